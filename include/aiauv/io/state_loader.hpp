#pragma once
// Loading an initial plant state (configuration and velocity) from YAML; format in
// docs/robot-format.md, section "State files". Problems are reported as InputError.
#include <string>
#include <vector>

#include "aiauv/dynamics/plant_state.hpp"
#include "aiauv/io/input_error.hpp"
#include "aiauv/model/robot_model.hpp"

namespace aiauv {

/// Parses a state for `model` from YAML text; source_name stands in for the file name.
/// Absent keys default to zero position, identity orientation, zero joint angles and zero
/// velocity.
PlantState parsePlantState(const std::string& yaml_text, const std::string& source_name,
                           const RobotModel& model);

/// The top-level keys of a state file (the loader's key check; `validate` tells a state file by
/// them).
const std::vector<std::string>& stateFileKeys();

/// Reads and parses a state file for `model`.
PlantState loadPlantState(const std::string& path, const RobotModel& model);

}  // namespace aiauv
