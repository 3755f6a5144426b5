#pragma once
// Loading a velocity-law plug-in (include/aiauv/control/velocity_law_plugin.hpp,
// docs/extending.md): dlopen, the entry point, the version and build checks, the gains against
// the declared parameters, and the factory. Every failure is an InputError at the controller's
// keys (exit code 3); an exception of the law during the run becomes a NumericalError.
#include <cstdint>
#include <memory>
#include <string>

#include "aiauv/app/scenario.hpp"
#include "aiauv/control/velocity_law.hpp"
#include "app/plugin_library.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv::app {

struct LoadedVelocityLawPlugin {
  std::shared_ptr<const VelocityLaw> law;  ///< keeps the library loaded while it lives
  VelocityLawPluginRecord record;
};

/// The plug-in the controller section names: `library` (a path; a relative one is relative to
/// the directory of the file that holds the key) and its `gains` map, for N = nv velocities.
LoadedVelocityLawPlugin loadVelocityLawPlugin(const io::YamlNode& controller, int nv);

}  // namespace aiauv::app
