#pragma once
// The plug-in interface of kinematic tasks (docs/extending.md): a shared library built outside
// the project exports one extern "C" function, aiauv_task_plugin_v1, that returns the
// description of its task: name, interface version, the build (as for velocity-law plug-ins,
// velocity_law_plugin.hpp), the parameters it reads from the task's `params` map and a factory.
// A scenario names it as one task of the SRMTP stack:
//   {name: ..., type: plugin, library: libmytask.so, params: {...}, gain: [...], priority: ...,
//    setpoints: [...]}
// and the loader (src/app/task_plugin.cpp) checks it as it checks a law plug-in.
//
// The task itself is a TaskFunction (aiauv/kinematic_control/task_function.hpp). This header
// needs Eigen and the public model headers only; a plug-in links nothing of the project.
#include <Eigen/Core>

#include "aiauv/control/velocity_law_plugin.hpp"
#include "aiauv/kinematic_control/task_function.hpp"

namespace aiauv {

/// The version of this interface. A change of TaskFunction or TaskPlugin increments it (and the
/// entry point's name: aiauv_task_plugin_v<version>).
constexpr int kTaskPluginInterfaceVersion = 1;

/// The entry point's name, for dlsym.
#define AIAUV_TASK_PLUGIN_SYMBOL "aiauv_task_plugin_v1"

/// The PluginBuildInfo of the translation unit that expands it, with this interface's version.
#define AIAUV_TASK_PLUGIN_BUILD AIAUV_PLUGIN_BUILD_INFO(::aiauv::kTaskPluginInterfaceVersion)

/// The description the entry point returns (static storage).
struct TaskPlugin {
  PluginBuildInfo build;  ///< AIAUV_TASK_PLUGIN_BUILD
  const char* name;       ///< recorded as the task's plugin_name
  const char* description;
  /// Read from the task's `params` map; kPerComponent means one value per velocity (nv).
  const PluginParameter* parameters;
  int num_parameters;
  /// Builds the task for the controller's model from checked parameters; the caller owns the
  /// result. May throw std::exception: the message is reported at the task's params map.
  TaskFunction* (*create)(const RobotModel& model, const PluginParameters& parameters);
};

}  // namespace aiauv

/// The signature of the entry point a task plug-in exports (define it with extern "C").
using AiauvTaskPluginEntry = const aiauv::TaskPlugin* (*)();
