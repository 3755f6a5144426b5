#pragma once
// Loading scenarios (docs/scenario.md): strict validation with file, key path and line, robot
// files found through a search path, and command-line --set overrides applied before the
// checks, so an override gets exactly the validation a value in the file gets.
#include <string>
#include <vector>

#include "aiauv/io/input_error.hpp"
#include "aiauv/sim/scenario.hpp"

namespace aiauv {

/// One `--set key.path=value` override. value is YAML (a number, a word, [1, 2, 3], ...).
struct ScenarioOverride {
  std::string key_path;  ///< e.g. "integrator.rtol", "initial_state.joint_angles[2]"
  std::string value;
};

/// Splits "key.path=value"; throws InputError (file "--set") for a malformed argument.
ScenarioOverride parseOverride(const std::string& argument);

/// Loads and validates a scenario file, with overrides applied in order.
Scenario loadScenario(const std::string& path, const std::vector<ScenarioOverride>& overrides = {});

/// Resolves a robot (or other config) reference: an absolute path as is; a relative one
/// against the scenario's directory, then each directory of $AIAUV_CONFIG_PATH (colon-
/// separated), then the repository's configs/ directory. Returns "" when nothing exists.
std::string resolveConfigPath(const std::string& reference, const std::string& scenario_dir);

}  // namespace aiauv
