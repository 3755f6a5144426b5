#pragma once
// YAML readers shared by the scenario loader and the registries' entries (private: yaml-cpp
// stays out of the public headers). The plausibility bounds are those of docs/scenario.md.
#include <string>
#include <vector>

#include "aiauv/model/robot_model.hpp"
#include "io/config_schema.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv::app {

constexpr double kMaxGain = 1e9;
constexpr double kMaxDamping = 1e3;
constexpr double kMaxOffset_m = 1e3;

/// A scalar (applied to every component) or a list of `size` numbers, each checked by
/// `check(element, component index)`. count says what the size is in the length error ("6 + n
/// = 6 + 2: one per component of ζ, ...").
template <typename Check>
std::vector<double> scalarOrList(const io::YamlNode& node, int size, const std::string& count,
                                 Check check) {
  std::vector<double> out;
  if (node.isSequence()) {
    if (static_cast<int>(node.size()) != size)
      node.fail("expected " + std::to_string(size) + " values (" + count + "), got " +
                node.describe());
    int i = 0;
    for (const io::YamlNode& e : node.elements())
      out.push_back(check(e, i++));
  } else {
    for (int i = 0; i < size; ++i)
      out.push_back(check(node, i));
  }
  return out;
}

/// The value of a gain of a law's `gains` map: one number for every component of zeta, or a
/// list of 6 + n numbers, each read by the accessor of range (positive(kMaxGain),
/// nonNegative(kMaxGain): io::readNumber).
VecX readGain(const io::YamlNode& value, int nv, const io::Range& range);

/// A link of model by name or 1-based position (io::resolveLinkReference, the robot files' rule).
int linkIndex(const io::YamlNode& node, const RobotModel& model);

/// A number as load-time limit messages write it (ostream's default format: 1e+07, 0.001).
std::string formatNumber(double v);

/// A rate whose period is at least scenario_limits::kMinPeriodS and that gives at most
/// max_samples samples over duration_s (what: "output samples").
double readRate(const io::YamlNode& node, double duration_s, double max_samples,
                const char* what);

}  // namespace aiauv::app
