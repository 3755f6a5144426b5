#include "app/task_type_registry.hpp"

#include <algorithm>

#include "app/task_plugin.hpp"
#include "app/yaml_values.hpp"

namespace aiauv::app {
namespace {

/// The task library's component names of one type (kinematic_control/task.hpp): one list.
template <TaskType Type>
std::vector<std::string> componentsOf(const RobotModel& model) {
  return taskComponentNames(Type, model);
}

/// `components`: distinct names of the type's components, at least one.
std::vector<int> readComponents(const io::YamlNode& node, const std::vector<std::string>& names) {
  std::vector<int> out;
  for (const io::YamlNode& e : node.elements()) {
    const int c = static_cast<int>(e.asChoice(names));
    if (std::find(out.begin(), out.end(), c) != out.end()) e.fail("component given twice");
    out.push_back(c);
  }
  if (out.empty()) node.fail("expected at least one component");
  return out;
}

/// The keys every type may have after `link`; the task library checks what does not apply.
void readCommonKeys(const io::YamlNode& t, const std::vector<std::string>& component_names,
                    TaskSpec& spec) {
  if (auto v = t.find("point_m")) spec.point_m = v->asVec3Bounded(kMaxOffset_m);
  if (auto v = t.find("components")) spec.components = readComponents(*v, component_names);
  if (auto v = t.find("position_frame"))
    spec.position_frame = v->asChoice({"link", "inertial"}) == 0 ? PositionErrorFrame::kLink
                                                                 : PositionErrorFrame::kInertial;
  if (auto v = t.find("orientation_jacobian"))
    spec.orientation_jacobian = v->asChoice({"body_rates", "analytic"}) == 0
                                    ? OrientationJacobian::kBodyRates
                                    : OrientationJacobian::kAnalytic;
}

template <TaskType Type>
void readLinkTask(const io::YamlNode& t, const RobotModel& model, TaskSpec& spec) {
  for (const char* key : {"library", "params"})
    if (auto v = t.find(key)) v->fail(std::string("only a plugin task has ") + key);
  spec.link = linkIndex(t.required("link"), model);
  readCommonKeys(t, taskComponentNames(Type, model), spec);
}

void readJointTask(const io::YamlNode& t, const RobotModel& model, TaskSpec& spec) {
  if (auto v = t.find("link")) v->fail("a joint_configuration task has no link");
  for (const char* key : {"library", "params"})
    if (auto v = t.find(key)) v->fail(std::string("only a plugin task has ") + key);
  readCommonKeys(t, taskComponentNames(TaskType::kJointConfiguration, model), spec);
}

/// A task from a shared library: `library` and `params` (docs/extending.md); the keys of the
/// built-in types do not apply.
void readPluginTask(const io::YamlNode& t, const RobotModel& model, TaskSpec& spec) {
  for (const char* key : {"link", "point_m", "components", "position_frame",
                          "orientation_jacobian"})
    if (auto v = t.find(key))
      v->fail(std::string("a plugin task has no ") + key + " (its params choose what it is)");
  spec.plugin = loadTaskPlugin(t, model);
}

template <TaskType Type>
TaskTypeEntry entry(void (*read)(const io::YamlNode&, const RobotModel&, TaskSpec&)) {
  return {toString(Type), Type, &componentsOf<Type>, read};
}

}  // namespace

const Registry<TaskTypeEntry>& taskTypeRegistry() {
  static const Registry<TaskTypeEntry> registry(
      "task type",
      {
          entry<TaskType::kLinkPose>(&readLinkTask<TaskType::kLinkPose>),
          entry<TaskType::kLinkPosition>(&readLinkTask<TaskType::kLinkPosition>),
          entry<TaskType::kLinkOrientation>(&readLinkTask<TaskType::kLinkOrientation>),
          entry<TaskType::kJointConfiguration>(&readJointTask),
          entry<TaskType::kPlugin>(&readPluginTask),
      });
  return registry;
}

}  // namespace aiauv::app
