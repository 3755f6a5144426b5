// Angles in input files (docs/scenario.md, "Angles"): the degree forms {deg: x}, {deg: [...]}
// and {deg_s: x} on every angle key, plain numbers that are implausible as radians refused with
// file, line, key and the degree form suggested; set-points that hold or are relative to the
// task's initial value (docs/scenario.md, "Set-points"), resolved at load time; and count
// messages that say what the count is.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "aiauv/app/exit_codes.hpp"
#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/io/hdf5_reader.hpp"
#include "aiauv/io/input_error.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/io/state_loader.hpp"
#include "aiauv/kinematic_control/kinematic_controller.hpp"
#include "aiauv/math/rotation.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kDeg = kPi / 180.0;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

template <typename F>
InputError inputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", "", -1, "");
}

// A two-link robot whose joint frame is given by `rpy`.
std::string twoLinkRobot(const std::string& rpy) {
  return "name: two\n"
         "links:\n"
         "  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 10}\n"
         "  - name: b\n"
         "    parent: a\n"
         "    length_m: 1\n"
         "    radius_m: 0.1\n"
         "    mass_kg: 10\n"
         "    joint: {axis: [0, 0, 1], rpy_rad: " +
         rpy + "}\n";  // line 9
}

// ---- degree forms ---------------------------------------------------------------------------

TEST(AngleInputs, JointFrameRpyTakesDegrees) {
  const RobotDescription per_element =
      parseRobotDescription(twoLinkRobot("[0, {deg: 90}, {deg: -45}]"), "r.yaml");
  EXPECT_EQ(per_element.links[1].joint.rpy_rad, Vec3(0.0, 90 * kDeg, -45 * kDeg));
  const RobotDescription whole =
      parseRobotDescription(twoLinkRobot("{deg: [0, 90, -45]}"), "r.yaml");
  EXPECT_EQ(whole.links[1].joint.rpy_rad, per_element.links[1].joint.rpy_rad);
  EXPECT_DOUBLE_EQ(whole.links[1].joint.rpy_rad[1], kPi / 2);
}

TEST(AngleInputs, StateEulerJointAnglesAndRatesTakeDegrees) {
  const RobotModel model = loadRobotModel(table1RobotPath());
  const PlantState deg = parsePlantState(
      "euler: {deg: [10, -20, 30]}\n"
      "joint_angles: [{deg: 30}, 0, 0, 0, 0, 0, 0, {deg: -90}]\n"
      "velocity: [0.1, 0, 0, {deg_s: 90}, 0, 0, {deg_s: 45}, 0, 0, 0, 0, 0, 0, 0]\n",
      "s.yaml", model);
  const PlantState rad =
      parsePlantState("euler: [" + std::to_string(10 * kDeg) + ", " + std::to_string(-20 * kDeg) +
                          ", " + std::to_string(30 * kDeg) + "]\n",
                      "s.yaml", model);
  EXPECT_TRUE(deg.config.q_world_base.isApprox(rad.config.q_world_base, 1e-6));
  EXPECT_DOUBLE_EQ(deg.config.joint_angles_rad[0], 30 * kDeg);
  EXPECT_DOUBLE_EQ(deg.config.joint_angles_rad[7], -90 * kDeg);
  EXPECT_DOUBLE_EQ(deg.zeta[0], 0.1);
  EXPECT_DOUBLE_EQ(deg.zeta[3], kPi / 2);
  EXPECT_DOUBLE_EQ(deg.zeta[6], kPi / 4);
  // The linear rates are not angles.
  const InputError e = inputErrorOf([&] {
    parsePlantState("velocity: [{deg_s: 1}, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]\n", "s.yaml",
                    model);
  });
  EXPECT_EQ(e.keyPath(), "velocity[0]") << e.what();
}

// A kinematic-only scenario on the Table 1 robot; the task's lines start at 10.
const char* const kHead = R"(name: angles
robot: robots/eelume_table1.yaml
duration_s: 0.02
integrator: {method: rk4, step_s: 1.0e-3}
initial_state: {euler: [0.1, -0.2, 0.3], joint_angles: [0.2, -0.1, 0.3, 0, 0.1, -0.2, 0.1, 0]}
controller: {type: kinematic_only}
output: {rate_hz: 1000}
kinematic_control:
  tasks:
)";

std::string poseTask(const std::string& value, const std::string& extra = "") {
  return "    - name: centre\n"                          // 10
         "      type: link_pose\n"                       // 11
         "      link: link5\n"                           // 12
         "      position_frame: inertial\n"              // 13
         "      gain: [0.5, 0.5, 0.5, 0.1, 0.5, 0.5]\n"  // 14
         "      priority: 1\n"                           // 15
         "      setpoints: [{time_s: 0, value: " +       // 16
         value +
         "}]\n" + extra;
}

std::string jointTask(const std::string& value) {
  return "    - name: joints\n"
         "      type: joint_configuration\n"
         "      components: [joint1, joint8]\n"
         "      gain: [1, 1]\n"
         "      priority: 2\n"
         "      setpoints: [{time_s: 0, value: " +
         value + "}]\n";
}

VecX firstSetpoint(const Scenario& sc, int task) {
  VecX v(sc.kinematic_control->setpoints[task].setpoint.dimension());
  sc.kinematic_control->setpoints[task].setpoint.evaluate(0.0, v);
  return v;
}

TEST(AngleInputs, SetpointsFiltersNoiseAndGuardTakeDegrees) {
  TempDir dir;
  const Scenario sc = loadScenario(dir.write(
      "s.yaml", std::string(kHead) +
                    poseTask("[1.41, 0, 0, 0, {deg: 10}, {deg: -45}]",
                             "      filter: {natural_frequency_rad_s: 1, "
                             "max_velocity: [1, 1, 1, {deg_s: 30}, 0.5, 0.5]}\n") +
                    jointTask("{deg: [15, -30]}") +
                    "control_timing: {mode: sampled, rate_hz: 1000}\n"
                    "measurement_noise: {orientation_rad: {deg: 0.5}, joint_angle_rad: 0.001,\n"
                    "  angular_velocity_rad_s: {deg_s: 2}}\n"
                    "divergence_guard: {max_angular_speed_rad_s: {deg_s: 720}}\n"));
  const VecX pose = firstSetpoint(sc, 0);
  EXPECT_DOUBLE_EQ(pose[0], 1.41);
  EXPECT_DOUBLE_EQ(pose[4], 10 * kDeg);
  EXPECT_DOUBLE_EQ(pose[5], -45 * kDeg);
  EXPECT_DOUBLE_EQ(sc.kinematic_control->setpoints[0].filter[3].max_velocity, 30 * kDeg);
  EXPECT_DOUBLE_EQ(sc.kinematic_control->setpoints[0].filter[4].max_velocity, 0.5);
  const VecX joints = firstSetpoint(sc, 1);
  EXPECT_DOUBLE_EQ(joints[0], 15 * kDeg);
  EXPECT_DOUBLE_EQ(joints[1], -30 * kDeg);
  EXPECT_DOUBLE_EQ(sc.plant_options.noise.orientation_rad, 0.5 * kDeg);
  EXPECT_DOUBLE_EQ(sc.plant_options.noise.angular_velocity_rad_s, 2 * kDeg);
  EXPECT_DOUBLE_EQ(sc.divergence.max_angular_speed_rad_s, 4 * kPi);
  // The resolved scenario keeps the degree form as written: it reloads to the same numbers.
  EXPECT_TRUE(contains(sc.resolved_yaml, "deg: -45")) << sc.resolved_yaml;
}

TEST(AngleInputs, InitialEulerAndJointAnglesTakeDegreesThroughSet) {
  TempDir dir;
  const std::string path = dir.write("s.yaml", std::string(kHead) + poseTask("hold"));
  const Scenario sc =
      loadScenario(path, {parseOverride("initial_state.euler={deg: [0, 0, 90]}"),
                          parseOverride("initial_state.joint_angles[2]={deg: 30}")});
  const Vec3 euler = eulerZYXFromRotation(sc.initial_state.config.q_world_base.toRotationMatrix());
  EXPECT_NEAR(euler[2], kPi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(sc.initial_state.config.joint_angles_rad[2], 30 * kDeg);
}

TEST(AngleInputs, DegreeFormIsForAnglesOnly) {
  TempDir dir;
  const auto error = [&](const std::string& tasks) {
    return inputErrorOf([&] { loadScenario(dir.write("s.yaml", std::string(kHead) + tasks)); });
  };
  const InputError position = error(poseTask("[{deg: 1}, 0, 0, 0, 0, 0]"));
  EXPECT_EQ(position.keyPath(), "kinematic_control.tasks[0].setpoints[0].value[0]");
  EXPECT_TRUE(contains(position.message(), "'x' is a position")) << position.what();
  const InputError whole = error(poseTask("{deg: [0, 0, 0, 0, 0, 0]}"));
  EXPECT_TRUE(contains(whole.message(), "component 'x' is a position")) << whole.what();
  const InputError typo = error(poseTask("[0, 0, 0, 0, 0, {dge: 3}]"));
  EXPECT_EQ(typo.keyPath(), "kinematic_control.tasks[0].setpoints[0].value[5].dge");
  EXPECT_TRUE(contains(typo.message(), "did you mean 'deg'?")) << typo.what();
}

// ---- implausible radians ------------------------------------------------------------------

TEST(AngleInputs, ImplausibleYawSetpointNamesKeyLineAndDegreeForm) {
  TempDir dir;
  const std::string path =
      dir.write("s.yaml", std::string(kHead) + poseTask("[1.41, 0, 0, 0, 0, 45]"));
  const InputError e = inputErrorOf([&] { loadScenario(path); });
  EXPECT_EQ(e.line(), 16);
  EXPECT_EQ(e.keyPath(), "kinematic_control.tasks[0].setpoints[0].value[5]");
  EXPECT_EQ(e.message(),
            "45 rad is not a plausible yaw (|angle| > 2π); write {deg: 45} for degrees");
  EXPECT_EQ(std::string(e.what()),
            path + ":16: kinematic_control.tasks[0].setpoints[0].value[5]: " + e.message());
  // The command line: exit code 3 and the same message.
  const CliResult r = runCli({"validate", "s.yaml"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
  EXPECT_TRUE(contains(r.output,
                       "s.yaml:16: kinematic_control.tasks[0].setpoints[0].value[5]: "
                       "45 rad is not a plausible yaw"))
      << r.output;
}

TEST(AngleInputs, ImplausibleRadiansOnEveryAngleKey) {
  TempDir dir;
  const std::string base =
      dir.write("s.yaml", std::string(kHead) + poseTask("hold") + jointTask("[0, 0]"));
  struct Case {
    const char* set;
    const char* key;
    const char* message;
  };
  const Case cases[] = {
      {"initial_state.euler=[0, 0, 90]", "initial_state.euler[2]",
       "90 rad is not a plausible yaw (|angle| > 2π); write {deg: 90} for degrees"},
      {"initial_state.joint_angles[3]=30", "initial_state.joint_angles[3]",
       "30 rad is not a plausible angle of joint 'joint4' (|angle| > 2π); write {deg: 30} for "
       "degrees"},
      {"kinematic_control.tasks[1].setpoints[0].value=[0, -20]",
       "kinematic_control.tasks[1].setpoints[0].value[1]",
       "-20 rad is not a plausible angle of joint 'joint8'"},
      {"kinematic_control.tasks[0].setpoints[0].value=[0, 0, 0, {relative: 10}, 0, 0]",
       "kinematic_control.tasks[0].setpoints[0].value[3].relative",
       "10 rad is not a plausible roll (|angle| > 2π); write {deg: 10} for degrees"},
      {"measurement_noise.orientation_rad=7", "measurement_noise.orientation_rad",
       "7 rad is not a plausible angle deviation"},
      // Beyond 360 degrees: no suggestion.
      {"initial_state.euler=[0, 400, 0]", "initial_state.euler[1]",
       "400 rad is not a plausible pitch (|angle| > 2π)"},
      {"initial_state.euler={deg: [0, 0, 400]}", "initial_state.euler.deg[2]",
       "400° is not a plausible yaw (|angle| > 360°)"},
  };
  for (const Case& c : cases) {
    const InputError e = inputErrorOf([&] { loadScenario(base, {parseOverride(c.set)}); });
    EXPECT_EQ(e.keyPath(), c.key) << c.set << ": " << e.what();
    EXPECT_TRUE(contains(e.message(), c.message)) << c.set << ": " << e.what();
  }
  const InputError far =
      inputErrorOf([&] { loadScenario(base, {parseOverride("initial_state.euler=[0, 400, 0]")}); });
  EXPECT_FALSE(contains(far.message(), "deg")) << far.what();

  // One turn is the bound, in either form.
  EXPECT_NO_THROW(loadScenario(base, {parseOverride("initial_state.euler=[6.28, -6.28, 0]")}));
  EXPECT_NO_THROW(loadScenario(base, {parseOverride("initial_state.euler={deg: [360, -360, 0]}")}));
  EXPECT_THROW(loadScenario(base, {parseOverride("initial_state.euler=[6.29, 0, 0]")}), InputError);
}

TEST(AngleInputs, ImplausibleRadiansInRobotAndStateFiles) {
  const InputError rpy =
      inputErrorOf([&] { parseRobotDescription(twoLinkRobot("[0, 90, 0]"), "r.yaml"); });
  EXPECT_EQ(rpy.line(), 9);
  EXPECT_EQ(rpy.keyPath(), "links[1].joint.rpy_rad[1]");
  EXPECT_EQ(rpy.message(),
            "90 rad is not a plausible pitch (|angle| > 2π); write {deg: 90} for degrees");

  const RobotModel model = loadRobotModel(table1RobotPath());
  const InputError joint = inputErrorOf([&] {
    parsePlantState("position: [0, 0, 0]\njoint_angles: [0, 0, 45, 0, 0, 0, 0, 0]\n", "st.yaml",
                    model);
  });
  EXPECT_EQ(joint.line(), 2);
  EXPECT_EQ(joint.keyPath(), "joint_angles[2]");
  EXPECT_TRUE(contains(joint.message(), "45 rad is not a plausible angle of joint 'joint3'"))
      << joint.what();
  const InputError euler =
      inputErrorOf([&] { parsePlantState("euler: [30, 0, 0]\n", "st.yaml", model); });
  EXPECT_EQ(euler.keyPath(), "euler[0]");
  EXPECT_TRUE(contains(euler.message(), "write {deg: 30} for degrees")) << euler.what();
}

TEST(AngleInputs, EveryShippedFileLoads) {
  // The repository's configs and the scenarios that use them are within the angle bounds.
  const RobotModel model = loadRobotModel(table1RobotPath());
  for (const char* state : {"bent_moving", "bent_rolled", "straight_rest", "straight_rolled"})
    EXPECT_NO_THROW(
        loadPlantState(sourcePath(std::string("configs/states/") + state + ".yaml"), model))
        << state;
  EXPECT_NO_THROW(loadRobotModel(sourcePath("configs/robots/hexarotor_arm3.yaml")));
  EXPECT_NO_THROW(loadScenario(sourcePath("scenarios/paper/fig2_smc.yaml")));
}

// ---- hold and relative set-points ---------------------------------------------------------

/// The kinematic layer of sc at t = 0 from the initial state: raw set-points, filtered
/// references, task values and errors.
KinematicOutputs atStart(const Scenario& sc) {
  const RobotModel model(sc.controller_robot);
  const KinematicController kc(model, *sc.kinematic_control);
  VecX xc = VecX::Zero(kc.numStates()), xc_dot = VecX::Zero(kc.numStates());
  kc.initialState(sc.initial_state, xc);
  KinematicData data = kc.makeData();
  KinematicOutputs out = kc.makeOutputs();
  kc.evaluate(0.0, sc.initial_state, xc, data, out, xc_dot);
  return out;
}

TEST(HeldSetpoints, HoldStartsWithoutAStep) {
  TempDir dir;
  const Scenario sc = loadScenario(
      dir.write("s.yaml", std::string(kHead) + poseTask("hold") + jointTask("[hold, {deg: 5}]")));
  const KinematicOutputs out = atStart(sc);
  // The set-point is the task's value at the initial state: no error at t = 0.
  EXPECT_LT((out.setpoint[0] - out.value[0]).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT(out.error[0].cwiseAbs().maxCoeff(), 1e-15);
  // ... which is the centre link's pose by the forward kinematics (position of its origin,
  // ZYX Euler angles), not a default: the base's yaw and the bent joints show in it.
  const RobotModel model(sc.controller_robot);
  DynamicsWorkspace ws(model);
  updateKinematics(model, ws, sc.initial_state.config);
  const Transform& T = ws.T_world_link[static_cast<size_t>(model.findLink("link5"))];
  const VecX held = firstSetpoint(sc, 0);
  EXPECT_EQ(Vec3(held.head<3>()), T.p);
  EXPECT_LT((Vec3(held.tail<3>()) - eulerZYXFromRotation(T.R)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_GT(std::abs(held[5]), 0.5);
  EXPECT_DOUBLE_EQ(out.setpoint[1][0], 0.2);  // joint1 held at its initial angle
  EXPECT_DOUBLE_EQ(out.error[1][0], 0.0);
  EXPECT_DOUBLE_EQ(out.setpoint[1][1], 5 * kDeg);
  // The resolved scenario holds the numbers, exactly: reloaded, the same set-points.
  EXPECT_FALSE(contains(sc.resolved_yaml, "hold")) << sc.resolved_yaml;
  const Scenario again = loadScenario(dir.write("resolved.yaml", sc.resolved_yaml));
  EXPECT_EQ(firstSetpoint(again, 0), firstSetpoint(sc, 0));
  EXPECT_EQ(firstSetpoint(again, 1), firstSetpoint(sc, 1));
}

TEST(HeldSetpoints, RelativeStartsAtTheOffset) {
  TempDir dir;
  const Scenario held = loadScenario(dir.write("h.yaml", std::string(kHead) + poseTask("hold")));
  const VecX initial = firstSetpoint(held, 0);
  const Scenario whole = loadScenario(dir.write(
      "w.yaml", std::string(kHead) + poseTask("{relative: [0, 0, 0.5, 0, 0, {deg: 10}]}")));
  const Scenario per_component = loadScenario(dir.write(
      "p.yaml", std::string(kHead) +
                    poseTask("[hold, hold, {relative: 0.5}, hold, hold, {relative: {deg: 10}}]")));
  VecX offset = VecX::Zero(6);
  offset[2] = 0.5;
  offset[5] = 10 * kDeg;
  for (const Scenario* sc : {&whole, &per_component}) {
    EXPECT_LT((firstSetpoint(*sc, 0) - (initial + offset)).cwiseAbs().maxCoeff(), 1e-15);
    const KinematicOutputs out = atStart(*sc);
    // Unfiltered: the error at t = 0 is the offset (inertial position frame, Euler angles).
    EXPECT_LT((out.error[0] - offset).cwiseAbs().maxCoeff(), 1e-12) << out.error[0].transpose();
    EXPECT_FALSE(contains(sc->resolved_yaml, "relative")) << sc->resolved_yaml;
  }
}

TEST(HeldSetpoints, FilteredReferenceStartsAtTheInitialValue) {
  TempDir dir;
  const std::string filter = "      filter: {natural_frequency_rad_s: 0.5}\n";
  for (const std::string value : {"hold", "{relative: [0.3, 0, 0, 0, 0.1, 0]}"}) {
    const Scenario sc =
        loadScenario(dir.write("s.yaml", std::string(kHead) + poseTask(value, filter)));
    const KinematicOutputs out = atStart(sc);
    EXPECT_LT((out.reference[0] - out.value[0]).cwiseAbs().maxCoeff(), 1e-15) << value;
    EXPECT_LT(out.error[0].cwiseAbs().maxCoeff(), 1e-15) << value;
    EXPECT_EQ(out.reference_rate[0], VecX::Zero(6)) << value;
  }
}

TEST(HeldSetpoints, RunProvenanceAndPrintHoldTheNumbers) {
  TempDir dir;
  dir.write("s.yaml", std::string(kHead) + poseTask("[hold, hold, hold, hold, hold, 0.25]"));
  const CliResult print = runCli({"validate", "s.yaml", "--print"}, dir.path());
  ASSERT_EQ(print.exit_code, exit_code::kOk) << print.output;
  EXPECT_FALSE(contains(print.output, "hold")) << print.output;
  EXPECT_TRUE(contains(print.output, ", 0.25]")) << print.output;

  const CliResult run = runCli({"run", "s.yaml", "-o", "run.h5", "--quiet"}, dir.path());
  ASSERT_EQ(run.exit_code, exit_code::kOk) << run.output;
  const Hdf5Reader file(dir.file("run.h5"));
  const std::string scenario = file.readStringAttribute("/", "scenario");
  EXPECT_FALSE(contains(scenario, "hold")) << scenario;
  // The recorded set-point and error at t = 0: the held components have no error.
  const Hdf5Array error = file.readDoubles("/tasks/centre/error");
  const Hdf5Array setpoint = file.readDoubles("/tasks/centre/setpoint");
  for (std::int64_t c = 0; c < 5; ++c)
    EXPECT_LT(std::abs(error.at({0, c})), 1e-15) << c;
  EXPECT_DOUBLE_EQ(setpoint.at({0, 5}), 0.25);
}

TEST(HeldSetpoints, TaskFileWithHoldIsInlinedIntoTheResolvedScenario) {
  TempDir dir;
  dir.write("tasks.yaml", "tasks:\n" + poseTask("hold"));
  std::string head = kHead;
  const std::string section = "kinematic_control:\n  tasks:\n";
  head.replace(head.find(section), section.size(), "kinematic_control: tasks.yaml\n");
  const Scenario sc = loadScenario(dir.write("s.yaml", head));
  EXPECT_EQ(sc.kinematic_control_source, dir.file("tasks.yaml"));
  EXPECT_FALSE(contains(sc.resolved_yaml, "hold")) << sc.resolved_yaml;
  EXPECT_FALSE(contains(sc.resolved_yaml, "tasks.yaml")) << sc.resolved_yaml;
  const Scenario again = loadScenario(dir.write("resolved.yaml", sc.resolved_yaml));
  EXPECT_EQ(again.kinematic_control_source, "inline");
  EXPECT_EQ(firstSetpoint(again, 0), firstSetpoint(sc, 0));
}

TEST(HeldSetpoints, HoldThroughSetAndBadForms) {
  TempDir dir;
  const std::string path =
      dir.write("s.yaml", std::string(kHead) + poseTask("[1.41, 0, 0, 0, 0, 0]"));
  const Scenario sc =
      loadScenario(path, {parseOverride("kinematic_control.tasks[0].setpoints[0].value=hold")});
  EXPECT_LT(atStart(sc).error[0].cwiseAbs().maxCoeff(), 1e-15);

  const auto error = [&](const std::string& value) {
    return inputErrorOf([&] {
      loadScenario(path, {parseOverride("kinematic_control.tasks[0].setpoints[0].value=" + value)});
    });
  };
  const InputError typo = error("{relativ: [0, 0, 0, 0, 0, 0]}");
  EXPECT_TRUE(contains(typo.message(), "did you mean 'relative'?")) << typo.what();
  const InputError length = error("{relative: [0, 0]}");
  EXPECT_EQ(length.keyPath(), "kinematic_control.tasks[0].setpoints[0].value.relative");
  EXPECT_TRUE(contains(length.message(), "expected 6 values")) << length.what();
  // The initial yaw 0.3 plus 6 is beyond one turn: the resolved number would not reload.
  const InputError beyond = error("[hold, hold, hold, hold, hold, {relative: 6}]");
  EXPECT_EQ(beyond.keyPath(), "kinematic_control.tasks[0].setpoints[0].value[5].relative");
  EXPECT_TRUE(contains(beyond.message(), "beyond the plausible range")) << beyond.what();
}

// ---- count messages -----------------------------------------------------------------------

TEST(CountMessages, SayWhatTheCountIs) {
  TempDir dir;
  const std::string path = dir.write("s.yaml", std::string(kHead) + poseTask("hold"));
  // The message without the " (value from --set ...)" that names the override.
  const auto message = [&](const std::string& set) {
    const std::string m = inputErrorOf([&] { loadScenario(path, {parseOverride(set)}); }).message();
    return m.substr(0, m.find(" (value from --set"));
  };
  EXPECT_EQ(message("controller={type: smc, gains: {k: [1, 2], k_d: 1, phi: 0.07}}"),
            "expected 14 values (6 + n = 6 + 8: one per component of ζ, the base twist then the "
            "joint rates), got a list of 2 values");
  EXPECT_EQ(message("kinematic_control.tasks[0].gain=[1, 1]"),
            "expected 6 gains (one per component of task 'centre': x y z roll pitch yaw), got a "
            "list of 2 values");
  EXPECT_EQ(message("kinematic_control.tasks[0].setpoints[0].value=[1, 1]"),
            "expected 6 values (one per component of task 'centre': x y z roll pitch yaw), got a "
            "list of 2 values; or hold, or {relative: [...]}");
  EXPECT_TRUE(contains(message("kinematic_control.tasks[0].filter={natural_frequency_rad_s: [1]}"),
                       "expected 6 values (one per component of task 'centre'"));
  EXPECT_TRUE(contains(message("initial_state.joint_angles=[0, 0]"),
                       "expected 8 values (one per joint), got 2"));
  EXPECT_TRUE(contains(message("initial_state.velocity=[0, 0]"),
                       "expected 14 values (6 + n = 6 + 8: one per component of ζ"));
  EXPECT_TRUE(contains(message("actuator_dynamics.thruster_time_constant_s=[0.1]"),
                       "expected 7 values (one per thruster), got 1"));
}

}  // namespace
}  // namespace aiauv::test
