// The exact zeta_r_dot (issue 14): the analytic derivative of the kinematic layer along the
// motion against a 4th-order central difference of the same map,
//
//   f'(0) ~ (-f(2h) + 8 f(h) - 8 f(-h) + f(-2h)) / (12 h),  error h^4 f^(5) / 30 + ~eps |f| / h,
//
// with h = 2.5e-4 (s): truncation ~1e-12 for these O(1) signals (at h = 1e-3 it reaches 1e-10
// for the joint rates), rounding 1.5 eps |f| / h ~ 1e-12. The difference quotient's own accuracy
// is checked by halving h (the two must agree to 1e-11), so a 1e-10 agreement with the exact
// rate says the rate is exact to ~1e-10. Covered: the Jacobian rates
// of every link and point on every test robot; the SRMTP with every task type (from the task
// type list), both null-space modes, both coordinate choices, with and without feed-forward, with
// the damping off, always on (smooth) and undamped below the threshold (minimum-norm fallback),
// and a rank-deficient higher level; the kinematic controller with reference filters (one
// clamped), an unfiltered ramp and a step; and closed PID and FL loops against the central
// difference they replace.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/app/scenario_runner.hpp"
#include "aiauv/control/dynamic_control.hpp"
#include "aiauv/dynamics/jacobian_rates.hpp"
#include "aiauv/dynamics/jacobians.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/io/hdf5_reader.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/kinematic_control/kinematic_controller.hpp"
#include "aiauv/kinematic_control/srmtp.hpp"
#include "aiauv/math/rotation.hpp"
#include "support/allocation_counter.hpp"
#include "support/sim_support.hpp"
#include "support/task_specs.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

const std::string kTable1 = std::string(AIAUV_SOURCE_DIR) + "/configs/robots/eelume_table1.yaml";
constexpr int kCentre = 4, kFront = 8, kBack = 0, kSeventh = 6;  // link5, link9, link1, link7
constexpr double kStep = 2.5e-4;  // of the difference quotients [s]

// 4th-order central difference of f at 0 with step h.
MatX difference4(const std::function<MatX(double)>& f, double h) {
  return (-f(2.0 * h) + 8.0 * f(h) - 8.0 * f(-h) + f(-2.0 * h)) / (12.0 * h);
}

// The difference quotient at kStep, after checking it against kStep / 2 (its own accuracy).
// The rounding floor of that check is 1.5 e_f / (kStep / 2) ~ 1.2e4 e_f for f's rounding noise
// e_f, measured at 2-8e-15 (10-40 ulp) for the SRMTP's zeta_r ~ 1: hence 2e-11, not tighter.
MatX checkedDifference(const std::function<MatX(double)>& f) {
  const MatX d = difference4(f, kStep), d_half = difference4(f, 0.5 * kStep);
  EXPECT_LE((d - d_half).lpNorm<Eigen::Infinity>(), 2e-11 * std::max(1.0, d.lpNorm<Eigen::Infinity>()))
      << "the difference quotient itself is not accurate enough";
  return d;
}

std::string scientific(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2e", x);
  return buffer;
}

double relativeDeviation(const MatX& exact, const MatX& fd) {
  return (exact - fd).lpNorm<Eigen::Infinity>() / std::max(1.0, fd.lpNorm<Eigen::Infinity>());
}


// ---------------------------------------------------------------------------------------------
// Jacobian rates (dynamics layer).

class JacobianRate : public ::testing::TestWithParam<RobotCase> {};

TEST_P(JacobianRate, MatchesTheDifferenceOfThePointJacobianAlongTheMotion) {
  const RobotModel model(GetParam().make());
  DynamicsWorkspace ws(model);
  std::mt19937 rng(11);
  const int nv = model.numVelocities();
  for (int trial = 0; trial < 3; ++trial) {
    const Configuration c0 = randomConfiguration(model, rng);
    const VecX zeta = randomZeta(model, rng);
    for (int link = 0; link < model.numLinks(); ++link) {
      const Vec3 r = randomVector(rng, 3, 0.3);
      updateKinematics(model, ws, c0);
      updateVelocities(model, ws, zeta);
      MatX exact(6, nv);
      pointJacobianRate(model, ws, link, r, exact);
      const auto J = [&](double s) {
        updateKinematics(model, ws, integrateConfiguration(c0, zeta, s));
        MatX out(6, nv);
        pointJacobian(model, ws, link, r, out);
        return out;
      };
      EXPECT_LT(relativeDeviation(exact, checkedDifference(J)), 1e-10)
          << "link " << link << " trial " << trial;
      // J_dot zeta is the velocity-product acceleration of the recursive pass (r = 0).
      updateKinematics(model, ws, c0);
      updateVelocities(model, ws, zeta);
      linkJacobianRate(model, ws, link, exact);
      EXPECT_LT((exact * zeta - ws.nu_dot_bias_link[link]).lpNorm<Eigen::Infinity>(), 1e-12);
    }
  }
}

// The rate of the Jacobian of the tree re-rooted at each link (the SRMTP's centre-link
// coordinates) against the difference quotient of pointJacobianFromLink, every pair of links;
// a single block's rate equals the same rows of the full one and leaves the others zero.
TEST_P(JacobianRate, ReRootedMatchesTheDifferenceAlongTheMotion) {
  const RobotModel model(GetParam().make());
  DynamicsWorkspace ws(model);
  std::mt19937 rng(12);
  const int nv = model.numVelocities();
  const Configuration c0 = randomConfiguration(model, rng);
  const VecX zeta = randomZeta(model, rng);
  MatX exact(6, nv), block(6, nv);
  for (int root = 0; root < model.numLinks(); ++root)
    for (int link = 0; link < model.numLinks(); ++link) {
      const Vec3 r = randomVector(rng, 3, 0.3);
      updateKinematics(model, ws, c0);
      updateVelocities(model, ws, zeta);
      pointJacobianFromLinkRate(model, ws, root, link, r, exact);
      pointJacobianFromLinkRate(model, ws, root, link, r, block, JacobianBlocks::kAngular);
      EXPECT_EQ(block.bottomRows(3), exact.bottomRows(3));
      EXPECT_TRUE(block.topRows(3).isZero(0.0));
      pointJacobianFromLinkRate(model, ws, root, link, r, block, JacobianBlocks::kLinear);
      EXPECT_EQ(block.topRows(3), exact.topRows(3));
      EXPECT_TRUE(block.bottomRows(3).isZero(0.0));
      const auto J = [&](double s) {
        updateKinematics(model, ws, integrateConfiguration(c0, zeta, s));
        MatX out(6, nv);
        pointJacobianFromLink(model, ws, root, link, r, out);
        return out;
      };
      EXPECT_LT(relativeDeviation(exact, checkedDifference(J)), 1e-10)
          << "root " << root << " link " << link;
    }
}

INSTANTIATE_TEST_SUITE_P(AllRobots, JacobianRate, ::testing::ValuesIn(allRobotCases()),
                         RobotCaseName());

// ---------------------------------------------------------------------------------------------
// The SRMTP.

enum class Damping { kInactive, kAlwaysOn, kUndampedFallback };

struct SrmtpCase {
  NullSpaceMode mode;
  bool centre_coordinates;
  bool feedforward;
  Damping damping;
  int stack;  ///< 0, 1: two stacks with every task type in different forms; 2: rank-deficient
};

std::string caseName(const ::testing::TestParamInfo<SrmtpCase>& info) {
  const SrmtpCase& c = info.param;
  const char* damping[] = {"Undamped", "Damped", "Fallback"};
  return std::string(c.mode == NullSpaceMode::kStacked ? "Stacked" : "PerLevel") +
         (c.centre_coordinates ? "Centre" : "Model") + (c.feedforward ? "Ff" : "NoFf") +
         damping[static_cast<int>(c.damping)] + "Stack" + std::to_string(c.stack);
}


// One task of every type (taskTypeNames() lists them; a new type fails here until it has a
// case), in two forms per stack. Priorities: distinct in the stacked mode, shared in per-level.
std::vector<TaskSpec> taskStack(const RobotModel& model, int stack, NullSpaceMode mode) {
  using F = PositionErrorFrame;
  using O = OrientationJacobian;
  const bool a = stack == 0;
  std::vector<TaskSpec> specs;
  for (size_t k = 0; k < taskTypeNames().size(); ++k) {
    const auto type = static_cast<TaskType>(k);
    switch (type) {
      case TaskType::kLinkPose:
        specs.push_back(taskSpec("pose", type, kCentre, {}, a ? F::kLink : F::kInertial,
                                 a ? O::kBodyRates : O::kAnalytic, 1));
        break;
      case TaskType::kLinkOrientation:
        specs.push_back(a ? taskSpec("front", type, kFront, {1, 2}, F::kLink, O::kAnalytic, 2)
                          : taskSpec("front", type, kFront, {}, F::kLink, O::kBodyRates, 2));
        break;
      case TaskType::kLinkPosition: {
        TaskSpec s = a ? taskSpec("back", type, kBack, {0, 2}, F::kInertial, O::kBodyRates, 3)
                       : taskSpec("back", type, kBack, {}, F::kLink, O::kBodyRates, 3);
        s.point_m = Vec3(0.12, -0.04, 0.03);
        specs.push_back(s);
        break;
      }
      case TaskType::kJointConfiguration:
        specs.push_back(taskSpec("joints", type, -1,
                                 a ? std::vector<int>{2, 5} : std::vector<int>{6}, F::kLink,
                                 O::kBodyRates, 4));
        break;
      case TaskType::kPlugin:  // needs a library: tests/app/test_task_plugin.cpp
        break;
      default:
        ADD_FAILURE() << "task type " << taskTypeNames()[k] << " has no case in this test";
    }
  }
  (void)model;
  if (stack == 0)  // a partial inertial pose at the lowest priority: projected by 12 rows
    specs.push_back(taskSpec("seventh", TaskType::kLinkPose, kSeventh, {0, 1, 3}, F::kInertial,
                             O::kAnalytic, 5));
  if (stack == 2) {
    // Per-level only: the centre's orientation twice in level 1 (pose and orientation rows
    // coincide), so the stacked Jacobian projecting level 2 has rank 6 of 9 rows.
    specs = {
        taskSpec("pose", TaskType::kLinkPose, kCentre, {}, F::kLink, O::kBodyRates, 1),
        taskSpec("centre_rpy", TaskType::kLinkOrientation, kCentre, {}, F::kLink, O::kBodyRates, 1),
        taskSpec("front", TaskType::kLinkOrientation, kFront, {1, 2}, F::kLink, O::kBodyRates, 2),
        taskSpec("joints", TaskType::kJointConfiguration, -1, {3}, F::kLink, O::kBodyRates, 2)};
  }
  if (mode == NullSpaceMode::kPerLevel && stack != 2)
    for (TaskSpec& s : specs)  // share levels: {1}, {2, 3}, {4, 5}
      s.priority = s.priority == 1 ? 1 : (s.priority <= 3 ? 2 : 3);
  return specs;
}

class SrmtpRate : public ::testing::TestWithParam<SrmtpCase> {};

TEST_P(SrmtpRate, ExactRateMatchesAFourthOrderDifference) {
  const SrmtpCase& c = GetParam();
  const RobotModel model = loadRobotModel(kTable1);
  DynamicsWorkspace ws(model);
  const std::vector<TaskSpec> specs = taskStack(model, c.stack, c.mode);
  SrmtpSettings settings;
  settings.null_space = c.mode;
  settings.coordinate_link = c.centre_coordinates ? kCentre : -1;
  settings.feedforward = c.feedforward;
  if (c.damping == Damping::kAlwaysOn) {  // smooth: every sigma_min far below the threshold
    settings.singular_threshold = 20.0;
    settings.damping_max = 0.7;
  } else if (c.damping == Damping::kUndampedFallback) {
    settings.singular_threshold = 20.0;
    settings.damping_max = 0.0;
  }
  const Srmtp srmtp = makeSrmtp(model, specs, settings);
  SrmtpWorkspace work(srmtp);
  std::mt19937 rng(7 + static_cast<unsigned>(c.stack));
  double worst = 0.0;
  for (int trial = 0; trial < 4; ++trial) {
    const Configuration c0 = moderateConfiguration(model, rng);
    const VecX zeta = randomZeta(model, rng, 0.7);
    updateKinematics(model, ws, c0);
    std::vector<VecX> desired, desired_dot, rate, rate_dot;
    for (const TaskSpec& s : specs) {
      const Task t(model, s);
      VecX sigma(t.dimension());
      t.value(ws, c0, sigma);
      desired.push_back(sigma + randomVector(rng, t.dimension(), 0.3));
      desired_dot.push_back(randomVector(rng, t.dimension(), 0.5));
      rate.push_back(randomVector(rng, t.dimension(), 0.5));
      rate_dot.push_back(randomVector(rng, t.dimension(), 0.5));
    }
    const auto shifted = [](const std::vector<VecX>& x, const std::vector<VecX>& x_dot, double s) {
      std::vector<VecX> out;
      for (size_t i = 0; i < x.size(); ++i)
        out.push_back(x[i] + s * x_dot[i]);
      return out;
    };
    const auto zeta_r = [&](double s) {
      const Configuration cs = integrateConfiguration(c0, zeta, s);
      updateKinematics(model, ws, cs);
      VecX out;
      srmtp.compute(model, ws, work, cs, shifted(desired, desired_dot, s),
                    shifted(rate, rate_dot, s), out);
      return MatX(out);
    };
    const MatX fd = checkedDifference(zeta_r);
    updateKinematics(model, ws, c0);
    VecX plain;
    srmtp.compute(model, ws, work, c0, desired, rate, plain);
    updateKinematics(model, ws, c0);
    updateVelocities(model, ws, zeta);
    VecX exact_r, exact_dot;
    srmtp.computeWithRate(model, ws, work, c0, zeta, desired, rate, desired_dot, rate_dot, exact_r,
                          exact_dot);
    EXPECT_EQ(exact_r, plain) << "zeta_r must be bit-identical to compute()'s";
    EXPECT_GT(fd.norm(), 1e-3);  // a real rate
    const double dev = relativeDeviation(exact_dot, fd);
    worst = std::max(worst, dev);
    EXPECT_LT(dev, 1e-10) << "trial " << trial << "\nexact " << exact_dot.transpose()
                          << "\nfd    " << fd.transpose();
  }
  RecordProperty("worst_relative_deviation", scientific(worst));
}

std::vector<SrmtpCase> srmtpCases() {
  std::vector<SrmtpCase> out;
  for (NullSpaceMode mode : {NullSpaceMode::kStacked, NullSpaceMode::kPerLevel})
    for (bool centre : {true, false})
      for (bool ff : {false, true})
        for (Damping d : {Damping::kInactive, Damping::kAlwaysOn, Damping::kUndampedFallback})
          for (int stack : {0, 1})
            out.push_back({mode, centre, ff, d, stack});
  for (bool centre : {true, false})
    for (Damping d : {Damping::kInactive, Damping::kAlwaysOn})
      out.push_back({NullSpaceMode::kPerLevel, centre, true, d, 2});
  return out;
}

INSTANTIATE_TEST_SUITE_P(AllModes, SrmtpRate, ::testing::ValuesIn(srmtpCases()), caseName);

// At the damping threshold the rate is the right derivative: the damping's, when sigma_min
// falls through eps, none when it rises. A one-sided difference from the right tells.
TEST(SrmtpRateAtTheDampingThreshold, IsTheRightDerivative) {
  const RobotModel model = loadRobotModel(kTable1);
  DynamicsWorkspace ws(model);
  TaskSpec s = taskSpec("front", TaskType::kLinkOrientation, kFront, {2}, PositionErrorFrame::kLink,
                        OrientationJacobian::kBodyRates, 1);
  std::mt19937 rng(5);
  const Configuration c0 = moderateConfiguration(model, rng);
  const VecX zeta = randomZeta(model, rng, 0.7);
  updateKinematics(model, ws, c0);
  const Task task(model, s);
  MatX J(1, model.numVelocities()), scratch(6, model.numVelocities());
  task.jacobian(model, ws, J, scratch);
  VecX sigma(1);
  task.value(ws, c0, sigma);
  const std::vector<VecX> desired = {sigma + VecX::Constant(1, 0.2)};
  const std::vector<VecX> desired_dot = {VecX::Zero(1)};
  for (double direction : {1.0, -1.0}) {
    SrmtpSettings settings;
    settings.null_space = NullSpaceMode::kStacked;
    // sigma_min of a one-row J, as the SRMTP forms it: the threshold sits exactly on it.
    MatX JJt(1, 1);
    JJt.noalias() = J * J.transpose();
    settings.singular_threshold = std::sqrt(JJt(0, 0));
    settings.damping_max = 0.5;
    const Srmtp srmtp(model, {task}, settings);
    SrmtpWorkspace work(srmtp);
    const VecX moving = direction * zeta;
    const auto zeta_r = [&](double h) {
      const Configuration cs = integrateConfiguration(c0, moving, h);
      updateKinematics(model, ws, cs);
      VecX out;
      srmtp.compute(model, ws, work, cs, desired, {}, out);
      return out;
    };
    // Right derivative by a 2nd-order one-sided difference.
    const double h = 1e-6;
    const VecX right = (-3.0 * zeta_r(0.0) + 4.0 * zeta_r(h) - zeta_r(2.0 * h)) / (2.0 * h);
    updateKinematics(model, ws, c0);
    updateVelocities(model, ws, moving);
    VecX r, r_dot;
    srmtp.computeWithRate(model, ws, work, c0, moving, desired, {}, desired_dot, {}, r, r_dot);
    EXPECT_LT(relativeDeviation(r_dot, right), 1e-6) << "direction " << direction;
    // The left derivative differs (the kink is real): the rate is one-sided.
    const VecX left = (3.0 * zeta_r(0.0) - 4.0 * zeta_r(-h) + zeta_r(-2.0 * h)) / (2.0 * h);
    EXPECT_GT(relativeDeviation(left, right), 1e-3) << "direction " << direction;
  }
}

// ---------------------------------------------------------------------------------------------
// The kinematic controller: filters (one component clamped), an unfiltered ramp and step.

KinematicControlConfig filteredCaseStudy() {
  using F = PositionErrorFrame;
  using O = OrientationJacobian;
  KinematicControlConfig cfg;
  cfg.srmtp.coordinate_link = kCentre;
  cfg.srmtp.feedforward = true;
  cfg.tasks = {
      taskSpec("pose", TaskType::kLinkPose, kCentre, {}, F::kLink, O::kBodyRates, 1),
      taskSpec("front", TaskType::kLinkOrientation, kFront, {1, 2}, F::kLink, O::kBodyRates, 2),
      taskSpec("back", TaskType::kLinkOrientation, kBack, {1, 2}, F::kLink, O::kBodyRates, 2)};
  ReferenceFilterComponent filter;
  filter.natural_frequency_rad_s = 0.4;
  std::vector<ReferenceFilterComponent> pose_filter(6, filter);
  pose_filter[1].max_velocity = 0.05;  // clamped in the test's state
  const auto knots = [](int m, double v0, double v1) {
    return std::vector<ScheduleKnot>{{0.0, VecX::Constant(m, v0)}, {10.0, VecX::Constant(m, v1)}};
  };
  cfg.setpoints = {
      {Schedule(knots(6, 0.2, 1.0), Interpolation::kLinear, 6), pose_filter},
      {Schedule(knots(2, 0.1, -0.3), Interpolation::kLinear, 2), {}},  // unfiltered ramp
      {Schedule(knots(2, -0.1, 0.2), Interpolation::kStep, 2), {}}};   // unfiltered step
  return cfg;
}

TEST(KinematicControllerRate, ExactRateMatchesAFourthOrderDifferenceAlongTheTrajectory) {
  const RobotModel model = loadRobotModel(kTable1);
  const KinematicController kin(model, filteredCaseStudy());
  KinematicData data = kin.makeData();
  KinematicOutputs out = kin.makeOutputs(), plain = kin.makeOutputs();
  std::mt19937 rng(3);
  const int n = kin.numStates();
  for (int trial = 0; trial < 4; ++trial) {
    PlantState state{moderateConfiguration(model, rng), randomZeta(model, rng, 0.7)};
    VecX xc(n);
    kin.initialState(state, xc);
    xc += randomVector(rng, n, 0.2);
    xc[3 * 1 + 1] = 0.2;  // pose component y: |v| > v_max = 0.05, clamped
    const double t = 3.0 + trial;
    VecX xc_dot(n), xc_dot_plain(n), rate;
    kin.evaluateWithRate(t, state, xc, data, out, xc_dot, rate);
    kin.evaluate(t, state, xc, data, plain, xc_dot_plain);
    EXPECT_EQ(out.zeta_r, plain.zeta_r);  // bit-identical outputs
    EXPECT_EQ(xc_dot, xc_dot_plain);
    for (size_t i = 0; i < out.error.size(); ++i) {
      EXPECT_EQ(out.error[i], plain.error[i]);
      EXPECT_EQ(out.value[i], plain.value[i]);
    }
    const auto zeta_r = [&](double s) {
      PlantState moved = state;
      moved.config = integrateConfiguration(state.config, state.zeta, s);
      VecX scratch(n);
      kin.evaluate(t + s, moved, xc + s * xc_dot, data, plain, scratch);
      return MatX(plain.zeta_r);
    };
    EXPECT_LT(relativeDeviation(rate, checkedDifference(zeta_r)), 1e-10) << "trial " << trial;
  }
}

TEST(KinematicControllerRate, DoesNotAllocate) {
  AIAUV_SKIP_IF_ASAN();
  const RobotModel model = loadRobotModel(kTable1);
  const KinematicController kin(model, filteredCaseStudy());
  KinematicData data = kin.makeData();
  KinematicOutputs out = kin.makeOutputs();
  std::mt19937 rng(4);
  const PlantState state{moderateConfiguration(model, rng), randomZeta(model, rng, 0.7)};
  VecX xc(kin.numStates()), xc_dot(kin.numStates()), rate(model.numVelocities());
  kin.initialState(state, xc);
  kin.evaluateWithRate(1.0, state, xc, data, out, xc_dot, rate);  // warm-up
  const AllocationCounts counts =
      countAllocations([&] { kin.evaluateWithRate(1.5, state, xc, data, out, xc_dot, rate); });
  EXPECT_EQ(counts.news, 0);
  EXPECT_EQ(counts.mallocs, 0);
}

// ---------------------------------------------------------------------------------------------
// Closed loops: the exact rate against the central difference it replaces. The difference
// quotient (delta = 1e-6 s) is off by delta^2 |zeta_r'''| / 6 ~ 1e-13 plus rounding
// ~eps |zeta_r| / delta ~ 1e-10, so the runs agree to that order and no better.

std::string loopScenario(const std::string& controller) {
  return R"(name: rate
robot: robots/eelume_table1.yaml
controller: controllers/)" +
         controller + R"(
duration_s: 1.5
integrator: {method: rk4, step_s: 5.0e-4}
initial_state:
  joint_angles: [0.1, -0.1, 0.05, 0, 0.05, -0.05, 0.1, -0.1]
  velocity: [0.2, -0.1, 0.05, 0.02, -0.03, 0.04, 0.05, -0.05, 0.02, 0.0, 0.03, -0.02, 0.04, -0.06]
output: {rate_hz: 20, links: false}
kinematic_control: tasks/paper_three_tasks.yaml
)";
}

struct LoopRun {
  Hdf5Array velocity, zeta_r_dot, zeta_r;
  std::string description;
};

LoopRun runLoop(const std::string& controller, ZetaRDotMethod method) {
  TempDir dir;
  Scenario sc = loadScenario(dir.write("s.yaml", loopScenario(controller)));
  sc.dynamic_control.zeta_r_dot = method;
  RunOptions options;
  options.output_path = dir.file("out.h5");
  EXPECT_EQ(runScenario(sc, options).run.status, RunStatus::kCompleted);
  const Hdf5Reader f(options.output_path);
  return {f.readDoubles("/velocity"), f.readDoubles("/control/zeta_ref_rate"),
          f.readDoubles("/control/zeta_ref"),
          f.readStringAttribute("/control/zeta_ref_rate", "description")};
}

double maxDifference(const Hdf5Array& a, const Hdf5Array& b) {
  double m = 0.0;
  for (size_t k = 0; k < a.data.size(); ++k)
    m = std::max(m, std::abs(a.data[k] - b.data[k]));
  return m;
}

class ClosedLoopRate : public ::testing::TestWithParam<const char*> {};

TEST_P(ClosedLoopRate, ExactAgreesWithTheCentralDifferenceWithinItsError) {
  const LoopRun exact = runLoop(GetParam(), ZetaRDotMethod::kExact);
  const LoopRun cd = runLoop(GetParam(), ZetaRDotMethod::kCentralDifference);
  double scale = 0.0;
  for (double x : exact.zeta_r_dot.data)
    scale = std::max(scale, std::abs(x));
  EXPECT_GT(scale, 1e-3);  // a real reference acceleration
  EXPECT_LT(maxDifference(exact.zeta_r_dot, cd.zeta_r_dot), 1e-8);
  EXPECT_LT(maxDifference(exact.zeta_r, cd.zeta_r), 1e-9);
  EXPECT_LT(maxDifference(exact.velocity, cd.velocity), 1e-9);
  EXPECT_NE(exact.description.find("exact"), std::string::npos) << exact.description;
  EXPECT_NE(cd.description.find("central difference"), std::string::npos) << cd.description;
  RecordProperty("zeta_r_dot_difference", scientific(maxDifference(exact.zeta_r_dot, cd.zeta_r_dot)));
  RecordProperty("velocity_difference", scientific(maxDifference(exact.velocity, cd.velocity)));
}

INSTANTIATE_TEST_SUITE_P(PidAndFl, ClosedLoopRate,
                         ::testing::Values("pid.yaml", "fl_ideal.yaml", "fl.yaml"));

}  // namespace
}  // namespace aiauv::test
