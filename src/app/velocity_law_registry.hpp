#pragma once
// The velocity-control laws a scenario can name as its controller `type` (docs/scenario.md,
// "Controller"). One entry per law: its name, its `gains` map declared key by key
// (io/config_schema.hpp: the reader, the allowed keys, the doc table `schema scenario --markdown
// gains.<law>` and the JSON Schema come from it), and how it builds itself for the controller
// model's N = 6 + n velocities.
#include <functional>
#include <memory>
#include <string>

#include "aiauv/app/registry.hpp"
#include "aiauv/control/velocity_law.hpp"
#include "io/config_schema.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv::app {

/// What a law's gains reader may consult besides the map: N, the length of a per-component list.
struct GainsContext {
  int nv = 0;
};
template <typename Gains>
using GainsSchema = io::SectionSchema<Gains, GainsContext>;

struct VelocityLawEntry {
  std::string name;
  /// The declared gains (section "gains.<name>").
  io::SectionInfo gains;
  /// Reads a `gains` map by that declaration and builds the law (errors at the offending key).
  std::function<std::shared_ptr<const VelocityLaw>(const io::YamlNode& gains, int nv)> build;
};

const Registry<VelocityLawEntry>& velocityLawRegistry();

}  // namespace aiauv::app
