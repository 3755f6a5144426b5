#pragma once
// Loading a task plug-in (include/aiauv/control/task_plugin.hpp, docs/extending.md)
// through the loader the velocity-law plug-ins use (plugin_library.hpp): the library, the
// version and build checks, the `params` map against the declared parameters and the factory.
// Every failure is an InputError at the task's keys (exit code 3); an exception of the task
// during the run becomes a NumericalError.
#include <memory>

#include "aiauv/app/scenario.hpp"
#include "aiauv/kinematic_control/task.hpp"
#include "aiauv/model/robot_model.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv::app {

/// The plug-in task one `type: plugin` entry of kinematic_control.tasks names: `library` and its
/// `params`, for the controller's model.
std::shared_ptr<const TaskFunction> loadTaskPlugin(const io::YamlNode& task,
                                                   const RobotModel& model);

/// The library record of a task loaded by loadTaskPlugin (null for any other task).
const VelocityLawPluginRecord* taskPluginRecord(const TaskSpec& spec);

}  // namespace aiauv::app
