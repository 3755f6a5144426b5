#include "app/yaml_values.hpp"

#include <sstream>

#include "aiauv/app/scenario.hpp"
#include "io/link_reference.hpp"

namespace aiauv::app {

VecX readGain(const io::YamlNode& value, int nv, const io::Range& range) {
  io::FieldInfo element;
  element.range = range;
  const std::vector<double> values =
      scalarOrList(value, nv, io::zetaCount(nv - 6),
                   [&](const io::YamlNode& e, int) { return io::readNumber(e, element); });
  return Eigen::Map<const VecX>(values.data(), nv);
}

int linkIndex(const io::YamlNode& node, const RobotModel& model) {
  std::vector<std::string> names;
  names.reserve(model.links().size());
  for (const LinkModel& l : model.links())
    names.push_back(l.name);
  return io::resolveLinkReference(node, names);
}

std::string formatNumber(double v) {
  std::ostringstream ss;
  ss << v;
  return ss.str();
}

double readRate(const io::YamlNode& node, double duration_s, double max_samples,
                const char* what) {
  const double rate_hz = node.asPositiveDouble();
  if (1.0 / rate_hz < scenario_limits::kMinPeriodS)
    node.fail("the sample period 1/rate_hz = " + formatNumber(1.0 / rate_hz) +
              " s is below the limit of " + formatNumber(scenario_limits::kMinPeriodS) + " s");
  if (duration_s * rate_hz > max_samples)
    node.fail(formatNumber(rate_hz) + " Hz over duration_s = " + formatNumber(duration_s) +
              " s gives " + formatNumber(duration_s * rate_hz) + " " + what +
              ", more than the limit of " + formatNumber(max_samples));
  return rate_hz;
}

}  // namespace aiauv::app
