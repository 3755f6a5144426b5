#include "app/task_schema.hpp"

#include <algorithm>
#include <limits>

#include "aiauv/kinematic_control/task.hpp"
#include "app/scenario_schema.hpp"
#include "app/task_type_registry.hpp"
#include "app/yaml_values.hpp"

namespace aiauv::app {

namespace {

using io::YamlNode;

Json anyOf(std::vector<Json> options) {
  Json list = Json::array();
  for (Json& o : options)
    list.push(std::move(o));
  return Json::object().set("anyOf", std::move(list));
}

Json numberJson(double bound) {
  return Json::object().set("type", "number").set("minimum", -bound).set("maximum", bound);
}

Json listOf(Json item) {
  return Json::object().set("type", "array").set("items", std::move(item));
}

/// {key: value} and nothing else.
Json oneKey(const char* key, Json value) {
  return Json::object()
      .set("type", "object")
      .set("properties", Json::object().set(key, std::move(value)))
      .set("required", Json::strings({key}))
      .set("additionalProperties", false);
}

/// A schedule: a list of knots whose `value` is value.
Json scheduleJson(Json value) {
  SectionInfo knot = knotSchema().info();
  for (FieldInfo& f : knot.fields)
    if (f.key == "value") f.json = std::move(value);
  return listOf(jsonSchema(knot));
}

/// A set-point's value (docs/scenario.md, "Set-points"): numbers, angles in either form, `hold`
/// and {relative: ...} per component or for the whole vector.
Json setpointValueJson() {
  const Json hold = Json::object().set("const", "hold");
  const Json number = numberJson(kMaxSetpoint);
  const Json degrees = oneKey("deg", number);
  const Json component =
      anyOf({number, degrees, hold, oneKey("relative", anyOf({number, degrees}))});
  return anyOf({hold, listOf(component), oneKey("relative", listOf(anyOf({number, degrees}))),
                oneKey("deg", listOf(number))});
}

/// filter.max_velocity's value: m/s for a position, rad/s or {deg_s: x} for an angle.
Json maxVelocityJson() {
  const Json rate = Json::object()
                        .set("type", "number")
                        .set("exclusiveMinimum", 0.0)
                        .set("maximum", kMaxSetpoint);
  const Json component = anyOf({rate, oneKey("deg_s", Json::object().set("type", "number"))});
  return anyOf({component, listOf(component)});
}

/// The type column of a filter key: "number or m numbers in (0, 1e4]".
std::string numbers(double max) {
  return "number or m numbers in (0, " + docNumber(max) + "]";
}

/// A component of filter.max_velocity: m/s for a position, rad/s or {deg_s: x} for an angle.
double maxVelocity(const Task& task, const YamlNode& e, int i) {
  if (std::string(task.componentUnit(i)) != "rad") {
    if (e.isMap())
      e.fail("component '" + task.componentName(i) +
             "' is a position: its max_velocity is in m/s ({deg_s: x} is for angles)");
    return e.asPositiveDoubleAtMost(kMaxSetpoint);
  }
  const double rate = e.asAngularRate(kMaxSetpoint);
  if (!(rate > 0.0)) e.fail("must be positive, got " + std::to_string(rate) + " rad/s");
  return rate;
}

std::vector<ScheduleKnot> readSchedule(const YamlNode& node, int dimension, const std::string& what,
                                       double bound) {
  return readKnots(node, [&](const YamlNode& value, const YamlNode&) {
    if (!value.isSequence() || static_cast<int>(value.size()) != dimension)
      value.fail("expected " + std::to_string(dimension) + " values (" + what + "), got " +
                 value.describe());
    return VecX(value.asVecXBounded(dimension, bound));
  });
}

io::SectionSchema<ScheduleKnot, KnotReadContext> makeKnot() {
  using C = ScheduleKnot;
  io::SectionSchema<C, KnotReadContext> s("knot");
  s.number("time_s", at(&C::time_s), "s", nonNegative(kMaxDuration_s),
           "from this time on the value holds (`step`) or the ramp to the next knot starts "
           "(`linear`); strictly increasing from one knot to the next")
      .required()
      .checkWith([](const YamlNode& time, const C& k, const KnotReadContext& context) {
        if (context.previous && !(k.time_s > context.previous->time_s))
          time.fail("times must increase strictly (previous entry: " +
                    std::to_string(context.previous->time_s) + " s)");
      });
  s.custom<VecX>(
       "value", at(&C::value), FieldType::kStructure, "", anyValue(),
       "the schedule's value at `time_s`: as many numbers as the schedule has "
       "components (the tables of [`open_loop`](#open_loop), a task's "
       "[Set-points](#set-points))",
       [](const YamlNode& v, const C&, const KnotReadContext& context) { return context.value(v); })
      .typeText("list")
      .required();
  return s;
}

SectionSchema<OpenLoopScheduleConfig> makeOpenLoop() {
  using C = OpenLoopScheduleConfig;
  SectionSchema<C> s("open_loop");
  s.choice<Interpolation>("interpolation", at(&C::interpolation),
                          {{"step", Interpolation::kStep}, {"linear", Interpolation::kLinear}},
                          "how the schedules below go from one entry to the next");
  const Json input = scheduleJson(listOf(numberJson(kMaxInput)));
  const std::string bound = "|x| ≤ " + docNumber(kMaxInput);
  s.custom<std::vector<ScheduleKnot>>(
       "thrust_n", at(&C::thrust_n), FieldType::kStructure, "N", plausible(kMaxInput),
       "the thrusts, in the order of the robot's `thrusters`; saturated at ±`max_thrust_n`",
       [](const YamlNode& v, const C&, const ReadContext& context) {
         return readSchedule(v, context.model->numThrusters(), "one per thruster", kMaxInput);
       })
      .typeText("schedule of k values, each " + bound)
      .defaultText("none (zero)")
      .json(input);
  s.custom<std::vector<ScheduleKnot>>(
       "joint_torque_nm", at(&C::joint_torque_nm), FieldType::kStructure, "N m",
       plausible(kMaxInput),
       "the joint torques; saturated at ±`torque_limit_nm` where the joint has one",
       [](const YamlNode& v, const C&, const ReadContext& context) {
         return readSchedule(v, context.model->numJoints(), "one per joint", kMaxInput);
       })
      .typeText("schedule of n values, each " + bound)
      .defaultText("none (zero)")
      .json(input);
  s.custom<std::vector<ScheduleKnot>>(
       "generalized_force", at(&C::generalized_force), FieldType::kStructure, "N, N m",
       plausible(kMaxInput),
       "τ in ζ order ([forces u v w; moments p q r] on the base link in its frame, then joint "
       "torques), applied to the plant as it is: no allocation, no saturation. Not together "
       "with `thrust_n` or `joint_torque_nm`",
       [](const YamlNode& v, const C& c, const ReadContext& context) {
         if (!c.thrust_n.empty() || !c.joint_torque_nm.empty())
           v.fail("give either generalized_force (applied directly) or thrust_n/joint_torque_nm");
         const RobotModel& model = *context.model;
         return readSchedule(v, model.numVelocities(), io::zetaCount(model.numJoints()), kMaxInput);
       })
      .typeText("schedule of 6 + n values, each " + bound)
      .defaultText("none")
      .json(input);
  return s;
}

io::SectionSchema<FilterConfig, TaskReadContext> makeFilter() {
  using C = FilterConfig;
  io::SectionSchema<C, TaskReadContext> s("filter");
  const ReferenceFilterComponent defaults;
  s.custom<std::vector<double>>(
       "natural_frequency_rad_s", at(&C::natural_frequency_rad_s), FieldType::kNumberOrList,
       "rad/s", positive(kMaxFilterFrequency_rad_s), "ω of every component, or one per component",
       [](const YamlNode& v, const C&, const TaskReadContext& context) {
         return scalarOrList(v, context.dimension, context.count, [](const YamlNode& e, int) {
           return e.asPositiveDoubleAtMost(kMaxFilterFrequency_rad_s);
         });
       })
      .typeText(numbers(kMaxFilterFrequency_rad_s))
      .required();
  s.custom<std::vector<double>>(
       "damping", at(&C::damping), FieldType::kNumberOrList, "", positive(kMaxDamping),
       "ζ of the filter's second-order part (1: critically damped)",
       [](const YamlNode& v, const C&, const TaskReadContext& context) {
         return scalarOrList(v, context.dimension, context.count, [](const YamlNode& e, int) {
           return e.asPositiveDoubleAtMost(kMaxDamping);
         });
       })
      .typeText(numbers(kMaxDamping))
      .defaultText(docNumber(defaults.damping));
  s.custom<std::vector<double>>(
       "max_velocity", at(&C::max_velocity), FieldType::kNumberOrList, "m/s, rad/s",
       positive(kMaxSetpoint),
       "clamp on the filtered rate, in m/s for a position component and in rad/s or "
       "`{deg_s: x}` for an angle",
       [](const YamlNode& v, const C&, const TaskReadContext& context) {
         return scalarOrList(v, context.dimension, context.count, [&](const YamlNode& e, int i) {
           return maxVelocity(*context.task, e, i);
         });
       })
      .typeText(numbers(kMaxSetpoint) + ", `{deg_s: x}`")
      .defaultText("none")
      .json(maxVelocityJson());
  s.finally([defaults](const YamlNode&, C& c, const TaskReadContext& context) {
    const auto size = static_cast<size_t>(context.dimension);
    if (c.damping.empty()) c.damping.assign(size, defaults.damping);
    if (c.max_velocity.empty()) c.max_velocity.assign(size, defaults.max_velocity);
  });
  return s;
}

TaskSchema makeTask() {
  using C = TaskConfig;
  TaskSchema s("task");
  // The order of the keys is the order of the allowed-key list in messages.
  s.custom<std::string>(
       "name", at(&C::spec, &TaskSpec::name), FieldType::kString, "", anyValue(),
       "unique; its recorded signals are under `/tasks/<name>/` (no `/` or spaces)",
       [](const YamlNode& v, const C&, const TaskReadContext& context) {
         std::string name = v.asNonEmptyString();
         if (name.find_first_of("/ ") != std::string::npos)
           v.fail("task names are HDF5 group names: no '/' or spaces");
         if (context.names &&
             std::find(context.names->begin(), context.names->end(), name) != context.names->end())
           v.fail("duplicate task name '" + name + "'");
         return name;
       })
      .json(Json::object().set("type", "string").set("pattern", "^[^/ ]+$"))
      .required();
  std::vector<std::pair<std::string, TaskType>> types;
  for (const TaskTypeEntry& e : taskTypeRegistry().entries())
    types.emplace_back(e.name, e.type);
  s.choice<TaskType>("type", at(&C::spec, &TaskSpec::type), types,
                     "`link_pose`: position x y z and ZYX Euler roll pitch yaw of a link (6); "
                     "`link_position`: of a point on a link; `link_orientation`: Euler "
                     "components; `joint_configuration`: joint angles; `plugin`: a task from a "
                     "shared library ([extending.md](extending.md#a-plug-in-task))")
      .required();
  declareTaskTypeKeys(s);
  s.custom<VecX>("gain", at(&C::spec, &TaskSpec::gain), FieldType::kStructure, "1/s",
                 positive(kMaxGain), "diagonal of Λ_i",
                 [](const YamlNode& gain, const C&, const TaskReadContext& context) {
                   const int m = context.dimension;
                   if (!gain.isSequence() || static_cast<int>(gain.size()) != m)
                     gain.fail("expected " + std::to_string(m) + " gains (" + context.count +
                               "), got " + gain.describe());
                   VecX out(m);
                   for (int i = 0; i < m; ++i)
                     out[i] = gain.at(static_cast<size_t>(i)).asPositiveDoubleAtMost(kMaxGain);
                   return out;
                 })
      .typeText("m numbers in (0, " + docNumber(kMaxGain) + "], one per component")
      .json(Json::object()
                .set("type", "array")
                .set("items", Json::object()
                                  .set("type", "number")
                                  .set("exclusiveMinimum", 0.0)
                                  .set("maximum", kMaxGain))
                .set("minItems", 1))
      .required();
  s.integer("priority", at(&C::spec, &TaskSpec::priority), atLeast(1), "1 is the highest")
      .checkWith([](const YamlNode& priority, const C& c, const TaskReadContext& context) {
        if (context.null_space != NullSpaceMode::kStacked || !context.priorities) return;
        for (const auto& [p, line] : *context.priorities)
          if (p == c.spec.priority)
            priority.fail("priority " + std::to_string(p) + " is already taken (line " +
                          std::to_string(line) +
                          "); the stacked null-space mode needs one task "
                          "per priority (use null_space: per_level for eq. 34)");
      })
      .required();
  s.structure("setpoints", "schedule of m values", scheduleJson(setpointValueJson()),
              "raw set-points σ_d(t), metres and radians, inertial frame (knots as in "
              "[`open_loop`](#open_loop); each value as under [Set-points](#set-points)); every "
              "`time_s` is an event")
      .required()
      .readAfter({"interpolation"});  // the schedule is built with its interpolation
  s.choice<Interpolation>("interpolation", at(&C::interpolation),
                          {{"step", Interpolation::kStep}, {"linear", Interpolation::kLinear}},
                          "of the set-point schedule");
  s.structure("filter", "map, or `none`",
              anyOf({Json::object().set("const", "none"), jsonSchema(filterSchema().info())}),
              "third-order reference filter per component, see [Filters](#filters) "
              "([control.md](control.md#set-points-and-reference-filters))")
      .defaultText("none (unfiltered)");
  return s;
}

}  // namespace

const TaskSchema& taskSchema() {
  static const TaskSchema s = makeTask();
  return s;
}
const io::SectionSchema<FilterConfig, TaskReadContext>& filterSchema() {
  static const io::SectionSchema<FilterConfig, TaskReadContext> s = makeFilter();
  return s;
}
const io::SectionSchema<ScheduleKnot, KnotReadContext>& knotSchema() {
  static const io::SectionSchema<ScheduleKnot, KnotReadContext> s = makeKnot();
  return s;
}
const SectionSchema<OpenLoopScheduleConfig>& openLoopSchema() {
  static const SectionSchema<OpenLoopScheduleConfig> s = makeOpenLoop();
  return s;
}

std::vector<ScheduleKnot> readKnots(
    const YamlNode& node,
    const std::function<VecX(const YamlNode& value, const YamlNode& knot)>& read_value) {
  std::vector<ScheduleKnot> knots;
  for (const YamlNode& knot : node.elements()) {
    ScheduleKnot k;
    const KnotReadContext context{knots.empty() ? nullptr : &knots.back(),
                                  [&](const YamlNode& value) { return read_value(value, knot); }};
    knotSchema().read(knot, k, context);
    knots.push_back(std::move(k));
  }
  return knots;
}

Json taskListJsonSchema() {
  // The keys each type refuses and requires, as if/then conditions (the loader's check).
  Json conditions = Json::array();
  for (const TaskTypeEntry& e : taskTypeRegistry().entries()) {
    Json refused = Json::object();
    for (const std::string& k : taskTypeKeys())
      if (std::find(e.keys.begin(), e.keys.end(), k) == e.keys.end())
        refused.set(k, Json::object().set("not", Json::object()));  // reported at the key
    Json then = Json::object().set("properties", std::move(refused));
    if (!e.required.empty()) then.set("required", Json::strings(e.required));
    conditions.push(
        Json::object()
            .set("if", Json::object()
                           .set("properties",
                                Json::object().set("type", Json::object().set("const", e.name)))
                           .set("required", Json::strings({"type"})))
            .set("then", std::move(then)));
  }
  Json task = jsonSchema(taskSchema().info());
  task.set("allOf", std::move(conditions));
  return Json::object().set("type", "array").set("minItems", 1).set("items", std::move(task));
}

}  // namespace aiauv::app
