#pragma once
// The task types a kinematic_control task's `type` names (docs/scenario.md, "Tasks"):
// link_pose, link_position, link_orientation, joint_configuration. Each entry names its
// components as the `components` key writes them and reads the keys specific to its type;
// the task library (kinematic_control/task.hpp) computes the value, error and Jacobian.
#include <string>
#include <vector>

#include "aiauv/app/registry.hpp"
#include "aiauv/kinematic_control/task.hpp"
#include "aiauv/model/robot_model.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv::app {

struct TaskTypeEntry {
  std::string name;
  TaskType type = TaskType::kLinkPose;
  /// The names of every component, in index order (a task without `components` has all).
  std::vector<std::string> (*component_names)(const RobotModel& model) = nullptr;
  /// Reads the type's keys of one task (link, point_m, components, frames) into spec.
  void (*read)(const io::YamlNode& task, const RobotModel& model, TaskSpec& spec) = nullptr;
};

const Registry<TaskTypeEntry>& taskTypeRegistry();

}  // namespace aiauv::app
