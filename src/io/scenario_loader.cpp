#include "aiauv/io/scenario_loader.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "aiauv/io/robot_loader.hpp"
#include "aiauv/model/robot_model.hpp"
#include "io/robot_yaml.hpp"
#include "io/yaml_reader.hpp"

#ifndef AIAUV_CONFIG_DIR
#define AIAUV_CONFIG_DIR ""
#endif

namespace aiauv {
namespace fs = std::filesystem;

namespace {

using io::YamlNode;

const std::vector<std::string> kScenarioKeys = {
    "name",       "description", "robot",          "controller_robot", "initial_state",
    "duration_s", "integrator",  "control_timing", "open_loop",        "output"};
const std::vector<std::string> kIntegratorKeys = {
    "method",        "step_s",     "rtol",
    "atol",          "max_step_s", "initial_step_s",
    "max_num_steps", "max_order",  "quaternion_tolerance"};
const std::vector<std::string> kMethods = {"rk4", "cvode_bdf", "cvode_adams"};
const std::vector<std::string> kTimingKeys = {"mode", "rate_hz"};
const std::vector<std::string> kTimingModes = {"continuous", "sampled"};
const std::vector<std::string> kOpenLoopKeys = {"interpolation", "thrust_n", "joint_torque_nm",
                                                "generalized_force"};
const std::vector<std::string> kInterpolations = {"step", "linear"};
const std::vector<std::string> kOutputKeys = {"path", "rate_hz", "links", "chunk_samples",
                                              "compression"};

// ---- --set overrides ---------------------------------------------------------------------

struct PathSegment {
  std::string key;  // map key, or empty for a list index
  long index = -1;
};

std::vector<PathSegment> splitKeyPath(const std::string& path) {
  std::vector<PathSegment> out;
  size_t i = 0;
  const auto bad = [&](const std::string& why) {
    return InputError("--set", path, 0, "malformed key path: " + why);
  };
  while (i < path.size()) {
    if (path[i] == '[') {
      const size_t close = path.find(']', i);
      if (close == std::string::npos) throw bad("missing ']'");
      const std::string digits = path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
        throw bad("list index '" + digits + "' is not a non-negative integer");
      if (digits.size() > 9) throw bad("list index '" + digits + "' is too large");
      out.push_back({"", std::stol(digits)});
      i = close + 1;
      if (i < path.size() && path[i] != '.' && path[i] != '[')
        throw bad("expected '.' or '[' after ']'");
      if (i < path.size() && path[i] == '.' && ++i == path.size()) throw bad("empty key");
      continue;
    }
    const size_t end = path.find_first_of(".[", i);
    const std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (key.empty()) throw bad("empty key");
    out.push_back({key, -1});
    if (end == std::string::npos) break;
    i = path[end] == '.' ? end + 1 : end;
    if (i == path.size()) throw bad("empty key");
  }
  if (out.empty()) throw bad("empty");
  return out;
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
                                    std::string& source) {
  if (node.isMap()) {
    source = "inline";
    return io::readRobotDescription(node);
  }
  const std::string ref = node.asNonEmptyString();
  const std::string path = resolveConfigPath(ref, scenario_dir);
  if (path.empty())
    node.fail("robot file '" + ref +
              "' not found (searched the scenario's directory, "
              "$AIAUV_CONFIG_PATH and the configs/ directory)");
  source = path;
  return loadRobotDescription(path);
}

IntegratorConfig readIntegrator(const YamlNode& node, double duration_s) {
  IntegratorConfig c;
  node.checkKeys(kIntegratorKeys);
  if (auto v = node.find("method")) c.method = static_cast<IntegratorMethod>(v->asChoice(kMethods));
  if (auto v = node.find("step_s")) {
    c.step_s = v->asPositiveDouble();
    if (c.step_s > duration_s) v->fail("the step must not exceed duration_s");
  }
  if (auto v = node.find("rtol")) c.cvode.rtol = v->asPositiveDouble();
  if (auto v = node.find("atol")) c.cvode.atol = v->asPositiveDouble();
  if (auto v = node.find("max_step_s")) c.cvode.max_step_s = v->asNonNegativeDouble();
  if (auto v = node.find("initial_step_s")) c.cvode.initial_step_s = v->asNonNegativeDouble();
  if (auto v = node.find("max_num_steps")) c.cvode.max_num_steps = v->asIntAtLeast(1);
  if (auto v = node.find("max_order")) c.cvode.max_order = v->asIntInRange(1, 12);
  if (auto v = node.find("quaternion_tolerance")) c.quaternion_tolerance = v->asPositiveDouble();
  c.cvode.method =
      c.method == IntegratorMethod::kCvodeAdams ? CvodeMethod::kAdams : CvodeMethod::kBdf;
  if (c.method == IntegratorMethod::kCvodeBdf && c.cvode.max_order > 5)
    node.required("max_order").fail("BDF supports orders 1 to 5");
  return c;
}

std::vector<ScheduleKnot> readSchedule(const YamlNode& node, int dimension,
                                       const std::string& what) {
  std::vector<ScheduleKnot> knots;
  for (const YamlNode& knot : node.elements()) {
    knot.checkKeys({"time_s", "value"});
    ScheduleKnot k;
    const YamlNode time = knot.required("time_s");
    k.time_s = time.asNonNegativeDouble();
    if (!knots.empty() && !(k.time_s > knots.back().time_s))
      time.fail("times must increase strictly (previous entry: " +
                std::to_string(knots.back().time_s) + " s)");
    const YamlNode value = knot.required("value");
    if (!value.isSequence() || static_cast<int>(value.size()) != dimension)
      value.fail("expected " + std::to_string(dimension) + " values (" + what + "), got " +
                 value.describe());
    k.value = value.asVecX(dimension);
    knots.push_back(std::move(k));
  }
  return knots;
}

OpenLoopScheduleConfig readOpenLoop(const YamlNode& node, const RobotModel& model) {
  OpenLoopScheduleConfig c;
  node.checkKeys(kOpenLoopKeys);
  if (auto v = node.find("interpolation"))
    c.interpolation = static_cast<Interpolation>(v->asChoice(kInterpolations));
  if (auto v = node.find("thrust_n"))
    c.thrust_n = readSchedule(*v, model.numThrusters(), "one per thruster");
  if (auto v = node.find("joint_torque_nm"))
    c.joint_torque_nm = readSchedule(*v, model.numJoints(), "one per joint");
  if (auto v = node.find("generalized_force")) {
    if (!c.thrust_n.empty() || !c.joint_torque_nm.empty())
      v->fail("give either generalized_force (applied directly) or thrust_n/joint_torque_nm");
    c.generalized_force = readSchedule(*v, model.numVelocities(), "one per entry of zeta");
  }
  return c;
}

OutputConfig readOutput(const std::optional<YamlNode>& section, const std::string& default_path) {
  OutputConfig c;
  c.path = default_path;
  if (!section) return c;
  const YamlNode& node = *section;
  node.checkKeys(kOutputKeys);
  if (auto v = node.find("path")) c.path = v->asNonEmptyString();
  if (auto v = node.find("rate_hz")) c.rate_hz = v->asPositiveDouble();
  if (auto v = node.find("links")) c.links = v->asBool();
  if (auto v = node.find("chunk_samples")) c.chunk_samples = v->asIntInRange(1, 1 << 20);
  if (auto v = node.find("compression")) c.compression = v->asIntInRange(0, 9);
  return c;
}

Scenario readScenario(const YamlNode& root, const std::string& path) {
  root.checkKeys(kScenarioKeys);
  Scenario sc;
  sc.source_file = path;
  const std::string stem = fs::path(path).stem().string();
  const std::string dir = fs::path(path).parent_path().string();
  sc.name = root.has("name") ? root.required("name").asNonEmptyString() : stem;
  if (auto v = root.find("description")) sc.description = v->asString();

  sc.robot = readRobotReference(root.required("robot"), dir, sc.robot_source);
  const RobotModel plant = [&] {
    try {
      return RobotModel(sc.robot);
    } catch (const ModelError& e) {
      throw root.required("robot").error(e.what());
    }
  }();
  if (auto v = root.find("controller_robot")) {
    sc.controller_robot = readRobotReference(*v, dir, sc.controller_robot_source);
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
  if (auto v = root.find("initial_state")) sc.initial_state = io::readPlantState(*v, plant);
  sc.duration_s = root.required("duration_s").asPositiveDouble();

  if (auto v = root.find("integrator")) sc.integrator = readIntegrator(*v, sc.duration_s);
  if (sc.integrator.quaternion_tolerance == 0.0)
    sc.integrator.quaternion_tolerance =
        sc.integrator.method == IntegratorMethod::kRk4 ? 1e-9 : 1e-6;
  if (auto v = root.find("control_timing")) {
    v->checkKeys(kTimingKeys);
    if (auto m = v->find("mode")) sc.control_timing.sampled = m->asChoice(kTimingModes) == 1;
    if (auto r = v->find("rate_hz")) sc.control_timing.rate_hz = r->asPositiveDouble();
  }
  if (auto v = root.find("open_loop")) sc.open_loop = readOpenLoop(*v, plant);
  sc.output = readOutput(root.find("output"), sc.name + ".h5");
  return sc;
}

}  // namespace

ScenarioOverride parseOverride(const std::string& argument) {
  const size_t eq = argument.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", argument, 0, "expected key.path=value");
  ScenarioOverride o{argument.substr(0, eq), argument.substr(eq + 1)};
  splitKeyPath(o.key_path);  // validates the syntax early
  return o;
}

std::string resolveConfigPath(const std::string& reference, const std::string& scenario_dir) {
  const fs::path ref(reference);
  std::error_code ec;
  if (ref.is_absolute()) return fs::is_regular_file(ref, ec) ? ref.string() : "";
  std::vector<fs::path> dirs{scenario_dir.empty() ? fs::path(".") : fs::path(scenario_dir)};
  if (const char* env = std::getenv("AIAUV_CONFIG_PATH")) {
    std::stringstream ss(env);
    std::string d;
    while (std::getline(ss, d, ':'))
      if (!d.empty()) dirs.emplace_back(d);
  }
  if (std::string(AIAUV_CONFIG_DIR).size() > 0) dirs.emplace_back(AIAUV_CONFIG_DIR);
  for (const fs::path& d : dirs) {
    const fs::path candidate = d / ref;
    if (fs::is_regular_file(candidate, ec)) return candidate.lexically_normal().string();
  }
  return "";
}

Scenario loadScenario(const std::string& path, const std::vector<ScenarioOverride>& overrides) {
  return io::rethrowYamlErrors(path, [&] {
    const YamlNode root = io::loadFile(path);
    if (!root.isMap()) root.fail("a scenario must be a map of keys");
    YAML::Node tree = root.raw();
    for (const ScenarioOverride& o : overrides) {
      YAML::Node value;
      try {
        value = YAML::Load(o.value);
      } catch (const YAML::Exception& e) {
        throw InputError("--set", o.key_path, 0, "cannot parse value '" + o.value + "': " + e.msg);
      }
      setAtPath(tree, splitKeyPath(o.key_path), 0, value, o.key_path);
    }
    Scenario sc;
    try {
      sc = readScenario(root, path);
    } catch (const InputError& e) {
      const std::string via = overrideFor(e.keyPath(), overrides);
      if (via.empty()) throw;
      throw InputError(path, e.keyPath(), 0, e.message() + " (value from " + via + ")");
    }
    YAML::Emitter out;
    out << tree;
    sc.resolved_yaml = std::string(out.c_str()) + "\n";
    return sc;
  });
}

}  // namespace aiauv
