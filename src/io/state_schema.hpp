#pragma once
// The declared keys of a state file and of a scenario's `initial_state` (docs/robot-format.md,
// "State files"): each key once (io/config_schema.hpp), read by readPlantState, printed by
// `aiauv-sim schema state` as a JSON Schema and as the key table of docs/robot-format.md.
#include "aiauv/dynamics/plant_state.hpp"
#include "aiauv/model/robot_model.hpp"
#include "io/config_schema.hpp"

namespace aiauv::io {

// Plausibility ranges of state components; angles: YamlNode::kMaxAngle_rad.
constexpr double kMaxPosition_m = 1e6;
constexpr double kMaxVelocity = 1e3;  // m/s and rad/s
/// How far a quaternion's norm may be from 1 (rounding in hand-written values; the messages
/// and the docs write it as 1e-3).
constexpr double kQuaternionNormTolerance = 1e-3;

/// A state's readers consult the robot: the number and names of its joints.
struct StateReadContext {
  const RobotModel* model = nullptr;
};

const SectionSchema<PlantState, StateReadContext>& stateSchema();

/// The state's one section ("top").
std::vector<SectionInfo> stateSections();

/// The JSON Schema (draft 2020-12) of a state, without the document's header: what a
/// scenario's `initial_state` holds.
Json stateSectionJsonSchema();
/// The JSON Schema of a state file.
Json stateJsonSchema();

}  // namespace aiauv::io
