#pragma once
// The declared keys of what the scenario schedules (docs/scenario.md): an element of
// kinematic_control.tasks, its reference `filter`, a schedule knot (a task's set-points, the
// open-loop schedules) and the `open_loop` section, each key once (app/config_schema.hpp). The
// task types' own keys (link, components, library, ...) are declared by the task type registry
// (task_type_registry.cpp) into the task's list, which is so the allowed-key list of a task.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "aiauv/app/scenario.hpp"
#include "app/config_schema.hpp"

namespace aiauv {
class Task;
}

namespace aiauv::app {

/// One element of kinematic_control.tasks as its declared keys read it (the set-points and the
/// filter are read by the loader, with the task checked by the task library).
struct TaskConfig {
  TaskSpec spec;
  Interpolation interpolation = Interpolation::kStep;  ///< of the set-point schedule
};

/// A task's `filter` map: one value per selected component of the task.
struct FilterConfig {
  std::vector<double> natural_frequency_rad_s;
  std::vector<double> damping;       ///< every component's default when not given
  std::vector<double> max_velocity;  ///< m/s or rad/s; +inf (no clamp) when not given
};

/// What a task's readers and its filter's consult besides their own keys.
struct TaskReadContext {
  const RobotModel* model = nullptr;  ///< the controller's robot
  NullSpaceMode null_space = NullSpaceMode::kPerLevel;
  const std::vector<std::string>* names = nullptr;  ///< the tasks read before this one
  /// Their (priority, line), for the stacked mode's one task per priority.
  const std::vector<std::pair<int, int>>* priorities = nullptr;
  std::vector<std::string> component_names;  ///< every component of the task's type
  int dimension = 0;                         ///< the number of selected components
  std::string count;           ///< "one per component of task 'centre': x y z roll pitch yaw"
  const Task* task = nullptr;  ///< the task as the task library checked it (the filter)
};

/// What a knot's readers consult: the knot before it and how the schedule reads a value.
struct KnotReadContext {
  const ScheduleKnot* previous = nullptr;
  std::function<VecX(const io::YamlNode& value)> value;
};

using TaskSchema = io::SectionSchema<TaskConfig, TaskReadContext>;

/// An element of kinematic_control.tasks: name, type, the task types' keys, gain, priority,
/// setpoints (read by the loader), interpolation and filter (read with filterSchema).
const TaskSchema& taskSchema();
const io::SectionSchema<FilterConfig, TaskReadContext>& filterSchema();
const io::SectionSchema<ScheduleKnot, KnotReadContext>& knotSchema();
/// open_loop (the context's model is the plant).
const SectionSchema<OpenLoopScheduleConfig>& openLoopSchema();

/// The knots of a schedule, each read by knotSchema: strictly increasing times, each value
/// read by read_value(value node, knot node).
std::vector<ScheduleKnot> readKnots(
    const io::YamlNode& node,
    const std::function<VecX(const io::YamlNode& value, const io::YamlNode& knot)>& read_value);

/// The JSON Schema of kinematic_control.tasks: the list, each task with the keys its type
/// takes and requires as if/then conditions.
Json taskListJsonSchema();

}  // namespace aiauv::app
