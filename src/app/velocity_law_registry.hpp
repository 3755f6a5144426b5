#pragma once
// The velocity-control laws a scenario can name as its controller `type` (docs/scenario.md,
// "Controller"). One entry per law: its name, and how it reads its `gains` map and builds
// itself for the controller model's N = 6 + n velocities.
#include <memory>
#include <string>

#include "aiauv/app/registry.hpp"
#include "aiauv/control/velocity_law.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv::app {

struct VelocityLawEntry {
  std::string name;
  /// Checks the keys of `gains`, reads them and builds the law (errors at the offending key).
  std::shared_ptr<const VelocityLaw> (*build)(const io::YamlNode& gains, int nv);
};

const Registry<VelocityLawEntry>& velocityLawRegistry();

}  // namespace aiauv::app
