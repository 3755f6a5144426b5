// `aiauv-sim inspect`: every term of eq. (1b) and the thruster map for one state, so a user
// can check a robot description before simulating it; for a scenario also each task's value
// at the initial state, so that a first set-point need not be computed by hand. The --json
// form is a stable contract for scripts (docs/cli.md).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/app/exit_codes.hpp"
#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"
#include "aiauv/io/input_error.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/io/state_loader.hpp"
#include "aiauv/kinematic_control/task.hpp"
#include "aiauv/math/rotation.hpp"
#include "cli/authoring.hpp"
#include "cli/commands.hpp"
#include "cli/json_writer.hpp"

namespace aiauv::cli {
namespace {

struct InspectOptions {
  std::string robot_path, state_path;
  std::vector<std::string> sets;
  bool json = false;
};

/// One task of a scenario at the inspected state: its value and its set-point at t = 0.
struct TaskAtState {
  std::string name, type, link;
  std::vector<std::string> components, units;
  std::vector<bool> angular;
  VecX value, setpoint;  ///< setpoint empty when the task has no schedule
};

struct InspectResult {
  MatX M, B;
  VecX bias, drag, restoring;
  int rank_T = 0;
  std::vector<std::string> unactuated;  ///< base directions T cannot produce here
  std::vector<Transform> link_poses;
  std::vector<TaskAtState> tasks;
};

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

InspectResult evaluate(const RobotModel& model, const PlantState& state) {
  DynamicsWorkspace ws(model);
  updateKinematics(model, ws, state.config);
  updateVelocities(model, ws, state.zeta);
  computeMassMatrix(model, ws);
  computeBiasForce(model, ws);
  computeDragForce(model, ws);
  computeRestoringForce(model, ws);
  computeActuationMatrix(model, ws);
  InspectResult r;
  r.M = ws.mass_matrix;
  r.B = ws.actuation_matrix;
  r.bias = ws.bias_force;
  r.drag = ws.drag_force;
  r.restoring = ws.restoring_force;
  r.unactuated = unactuatedDirections(model, state.config, r.rank_T);
  r.link_poses = ws.T_world_link;
  return r;
}

/// The scenario's tasks at `config`, computed as the controller does: with the controller's
/// robot (its own kinematics) and the task's own value function.
std::vector<TaskAtState> evaluateTasks(const Scenario& sc, const Configuration& config) {
  std::vector<TaskAtState> out;
  if (!sc.kinematic_control) return out;
  const RobotModel model(sc.controller_robot);
  DynamicsWorkspace ws(model);
  updateKinematics(model, ws, config);
  const KinematicControlConfig& kc = *sc.kinematic_control;
  for (std::size_t i = 0; i < kc.tasks.size(); ++i) {
    const Task task(model, kc.tasks[i]);
    TaskAtState t;
    t.name = task.name();
    t.type = toString(task.spec().type);
    if (task.spec().link >= 0) t.link = model.link(task.spec().link).name;
    for (int c = 0; c < task.dimension(); ++c) {
      t.components.push_back(task.componentName(c));
      t.units.push_back(task.componentUnit(c));
      t.angular.push_back(task.isAngular(c));
    }
    t.value = VecX::Zero(task.dimension());
    task.value(ws, config, t.value);
    if (i < kc.setpoints.size() && !kc.setpoints[i].setpoint.empty()) {
      t.setpoint = VecX::Zero(kc.setpoints[i].setpoint.dimension());
      kc.setpoints[i].setpoint.evaluate(0.0, t.setpoint);
    }
    out.push_back(std::move(t));
  }
  return out;
}

/// Names the first term with a non-finite entry, or "" when every term is finite.
std::string nonFiniteTerm(const InspectResult& r) {
  if (!r.M.allFinite()) return "the mass matrix M";
  if (!r.bias.allFinite()) return "the bias C(q,zeta) zeta";
  if (!r.drag.allFinite()) return "the drag D(q,zeta) zeta";
  if (!r.restoring.allFinite()) return "the restoring forces g(q,R)";
  if (!r.B.allFinite()) return "the actuation matrix B";
  for (const Transform& pose : r.link_poses)
    if (!pose.p.allFinite() || !pose.R.allFinite()) return "a link pose";
  return "";
}

void writeJson(const RobotModel& model, const InspectResult& r, const std::string& state_source) {
  JsonWriter w(std::cout);
  w.beginObject();
  w.key("robot").value(model.name());
  w.key("state").value(state_source);
  w.key("base_link").value(model.link(model.baseLink()).name);
  w.key("num_joints").value(model.numJoints());
  w.key("num_thrusters").value(model.numThrusters());
  w.key("M").matrix(r.M);
  w.key("bias").vector(r.bias);
  w.key("drag").vector(r.drag);
  w.key("restoring").vector(r.restoring);
  w.key("B").matrix(r.B);
  w.key("rank_T").value(r.rank_T);
  w.key("unactuated").beginArray();
  for (const std::string& d : r.unactuated)
    w.value(d);
  w.endArray();
  w.key("links").beginArray();
  for (int i = 0; i < model.numLinks(); ++i) {
    w.beginObject();
    w.key("name").value(model.link(i).name);
    w.key("position").vector(r.link_poses[i].p);
    w.key("rotation").matrix(r.link_poses[i].R);
    w.key("euler").vector(eulerZYXFromRotation(r.link_poses[i].R));
    w.endObject();
  }
  w.endArray();
  w.key("tasks").beginArray();
  for (const TaskAtState& t : r.tasks) {
    w.beginObject();
    w.key("name").value(t.name);
    w.key("type").value(t.type);
    w.key("components").beginArray();
    for (const std::string& c : t.components)
      w.value(c);
    w.endArray();
    w.key("units").beginArray();
    for (const std::string& u : t.units)
      w.value(u);
    w.endArray();
    w.key("value").vector(t.value);
    w.key("setpoint").vector(t.setpoint);
    w.endObject();
  }
  w.endArray();
  w.endObject();
  std::cout << "\n";
}

// Rounding residue (|x| below 1e-12 of the largest entry) prints as 0, and -0 as 0: the text
// form is for reading; --json keeps every digit.
double tidy(double x, double scale) {
  return std::abs(x) <= 1e-12 * scale ? 0.0 : x;
}

/// Positions and angles of the text form: rounding residue below 1e-12 (m, rad) and -0 print as 0.
double tidyAngle(double x) {
  return std::abs(x) < 1e-12 ? 0.0 : x;
}

void printVector(const char* title, const VecX& v) {
  const double scale = v.size() ? v.cwiseAbs().maxCoeff() : 0.0;
  std::printf("%s\n ", title);
  for (Eigen::Index i = 0; i < v.size(); ++i)
    std::printf(" %10.4g", tidy(v[i], scale));
  std::printf("\n\n");
}

void printMatrix(const char* title, const MatX& m) {
  const double scale = m.size() ? m.cwiseAbs().maxCoeff() : 0.0;
  std::printf("%s (%ld x %ld)\n", title, static_cast<long>(m.rows()), static_cast<long>(m.cols()));
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    std::printf(" ");
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      std::printf(" %9.4g", tidy(m(r, c), scale));
    std::printf("\n");
  }
  std::printf("\n");
}

void writeText(const RobotModel& model, const InspectResult& r, const std::string& state_source) {
  double mass = 0.0, length = 0.0;
  for (const LinkModel& l : model.links()) {
    mass += l.mass_kg;
    length += l.length_m;
  }
  std::printf("robot %s: %d links (%.3f m, %.2f kg), %d joints, %d thrusters, base link %s\n",
              model.name().c_str(), model.numLinks(), length, mass, model.numJoints(),
              model.numThrusters(), model.link(model.baseLink()).name.c_str());
  std::printf("state: %s\n\n", state_source.c_str());
  // Link frames' origins and ZYX Euler angles (roll about x, pitch about y, yaw about z).
  std::printf(
      "link poses (inertial frame, ZYX Euler angles)\n  %-12s %10s %10s %10s  %8s %8s %8s"
      "  %9s %9s %9s\n",
      "link", "x [m]", "y [m]", "z [m]", "roll [°]", "pitch", "yaw", "roll [rad]", "pitch", "yaw");
  for (int i = 0; i < model.numLinks(); ++i) {
    const Vec3 e = eulerZYXFromRotation(r.link_poses[i].R).unaryExpr(&tidyAngle);
    const Vec3 p = r.link_poses[i].p.unaryExpr(&tidyAngle);
    std::printf("  %-12s %10.4f %10.4f %10.4f  %8.3f %8.3f %8.3f  %9.5f %9.5f %9.5f\n",
                model.link(i).name.c_str(), p.x(), p.y(), p.z(), e.x() * kDegPerRad,
                e.y() * kDegPerRad, e.z() * kDegPerRad, e.x(), e.y(), e.z());
  }
  std::printf("\n");
  printMatrix("mass matrix M (incl. added mass)", r.M);
  printVector("bias C(q,zeta) zeta", r.bias);
  printVector("drag D(q,zeta) zeta", r.drag);
  printVector("restoring g(q,R)", r.restoring);
  printMatrix("actuation matrix B = [T 0; T_q I]", r.B);
  const std::string directions = directionList(r.unactuated);
  std::printf("rank T = %d of 6%s\n", r.rank_T,
              r.rank_T < 6
                  ? (": " + directions + " cannot be actuated by the thrusters here").c_str()
                  : "");
  if (r.tasks.empty()) return;
  // The value a set-point must equal for no step at t = 0; angles also in degrees.
  std::printf("\ntasks at this state (the controller's robot), and the set-point at t = 0\n");
  for (const TaskAtState& t : r.tasks) {
    std::printf("  %s (%s%s%s)\n", t.name.c_str(), t.type.c_str(), t.link.empty() ? "" : ", link ",
                t.link.c_str());
    for (std::size_t c = 0; c < t.components.size(); ++c) {
      const auto i = static_cast<Eigen::Index>(c);
      const double value = tidyAngle(t.value[i]);
      std::printf("    %-10s %12.6f %-3s", t.components[c].c_str(), value, t.units[c].c_str());
      if (t.angular[c]) std::printf(" = %10.4f°", value * kDegPerRad);
      if (i < t.setpoint.size()) {
        const double setpoint = tidyAngle(t.setpoint[i]);
        std::printf("   set-point %12.6f", setpoint);
        if (t.angular[c]) std::printf(" = %10.4f°", setpoint * kDegPerRad);
      }
      std::printf("\n");
    }
  }
}

}  // namespace

void registerInspect(CLI::App& app, int& exit_status) {
  auto opts = std::make_shared<InspectOptions>();
  CLI::App* cmd = app.add_subcommand(
      "inspect",
      "Print link poses, M, bias, drag, restoring, B and rank T for one state (default: the "
      "rest pose, or a scenario's initial state with its tasks' values)");
  cmd->add_option("file", opts->robot_path,
                  "Robot description or scenario (YAML), found like a scenario's references")
      ->required();
  cmd->add_option("--state", opts->state_path,
                  "State file (YAML: position, quaternion|euler, joint_angles, velocity); "
                  "default: the rest pose of a robot, the initial state of a scenario");
  cmd->add_option("--set", opts->sets, "Override a value of a scenario (repeatable)")
      ->type_name("KEY=VALUE");
  cmd->add_flag("--json", opts->json, "Print one JSON object instead of tables");
  cmd->callback([opts, &exit_status]() {
    const ResolvedInput input = resolveInput(opts->robot_path, "robot or scenario");
    if (input.origin != kAsGiven)
      std::fprintf(stderr, "note: '%s' found in %s: %s\n", opts->robot_path.c_str(),
                   input.origin.c_str(), input.path.c_str());
    const InputKind kind = inputKind(input.path);
    if (kind == InputKind::kState)
      throw InputError(input.path, "", 0,
                       "a state file: inspect takes a robot or a scenario, give the state with "
                       "--state");
    if (kind == InputKind::kRobot && !opts->sets.empty())
      throw InputError("--set", "", 0, "applies to a scenario, not to a robot file");
    std::optional<Scenario> scenario;
    if (kind == InputKind::kScenario) {
      std::vector<ScenarioOverride> overrides;
      for (const std::string& s : opts->sets)
        overrides.push_back(parseOverride(s));
      scenario = loadScenario(input.path, overrides);
    }
    const RobotModel model = scenario ? RobotModel(scenario->robot) : loadRobotModel(input.path);
    PlantState state = scenario ? scenario->initial_state : PlantState::zero(model);
    std::string state_source = scenario ? "the scenario's initial state" : "the rest pose";
    std::string error_file = input.path;
    if (!opts->state_path.empty()) {
      const ResolvedInput s = resolveInput(opts->state_path, "state");
      if (s.origin != kAsGiven)
        std::fprintf(stderr, "note: '%s' found in %s: %s\n", opts->state_path.c_str(),
                     s.origin.c_str(), s.path.c_str());
      state = loadPlantState(s.path, model);
      state_source = opts->state_path;
      error_file = opts->state_path;
    }
    InspectResult r = evaluate(model, state);
    if (scenario) r.tasks = evaluateTasks(*scenario, state.config);
    // Plausibility ranges keep inputs finite, but their combination may still overflow:
    // printing inf or NaN as a successful result would hide it.
    if (const std::string term = nonFiniteTerm(r); !term.empty())
      throw InputError(error_file, "", 0,
                       term + " is not finite for this robot and state (values too large?)");
    if (opts->json)
      writeJson(model, r, state_source);
    else
      writeText(model, r, state_source);
    exit_status = exit_code::kOk;
  });
}

}  // namespace aiauv::cli
