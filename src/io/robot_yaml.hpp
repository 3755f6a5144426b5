#pragma once
// Readers for the robot and state sections, on an already parsed YAML node, so that a
// scenario file can embed a robot or an initial state and get the same checks and messages.
#include "aiauv/dynamics/plant_state.hpp"
#include "aiauv/model/robot_description.hpp"
#include "aiauv/model/robot_model.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv::io {

/// Reads a robot description from a map node (format: docs/robot-format.md).
RobotDescription readRobotDescription(const YamlNode& node);

/// A variant of a robot read from a file: the keys of `node` other than `file` (`name`,
/// `restoring`) replace the description's (docs/scenario.md, `robot`).
void applyRobotVariant(const YamlNode& node, RobotDescription& description);

/// "angle of joint '<name>'" for each joint of model, in joint order: the names of the
/// elements of a joint-angle list in messages.
std::vector<std::string> jointAngleNames(const RobotModel& model);

/// Reads a plant state for `model` from a map node (docs/robot-format.md, "State files").
PlantState readPlantState(const YamlNode& node, const RobotModel& model);

}  // namespace aiauv::io
