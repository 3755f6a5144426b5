#include "aiauv/app/scenario_loader.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/kinematic_control/task_function.hpp"
#include "aiauv/model/robot_model.hpp"
#include "app/controller_registry.hpp"
#include "app/controller_schema.hpp"
#include "app/integrator_registry.hpp"
#include "app/key_path.hpp"
#include "app/registry_yaml.hpp"
#include "app/scenario_schema.hpp"
#include "app/task_schema.hpp"
#include "app/task_type_registry.hpp"
#include "app/yaml_values.hpp"
#include "io/input_file.hpp"
#include "io/robot_yaml.hpp"
#include "io/yaml_reader.hpp"

#ifndef AIAUV_CONFIG_DIR
#define AIAUV_CONFIG_DIR ""
#endif

namespace aiauv {
namespace fs = std::filesystem;

namespace {

using app::formatNumber;
using app::kMaxSetpoint;
using io::YamlNode;

// ---- --set overrides ---------------------------------------------------------------------

using PathSegment = app::KeyPathSegment;

/// The segments of a --set key path (app/key_path.hpp; no [*]), errors located at --set.
std::vector<PathSegment> splitKeyPath(const std::string& path) {
  try {
    return app::parseKeyPath(path);
  } catch (const app::KeyPathError& e) {
    if (e.kind() != app::KeyPathError::Kind::kMalformed)
      throw InputError("--set", path.substr(0, 40) + "...", 0, e.what());
    throw InputError("--set", path, 0, std::string("malformed key path: ") + e.what());
  }
}

// yaml-cpp nodes have reference semantics and assigning one Node to another rebinds shared
// data, so the path is walked by recursion on copies, never by re-assigning a cursor.
void setAtPath(YAML::Node node, const std::vector<PathSegment>& segs, size_t i,
               const YAML::Node& value, const std::string& full) {
  const PathSegment& s = segs[i];
  const bool last = i + 1 == segs.size();
  if (s.key.empty()) {
    if (!node.IsSequence())
      throw InputError("--set", full, 0, "cannot index into a value that is not a list");
    if (s.index >= static_cast<long>(node.size()))
      throw InputError("--set", full, 0,
                       "list index " + std::to_string(s.index) + " is out of range (the list has " +
                           std::to_string(node.size()) + " elements)");
    if (last) {
      node[static_cast<size_t>(s.index)] = value;
      return;
    }
    setAtPath(node[static_cast<size_t>(s.index)], segs, i + 1, value, full);
    return;
  }
  if (node.IsDefined() && !node.IsNull() && !node.IsMap())
    throw InputError("--set", full, 0,
                     "cannot set key '" + s.key + "' inside a value that is not a map");
  if (last) {
    node[s.key] = value;
    return;
  }
  if (!node[s.key].IsDefined() || node[s.key].IsNull())
    node[s.key] = YAML::Node(YAML::NodeType::Map);
  setAtPath(node[s.key], segs, i + 1, value, full);
}

std::string joinPaths(const std::vector<std::string>& paths) {
  std::string out;
  for (const std::string& p : paths)
    out += (out.empty() ? "" : ", ") + p;
  return out.empty() ? "nothing (an absolute path that does not exist)" : out;
}

/// The file a reference names, recorded in `resolved`; a reference that matches nothing is an
/// error at node listing every candidate tried.
std::string resolveReference(const YamlNode& node, const std::string& what, const std::string& dir,
                             std::vector<ConfigResolution>& resolved) {
  const std::string ref = node.asNonEmptyString();
  const ConfigSearch found = searchConfigPath(ref, dir);
  if (found.path.empty())
    node.fail(what + " file '" + ref + "' not found (searched: " + joinPaths(found.searched) + ")");
  resolved.push_back({node.path(), ref, found.path, found.origin, found.fallback});
  return found.path;
}

/// `--set controller.gains.phi=0.02` on a scenario whose controller is a file reference: the
/// referenced file's content replaces the reference first (the section becomes inline, and the
/// resolved scenario stored in the output shows the values used), so gain and parameter sweeps
/// work without copying files. The same for kinematic_control, robot and controller_robot. The
/// file is read by the strict reader, and its name is kept so that errors in it name it.
void inlineReferencedSection(const YamlNode& root, const std::vector<PathSegment>& segs,
                             const std::string& scenario_dir,
                             std::map<std::string, std::string>& inlined,
                             std::vector<ConfigResolution>& resolved) {
  if (segs.size() < 2 || segs[0].key.empty()) return;
  const app::FileSection* section = app::findFileSection(segs[0].key);
  if (!section) return;
  const std::optional<YamlNode> node = root.find(section->key);
  if (!node || !node->isScalar()) return;
  const std::string file = resolveReference(*node, section->holds, scenario_dir, resolved);
  YAML::Node tree = root.raw();
  tree[section->key] = io::loadFile(file).raw();
  inlined[section->key] = file;
}

/// A section as read: inline sections that came from a file (by --set) name that file.
std::optional<YamlNode> section(const YamlNode& root, const std::string& key,
                                const std::map<std::string, std::string>& inlined) {
  std::optional<YamlNode> node = root.find(key);
  const auto it = inlined.find(key);
  if (!node || it == inlined.end()) return node;
  return YamlNode(node->raw(), std::make_shared<const std::string>(it->second), "", 1);
}

/// An error inside an overridden subtree points at the override, not at a line.
std::string overrideFor(const std::string& key_path,
                        const std::vector<ScenarioOverride>& overrides) {
  for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
    const std::string& p = it->key_path;
    if (key_path == p ||
        (key_path.rfind(p, 0) == 0 && (key_path[p.size()] == '.' || key_path[p.size()] == '[')))
      return "--set " + p + "=" + it->value;
  }
  return "";
}

// ---- sections ----------------------------------------------------------------------------

RobotDescription readRobotReference(const YamlNode& node, const std::string& scenario_dir,
                                    std::string& source, std::vector<ConfigResolution>& resolved) {
  if (node.isMap() && !node.has("file")) {
    source = "inline";
    return io::readRobotDescription(node);
  }
  // A file, or a variant of one: {file: robots/x.yaml, restoring: {...}}.
  const YamlNode file_node = node.isMap() ? node.required("file") : node;
  const std::string path = resolveReference(file_node, "robot", scenario_dir, resolved);
  source = path;
  RobotDescription d = loadRobotDescription(path);
  if (node.isMap()) io::applyRobotVariant(node, d);
  return d;
}

/// What a task's components are, for count messages: "one per component of task 'centre': x
/// y z roll pitch yaw".
std::string taskCount(const TaskSpec& spec, const std::vector<std::string>& all_names) {
  std::string out = "one per component of task '" + spec.name + "':";
  if (spec.components.empty())
    for (const std::string& name : all_names)
      out += " " + name;
  for (int c : spec.components)
    out += " " + all_names.at(static_cast<size_t>(c));
  return out;
}

/// Reads the values of one task's set-points (docs/scenario.md, "Set-points"): per component
/// a number ({deg: x} for an angle), `hold` (the task's value at the initial state) or
/// {relative: x} (that value plus x); for the whole vector `hold`, {relative: [...]}, or
/// {deg: [...]} when every component is an angle.
class SetpointReader {
 public:
  SetpointReader(const Task& task, std::string count, const DynamicsWorkspace& initial_ws,
                 const Configuration& initial_config)
      : task_(task), count_(std::move(count)), m_(task.dimension()), initial_(m_) {
    task.value(initial_ws, initial_config, initial_);
  }

  /// The value in the task's units (m, rad). A value that uses the initial one sets `written`
  /// to the numbers it resolves to (the others as written), for the resolved scenario.
  VecX read(const YamlNode& value, std::optional<YAML::Node>& written) const {
    if (value.isMap()) value.checkKeys({"relative", "deg"});
    if (isHold(value)) {
      written = numbers(initial_);
      return initial_;
    }
    if (value.isMap() && value.has("relative")) {
      value.checkKeys({"relative"});
      const YamlNode offsets = value.required("relative");
      const VecX offset = components(offsets, nullptr);
      VecX out(m_);
      for (int i = 0; i < m_; ++i)
        out[i] = relative(offsets.isSequence() ? offsets.at(static_cast<size_t>(i)) : offsets, i,
                          offset[i]);
      written = numbers(out);
      return out;
    }
    YAML::Node copy(YAML::NodeType::Sequence);
    bool resolved = false;
    const VecX out = components(value, &copy, &resolved);
    if (resolved) written = copy;
    return out;
  }

 private:
  static bool isHold(const YamlNode& e) { return e.isPlainScalar() && e.asString() == "hold"; }
  bool isAngle(int i) const { return std::string(task_.componentUnit(i)) == "rad"; }
  /// The angle's name in messages: "yaw", "angle of joint 'joint3'".
  std::string angleName(int i) const {
    return task_.isAngular(i) ? task_.componentName(i)
                              : "angle of joint '" + task_.componentName(i) + "'";
  }
  /// Component i as written: a number, or an angle in either form.
  double component(const YamlNode& e, int i) const {
    if (isAngle(i)) return e.asAngle(angleName(i));
    if (e.isMap())
      e.fail("component '" + task_.componentName(i) +
             "' is a position in m; the degree form {deg: x} is for angles");
    return e.asPlausibleDouble(kMaxSetpoint);
  }
  /// The initial value of component i plus offset, within the component's plausible range.
  double relative(const YamlNode& e, int i, double offset) const {
    const double value = initial_[i] + offset;
    const double bound = isAngle(i) ? YamlNode::kMaxAngle_rad : kMaxSetpoint;
    if (!(std::abs(value) <= bound)) {
      std::ostringstream message;
      message << "the initial " << task_.componentName(i) << " " << initial_[i] << " plus "
              << offset << " is " << value << " " << task_.componentUnit(i)
              << ", beyond the plausible range (|x| <= " << (isAngle(i) ? "2π" : "1e+06") << ")";
      e.fail(message.str());
    }
    return value;
  }
  /// The m components of a list (each as written, `hold` or {relative: x} where copy is given)
  /// or of {deg: [...]}. copy receives the list with the resolved numbers.
  VecX components(const YamlNode& value, YAML::Node* copy, bool* resolved = nullptr) const {
    VecX out(m_);
    if (value.isDegreeForm()) {
      std::vector<std::string> names;
      for (int i = 0; i < m_; ++i) {
        if (!isAngle(i))
          value.fail("{deg: [...]} gives every component in degrees, but component '" +
                     task_.componentName(i) + "' is a position: write {deg: x} for each angle");
        names.push_back(angleName(i));
      }
      return value.asAngleList(names, count_);
    }
    if (!value.isSequence() || static_cast<int>(value.size()) != m_)
      value.fail("expected " + std::to_string(m_) + " values (" + count_ + "), got " +
                 value.describe() + (copy ? "; or hold, or {relative: [...]}" : ""));
    const std::vector<YamlNode> items = value.elements();
    for (int i = 0; i < m_; ++i) {
      const YamlNode& e = items[static_cast<size_t>(i)];
      if (copy && e.isMap()) e.checkKeys({"deg", "relative"});
      const bool uses_initial = copy && (isHold(e) || (e.isMap() && e.has("relative")));
      if (!uses_initial) {
        out[i] = component(e, i);
        if (copy) copy->push_back(e.raw());
        continue;
      }
      if (isHold(e)) {
        out[i] = initial_[i];
      } else {
        e.checkKeys({"relative"});
        const YamlNode offset = e.required("relative");
        out[i] = relative(offset, i, component(offset, i));
      }
      copy->push_back(io::roundTripText(out[i]));
      *resolved = true;
    }
    if (copy) copy->SetStyle(YAML::EmitterStyle::Flow);
    return out;
  }
  /// A flow list of the numbers (for a whole-vector hold or relative).
  static YAML::Node numbers(const VecX& v) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (Eigen::Index i = 0; i < v.size(); ++i)
      list.push_back(io::roundTripText(v[i]));
    list.SetStyle(YAML::EmitterStyle::Flow);
    return list;
  }

  const Task& task_;
  std::string count_;
  int m_;
  VecX initial_;  ///< the task's value at the initial state
};

/// The kinematic_control section, with its set-points resolved against the task values at
/// `initial` (hold, relative). A set-point that used the initial value is rewritten in the YAML
/// tree of node as the numbers it resolved to, and sets resolved_from_initial.
KinematicControlConfig readKinematicControl(const YamlNode& node, const RobotModel& model,
                                            const PlantState& initial,
                                            bool& resolved_from_initial) {
  KinematicControlConfig kc;
  // The SRMTP settings (the section's declared keys); the tasks follow.
  app::kinematicControlSchema().read(node, kc, app::ReadContext{nullptr, &model});
  DynamicsWorkspace initial_ws(model);
  updateKinematics(model, initial_ws, initial.config);
  const YamlNode tasks = node.required("tasks");
  if (tasks.size() == 0) tasks.fail("expected at least one task");
  std::vector<std::string> names;
  std::vector<std::pair<int, int>> priorities;  // (priority, line) for the stacked check
  for (const YamlNode& t : tasks.elements()) {
    app::TaskConfig task;
    TaskSpec& spec = task.spec;
    // The loader's steps fill in what the readers of the later keys consult (the type's
    // component names, the task's dimension, the task as the task library checked it); read
    // sees this context by reference.
    app::TaskReadContext context;
    context.model = &model;
    context.null_space = kc.srmtp.null_space;
    context.names = &names;
    context.priorities = &priorities;
    const app::TaskTypeEntry* type = nullptr;
    std::optional<Task> checked;
    TaskSetpoints sp;
    const io::LoaderSteps steps = {
        {"name", [&](const YamlNode&) { names.push_back(spec.name); }},
        {"type",
         [&](const YamlNode& task_node) {
           type = &app::taskTypeRegistry().at(toString(spec.type));
           context.component_names = type->component_names(model);
           app::checkTaskTypeKeys(*type, task_node);
         }},
        // After the type's keys: its own read, then the components the gains count.
        {app::taskTypeKeys().back(),
         [&](const YamlNode& task_node) {
           if (type->read) type->read(task_node, model, spec);
           // A plug-in task names its own components.
           std::vector<std::string> all_names = context.component_names;
           if (spec.plugin)
             for (int i = 0; i < spec.plugin->dimension(); ++i)
               all_names.emplace_back(spec.plugin->componentName(i));
           context.dimension = spec.components.empty() ? static_cast<int>(all_names.size())
                                                       : static_cast<int>(spec.components.size());
           context.count = taskCount(spec, all_names);
         }},
        // The task library's remaining checks; the set-points and filter need its components.
        {"priority",
         [&](const YamlNode& task_node) {
           priorities.emplace_back(spec.priority, task_node.required("priority").line());
           try {
             checked.emplace(model, spec);
           } catch (const std::invalid_argument& e) {
             task_node.fail(e.what());
           }
           context.task = &*checked;
         }},
        {"setpoints",
         [&](const YamlNode& task_node) {
           const YamlNode setpoints = task_node.required("setpoints");
           const SetpointReader reader{*checked, context.count, initial_ws, initial.config};
           std::vector<ScheduleKnot> knots =
               app::readKnots(setpoints, [&](const YamlNode& value, const YamlNode& knot) {
                 std::optional<YAML::Node> written;
                 VecX v = reader.read(value, written);
                 if (written) {
                   YAML::Node knot_tree = knot.raw();  // shares the tree: the resolved scenario
                   knot_tree["value"] = *written;
                   resolved_from_initial = true;
                 }
                 return v;
               });
           if (knots.empty()) setpoints.fail("expected at least one set-point");
           sp.setpoint = Schedule(std::move(knots), task.interpolation, context.dimension);
         }},
        {"filter",
         [&](const YamlNode& task_node) {
           const std::optional<YamlNode> f = task_node.find("filter");
           if (!f || (f->isScalar() && f->asString() == "none")) return;
           app::FilterConfig filter;
           app::filterSchema().read(*f, filter, context);
           for (size_t i = 0; i < static_cast<size_t>(context.dimension); ++i) {
             ReferenceFilterComponent c;
             c.natural_frequency_rad_s = filter.natural_frequency_rad_s[i];
             c.damping = filter.damping[i];
             c.max_velocity = filter.max_velocity[i];
             sp.filter.push_back(c);
           }
         }},
    };
    app::taskSchema().read(t, task, context, steps);
    kc.tasks.push_back(std::move(spec));
    kc.setpoints.push_back(std::move(sp));
  }
  return kc;
}

/// The controller section (its declared keys, its type's law: app/controller_schema.hpp).
void readController(const YamlNode& node, const RobotModel& model, Scenario& sc) {
  app::readControllerSection(node, model, sc);
  // The exact zeta_r_dot differentiates every task: a plug-in task without rates cannot.
  const DynamicControlConfig& dc = sc.dynamic_control;
  if (sc.controller == ControllerType::kDynamic && sc.kinematic_control && dc.law &&
      dc.law->needs().zeta_r_dot && dc.zeta_r_dot == ZetaRDotMethod::kExact)
    for (const TaskSpec& t : sc.kinematic_control->tasks)
      if (t.plugin && !t.plugin->hasRates())
        (node.has("zeta_r_dot") ? node.required("zeta_r_dot") : node.required("type"))
            .fail("the law needs the exact zeta_r_dot, and plug-in task '" + t.name +
                  "' gives no rates (jacobianRate, errorRate): implement them, or set "
                  "controller.zeta_r_dot: central_difference");
}

Scenario readScenario(const YamlNode& root, const std::string& path,
                      const std::map<std::string, std::string>& inlined) {
  const app::SectionSchema<Scenario>& top = app::scenarioTopLevelSchema();
  root.checkKeys(top.keys());
  Scenario sc;
  sc.source_file = path;
  const std::string dir = fs::path(path).parent_path().string();
  sc.name = fs::path(path).stem().string();

  root.required("robot");  // a missing robot is reported at the root
  const YamlNode robot = *section(root, "robot", inlined);
  sc.robot = readRobotReference(robot, dir, sc.robot_source, sc.resolved_files);
  const RobotModel plant = [&] {
    try {
      return RobotModel(sc.robot);
    } catch (const ModelError& e) {
      throw robot.error(e.what());
    }
  }();
  if (auto v = section(root, "controller_robot", inlined)) {
    sc.controller_robot =
        readRobotReference(*v, dir, sc.controller_robot_source, sc.resolved_files);
    try {
      const RobotModel controller(sc.controller_robot);
      if (controller.numJoints() != plant.numJoints() ||
          controller.numThrusters() != plant.numThrusters())
        v->fail("the controller's robot must have the plant's numbers of joints and thrusters");
    } catch (const ModelError& e) {
      throw v->error(e.what());
    }
  } else {
    sc.controller_robot = sc.robot;
    sc.controller_robot_source = sc.robot_source;
  }

  sc.initial_state = PlantState::zero(plant);
  // The sections of plain settings (app/scenario_schema.cpp) see the scenario read so far.
  const app::ReadContext context{&sc, &plant};
  // The keys of the top level (name, description, initial_state, duration_s), with the robot;
  // the other sections are the loader's structure, read below in the order their limits need.
  top.read(root, sc, context);

  if (auto v = root.find("integrator")) app::integratorSchema().read(*v, sc.integrator, context);
  const app::IntegratorEntry& integrator = app::integratorRegistry().at(sc.integrator.method);
  if (integrator.fixed_step &&
      sc.duration_s / sc.integrator.step_s > scenario_limits::kMaxRk4Steps) {
    const auto step =
        root.find("integrator") ? root.required("integrator").find("step_s") : std::nullopt;
    (step ? *step : root.required("duration_s"))
        .fail("duration_s / integrator.step_s = " +
              formatNumber(sc.duration_s / sc.integrator.step_s) +
              " RK4 steps, more than the limit of " + formatNumber(scenario_limits::kMaxRk4Steps));
  }
  if (sc.integrator.quaternion_tolerance == 0.0)
    sc.integrator.quaternion_tolerance = integrator.default_quaternion_tolerance;
  if (auto v = root.find("control_timing"))
    app::controlTimingSchema().read(*v, sc.control_timing, context);
  if (auto v = root.find("actuator_dynamics"))
    app::actuatorDynamicsSchema().read(*v, sc.plant_options, context);
  if (auto v = root.find("measurement_noise"))
    app::measurementNoiseSchema().read(*v, sc.plant_options.noise, context);
  sc.plant_options.control_rate_hz = sc.control_timing.rate_hz;
  if (auto v = root.find("open_loop")) app::openLoopSchema().read(*v, sc.open_loop, context);
  const RobotModel controller_model(sc.controller_robot);
  if (auto v = section(root, "kinematic_control", inlined)) {
    if (v->isScalar()) {
      // A file holding the section (a ready task stack, e.g. configs/tasks/...).
      const std::string file = resolveReference(*v, "kinematic-control", dir, sc.resolved_files);
      sc.kinematic_control_source = file;
      const YamlNode file_root = io::loadFile(file);
      bool resolved = false;
      sc.kinematic_control =
          readKinematicControl(file_root, controller_model, sc.initial_state, resolved);
      // Set-points that hold or are relative to the initial value: the resolved scenario
      // holds the section, with the numbers they resolved to.
      if (resolved) {
        YAML::Node tree = root.raw();
        tree["kinematic_control"] = file_root.raw();
      }
    } else {
      sc.kinematic_control_source = "inline";
      bool resolved = false;
      sc.kinematic_control = readKinematicControl(*v, controller_model, sc.initial_state, resolved);
    }
  }
  if (auto v = section(root, "controller", inlined)) {
    if (v->isScalar()) {
      const std::string file = resolveReference(*v, "controller", dir, sc.resolved_files);
      sc.controller_source = file;
      readController(io::loadFile(file), controller_model, sc);
    } else {
      sc.controller_source = "inline";
      readController(*v, controller_model, sc);
    }
    if (sc.controller != ControllerType::kOpenLoop && !sc.kinematic_control) {
      if (v->isMap()) v->required("type").fail("this controller needs a kinematic_control section");
      v->fail("this controller needs a kinematic_control section");
    }
    if (sc.controller != ControllerType::kOpenLoop && root.has("open_loop"))
      root.required("open_loop")
          .fail("open_loop schedules only apply to controller type open_loop");
  }
  sc.output.path = sc.name + ".h5";
  if (auto v = root.find("output")) app::outputSchema().read(*v, sc.output, context);
  if (sc.duration_s * sc.output.rate_hz > scenario_limits::kMaxOutputSamples)
    root.required("duration_s")
        .fail("the default output.rate_hz of " + formatNumber(sc.output.rate_hz) + " Hz gives " +
              formatNumber(sc.duration_s * sc.output.rate_hz) +
              " output samples, more than the limit of " +
              formatNumber(scenario_limits::kMaxOutputSamples) + " (lower output.rate_hz)");
  if (auto v = root.find("divergence_guard"))
    app::divergenceGuardSchema().read(*v, sc.divergence, context);
  return sc;
}

}  // namespace

const std::vector<std::string>& scenarioFileKeys() {
  static const std::vector<std::string> keys = app::scenarioTopLevelSchema().keys();
  return keys;
}

ScenarioOverride parseOverride(const std::string& argument) {
  const size_t eq = argument.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", argument, 0, "expected key.path=value");
  ScenarioOverride o{argument.substr(0, eq), argument.substr(eq + 1)};
  splitKeyPath(o.key_path);  // validates the syntax early
  return o;
}

namespace {

/// The configs/ directory of the nearest directory enclosing dir that has one, or "".
fs::path enclosingConfigs(const fs::path& dir) {
  std::error_code ec;
  for (fs::path d = fs::absolute(dir, ec).lexically_normal(); !d.empty(); d = d.parent_path()) {
    if (fs::is_directory(d / "configs", ec)) return d / "configs";
    if (d == d.parent_path()) break;
  }
  return {};
}

/// share/aiauv/configs of the installation the running binary belongs to (<prefix>/bin/
/// aiauv-sim -> <prefix>/share/aiauv/configs), or empty when there is none (a build tree).
fs::path installedConfigs() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  const fs::path dir = exe.parent_path().parent_path() / "share" / "aiauv" / "configs";
  return fs::is_directory(dir, ec) ? dir.lexically_normal() : fs::path();
}

bool sameDirectory(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return !a.empty() && !b.empty() && fs::equivalent(a, b, ec);
}

}  // namespace

ConfigSearch searchConfigPath(const std::string& reference, const std::string& scenario_dir) {
  ConfigSearch out;
  const fs::path ref(reference);
  std::error_code ec;
  const auto found = [&](const fs::path& candidate, const std::string& origin) {
    const std::string abs = fs::absolute(candidate, ec).lexically_normal().string();
    out.searched.push_back(abs);
    if (!io::entryExists(abs)) return false;
    out.path = abs;
    out.origin = origin;
    return true;
  };
  if (ref.is_absolute()) {
    found(ref, "absolute path");
    return out;
  }
  const fs::path here = scenario_dir.empty() ? fs::path(".") : fs::path(scenario_dir);
  if (found(here / ref, "the scenario's directory")) return out;
  if (const char* env = std::getenv("AIAUV_CONFIG_PATH")) {
    std::stringstream ss(env);
    std::string d;
    while (std::getline(ss, d, ':'))
      if (!d.empty() && found(fs::path(d) / ref, "$AIAUV_CONFIG_PATH")) return out;
  }
  const fs::path project = enclosingConfigs(here);
  if (!project.empty() && found(project / ref, "the enclosing configs/ directory")) return out;
  static const fs::path installed = installedConfigs();
  if (!installed.empty() && !sameDirectory(installed, project) &&
      found(installed / ref, "the installation's share/aiauv/configs/ directory"))
    return out;
  const fs::path builtin(AIAUV_CONFIG_DIR);
  if (!builtin.empty() && !sameDirectory(builtin, project) &&
      found(builtin / ref, "the configs/ directory of the build's source tree"))
    out.fallback = true;
  return out;
}

std::string resolveConfigPath(const std::string& reference, const std::string& scenario_dir) {
  return searchConfigPath(reference, scenario_dir).path;
}

namespace {

/// A --set value, through the same limits as a file (an empty value is a YAML null).
YAML::Node parseOverrideValue(const ScenarioOverride& o) {
  std::vector<YAML::Node> docs;
  try {
    docs = io::loadAllBounded(o.value, "--set");
  } catch (const InputError& e) {
    const std::string shown = o.value.size() > 60 ? o.value.substr(0, 57) + "..." : o.value;
    throw InputError("--set", o.key_path, 0, "cannot parse value '" + shown + "': " + e.message());
  }
  if (docs.size() > 1)
    throw InputError("--set", o.key_path, 0,
                     "cannot parse value '" + o.value + "': more than one YAML document");
  return docs.empty() ? YAML::Node(YAML::NodeType::Null) : docs.front();
}

/// The key path of an error from the scenario's view: errors inside a section inlined from a
/// file have paths relative to that file.
std::string scenarioKeyPath(const InputError& e,
                            const std::map<std::string, std::string>& inlined) {
  for (const auto& [key, file] : inlined)
    if (e.file() == file)
      return e.keyPath().empty()     ? key
             : e.keyPath()[0] == '[' ? key + e.keyPath()
                                     : key + "." + e.keyPath();
  return e.keyPath();
}

}  // namespace

Scenario loadScenario(const std::string& path, const std::vector<ScenarioOverride>& overrides) {
  return io::rethrowYamlErrors(path, [&] {
    const YamlNode root = io::loadFile(path);
    if (!root.isMap()) root.fail("a scenario must be a map of keys");
    YAML::Node tree = root.raw();
    const std::string dir = fs::path(path).parent_path().string();
    std::map<std::string, std::string> inlined;
    std::vector<ConfigResolution> resolved;
    for (const ScenarioOverride& o : overrides) {
      const YAML::Node value = parseOverrideValue(o);
      const std::vector<PathSegment> segs = splitKeyPath(o.key_path);
      inlineReferencedSection(root, segs, dir, inlined, resolved);
      setAtPath(tree, segs, 0, value, o.key_path);
    }
    Scenario sc;
    try {
      sc = readScenario(root, path, inlined);
    } catch (const InputError& e) {
      const std::string key = scenarioKeyPath(e, inlined);
      const std::string via = overrideFor(key, overrides);
      if (via.empty()) throw;
      throw InputError(path, key, 0, e.message() + " (value from " + via + ")");
    }
    sc.resolved_files.insert(sc.resolved_files.begin(), resolved.begin(), resolved.end());
    YAML::Emitter out;
    out << tree;
    sc.resolved_yaml = std::string(out.c_str()) + "\n";
    return sc;
  });
}

}  // namespace aiauv
