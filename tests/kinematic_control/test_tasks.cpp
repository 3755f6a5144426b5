// Kinematic tasks (kinematic_control/task.hpp): values, Jacobians against central differences of
// the task functions along random motions (every task type, component selection, error frame
// and orientation-row form, on the Table 1 robot and on the branched tree), errors (angle
// wrapping, link-frame position error), and the rejection of invalid task specs (including two
// tasks at one priority in the SRMTP's stacked mode).
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/plant_state.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/kinematic_control/srmtp.hpp"
#include "aiauv/kinematic_control/task.hpp"
#include "aiauv/math/rotation.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

const std::string kTable1 = std::string(AIAUV_SOURCE_DIR) + "/configs/robots/eelume_table1.yaml";

TaskSpec linkSpec(TaskType type, int link, std::vector<int> components,
                  PositionErrorFrame frame = PositionErrorFrame::kLink,
                  OrientationJacobian rows = OrientationJacobian::kBodyRates) {
  TaskSpec s;
  s.name = "task";
  s.type = type;
  s.link = link;
  s.components = std::move(components);
  s.position_frame = frame;
  s.orientation_jacobian = rows;
  int dim = static_cast<int>(s.components.size());
  if (dim == 0) dim = type == TaskType::kLinkPose ? 6 : 3;
  s.gain = VecX::Constant(dim, 0.5);
  return s;
}

TaskSpec jointSpec(std::vector<int> components, int num_joints) {
  TaskSpec s;
  s.name = "joints";
  s.type = TaskType::kJointConfiguration;
  s.components = std::move(components);
  const int dim = s.components.empty() ? num_joints : static_cast<int>(s.components.size());
  s.gain = VecX::Constant(dim, 1.0);
  return s;
}

// What each selected component is, decided by the test from the spec alone (not from the Task):
// kind 0 position axis, 1 Euler angle (roll pitch yaw), 2 joint.
struct Expected {
  int kind;
  int index;
};
std::vector<Expected> expectedComponents(const TaskSpec& s, int num_joints) {
  std::vector<int> sel = s.components;
  if (sel.empty()) {
    const int n = s.type == TaskType::kLinkPose             ? 6
                  : s.type == TaskType::kJointConfiguration ? num_joints
                                                            : 3;
    for (int i = 0; i < n; ++i)
      sel.push_back(i);
  }
  std::vector<Expected> out;
  for (int c : sel) {
    switch (s.type) {
      case TaskType::kLinkPose:
        out.push_back(c < 3 ? Expected{0, c} : Expected{1, c - 3});
        break;
      case TaskType::kLinkPosition:
        out.push_back({0, c});
        break;
      case TaskType::kLinkOrientation:
        out.push_back({1, c});
        break;
      case TaskType::kJointConfiguration:
        out.push_back({2, c});
        break;
      case TaskType::kPlugin:  // not among the built-in specs of this test
        break;
    }
  }
  return out;
}

// Whether a selection has all three position components or none (empty = all).
bool fullOrNoPosition(TaskType type, const std::vector<int>& sel) {
  if (sel.empty()) return true;
  int n = 0;
  for (int c : sel)
    n += (type == TaskType::kLinkPosition || c < 3) ? 1 : 0;
  return n == 0 || n == 3;
}

// vee of the skew-symmetric part of W.
Vec3 vee(const Mat3& W) {
  return 0.5 * Vec3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
}

class TaskJacobianFd : public ::testing::TestWithParam<RobotCase> {
 protected:
  TaskJacobianFd() : model_(GetParam().make()), ws_(model_) {}

  // All the specs of the sweep: every link, type, selection, frame and row form.
  std::vector<TaskSpec> allSpecs() const {
    std::vector<TaskSpec> specs;
    // Partial position selections only with the inertial error (link frame needs all three).
    const std::vector<std::vector<int>> pose_sel = {
        {}, {0}, {1}, {2}, {3}, {4}, {5}, {3, 4, 5}, {5, 1, 3}, {0, 4}, {4, 2, 0, 1}, {1, 2, 5, 0}};
    const std::vector<std::vector<int>> pos_sel = {{}, {0}, {1}, {2}, {2, 0}, {1, 2, 0}};
    const std::vector<std::vector<int>> ori_sel = {{}, {0}, {1}, {2}, {1, 2}, {2, 0}};
    const PositionErrorFrame frames[] = {PositionErrorFrame::kInertial, PositionErrorFrame::kLink};
    const OrientationJacobian rows[] = {OrientationJacobian::kBodyRates,
                                        OrientationJacobian::kAnalytic};
    for (int link = 0; link < model_.numLinks(); ++link) {
      // A point away from the link origin (and off its axis) for the position rows.
      const Vec3 point(0.5 * model_.link(link).length_m, 0.03, -0.02);
      for (PositionErrorFrame f : frames) {
        for (OrientationJacobian r : rows) {
          for (const auto& sel : pose_sel) {
            if (f == PositionErrorFrame::kLink && !fullOrNoPosition(TaskType::kLinkPose, sel))
              continue;
            specs.push_back(linkSpec(TaskType::kLinkPose, link, sel, f, r));
            specs.back().point_m = point;
          }
          for (const auto& sel : ori_sel)
            specs.push_back(linkSpec(TaskType::kLinkOrientation, link, sel, f, r));
        }
        for (const auto& sel : pos_sel) {
          if (f == PositionErrorFrame::kLink && !fullOrNoPosition(TaskType::kLinkPosition, sel))
            continue;
          specs.push_back(linkSpec(TaskType::kLinkPosition, link, sel, f));
          specs.back().point_m = point;
        }
        // The link origin as well (default point).
        specs.push_back(linkSpec(TaskType::kLinkPosition, link, {}, f));
      }
    }
    const int n = model_.numJoints();
    specs.push_back(jointSpec({}, n));
    specs.push_back(jointSpec({0}, n));
    specs.push_back(jointSpec({n - 1, 0}, n));
    return specs;
  }

  RobotModel model_;
  DynamicsWorkspace ws_;
  std::mt19937 rng_{20240604u};
};

// J zeta against central differences of the task function along integrateConfiguration(zeta):
//   inertial position: d/dt p;  link-frame position: R^T d/dt p;  analytic orientation rows:
//   d/dt of the Euler angles;  body-rate rows: vee(R^T R_dot);  joints: unit rows.
// The value itself is checked against the workspace's pose as well (selection order included).
TEST_P(TaskJacobianFd, EveryTypeAndSelectionMatchesFiniteDifferences) {
  constexpr double h = 1e-5;
  const int nv = model_.numVelocities();
  const std::vector<TaskSpec> specs = allSpecs();
  std::vector<Task> tasks;
  for (const TaskSpec& s : specs)
    tasks.emplace_back(model_, s);
  MatX scratch(6, nv);
  int checked_analytic = 0;
  for (int sample = 0; sample < 3; ++sample) {
    const Configuration c = randomConfiguration(model_, rng_, 1.0);
    for (int motion = 0; motion < 2; ++motion) {
      const VecX zeta = randomZeta(model_, rng_);
      const Configuration cp = integrateConfiguration(c, zeta, h);
      const Configuration cm = integrateConfiguration(c, zeta, -h);
      // Poses at the three configurations.
      updateKinematics(model_, ws_, cp);
      const std::vector<Transform> Tp = ws_.T_world_link;
      updateKinematics(model_, ws_, cm);
      const std::vector<Transform> Tm = ws_.T_world_link;
      updateKinematics(model_, ws_, c);
      const std::vector<Transform> T0 = ws_.T_world_link;
      for (const Task& task : tasks) {
        const TaskSpec& s = task.spec();
        SCOPED_TRACE("sample " + std::to_string(sample) + " link " + std::to_string(s.link) +
                     " type " + std::to_string(static_cast<int>(s.type)) + " frame " +
                     std::to_string(static_cast<int>(s.position_frame)) + " rows " +
                     std::to_string(static_cast<int>(s.orientation_jacobian)) + " dim " +
                     std::to_string(task.dimension()));
        const std::vector<Expected> comps = expectedComponents(s, model_.numJoints());
        const int m = task.dimension();
        ASSERT_EQ(m, static_cast<int>(comps.size()));
        VecX sigma(m);
        MatX J(m, nv);
        task.value(ws_, c, sigma);
        task.jacobian(model_, ws_, J, scratch);

        const bool link_task = s.type != TaskType::kJointConfiguration;
        Vec3 p = Vec3::Zero(), p_dot = Vec3::Zero(), omega = Vec3::Zero(), rpy = Vec3::Zero(),
             rpy_dot = Vec3::Zero();
        Mat3 R = Mat3::Identity();
        if (link_task) {
          const int l = s.link;
          R = T0[l].R;
          p = T0[l].apply(s.point_m);
          p_dot = (Tp[l].apply(s.point_m) - Tm[l].apply(s.point_m)) / (2.0 * h);
          omega = vee(R.transpose() * (Tp[l].R - Tm[l].R) / (2.0 * h));
          rpy = eulerZYXFromRotation(R);
          const Vec3 rp = eulerZYXFromRotation(Tp[l].R), rm = eulerZYXFromRotation(Tm[l].R);
          for (int k = 0; k < 3; ++k)
            rpy_dot[k] = wrapToPi(rp[k] - rm[k]) / (2.0 * h);
        }
        // The analytic rows are d/dt of the Euler angles only away from pitch +-90 deg.
        const bool analytic = s.orientation_jacobian == OrientationJacobian::kAnalytic;
        bool has_orientation = false;
        for (const Expected& e : comps)
          has_orientation = has_orientation || e.kind == 1;
        if (analytic && has_orientation && std::cos(rpy[1]) < 0.2) continue;
        if (analytic && has_orientation) ++checked_analytic;

        VecX sigma_expected(m), rate_expected(m);
        MatX J_joint_expected = MatX::Zero(m, nv);
        for (int i = 0; i < m; ++i) {
          const Expected& e = comps[static_cast<size_t>(i)];
          if (e.kind == 0) {
            sigma_expected[i] = p[e.index];
            rate_expected[i] = s.position_frame == PositionErrorFrame::kInertial
                                   ? p_dot[e.index]
                                   : (R.transpose() * p_dot)[e.index];
          } else if (e.kind == 1) {
            sigma_expected[i] = rpy[e.index];
            rate_expected[i] = analytic ? rpy_dot[e.index] : omega[e.index];
          } else {
            sigma_expected[i] = c.joint_angles_rad[e.index];
            rate_expected[i] =
                (cp.joint_angles_rad[e.index] - cm.joint_angles_rad[e.index]) / (2.0 * h);
            J_joint_expected(i, 6 + e.index) = 1.0;
          }
        }
        EXPECT_MATRIX_NEAR(sigma, sigma_expected, 1e-12);
        EXPECT_MATRIX_NEAR(VecX(J * zeta), rate_expected, 1e-7);
        if (s.type == TaskType::kJointConfiguration) {
          EXPECT_MATRIX_NEAR(J, J_joint_expected, 0.0);
        }
      }
    }
  }
  EXPECT_GT(checked_analytic, 100);  // the pitch guard must not skip the analytic rows wholesale
}

INSTANTIATE_TEST_SUITE_P(
    Kinematic, TaskJacobianFd,
    ::testing::Values(RobotCase{"Table1Yaml", [] { return loadRobotDescription(kTable1); }},
                      RobotCase{"Tree", [] { return branchedTree(); }},
                      RobotCase{"TreeArmBase", [] { return withBaseLink(branchedTree(), "a2"); }}),
    RobotCaseName());

// ---------------------------------------------------------------------------------------------
// Errors.

class TaskError : public ::testing::Test {
 protected:
  TaskError() : model_(loadRobotModel(kTable1)), ws_(model_) {}
  RobotModel model_;
  DynamicsWorkspace ws_;
  std::mt19937 rng_{77u};
};

TEST_F(TaskError, AnglesAreWrappedTheShortWay) {
  updateKinematics(model_, ws_, randomConfiguration(model_, rng_));
  const Task task(model_, linkSpec(TaskType::kLinkOrientation, 8, {}));
  VecX desired(3), sigma(3), err(3);
  desired << 3.1, 0.2, -3.1;
  sigma << -3.1, 0.1, 3.1;
  task.error(ws_, desired, sigma, err);
  const double expected = 6.2 - 2.0 * M_PI;  // -0.08319
  EXPECT_NEAR(err[0], expected, 1e-12);
  EXPECT_NEAR(err[0], -0.083, 5e-4);
  EXPECT_NEAR(err[1], 0.1, 1e-12);
  EXPECT_NEAR(err[2], -expected, 1e-12);
  for (int i = 0; i < 3; ++i)
    EXPECT_TRUE(task.isAngular(i));
  // The wrap of the pose task's angle components, not of its positions.
  const Task pose(model_, linkSpec(TaskType::kLinkPose, 4, {3, 0}, PositionErrorFrame::kInertial));
  VecX d2(2), s2(2), e2(2);
  d2 << 3.1, 7.0;
  s2 << -3.1, -0.5;
  pose.error(ws_, d2, s2, e2);
  EXPECT_NEAR(e2[0], expected, 1e-12);
  EXPECT_NEAR(e2[1], 7.5, 1e-12);
  EXPECT_TRUE(pose.isAngular(0));
  EXPECT_FALSE(pose.isAngular(1));
}

TEST_F(TaskError, JointErrorsAreNotWrapped) {
  updateKinematics(model_, ws_, Configuration::zero(model_));
  const Task task(model_, jointSpec({2, 0}, model_.numJoints()));
  VecX desired(2), sigma(2), err(2);
  desired << 3.1, 0.3;
  sigma << -3.1, 0.1;
  task.error(ws_, desired, sigma, err);
  EXPECT_NEAR(err[0], 6.2, 1e-12);
  EXPECT_NEAR(err[1], 0.2, 1e-12);
  EXPECT_FALSE(task.isAngular(0));
}

// Position errors: inertial p_d - p, link frame R^T (p_d - p), for a permuted full selection.
TEST_F(TaskError, PositionErrorInInertialAndLinkFrame) {
  for (int n = 0; n < 5; ++n) {
    const Configuration c = randomConfiguration(model_, rng_);
    updateKinematics(model_, ws_, c);
    const int link = n % model_.numLinks();
    const Vec3 point(0.1, -0.02, 0.04);
    const Mat3& R = ws_.T_world_link[link].R;
    const Vec3 p = ws_.T_world_link[link].apply(point);
    const Vec3 p_d = p + randomVector(rng_, 3, 1.5);
    const std::vector<int> order = {2, 0, 1};
    for (PositionErrorFrame f : {PositionErrorFrame::kInertial, PositionErrorFrame::kLink}) {
      TaskSpec s = linkSpec(TaskType::kLinkPosition, link, order, f);
      s.point_m = point;
      const Task task(model_, s);
      VecX sigma(3), desired(3), err(3);
      task.value(ws_, c, sigma);
      for (int i = 0; i < 3; ++i)
        desired[i] = p_d[order[static_cast<size_t>(i)]];
      task.error(ws_, desired, sigma, err);
      const Vec3 full =
          f == PositionErrorFrame::kLink ? Vec3(R.transpose() * (p_d - p)) : Vec3(p_d - p);
      VecX expected(3);
      for (int i = 0; i < 3; ++i)
        expected[i] = full[order[static_cast<size_t>(i)]];
      EXPECT_MATRIX_NEAR(err, expected, 1e-12);
    }
    // The pose task (paper's task 1): [R^T (p_d - p); ssa(Theta_d - Theta)].
    TaskSpec s = linkSpec(TaskType::kLinkPose, link, {});
    const Task pose(model_, s);
    VecX sigma(6), desired(6), err(6);
    pose.value(ws_, c, sigma);
    desired.head<3>() = ws_.T_world_link[link].p + Vec3(0.3, -0.2, 0.1);
    desired.tail<3>() = sigma.tail<3>() + Vec3(0.2, -0.1, 0.3);
    pose.error(ws_, desired, sigma, err);
    VecX expected(6);
    expected.head<3>() = R.transpose() * Vec3(0.3, -0.2, 0.1);
    for (int k = 0; k < 3; ++k)
      expected[3 + k] = wrapToPi(desired[3 + k] - sigma[3 + k]);
    EXPECT_MATRIX_NEAR(err, expected, 1e-12);
  }
}

// ---------------------------------------------------------------------------------------------
// Invalid specs.

class TaskSpecValidation : public ::testing::Test {
 protected:
  TaskSpecValidation() : model_(loadRobotModel(kTable1)) {}
  RobotModel model_;
};

TEST_F(TaskSpecValidation, ValidSpecsAreAccepted) {
  EXPECT_NO_THROW(Task(model_, linkSpec(TaskType::kLinkPose, 4, {})));
  EXPECT_NO_THROW(Task(model_, linkSpec(TaskType::kLinkOrientation, 8, {1, 2})));
  EXPECT_NO_THROW(Task(model_, jointSpec({7, 0}, model_.numJoints())));
  const Task t(model_, linkSpec(TaskType::kLinkPose, 4, {}));
  EXPECT_EQ(t.dimension(), 6);
  EXPECT_EQ(t.spec().components, (std::vector<int>{0, 1, 2, 3, 4, 5}));
}

TEST_F(TaskSpecValidation, UnknownLinkIsRejected) {
  EXPECT_THROW(Task(model_, linkSpec(TaskType::kLinkPose, -1, {})), std::invalid_argument);
  EXPECT_THROW(Task(model_, linkSpec(TaskType::kLinkPosition, 9, {})), std::invalid_argument);
  EXPECT_THROW(Task(model_, linkSpec(TaskType::kLinkOrientation, 42, {1})), std::invalid_argument);
}

TEST_F(TaskSpecValidation, ComponentOutOfRangeOrRepeatedIsRejected) {
  EXPECT_THROW(Task(model_, linkSpec(TaskType::kLinkPose, 4, {6})), std::invalid_argument);
  EXPECT_THROW(Task(model_, linkSpec(TaskType::kLinkPose, 4, {-1})), std::invalid_argument);
  EXPECT_THROW(Task(model_, linkSpec(TaskType::kLinkPosition, 4, {3})), std::invalid_argument);
  EXPECT_THROW(Task(model_, linkSpec(TaskType::kLinkOrientation, 4, {1, 3})),
               std::invalid_argument);
  EXPECT_THROW(Task(model_, jointSpec({8}, model_.numJoints())), std::invalid_argument);
  EXPECT_THROW(Task(model_, jointSpec({-1}, model_.numJoints())), std::invalid_argument);
  EXPECT_THROW(Task(model_, linkSpec(TaskType::kLinkOrientation, 8, {2, 2})),
               std::invalid_argument);
  EXPECT_THROW(Task(model_, linkSpec(TaskType::kLinkPose, 8, {0, 4, 0})), std::invalid_argument);
  EXPECT_THROW(Task(model_, jointSpec({1, 3, 1}, model_.numJoints())), std::invalid_argument);
}

TEST_F(TaskSpecValidation, BadGainIsRejected) {
  TaskSpec s = linkSpec(TaskType::kLinkOrientation, 8, {1, 2});
  s.gain = VecX::Constant(3, 0.5);
  EXPECT_THROW(Task(model_, s), std::invalid_argument);
  s.gain = VecX::Constant(1, 0.5);
  EXPECT_THROW(Task(model_, s), std::invalid_argument);
  s.gain = VecX();
  EXPECT_THROW(Task(model_, s), std::invalid_argument);
  s.gain = (VecX(2) << 0.5, 0.0).finished();
  EXPECT_THROW(Task(model_, s), std::invalid_argument);
  s.gain = (VecX(2) << -0.5, 0.5).finished();
  EXPECT_THROW(Task(model_, s), std::invalid_argument);
  s.gain = (VecX(2) << std::numeric_limits<double>::quiet_NaN(), 0.5).finished();
  EXPECT_THROW(Task(model_, s), std::invalid_argument);
  // All components (empty selection) need one gain per component of the type.
  TaskSpec pose = linkSpec(TaskType::kLinkPose, 4, {});
  pose.gain = VecX::Constant(3, 0.5);
  EXPECT_THROW(Task(model_, pose), std::invalid_argument);
  TaskSpec joints = jointSpec({}, model_.numJoints());
  joints.gain = VecX::Constant(model_.numJoints() - 1, 1.0);
  EXPECT_THROW(Task(model_, joints), std::invalid_argument);
}

// A link-frame position error needs all three components: R^T (p_d - p) cannot be formed from
// part of p_d. Filling the unselected components with zero error would make, e.g., the x row
// R_11 (x_d - x): zero whenever the link's x axis is horizontal and perpendicular to the
// inertial x, with the set-point far away, while its Jacobian row (body x velocity) moves the
// point along another direction than the value it reports.
TEST_F(TaskSpecValidation, PartialLinkFramePositionIsRejected) {
  EXPECT_THROW(Task(model_, linkSpec(TaskType::kLinkPosition, 4, {0})), std::invalid_argument);
  EXPECT_THROW(Task(model_, linkSpec(TaskType::kLinkPosition, 4, {2, 0})), std::invalid_argument);
  EXPECT_THROW(Task(model_, linkSpec(TaskType::kLinkPose, 4, {0, 1, 3})), std::invalid_argument);
  // All three (any order), none (orientation only), or the inertial frame are fine.
  EXPECT_NO_THROW(Task(model_, linkSpec(TaskType::kLinkPosition, 4, {2, 0, 1})));
  EXPECT_NO_THROW(Task(model_, linkSpec(TaskType::kLinkPose, 4, {3, 4, 5})));
  EXPECT_NO_THROW(Task(model_, linkSpec(TaskType::kLinkPose, 4, {5, 0, 2, 1})));
  EXPECT_NO_THROW(
      Task(model_, linkSpec(TaskType::kLinkPosition, 4, {2}, PositionErrorFrame::kInertial)));
}

// A task must select something (a joint task on a robot without joints has nothing to select;
// a zero-row task would reach the SRMTP's eigen-decompositions with empty matrices).
TEST_F(TaskSpecValidation, EmptyTaskIsRejected) {
  const RobotModel cylinder(singleCylinder());
  EXPECT_THROW(Task(cylinder, jointSpec({}, 0)), std::invalid_argument);
  EXPECT_NO_THROW(Task(cylinder, linkSpec(TaskType::kLinkPose, 0, {})));
}

TEST_F(TaskSpecValidation, PriorityBelowOneIsRejected) {
  TaskSpec s = linkSpec(TaskType::kLinkPose, 4, {});
  s.priority = 0;
  EXPECT_THROW(Task(model_, s), std::invalid_argument);
  s.priority = -3;
  EXPECT_THROW(Task(model_, s), std::invalid_argument);
}

TEST_F(TaskSpecValidation, SharedPriorityOnlyInPerLevelMode) {
  TaskSpec front = linkSpec(TaskType::kLinkOrientation, 8, {1, 2});
  TaskSpec back = linkSpec(TaskType::kLinkOrientation, 0, {1, 2});
  TaskSpec centre = linkSpec(TaskType::kLinkPose, 4, {});
  centre.priority = 1;
  front.priority = 2;
  back.priority = 2;
  const std::vector<Task> tasks = {Task(model_, centre), Task(model_, front), Task(model_, back)};
  SrmtpSettings stacked;
  stacked.null_space = NullSpaceMode::kStacked;
  stacked.coordinate_link = 4;
  EXPECT_THROW(Srmtp(model_, tasks, stacked), std::invalid_argument);
  SrmtpSettings per_level = stacked;
  per_level.null_space = NullSpaceMode::kPerLevel;
  EXPECT_NO_THROW(Srmtp(model_, tasks, per_level));
  // Distinct priorities are fine in both modes; gaps in the numbering are allowed.
  back.priority = 5;
  const std::vector<Task> distinct = {Task(model_, centre), Task(model_, front),
                                      Task(model_, back)};
  EXPECT_NO_THROW(Srmtp(model_, distinct, stacked));
  EXPECT_NO_THROW(Srmtp(model_, distinct, per_level));
  // Other SRMTP misuse.
  EXPECT_THROW(Srmtp(model_, {}, per_level), std::invalid_argument);
  SrmtpSettings bad_link = per_level;
  bad_link.coordinate_link = model_.numLinks();
  EXPECT_THROW(Srmtp(model_, tasks, bad_link), std::invalid_argument);
}

}  // namespace
}  // namespace aiauv::test
