// The SRMTP split into an immutable plan (Srmtp) and its scratch (SrmtpWorkspace), as RobotModel
// and DynamicsWorkspace: one const Srmtp serving two workspaces, evaluated interleaved, gives to
// the bit what two independent Srmtps give (zeta_r, its exact rate, errors, the task values and
// Jacobians each workspace keeps, the explicit path's diagnostics), also from two threads at
// once; a KinematicController's users (KinematicData) and copies share its one Srmtp and agree
// with independent controllers. Any scratch left in the plan would be overwritten by the other
// user between an evaluation and the reading of its results (or raced by the other thread).
#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <random>
#include <thread>
#include <tuple>
#include <type_traits>
#include <vector>

#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/kinematic_control/kinematic_controller.hpp"
#include "aiauv/kinematic_control/srmtp.hpp"
#include "aiauv/math/rotation.hpp"
#include "support/sim_support.hpp"
#include "support/task_specs.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

// Every evaluation is a const function of the plan, writing into the workspace.
static_assert(std::is_invocable_v<decltype(&Srmtp::compute), const Srmtp&, const RobotModel&,
                                  const DynamicsWorkspace&, SrmtpWorkspace&, const Configuration&,
                                  const std::vector<VecX>&, const std::vector<VecX>&, VecX&,
                                  std::vector<VecX>*, SrmtpDiagnostics*>);
static_assert(
    std::is_invocable_v<decltype(&Srmtp::computeWithRate), const Srmtp&, const RobotModel&,
                        const DynamicsWorkspace&, SrmtpWorkspace&, const Configuration&,
                        const Eigen::Ref<const VecX>&, const std::vector<VecX>&,
                        const std::vector<VecX>&, const std::vector<VecX>&,
                        const std::vector<VecX>&, VecX&, VecX&, std::vector<VecX>*>);
// A workspace exists only sized from a plan; the controller hands out its plan read-only.
static_assert(!std::is_default_constructible_v<SrmtpWorkspace>);
static_assert(
    std::is_same_v<decltype(std::declval<const KinematicController&>().srmtp()), const Srmtp&>);

const std::string kTable1 = std::string(AIAUV_SOURCE_DIR) + "/configs/robots/eelume_table1.yaml";
constexpr int kCentre = 4, kFront = 8, kBack = 0, kSeventh = 6;  // link5, link9, link1, link7

/// One evaluation's inputs: a state with its kinematics and twists, set-points and rates.
struct Point {
  Configuration config;
  VecX zeta;
  std::vector<VecX> desired, desired_rate, desired_dot, desired_rate_dot;
};

/// Everything one evaluation leaves for its caller: both paths' outputs and the workspace's
/// task values and Jacobians, read after the other user's evaluation.
struct Result {
  VecX zeta_r, zeta_r_rate_path, zeta_r_dot, zeta_r_explicit;
  std::vector<VecX> errors, values;
  std::vector<MatX> jacobians;
  SrmtpDiagnostics diagnostics;
};

void expectSame(const Result& a, const Result& b) {
  EXPECT_EQ(a.zeta_r, b.zeta_r);
  EXPECT_EQ(a.zeta_r_rate_path, b.zeta_r_rate_path);
  EXPECT_EQ(a.zeta_r_dot, b.zeta_r_dot);
  EXPECT_EQ(a.zeta_r_explicit, b.zeta_r_explicit);
  EXPECT_EQ(a.errors, b.errors);
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.jacobians, b.jacobians);
  EXPECT_EQ(a.diagnostics.task_sigma_min, b.diagnostics.task_sigma_min);
  EXPECT_EQ(a.diagnostics.task_damping_squared, b.diagnostics.task_damping_squared);
  EXPECT_EQ(a.diagnostics.stacked_sigma_min, b.diagnostics.stacked_sigma_min);
  EXPECT_EQ(a.diagnostics.p_min_eigenvalue, b.diagnostics.p_min_eigenvalue);
}

class SrmtpSharing : public ::testing::Test {
 protected:
  SrmtpSharing() : model_(loadRobotModel(kTable1)) {}

  Point point(const std::vector<TaskSpec>& specs, std::mt19937& rng, bool straight) const {
    Point p{straight ? Configuration::zero(model_) : moderateConfiguration(model_, rng),
            randomZeta(model_, rng, 0.7),
            {},
            {},
            {},
            {}};
    DynamicsWorkspace ws(model_);
    p.desired = desiredNear(model_, ws, specs, p.config, rng, 0.3);
    for (const TaskSpec& s : specs) {
      const int m = Task(model_, s).dimension();
      p.desired_rate.push_back(randomVector(rng, m, 0.5));
      p.desired_dot.push_back(randomVector(rng, m, 0.5));
      p.desired_rate_dot.push_back(randomVector(rng, m, 0.5));
    }
    return p;
  }

  /// The three paths at p with work, reading the workspace's results at once.
  Result evaluate(const Srmtp& srmtp, SrmtpWorkspace& work, DynamicsWorkspace& ws,
                  const Point& p) const {
    Result r;
    updateKinematics(model_, ws, p.config);
    updateVelocities(model_, ws, p.zeta);
    srmtp.compute(model_, ws, work, p.config, p.desired, p.desired_rate, r.zeta_r, &r.errors);
    r.values = work.lastValues();
    r.jacobians = work.lastJacobians();
    srmtp.computeWithRate(model_, ws, work, p.config, p.zeta, p.desired, p.desired_rate,
                          p.desired_dot, p.desired_rate_dot, r.zeta_r_rate_path, r.zeta_r_dot);
    srmtp.compute(model_, ws, work, p.config, p.desired, p.desired_rate, r.zeta_r_explicit, nullptr,
                  &r.diagnostics);
    return r;
  }

  /// The paths at p with work, the results read only after `between` ran (another user's
  /// evaluation): what is left in the workspace must still be p's.
  Result evaluateThen(const Srmtp& srmtp, SrmtpWorkspace& work, DynamicsWorkspace& ws,
                      const Point& p, const std::function<void()>& between) const {
    Result r;
    updateKinematics(model_, ws, p.config);
    updateVelocities(model_, ws, p.zeta);
    srmtp.computeWithRate(model_, ws, work, p.config, p.zeta, p.desired, p.desired_rate,
                          p.desired_dot, p.desired_rate_dot, r.zeta_r_rate_path, r.zeta_r_dot);
    srmtp.compute(model_, ws, work, p.config, p.desired, p.desired_rate, r.zeta_r_explicit, nullptr,
                  &r.diagnostics);
    srmtp.compute(model_, ws, work, p.config, p.desired, p.desired_rate, r.zeta_r, &r.errors);
    between();
    r.values = work.lastValues();
    r.jacobians = work.lastJacobians();
    return r;
  }

  /// Task sets that take the hot path's branches: selections and the selected-columns
  /// projection (the case study in centre coordinates), Gram projections with damping on
  /// (stacked, model coordinates, a joint task), and a rank-deficient stack (the QR).
  std::vector<std::pair<std::vector<TaskSpec>, SrmtpSettings>> variants() const {
    using F = PositionErrorFrame;
    using O = OrientationJacobian;
    std::vector<std::pair<std::vector<TaskSpec>, SrmtpSettings>> out;
    SrmtpSettings centre;
    centre.coordinate_link = kCentre;
    centre.feedforward = true;
    out.push_back(
        {{taskSpec("pose", TaskType::kLinkPose, kCentre, {}, F::kLink, O::kBodyRates, 1),
          taskSpec("front", TaskType::kLinkOrientation, kFront, {1, 2}, F::kLink, O::kBodyRates, 2),
          taskSpec("back", TaskType::kLinkOrientation, kBack, {1, 2}, F::kLink, O::kBodyRates, 2)},
         centre});
    SrmtpSettings damped;
    damped.null_space = NullSpaceMode::kStacked;
    damped.feedforward = true;
    damped.singular_threshold = 20.0;  // every task damped
    damped.damping_max = 0.7;
    TaskSpec joints = taskSpec("joints", TaskType::kJointConfiguration, -1, {0, 3, 7}, F::kLink,
                               O::kBodyRates, 4);
    out.push_back(
        {{taskSpec("pose", TaskType::kLinkPose, kCentre, {}, F::kLink, O::kBodyRates, 1),
          taskSpec("front", TaskType::kLinkPosition, kFront, {}, F::kInertial, O::kBodyRates, 2),
          taskSpec("seventh", TaskType::kLinkOrientation, kSeventh, {1, 2}, F::kLink, O::kAnalytic,
                   3),
          joints},
         damped});
    SrmtpSettings deficient;
    deficient.null_space = NullSpaceMode::kStacked;
    out.push_back(
        {{taskSpec("pose", TaskType::kLinkPose, kCentre, {}, F::kLink, O::kBodyRates, 1),
          taskSpec("point", TaskType::kLinkPosition, kCentre, {}, F::kInertial, O::kBodyRates, 2),
          taskSpec("front", TaskType::kLinkOrientation, kFront, {1, 2}, F::kLink, O::kBodyRates,
                   3)},
         deficient});
    return out;
  }

  RobotModel model_;
};

TEST_F(SrmtpSharing, OnePlanTwoWorkspacesInterleavedEqualsTwoIndependentPlans) {
  int index = 0;
  for (const auto& [specs, settings] : variants()) {
    SCOPED_TRACE("variant " + std::to_string(index++));
    const Srmtp shared = makeSrmtp(model_, specs, settings);
    const Srmtp own_a = makeSrmtp(model_, specs, settings), own_b = own_a;
    SrmtpWorkspace shared_a(shared), shared_b(shared), work_a(own_a), work_b(own_b);
    DynamicsWorkspace ws_a(model_), ws_b(model_), ws_own_a(model_), ws_own_b(model_);
    std::mt19937 rng_a(11), rng_b(12);
    for (int step = 0; step < 5; ++step) {
      SCOPED_TRACE("step " + std::to_string(step));
      // A and B at different states (B straight at first: singular stacks, the QR's rank).
      const Point a = point(specs, rng_a, false), b = point(specs, rng_b, step == 0);
      Result from_b;
      const Result from_a = evaluateThen(shared, shared_a, ws_a, a, [&] {
        from_b = evaluateThen(shared, shared_b, ws_b, b, [] {});
      });
      const Result alone_b = evaluate(own_b, work_b, ws_own_b, b);
      const Result alone_a = evaluate(own_a, work_a, ws_own_a, a);
      expectSame(from_a, alone_a);
      expectSame(from_b, alone_b);
      EXPECT_NE(from_a.zeta_r, from_b.zeta_r);  // the two users' results are distinct
      EXPECT_GT(from_a.zeta_r_dot.norm(), 1e-3);
    }
  }
}

TEST_F(SrmtpSharing, OnePlanEvaluatedFromTwoThreadsAtOnceEqualsSerialEvaluation) {
  const auto [specs, settings] = variants()[1];
  const Srmtp shared = makeSrmtp(model_, specs, settings);
  std::mt19937 rng(21);
  std::vector<Point> points;
  for (int k = 0; k < 6; ++k)
    points.push_back(point(specs, rng, k == 0));
  // Serial: every point with one workspace.
  std::vector<Result> serial;
  {
    SrmtpWorkspace work(shared);
    DynamicsWorkspace ws(model_);
    for (const Point& p : points)
      serial.push_back(evaluate(shared, work, ws, p));
  }
  // Two threads, each with its own workspaces, cycling through the points in opposite orders,
  // started together so that their evaluations overlap.
  constexpr int kRounds = 100;
  std::vector<std::vector<Result>> results(2);
  std::atomic<int> ready{0};
  const auto run = [&](int thread) {
    SrmtpWorkspace work(shared);
    DynamicsWorkspace ws(model_);
    ready.fetch_add(1);
    while (ready.load() < 2) {
    }
    for (int round = 0; round < kRounds; ++round)
      for (size_t k = 0; k < points.size(); ++k) {
        const size_t i = thread == 0 ? k : points.size() - 1 - k;
        results[static_cast<size_t>(thread)].push_back(evaluate(shared, work, ws, points[i]));
      }
  };
  std::thread first(run, 0), second(run, 1);
  first.join();
  second.join();
  for (int thread = 0; thread < 2; ++thread)
    for (int round = 0; round < kRounds; ++round)
      for (size_t k = 0; k < points.size(); ++k) {
        SCOPED_TRACE("thread " + std::to_string(thread) + " round " + std::to_string(round) +
                     " point " + std::to_string(k));
        const size_t i = thread == 0 ? k : points.size() - 1 - k;
        expectSame(results[static_cast<size_t>(thread)][round * points.size() + k], serial[i]);
      }
}

// The controller's users (KinematicData) and copies share its one Srmtp; two users evaluated
// interleaved give what two independent controllers give, on the paper's PID scenario.
TEST(KinematicControllerSharing, TwoUsersOfOneControllerEqualTwoControllers) {
  const Scenario sc = loadScenario(test::sourcePath("scenarios/paper/fig4_pid.yaml"));
  const RobotModel model(sc.controller_robot);
  const KinematicController kin(model, *sc.kinematic_control);
  const KinematicController copy = kin;
  EXPECT_EQ(&copy.srmtp(), &kin.srmtp());
  const KinematicController own_a(model, *sc.kinematic_control),
      own_b(model, *sc.kinematic_control);
  EXPECT_NE(&own_a.srmtp(), &own_b.srmtp());
  KinematicData data_a = kin.makeData(), data_b = copy.makeData(), alone_a = own_a.makeData(),
                alone_b = own_b.makeData();
  std::mt19937 rng(31);
  const int n = kin.numStates(), nv = model.numVelocities();
  for (int step = 0; step < 4; ++step) {
    SCOPED_TRACE("step " + std::to_string(step));
    PlantState a = sc.initial_state, b = sc.initial_state;
    a.config = moderateConfiguration(model, rng);
    b.config = moderateConfiguration(model, rng);
    a.zeta = randomZeta(model, rng, 0.7);
    b.zeta = randomZeta(model, rng, 0.7);
    VecX xc_a(n), xc_b(n);
    kin.initialState(a, xc_a);
    kin.initialState(b, xc_b);
    xc_a += randomVector(rng, n, 0.2);
    xc_b += randomVector(rng, n, 0.2);
    const double t_a = 5.0 + step, t_b = 13.0 + step;
    KinematicOutputs out_a = kin.makeOutputs(), out_b = kin.makeOutputs(),
                     ref_a = kin.makeOutputs(), ref_b = kin.makeOutputs();
    VecX dot_a(n), dot_b(n), ref_dot_a(n), ref_dot_b(n);
    VecX rate_a(nv), rate_b(nv), ref_rate_a(nv), ref_rate_b(nv);
    kin.evaluateWithRate(t_a, a, xc_a, data_a, out_a, dot_a, rate_a);
    copy.evaluateWithRate(t_b, b, xc_b, data_b, out_b, dot_b, rate_b);
    own_b.evaluateWithRate(t_b, b, xc_b, alone_b, ref_b, ref_dot_b, ref_rate_b);
    own_a.evaluateWithRate(t_a, a, xc_a, alone_a, ref_a, ref_dot_a, ref_rate_a);
    for (const auto& [out, ref, rate, ref_rate] :
         {std::tie(out_a, ref_a, rate_a, ref_rate_a), std::tie(out_b, ref_b, rate_b, ref_rate_b)}) {
      EXPECT_EQ(out.zeta_r, ref.zeta_r);
      EXPECT_EQ(rate, ref_rate);
      EXPECT_EQ(out.value, ref.value);
      EXPECT_EQ(out.error, ref.error);
    }
    EXPECT_EQ(dot_a, ref_dot_a);
    EXPECT_EQ(dot_b, ref_dot_b);
    EXPECT_NE(out_a.zeta_r, out_b.zeta_r);
    // The plain evaluation of the other user in between leaves this user's workspace alone.
    kin.evaluate(t_a, a, xc_a, data_a, out_a, dot_a);
    copy.evaluate(t_b, b, xc_b, data_b, out_b, dot_b);
    EXPECT_EQ(data_a.srmtp_workspace.lastValues(), ref_a.value);
    EXPECT_EQ(data_b.srmtp_workspace.lastValues(), ref_b.value);
  }
}

// A workspace sized from another Srmtp (even one of the same tasks and settings: its constant
// Jacobians are its own) is refused by every evaluation; a copy's workspace is accepted.
TEST_F(SrmtpSharing, AWorkspaceOfAnotherSrmtpIsRefused) {
  const auto all = variants();
  const auto& [specs, settings] = all.front();
  const Srmtp plan = makeSrmtp(model_, specs, settings);
  const Srmtp other = makeSrmtp(model_, specs, settings);
  const Srmtp copy = plan;
  SrmtpWorkspace of_other(other), of_copy(copy);
  std::mt19937 rng(3);
  const Point p = point(specs, rng, false);
  DynamicsWorkspace ws(model_);
  updateKinematics(model_, ws, p.config);
  updateVelocities(model_, ws, p.zeta);
  VecX zeta_r, zeta_r_dot;
  SrmtpDiagnostics diagnostics;
  EXPECT_THROW(plan.compute(model_, ws, of_other, p.config, p.desired, p.desired_rate, zeta_r),
               std::invalid_argument);
  EXPECT_THROW(plan.compute(model_, ws, of_other, p.config, p.desired, p.desired_rate, zeta_r,
                            nullptr, &diagnostics),
               std::invalid_argument);
  EXPECT_THROW(plan.computeWithRate(model_, ws, of_other, p.config, p.zeta, p.desired,
                                    p.desired_rate, p.desired_dot, p.desired_rate_dot, zeta_r,
                                    zeta_r_dot),
               std::invalid_argument);
  EXPECT_NO_THROW(plan.compute(model_, ws, of_copy, p.config, p.desired, p.desired_rate, zeta_r));
  EXPECT_NO_THROW(other.compute(model_, ws, of_other, p.config, p.desired, p.desired_rate, zeta_r));
}

}  // namespace
}  // namespace aiauv::test
