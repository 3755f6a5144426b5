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

/// A task from a shared library: `library` and `params` (docs/extending.md).
void readPluginTask(const io::YamlNode& t, const RobotModel& model, TaskSpec& spec) {
  spec.plugin = loadTaskPlugin(t, model);
}

// The keys of the built-in types; the task library checks what does not apply to a type (a
// point on an orientation task).
const std::vector<std::string> kLinkTaskKeys = {"link", "point_m", "components", "position_frame",
                                                "orientation_jacobian"};
const std::vector<std::string> kJointTaskKeys = {"point_m", "components", "position_frame",
                                                 "orientation_jacobian"};

template <TaskType Type>
TaskTypeEntry entry(std::vector<std::string> keys, std::vector<std::string> required = {},
                    std::string refusal_note = "",
                    void (*read)(const io::YamlNode&, const RobotModel&, TaskSpec&) = nullptr) {
  return {toString(Type),          Type, &componentsOf<Type>, std::move(keys), std::move(required),
          std::move(refusal_note), read};
}

bool takes(const TaskTypeEntry& e, const std::string& key) {
  return std::find(e.keys.begin(), e.keys.end(), key) != e.keys.end();
}

/// The types that take key.
std::vector<const TaskTypeEntry*> takers(const std::string& key) {
  std::vector<const TaskTypeEntry*> out;
  for (const TaskTypeEntry& e : taskTypeRegistry().entries())
    if (takes(e, key)) out.push_back(&e);
  return out;
}

/// "(`link_pose`, `link_position`, `link_orientation`) " before the meaning of a type key, or
/// "(all but `plugin`) " where one type does not take it.
std::string typesPrefix(const std::string& key) {
  std::string takes_it, not_it;
  int taking = 0, others = 0;
  for (const TaskTypeEntry& e : taskTypeRegistry().entries()) {
    std::string& list = takes(e, key) ? takes_it : not_it;
    list += (list.empty() ? "`" : ", `") + e.name + "`";
    ++(takes(e, key) ? taking : others);
  }
  return "(" + (others == 1 && taking > 1 ? "all but " + not_it : takes_it) + ") ";
}

/// "**required** for `link_pose`, ..." of a type key some types require.
std::string requiredText(const std::string& key) {
  std::string types;
  for (const TaskTypeEntry& e : taskTypeRegistry().entries())
    if (std::find(e.required.begin(), e.required.end(), key) != e.required.end())
      types += (types.empty() ? "`" : ", `") + e.name + "`";
  return "**required** for " + types;
}

/// The refusal of a type key by a type that does not take it.
std::string refusal(const TaskTypeEntry& e, const std::string& key) {
  const std::vector<const TaskTypeEntry*> t = takers(key);
  if (t.size() == 1) return "only a " + t.front()->name + " task has " + key;
  return "a " + e.name + " task has no " + key + e.refusal_note;
}

Json linkReferenceJson() {
  return Json::object().set("anyOf",
                            Json::array()
                                .push(Json::object().set("type", "string").set("minLength", 1))
                                .push(Json::object().set("type", "integer").set("minimum", 1)));
}

}  // namespace

const Registry<TaskTypeEntry>& taskTypeRegistry() {
  static const Registry<TaskTypeEntry> registry(
      "task type", {
                       entry<TaskType::kLinkPose>(kLinkTaskKeys, {"link"}),
                       entry<TaskType::kLinkPosition>(kLinkTaskKeys, {"link"}),
                       entry<TaskType::kLinkOrientation>(kLinkTaskKeys, {"link"}),
                       entry<TaskType::kJointConfiguration>(kJointTaskKeys),
                       entry<TaskType::kPlugin>({"library", "params"}, {"library"},
                                                " (its params choose what it is)", &readPluginTask),
                   });
  return registry;
}

void declareTaskTypeKeys(TaskSchema& s) {
  using C = TaskConfig;
  s.custom<int>("link", at(&C::spec, &TaskSpec::link), FieldType::kStructure, "", anyValue(),
                typesPrefix("link") + "the link",
                [](const io::YamlNode& v, const C&, const TaskReadContext& context) {
                  return linkIndex(v, *context.model);
                })
      .typeText("link name or 1-based number")
      .defaultText(requiredText("link"))
      .json(linkReferenceJson());
  s.vec3("point_m", at(&C::spec, &TaskSpec::point_m), "m", kMaxOffset_m,
         typesPrefix("point_m") + "position components: the point, link frame");
  s.custom<std::vector<int>>(
       "components", at(&C::spec, &TaskSpec::components), FieldType::kStructure, "", anyValue(),
       typesPrefix("components") +
           "the selected components, each once: `x y z roll pitch yaw` (pose), `x y z` "
           "(position), `roll pitch yaw` (orientation), joint names (joint task)",
       [](const io::YamlNode& v, const C&, const TaskReadContext& context) {
         return readComponents(v, context.component_names);
       })
      .typeText("list of names")
      .defaultText("all")
      .json(Json::object()
                .set("type", "array")
                .set("items", Json::object().set("type", "string"))
                .set("minItems", 1)
                .set("uniqueItems", true));
  s.choice<PositionErrorFrame>(
      "position_frame", at(&C::spec, &TaskSpec::position_frame),
      {{"link", PositionErrorFrame::kLink}, {"inertial", PositionErrorFrame::kInertial}},
      typesPrefix("position_frame") +
          "frame of the position error: `link` is the case study's p̃ = Rᵀ(p_d − p) with "
          "body-velocity Jacobian rows");
  s.choice<OrientationJacobian>(
      "orientation_jacobian", at(&C::spec, &TaskSpec::orientation_jacobian),
      {{"body_rates", OrientationJacobian::kBodyRates},
       {"analytic", OrientationJacobian::kAnalytic}},
      typesPrefix("orientation_jacobian") +
          "`body_rates`: the paper's rows of the body Jacobian (body angular rates); "
          "`analytic`: T(Θ) J_ω (Euler-angle rates)");
  s.structure("library", "path", Json::object().set("type", "string").set("minLength", 1),
              typesPrefix("library") +
                  "the task plug-in's shared library, relative to the file that holds the key "
                  "([extending.md](extending.md#a-plug-in-task))")
      .defaultText(requiredText("library"));
  s.structure("params", "map", Json::object().set("type", "object"),
              typesPrefix("params") + "the parameters the plug-in declares, checked at their keys")
      .defaultText("per the plug-in");
}

const std::vector<std::string>& taskTypeKeys() {
  static const std::vector<std::string> keys = [] {
    TaskSchema declared("task type keys");
    declareTaskTypeKeys(declared);
    return declared.keys();
  }();
  return keys;
}

void checkTaskTypeKeys(const TaskTypeEntry& entry, const io::YamlNode& task) {
  for (const std::string& k : taskTypeKeys())
    if (!takes(entry, k))
      if (auto v = task.find(k)) v->fail(refusal(entry, k));
  for (const std::string& k : taskTypeKeys())
    if (std::find(entry.required.begin(), entry.required.end(), k) != entry.required.end())
      task.required(k);  // a missing one is reported at the task
}

}  // namespace aiauv::app
