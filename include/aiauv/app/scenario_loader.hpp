#pragma once
// Loading scenarios (docs/scenario.md): strict validation with file, key path and line, robot
// files found through a search path, and command-line --set overrides applied before the
// checks, so an override gets exactly the validation a value in the file gets.
#include <string>
#include <vector>

#include "aiauv/io/input_error.hpp"
#include "aiauv/app/scenario.hpp"

namespace aiauv {

/// One `--set key.path=value` override. value is YAML (a number, a word, [1, 2, 3], ...).
struct ScenarioOverride {
  std::string key_path;  ///< e.g. "integrator.rtol", "initial_state.joint_angles[2]"
  std::string value;
};

/// Splits "key.path=value"; throws InputError (file "--set") for a malformed argument.
ScenarioOverride parseOverride(const std::string& argument);

/// The top-level keys of a scenario file (the loader's key check; `validate` tells a scenario by
/// them).
const std::vector<std::string>& scenarioFileKeys();

/// Loads and validates a scenario file, with overrides applied in order.
Scenario loadScenario(const std::string& path, const std::vector<ScenarioOverride>& overrides = {});

/// The outcome of looking up a config reference (docs/scenario.md, "Config files").
struct ConfigSearch {
  std::string path;                   ///< absolute; empty when nothing was found
  std::string origin;                 ///< which step of the search order found it
  bool fallback = false;              ///< only the build's own configs/ directory had it
  std::vector<std::string> searched;  ///< every candidate tried, in order
};

/// Looks a reference up: an absolute path as is; a relative one in the scenario's directory,
/// then each directory of $AIAUV_CONFIG_PATH (colon-separated), then the configs/ directory of
/// the nearest enclosing directory of the scenario that has one (a checkout or copy of the
/// repository), then share/aiauv/configs/ of the installation the running binary belongs to
/// (<prefix>/bin/.. when installed), then the configs/ directory of the source tree the binary
/// was built from. The first candidate that exists as a directory entry of any kind wins (so
/// that the reader can say what it is when it is not a regular file).
ConfigSearch searchConfigPath(const std::string& reference, const std::string& scenario_dir);

/// searchConfigPath(...).path.
std::string resolveConfigPath(const std::string& reference, const std::string& scenario_dir);

}  // namespace aiauv
