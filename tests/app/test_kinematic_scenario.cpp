// Kinematic control from scenario files: task definitions are validated with file, key and
// line; the paper's task stack loads from configs/tasks/; and the kinematic-only closed loop of
// the case study fulfils all three tasks, with the transient front/back deviations the paper
// describes when the centre link's pitch and yaw set-points change.
#include <gtest/gtest.h>

#include <cmath>

#include "aiauv/io/input_error.hpp"
#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/app/scenario_runner.hpp"
#include "aiauv/kinematic_control/kinematic_controller.hpp"
#include "aiauv/sim/closed_loop.hpp"
#include "aiauv/sim/run_loop.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

// A scenario whose kinematic_control section starts at line 5; task 1 at line 8.
const char* kScenarioHead = R"(name: k
robot: robots/eelume_table1.yaml
duration_s: 1
controller: {type: kinematic_only}
kinematic_control:
  coordinate_link: link5
  tasks:
)";

const char* kGoodTask = R"(    - name: centre
      type: link_pose
      link: link5
      gain: [0.5, 0.5, 0.5, 0.1, 0.5, 0.5]
      priority: 1
      setpoints: [{time_s: 0, value: [1.41, 0, 0, 0, 0, 0]}]
)";

class KinematicScenario : public ::testing::Test {
 protected:
  InputError loadExpectingError(const std::string& tasks) {
    const std::string path = dir_.write("scenario.yaml", std::string(kScenarioHead) + tasks);
    try {
      loadScenario(path);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      return e;
    }
    ADD_FAILURE() << "no InputError for\n" << tasks;
    return InputError("", "", -1, "");
  }
  void expectError(const std::string& tasks, const std::string& key, int line,
                   const std::string& part) {
    const InputError e = loadExpectingError(tasks);
    EXPECT_EQ(e.keyPath(), key) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
  TempDir dir_;
};

TEST_F(KinematicScenario, GoodTaskLoads) {
  const Scenario sc =
      loadScenario(dir_.write("scenario.yaml", std::string(kScenarioHead) + kGoodTask));
  ASSERT_TRUE(sc.kinematic_control.has_value());
  EXPECT_EQ(sc.controller, ControllerType::kKinematicOnly);
  ASSERT_EQ(sc.kinematic_control->tasks.size(), 1u);
  EXPECT_EQ(sc.kinematic_control->tasks[0].link, 4);
  EXPECT_EQ(sc.kinematic_control->srmtp.coordinate_link, 4);
}

TEST_F(KinematicScenario, BadTaskDefinitionsAreLocated) {
  std::string t = kGoodTask;
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = t;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  expectError(replace("link: link5", "link: link55"), "kinematic_control.tasks[0].link", 10,
              "did you mean 'link5'?");
  expectError(replace("type: link_pose", "type: link_pos"), "kinematic_control.tasks[0].type", 9,
              "link_pose");
  expectError(replace("gain: [0.5, 0.5, 0.5, 0.1, 0.5, 0.5]", "gain: [0.5, 0.5]"),
              "kinematic_control.tasks[0].gain", 11, "expected 6 gains");
  expectError(replace("gain: [0.5, 0.5, 0.5, 0.1, 0.5, 0.5]", "gain: [0.5, 0.5, 0.5, 0, 0.5, 0.5]"),
              "kinematic_control.tasks[0].gain[3]", 11, "");
  expectError(replace("      priority: 1\n", "      priority: 1\n      components: [x, yy]\n"),
              "kinematic_control.tasks[0].components[1]", 13, "");
  expectError(replace("priority: 1", "priorty: 1"), "kinematic_control.tasks[0].priorty", 12,
              "did you mean 'priority'?");
  expectError(replace("setpoints: [{time_s: 0, value: [1.41, 0, 0, 0, 0, 0]}]",
                      "setpoints: [{time_s: 0, value: [1.41, 0, 0]}]"),
              "kinematic_control.tasks[0].setpoints[0].value", 13, "expected 6 values");
}

TEST_F(KinematicScenario, TwoTasksAtOnePriorityNeedThePerLevelMode) {
  const std::string second = R"(    - name: front
      type: link_orientation
      link: link9
      components: [pitch, yaw]
      gain: [0.5, 0.5]
      priority: 1
      setpoints: [{time_s: 0, value: [0, 0]}]
)";
  const std::string stacked = std::string(kScenarioHead)
                                  .replace(std::string(kScenarioHead).find("  tasks:"), 8,
                                           "  null_space: stacked\n  tasks:");
  const std::string path = dir_.write("stacked.yaml", stacked + kGoodTask + second);
  try {
    loadScenario(path);
    ADD_FAILURE() << "two tasks at priority 1 accepted in the stacked mode";
  } catch (const InputError& e) {
    EXPECT_EQ(e.keyPath(), "kinematic_control.tasks[1].priority") << e.what();
    EXPECT_EQ(e.line(), 20) << e.what();
  }
  // The per_level mode (eq. 34, the default) accepts them.
  EXPECT_NO_THROW(
      loadScenario(dir_.write("level.yaml", std::string(kScenarioHead) + kGoodTask + second)));
}

TEST_F(KinematicScenario, ControllerNeedsTasks) {
  const std::string path = dir_.write("s.yaml", R"(robot: robots/eelume_table1.yaml
duration_s: 1
controller: {type: kinematic_only}
)");
  try {
    loadScenario(path);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.keyPath(), "controller.type");
    EXPECT_EQ(e.line(), 3);
  }
}

// The case study in the kinematic-only mode (scenarios/kinematic/, configs/tasks/).
class CaseStudyKinematicOnly : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    Scenario sc = loadScenario(sourcePath("scenarios/kinematic/paper_tasks_kinematic_only.yaml"),
                               {{"integrator.step_s", "0.01"}, {"output.rate_hz", "2"}});
    // The front and back ends keep pitch = yaw = 0 throughout, so any error they show comes
    // from the primary task turning the centre link (t = 60 s), not from their own set-points.
    for (int task : {1, 2})
      sc.kinematic_control->setpoints[task].setpoint =
          Schedule({{0.0, VecX::Zero(2)}}, Interpolation::kStep, 2);
    const RobotModel plant(sc.robot);
    KinematicOnlyControl control(plant, *sc.kinematic_control);
    ClosedLoop loop(plant, control);
    auto integrator = makeRk4Integrator(
        [&](double t, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> xd) { loop.rhs(t, x, xd); },
        loop.stateSize(), 0.01);
    sink_ = new MemorySink();
    Recorder recorder(plant, control, *sink_, RecorderOptions{false, 0.0, {}});
    recorder.declare();
    RunSettings rs;
    rs.duration_s = sc.duration_s;
    rs.output_rate_hz = 2.0;
    result_ = runClosedLoop(loop, *integrator, recorder, sc.initial_state, rs);
  }
  static void TearDownTestSuite() { delete sink_; }

  /// Largest |error| of component c of a task over samples with t in [t0, t1].
  static double maxError(const std::string& task, int c, double t0, double t1) {
    const auto& time = sink_->series("/time");
    const auto& err = sink_->series("/tasks/" + task + "/error");
    double worst = 0.0;
    for (long k = 0; k < time.samples(); ++k)
      if (time.at(k) >= t0 && time.at(k) <= t1) worst = std::max(worst, std::abs(err.at(k, c)));
    return worst;
  }

  static MemorySink* sink_;
  static RunResult result_;
};
MemorySink* CaseStudyKinematicOnly::sink_ = nullptr;
RunResult CaseStudyKinematicOnly::result_;

TEST_F(CaseStudyKinematicOnly, AllThreeTasksReachTheirSetPoints) {
  ASSERT_EQ(result_.status, RunStatus::kCompleted) << result_.message;
  // 50 s after the last set-point change (t = 110 s) every error is gone.
  for (int c = 0; c < 6; ++c)
    EXPECT_LT(maxError("centre_pose", c, 155, 160), 1e-3) << c;
  for (int c = 0; c < 2; ++c) {
    EXPECT_LT(maxError("front_orientation", c, 155, 160), 1e-3) << c;
    EXPECT_LT(maxError("back_orientation", c, 155, 160), 1e-3) << c;
  }
  // The diagnostic of Theorem 1 stays positive throughout.
  const auto& p = sink_->series("/kinematics/p_min_eigenvalue");
  for (long k = 0; k < p.samples(); ++k)
    EXPECT_GT(p.at(k), 0.0) << k;
}

TEST_F(CaseStudyKinematicOnly, FrontAndBackDeviateWhileTheCentreTurns) {
  // While the centre only translates (t < 60 s) the ends hold their orientation.
  for (int c = 0; c < 2; ++c) {
    EXPECT_LT(maxError("front_orientation", c, 0, 59), 1e-6) << c;
    EXPECT_LT(maxError("back_orientation", c, 0, 59), 1e-6) << c;
  }
  // From t = 60 s the primary task pitches and yaws the centre link by 0.2 and 0.3 rad. Its
  // term in eq. 34 ignores tasks 2 and 3, so the ends are carried along at first (the paper's
  // "transient deviations ... when changing the pitch and yaw set-points for the centre link")
  // until the null-space terms bring them back.
  for (int c = 0; c < 2; ++c) {
    const double front = maxError("front_orientation", c, 60, 160);
    const double back = maxError("back_orientation", c, 60, 160);
    EXPECT_GT(front, 0.01) << c;
    EXPECT_GT(back, 0.01) << c;
    EXPECT_LT(maxError("front_orientation", c, 140, 160), 0.01 * front) << c;
    EXPECT_LT(maxError("back_orientation", c, 140, 160), 0.01 * back) << c;
  }
}

}  // namespace
}  // namespace aiauv::test
