// The combined closed loop (plant, SRMTP, velocity-control law, thruster allocation) on the
// Table 1 robot with the paper's gains (configs/controllers/): from a displaced centre-link
// set-point every task converges and every thrust stays within the 100 N limit (first-order
// SMC here; GSTA and PID follow once longer runs are affordable). Short runs (8 s) at RK4 h = 2e-4
// s, inside RK4's stability limit for the SMC loop (docs/control.md, 'Time'), so the suite stays
// fast.
#include <gtest/gtest.h>

#include <cmath>

#include "aiauv/control/dynamic_control.hpp"
#include "aiauv/control/velocity_controllers.hpp"
#include "aiauv/io/hdf5_reader.hpp"
#include "aiauv/io/input_error.hpp"
#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/app/scenario_runner.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

std::string scenarioText(const std::string& controller) {
  return R"(name: combined
robot: robots/eelume_table1.yaml
controller: controllers/)" +
         controller + R"(
duration_s: 8
integrator: {method: rk4, step_s: 2.0e-4}
output: {rate_hz: 10, links: false}
kinematic_control:
  coordinate_link: link5
  tasks:
    - name: centre_pose
      type: link_pose
      link: link5
      gain: [0.5, 0.5, 0.5, 0.1, 0.5, 0.5]
      priority: 1
      setpoints: [{time_s: 0, value: [1.61, 0.1, -0.05, 0, 0, 0]}]
    - name: front_orientation
      type: link_orientation
      link: link9
      components: [pitch, yaw]
      gain: [0.5, 0.5]
      priority: 2
      setpoints: [{time_s: 0, value: [0.1, -0.1]}]
    - name: back_orientation
      type: link_orientation
      link: link1
      components: [pitch, yaw]
      gain: [0.5, 0.5]
      priority: 2
      setpoints: [{time_s: 0, value: [-0.1, 0.1]}]
)";
}

double maxAbs(const Hdf5Array& a, std::int64_t from_row) {
  const std::int64_t cols = a.size() / a.shape[0];
  double m = 0.0;
  for (std::int64_t r = from_row; r < a.shape[0]; ++r)
    for (std::int64_t c = 0; c < cols; ++c)
      m = std::max(m, std::abs(a.data[static_cast<size_t>(r * cols + c)]));
  return m;
}

struct LoopCase {
  const char* controller;
  const char* integrator;  ///< an integrator override for the run
  double duration_s;
  double task_tolerance;  ///< on every task component at the end (centre position: 2.5 % of 0.2 m)
  double s_bound;         ///< |s| after the first 2 s
};

class CombinedClosedLoop : public ::testing::TestWithParam<LoopCase> {};

TEST_P(CombinedClosedLoop, TasksConvergeWithFeasibleThrusts) {
  const LoopCase& c = GetParam();
  TempDir dir;
  const std::string path = dir.write("s.yaml", scenarioText(c.controller));
  const Scenario sc = loadScenario(
      path, {{"duration_s", std::to_string(c.duration_s)}, {"integrator", c.integrator}});
  RunOptions options;
  options.output_path = dir.file("out.h5");
  const ScenarioRunResult r = runScenario(sc, options);
  ASSERT_EQ(r.run.status, RunStatus::kCompleted) << r.run.message;

  const Hdf5Reader f(options.output_path);
  const Hdf5Array centre = f.readDoubles("/tasks/centre_pose/error");
  const std::int64_t last = centre.shape[0] - 1;
  for (int k = 0; k < 6; ++k)
    EXPECT_LT(std::abs(centre.at({last, k})), k < 3 ? 0.2 * 0.025 + 1e-3 : c.task_tolerance)
        << "component " << k;
  const Hdf5Array front = f.readDoubles("/tasks/front_orientation/error");
  const Hdf5Array back = f.readDoubles("/tasks/back_orientation/error");
  for (int k : {0, 1}) {
    EXPECT_LT(std::abs(front.at({last, k})), c.task_tolerance) << k;
    EXPECT_LT(std::abs(back.at({last, k})), c.task_tolerance) << k;
  }
  // The initial errors were real (the test starts away from the set-points: 0.2 m, 0.1 rad).
  EXPECT_GT(std::abs(centre.at({0, 0})), 0.15);
  EXPECT_GT(std::abs(front.at({0, 0})), 0.09);
  // Feasible inputs: every thrust within the 100 N limit, before saturation too.
  EXPECT_LE(maxAbs(f.readDoubles("/actuators/thrust_command"), 0), 100.0);
  // The velocity loop follows zeta_r: s is small once the initial transient has passed.
  EXPECT_LT(maxAbs(f.readDoubles("/control/s"), 20), c.s_bound);
}

// SMC converges in 8 s at RK4 h = 2e-4 s (inside RK4's stability limit of the SMC loop,
// docs/control.md, 'Time'). GSTA (from k1(0) = 0.4) and PID (with its overshoot) are slower: 30 s,
// GSTA at RK4 5e-4 s (the step of its fast paper variant), PID with CVODE BDF (smooth law).
INSTANTIATE_TEST_SUITE_P(
    PaperGains, CombinedClosedLoop,
    ::testing::Values(LoopCase{"smc.yaml", "{method: rk4, step_s: 2.0e-4}", 8.0, 0.01, 0.05},
                      LoopCase{"gsta.yaml", "{method: rk4, step_s: 5.0e-4}", 30.0, 1e-3, 0.1},
                      LoopCase{"pid.yaml", "{method: cvode_bdf}", 30.0, 3e-3, 0.02}),
    [](const ::testing::TestParamInfo<LoopCase>& p) {
      std::string n = p.param.controller;
      return n.substr(0, n.find('.'));
    });

}  // namespace
}  // namespace aiauv::test

namespace aiauv::test {
namespace {

// Bad controller definitions are located by file, key path and line.
TEST(DynamicControlScenario, BadControllerDefinitions) {
  TempDir dir;
  const std::string head = R"(robot: robots/eelume_table1.yaml
duration_s: 1
kinematic_control: tasks/paper_three_tasks.yaml
controller:
)";
  struct Case {
    const char* body;
    const char* key;
    int line;
    const char* part;
  };
  const Case cases[] = {
      {"  type: smcc\n", "controller.type", 5, "did you mean 'smc'"},
      {"  type: smc\n  gains: {k: [1, 2], k_d: 1, phi: 0.07}\n", "controller.gains.k", 6,
       "expected 14 values"},
      {"  type: pid\n  gains: {k_p: 0, k_i: 1, k_d: 1}\n", "controller.gains.k_p", 6, ""},
      {"  type: gsta\n  gains: {beta: 80}\n", "controller.gains.epsilon", 6, ""},
      {"  type: gsta\n  gains: {beta: 80, epsilon: 1.0e-5, lambda: 0.1, gamma1: 1, omega1: 1,\n"
       "    alpha_m: 0.005, k1_0: 0.4, sign: sharp, sign_band: 1.0e-8}\n",
       "controller.gains.sign", 7, "exact, band, smooth"},
      {"  type: gsta\n  gains: {beta: 80, epsilon: 1.0e-5, lambda: 0.1, gamma1: 1, omega1: 1,\n"
       "    alpha_m: 0.005, k1_0: 0.4, sign: band}\n",
       "controller.gains.sign_band", 6, ""},
      {"  type: gsta\n  gains: {beta: 80, epsilon: 1.0e-5, lambda: 0.1, gamma1: 1, omega1: 1,\n"
       "    alpha_m: 0.005, k1_0: 0.4, sign_band: 1.0e-8}\n",
       "controller.gains.sign_band", 7, "needs sign: band or smooth"},
      {"  type: gsta\n  gains: {beta: 80, epsilon: 1.0e-5, lambda: 0.1, gamma1: 1, omega1: 1,\n"
       "    alpha_m: 0.005, k1_0: 0.4, sign: band, sign_band: 1.0e-3}\n",
       "controller.gains", 6, "at most 0.1 alpha_m"},
      {"  type: feedback_linearisation\n  gains: {k_p: 10, kp: 3}\n", "controller.gains.kp", 6,
       "unknown key"},
      {"  type: smc\n  gains: {k: 50, k_d: 30, phi: 0.07}\n  allocation: {mode: dampd}\n",
       "controller.allocation.mode", 7, "damped"},
  };
  for (const Case& c : cases) {
    const std::string path = dir.write("s.yaml", head + c.body);
    try {
      loadScenario(path);
      ADD_FAILURE() << "accepted:\n" << c.body;
    } catch (const InputError& e) {
      EXPECT_EQ(e.keyPath(), c.key) << e.what();
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.part), std::string::npos) << e.what();
    }
  }
  // The regularised GSTA loads (its law's own tests are in control/test_velocity_controllers.cpp).
  EXPECT_NO_THROW(loadScenario(dir.write(
      "band.yaml", head + "  type: gsta\n  gains: {beta: 80, epsilon: 1.0e-5, lambda: 0.1, "
                          "gamma1: 1, omega1: 1, alpha_m: 0.005, k1_0: 0.4, sign: band, "
                          "sign_band: 5.0e-8}\n")));
  // The paper's gain sets load.
  for (const char* file : {"smc", "gsta", "pid", "fl", "fl_table3"}) {
    const std::string path =
        dir.write("ok.yaml",
                  head.substr(0, head.size() - 12) + "controller: controllers/" + file + ".yaml\n");
    EXPECT_NO_THROW(loadScenario(path)) << file;
  }
}

}  // namespace
}  // namespace aiauv::test

namespace aiauv::test {
namespace {

// Feedback linearisation with a perfect model and ideal actuation makes the velocity error
// obey s_dot = -k_p s exactly (eq. 37 cancels M, C, D, g and feeds zeta_r_dot forward): from an
// initial velocity away from zeta_r, every component of s decays as s(0) e^{-k_p t}. With the
// Table 3 plant under the Table 1 model (Section 5.2.2) the cancellation is wrong and s departs
// from the exponential: the check can tell.
TEST(FeedbackLinearisationClosedLoop, PerfectModelGivesExactExponentialDecayOfS) {
  const auto run = [](const std::string& plant) {
    TempDir dir;
    const std::string text = R"(robot: robots/)" + plant + R"(
controller_robot: robots/eelume_table1.yaml
controller: controllers/fl_ideal.yaml
duration_s: 0.5
integrator: {method: rk4, step_s: 5.0e-4}
initial_state:
  joint_angles: [0.1, -0.1, 0.05, 0, 0.05, -0.05, 0.1, -0.1]
  velocity: [0.2, -0.1, 0.05, 0.02, -0.03, 0.04, 0.05, -0.05, 0.02, 0.0, 0.03, -0.02, 0.04, -0.06]
output: {rate_hz: 100, links: false}
kinematic_control: tasks/paper_three_tasks.yaml
)";
    const Scenario sc = loadScenario(dir.write("s.yaml", text));
    RunOptions options;
    options.output_path = dir.file("out.h5");
    EXPECT_EQ(runScenario(sc, options).run.status, RunStatus::kCompleted);
    const Hdf5Reader f(options.output_path);
    const Hdf5Array t = f.readDoubles("/time"), s = f.readDoubles("/control/s");
    const std::int64_t nv = s.shape[1];
    double s0_norm = 0.0, worst = 0.0;
    for (std::int64_t k = 0; k < nv; ++k)
      s0_norm = std::max(s0_norm, std::abs(s.at({0, k})));
    for (std::int64_t r = 0; r < t.shape[0]; ++r)
      for (std::int64_t k = 0; k < nv; ++k)
        worst = std::max(worst, std::abs(s.at({r, k}) - s.at({0, k}) * std::exp(-10.0 * t.at({r}))));
    return std::make_pair(s0_norm, worst / s0_norm);
  };
  const auto [s0, exact_deviation] = run("eelume_table1.yaml");
  EXPECT_GT(s0, 0.05);                // a real initial velocity error
  EXPECT_LT(exact_deviation, 1e-6);   // exact up to RK4 and the zeta_r_dot difference quotient
  const auto [s0_mismatch, mismatch_deviation] = run("eelume_table3.yaml");
  EXPECT_GT(s0_mismatch, 0.05);
  EXPECT_GT(mismatch_deviation, 1e-3);  // the wrong model breaks the exact cancellation
}

}  // namespace
}  // namespace aiauv::test

namespace aiauv::test {
namespace {

// --set into a section given as a file reference inlines the file first: a gain sweep over the
// paper's controller file without copying it; the other gains keep the file's values, and the
// resolved scenario shows the section inline.
TEST(DynamicControlScenario, SetIntoAReferencedControllerFile) {
  const std::string path = sourcePath("scenarios/paper/fig2_smc.yaml");
  const Scenario sc = loadScenario(path, {{"controller.gains.phi", "0.02"},
                                          {"kinematic_control.tasks[1].gain", "[0.3, 0.4]"}});
  const auto* smc = dynamic_cast<const FirstOrderSmc*>(sc.dynamic_control.law.get());
  ASSERT_NE(smc, nullptr);
  EXPECT_EQ(smc->gains().phi, VecX::Constant(14, 0.02));
  EXPECT_DOUBLE_EQ(smc->gains().k[0], 50.0);
  EXPECT_DOUBLE_EQ(smc->gains().k[6], 75.0);
  EXPECT_EQ(sc.controller_source, "inline");
  ASSERT_TRUE(sc.kinematic_control.has_value());
  EXPECT_DOUBLE_EQ(sc.kinematic_control->tasks[1].gain[1], 0.4);
  EXPECT_NE(sc.resolved_yaml.find("phi: 0.02"), std::string::npos) << sc.resolved_yaml;
  // Unknown keys inside the inlined file are still rejected, naming the override.
  try {
    loadScenario(path, {{"controller.gains.phii", "0.02"}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'phi'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aiauv::test

namespace aiauv::test {
namespace {

// With a separate controller model the output holds the tasks' true values too: on the Table 3
// plant (links 0.8x) the Table 1 controller believes the straight robot's centre link to be at
// x = 1.41 m; it is at 1.13 m (the lengths of the links behind it differ by 0.28 m). Orientations
// depend on the joint angles and the base attitude only and agree. A run whose controller uses
// the plant's model has no value_plant.
TEST(DynamicControlScenario, SeparateControllerModelRecordsTheTrueTaskValues) {
  TempDir dir;
  RunOptions options;
  options.output_path = dir.file("t3.h5");
  const Scenario t3 = loadScenario(sourcePath("scenarios/paper/fig7_smc_table3_fast.yaml"),
                                   {{"duration_s", "1"}, {"output.links", "false"}});
  ASSERT_EQ(runScenario(t3, options).run.status, RunStatus::kCompleted);
  const Hdf5Reader f(options.output_path);
  const Hdf5Array believed = f.readDoubles("/tasks/centre_pose/value");
  const Hdf5Array truth = f.readDoubles("/tasks/centre_pose/value_plant");
  EXPECT_NEAR(believed.at({0, 0}), 1.41, 1e-12);
  EXPECT_NEAR(truth.at({0, 0}), 1.13, 1e-12);
  for (std::int64_t r = 0; r < truth.shape[0]; ++r)
    for (int k = 3; k < 6; ++k)
      EXPECT_NEAR(truth.at({r, k}), believed.at({r, k}), 1e-12);
  EXPECT_TRUE(f.isDataset("/tasks/front_orientation/value_plant"));

  options.output_path = dir.file("t1.h5");
  const Scenario t1 = loadScenario(sourcePath("scenarios/paper/fig2_smc_fast.yaml"),
                                   {{"duration_s", "1"}, {"output.links", "false"}});
  ASSERT_EQ(runScenario(t1, options).run.status, RunStatus::kCompleted);
  EXPECT_FALSE(Hdf5Reader(options.output_path).exists("/tasks/centre_pose/value_plant"));
}

// PID needs zeta_r_dot: by central difference every evaluation also runs the kinematic layer
// at +-delta along the motion. What is recorded after it is the centre point's, exactly as the
// kinematic layer gives it there on its own (and not the shifted points', which differ: the
// robot moves).
TEST(DynamicControlRecording, RecordsTheCentreEvaluationNotTheShiftedOnes) {
  TempDir dir;
  Scenario sc = loadScenario(dir.write("s.yaml", scenarioText("pid.yaml")));
  sc.dynamic_control.zeta_r_dot = ZetaRDotMethod::kCentralDifference;
  const RobotModel model(sc.controller_robot);
  DynamicControl control(model, *sc.kinematic_control, sc.dynamic_control);
  ASSERT_TRUE(control.law().needs().zeta_r_dot);
  PlantState state = sc.initial_state;
  for (int i = 0; i < model.numVelocities(); ++i)
    state.zeta[i] = 0.02 * (i + 1) * (i % 2 == 0 ? 1.0 : -1.0);
  VecX xc = VecX::Zero(control.numStates()), xc_dot = xc;
  control.initialState(0.0, state, xc);
  ActuatorCommand cmd;
  cmd.u = VecX::Zero(model.numThrusters() + model.numJoints());
  cmd.tau = VecX::Zero(model.numVelocities());
  MemorySink sink;
  control.declareSignals(sink);
  const double t = 0.3;
  control.evaluate(t, state, xc, cmd, xc_dot);
  control.recordSignals(sink);

  const KinematicController kinematics(model, *sc.kinematic_control);
  KinematicData data = kinematics.makeData();
  KinematicOutputs centre = kinematics.makeOutputs(), shifted = centre;
  const int nk = kinematics.numStates();
  VecX kin_dot = VecX::Zero(nk);
  kinematics.evaluate(t, state, xc.head(nk), data, centre, kin_dot);
  PlantState moved = state;
  integrateConfiguration(state.config, state.zeta, -1e-6, moved.config);
  kinematics.evaluate(t - 1e-6, moved, xc.head(nk), data, shifted, kin_dot);

  const auto recorded = [&](const std::string& path) {
    const MemorySink::Series& s = sink.series(path);
    EXPECT_EQ(s.samples(), 1) << path;
    return Eigen::Map<const VecX>(s.data.data(), s.sample_size);
  };
  for (size_t i = 0; i < kinematics.tasks().size(); ++i) {
    const std::string base = "/tasks/" + kinematics.tasks()[i].name();
    ASSERT_NE(shifted.value[i], centre.value[i]) << "the shifted point must differ: " << base;
    EXPECT_EQ(recorded(base + "/value"), centre.value[i]) << base;
    EXPECT_EQ(recorded(base + "/error"), centre.error[i]) << base;
    EXPECT_EQ(recorded(base + "/reference"), centre.reference[i]) << base;
  }
  ASSERT_NE(shifted.zeta_r, centre.zeta_r);
  EXPECT_EQ(recorded("/control/zeta_ref"), centre.zeta_r);
  EXPECT_EQ(recorded("/control/s"), VecX(state.zeta - centre.zeta_r));
  EXPECT_EQ(control.kinematicOutputs().zeta_r, centre.zeta_r);
  // zeta_r_dot is not zero: the shifted evaluations did run.
  EXPECT_GT(recorded("/control/zeta_ref_rate").norm(), 0.0);
}

}  // namespace
}  // namespace aiauv::test
