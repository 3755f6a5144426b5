#pragma once
// The task types a kinematic_control task's `type` names (docs/scenario.md, "Tasks"):
// link_pose, link_position, link_orientation, joint_configuration, plugin. Each entry names its
// components as the `components` key writes them and the type keys it takes, of those
// declareTaskTypeKeys declares into the task's list (app/task_schema.hpp); the task library
// (kinematic_control/task.hpp) computes the value, error and Jacobian.
#include <string>
#include <vector>

#include "aiauv/app/registry.hpp"
#include "aiauv/kinematic_control/task.hpp"
#include "aiauv/model/robot_model.hpp"
#include "app/task_schema.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv::app {

struct TaskTypeEntry {
  std::string name;
  TaskType type = TaskType::kLinkPose;
  /// The names of every component, in index order (a task without `components` has all).
  std::vector<std::string> (*component_names)(const RobotModel& model) = nullptr;
  /// The declared type keys this type takes (declareTaskTypeKeys); a task of this type that
  /// has one of the others is refused at that key.
  std::vector<std::string> keys;
  /// Those of its keys it requires.
  std::vector<std::string> required;
  /// Added to its refusal of a type key: " (its params choose what it is)".
  std::string refusal_note;
  /// Reads what its keys' declarations leave to the type (a plug-in's library and params);
  /// null when they read everything.
  void (*read)(const io::YamlNode& task, const RobotModel& model, TaskSpec& spec) = nullptr;
};

const Registry<TaskTypeEntry>& taskTypeRegistry();

/// Declares the keys only some task types take (link, point_m, components, position_frame,
/// orientation_jacobian, library, params), each once, into a task's list.
void declareTaskTypeKeys(TaskSchema& schema);
/// The keys declareTaskTypeKeys declares, in their order.
const std::vector<std::string>& taskTypeKeys();

/// The type keys of one task of type `entry`, before the schema reads them: a declared type key
/// the type does not take is an error at that key, one it requires and that is missing an error
/// at the task. The loader then runs the entry's own `read` after the last of taskTypeKeys().
void checkTaskTypeKeys(const TaskTypeEntry& entry, const io::YamlNode& task);

}  // namespace aiauv::app
