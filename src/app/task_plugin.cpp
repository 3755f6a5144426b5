#include "app/task_plugin.hpp"

#include <string>
#include <utility>

#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/control/task_plugin.hpp"
#include "app/plugin_library.hpp"

namespace aiauv::app {
namespace {

/// A failure of plug-in code during the run: a numerical failure (status failed, exit code 1).
class TaskPluginError : public NumericalError {
 public:
  using NumericalError::NumericalError;
};

/// The plug-in's task with the library it lives in (destroyed first) and its record. Calls
/// forward to the task; what it throws becomes a TaskPluginError naming the plug-in.
class LoadedTaskFunction final : public TaskFunction {
 public:
  LoadedTaskFunction(std::shared_ptr<void> library, std::unique_ptr<TaskFunction> task,
                     VelocityLawPluginRecord record)
      : library_(std::move(library)), task_(std::move(task)), record_(std::move(record)) {}

  const VelocityLawPluginRecord& record() const { return record_; }

  int dimension() const override { return task_->dimension(); }
  const char* componentName(int i) const override { return task_->componentName(i); }
  bool isAngle(int i) const override { return task_->isAngle(i); }
  bool isWrapped(int i) const override { return task_->isWrapped(i); }
  void value(const DynamicsWorkspace& ws, const Configuration& config,
             Eigen::Ref<VecX> sigma) const override {
    guarded("value", [&] { task_->value(ws, config, sigma); });
  }
  void error(const DynamicsWorkspace& ws, const Eigen::Ref<const VecX>& desired,
             const Eigen::Ref<const VecX>& sigma, Eigen::Ref<VecX> err) const override {
    guarded("error", [&] { task_->error(ws, desired, sigma, err); });
  }
  void jacobian(const RobotModel& model, const DynamicsWorkspace& ws,
                Eigen::Ref<MatX> J) const override {
    guarded("jacobian", [&] { task_->jacobian(model, ws, J); });
  }
  bool hasRates() const override { return task_->hasRates(); }
  void jacobianRate(const RobotModel& model, const DynamicsWorkspace& ws,
                    Eigen::Ref<MatX> J_dot) const override {
    guarded("jacobianRate", [&] { task_->jacobianRate(model, ws, J_dot); });
  }
  void errorRate(const DynamicsWorkspace& ws, const Eigen::Ref<const VecX>& zeta,
                 const Eigen::Ref<const VecX>& desired_dot, const Eigen::Ref<const VecX>& err,
                 Eigen::Ref<VecX> error_dot) const override {
    guarded("errorRate", [&] { task_->errorRate(ws, zeta, desired_dot, err, error_dot); });
  }

 private:
  /// Runs plug-in code; what it throws becomes a TaskPluginError naming the plug-in and `where`.
  template <class Call>
  void guarded(const char* where, Call&& call) const {
    try {
      call();
    } catch (...) {
      throw TaskPluginError("task plug-in '" + record_.name + "' failed in " + where + ": " +
                            currentExceptionText());
    }
  }

  std::shared_ptr<void> library_;
  std::unique_ptr<TaskFunction> task_;
  VelocityLawPluginRecord record_;
};

}  // namespace

std::shared_ptr<const TaskFunction> loadTaskPlugin(const io::YamlNode& task,
                                                   const RobotModel& model) {
  const io::YamlNode library_node = task.required("library");
  VelocityLawPluginRecord rec;
  const OpenedPluginLibrary lib = openPluginLibrary(
      library_node, AIAUV_TASK_PLUGIN_SYMBOL, "include/aiauv/control/task_plugin.hpp",
      rec);
  const TaskPlugin* plugin =
      callPluginEntry<TaskPlugin>(library_node, lib, rec.library, AIAUV_TASK_PLUGIN_SYMBOL);
  if (!plugin || !plugin->name || !plugin->create ||
      (plugin->num_parameters > 0 && !plugin->parameters) || plugin->num_parameters < 0)
    library_node.fail("plug-in library " + rec.library + ": " + AIAUV_TASK_PLUGIN_SYMBOL +
                      " returned an incomplete description (name, create and parameters)");
  checkPluginBuild(library_node, plugin->name, plugin->build, AIAUV_TASK_PLUGIN_BUILD, "task",
                   rec);
  checkPluginParameterList(library_node, rec, plugin->parameters, plugin->num_parameters);
  const int nv = model.numVelocities();
  const PluginParameters values =
      readPluginParameters(task, "params", plugin->parameters, plugin->num_parameters, nv);
  const std::optional<io::YamlNode> params = task.find("params");
  const io::YamlNode& at = params ? *params : library_node;
  std::unique_ptr<TaskFunction> function;
  try {
    function.reset(plugin->create(model, values));
  } catch (...) {
    at.fail("plug-in '" + rec.name + "' refused its parameters: " + currentExceptionText());
  }
  if (!function) at.fail("plug-in '" + rec.name + "' built no task (create returned null)");
  if (function->dimension() < 1)
    at.fail("plug-in '" + rec.name + "' built a task of " +
            std::to_string(function->dimension()) + " components (at least one)");
  return std::make_shared<const LoadedTaskFunction>(lib.library, std::move(function),
                                                    std::move(rec));
}

const VelocityLawPluginRecord* taskPluginRecord(const TaskSpec& spec) {
  const auto* loaded = dynamic_cast<const LoadedTaskFunction*>(spec.plugin.get());
  return loaded ? &loaded->record() : nullptr;
}

}  // namespace aiauv::app
