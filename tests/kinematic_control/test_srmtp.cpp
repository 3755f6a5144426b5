// SRMTP inverse kinematics (kinematic_control/srmtp.hpp) on the paper's case study (Section 5,
// eq. 34): task 1 the pose of the centre link (link5), tasks 2 and 3 pitch and yaw of the front
// (link9) and back (link1) ends. Checks the centre-link coordinates (J_1 = [I 0]), strict
// priority (a lower task never changes the velocities of a higher one), eq. 34 = eq. 7 for these
// tasks, model versus centre coordinates, the damped inverse through a singularity and its exact
// bound, exact null-space projectors, the diagnostics, and kinematic-only convergence.
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "aiauv/dynamics/jacobians.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/plant_state.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/kinematic_control/srmtp.hpp"
#include "aiauv/kinematic_control/task.hpp"
#include "aiauv/math/damping.hpp"
#include "aiauv/math/rotation.hpp"
#include "support/allocation_counter.hpp"
#include "support/task_specs.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

const std::string kTable1 = std::string(AIAUV_SOURCE_DIR) + "/configs/robots/eelume_table1.yaml";
constexpr int kCentre = 4, kFront = 8, kBack = 0;  // link5, link9, link1

TaskSpec centreTask() {
  TaskSpec s;
  s.name = "centre_pose";
  s.type = TaskType::kLinkPose;
  s.link = kCentre;
  s.position_frame = PositionErrorFrame::kLink;
  s.orientation_jacobian = OrientationJacobian::kBodyRates;
  s.gain = (VecX(6) << 0.5, 0.5, 0.5, 0.1, 0.5, 0.5).finished();
  s.priority = 1;
  return s;
}

TaskSpec endTask(const std::string& name, int link, int priority) {
  TaskSpec s;
  s.name = name;
  s.type = TaskType::kLinkOrientation;
  s.link = link;
  s.components = {1, 2};  // pitch, yaw
  s.orientation_jacobian = OrientationJacobian::kBodyRates;
  s.gain = VecX::Constant(2, 0.5);
  s.priority = priority;
  return s;
}

Configuration randomStart(const RobotModel& model, std::mt19937& rng, double joint_range) {
  Configuration c = Configuration::zero(model);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  c.p_world_base_m = randomVector(rng, 3, 2.0);
  const Vec3 rpy(0.4 * u(rng), 0.3 * u(rng), M_PI * u(rng));
  c.q_world_base = Quat(rotationFromEulerZYX(rpy));
  c.joint_angles_rad = randomVector(rng, model.numJoints(), joint_range);
  return c;
}

class SrmtpCaseStudy : public ::testing::Test {
 protected:
  SrmtpCaseStudy() : model_(loadRobotModel(kTable1)), ws_(model_) {}

  Srmtp make(const std::vector<TaskSpec>& specs, NullSpaceMode mode, int coordinate_link) const {
    SrmtpSettings settings;
    settings.null_space = mode;
    settings.coordinate_link = coordinate_link;
    return makeSrmtp(model_, specs, settings);
  }

  // The three case-study tasks with the given priorities of tasks 2 and 3.
  std::vector<TaskSpec> caseStudy(int p2, int p3) const {
    return {centreTask(), endTask("front", kFront, p2), endTask("back", kBack, p3)};
  }

  // Set-points: each task's current value plus a random offset.
  std::vector<VecX> desiredNear(const std::vector<TaskSpec>& specs, const Configuration& c,
                                double scale) {
    return test::desiredNear(model_, ws_, specs, c, rng_, scale);
  }

  VecX solve(const Srmtp& srmtp, SrmtpWorkspace& work, const Configuration& c,
             const std::vector<VecX>& desired, std::vector<VecX>* errors = nullptr,
             SrmtpDiagnostics* diag = nullptr) {
    updateKinematics(model_, ws_, c);
    VecX zeta_r;
    srmtp.compute(model_, ws_, work, c, desired, {}, zeta_r, errors, diag);
    return zeta_r;
  }

  // A task's Jacobian with respect to the model's zeta (coordinate-free check of J zeta).
  MatX modelJacobian(const TaskSpec& s, const Configuration& c) {
    updateKinematics(model_, ws_, c);
    const Task t(model_, s);
    MatX J(t.dimension(), model_.numVelocities()), scratch(6, model_.numVelocities());
    t.jacobian(model_, ws_, J, scratch);
    return J;
  }

  RobotModel model_;
  DynamicsWorkspace ws_;
  std::mt19937 rng_{8675309u};
};

// In centre-link coordinates task 1's Jacobian is [I_6 0]; task 2 (front) does not depend on the
// joints behind the centre link (joints 1-4) and task 3 (back) not on those in front (5-8).
TEST_F(SrmtpCaseStudy, CentreCoordinatesGiveIdentityPrimaryJacobian) {
  const int nv = model_.numVelocities();
  const Srmtp srmtp = make(caseStudy(2, 2), NullSpaceMode::kPerLevel, kCentre);
  SrmtpWorkspace work(srmtp);
  for (int n = 0; n < 5; ++n) {
    const Configuration c = randomConfiguration(model_, rng_, 1.0);
    solve(srmtp, work, c, desiredNear(caseStudy(2, 2), c, 0.3));
    const std::vector<MatX>& J = work.lastJacobians();
    MatX expected = MatX::Zero(6, nv);
    expected.leftCols<6>().setIdentity();
    EXPECT_MATRIX_NEAR(J[0], expected, 1e-12);
    EXPECT_MATRIX_NEAR(MatX(J[1].middleCols(6, 4)), MatX::Zero(2, 4), 1e-12);
    EXPECT_MATRIX_NEAR(MatX(J[2].middleCols(10, 4)), MatX::Zero(2, 4), 1e-12);
    // ...and they do depend on their own joints.
    EXPECT_GT(J[1].middleCols(10, 4).norm(), 0.5);
    EXPECT_GT(J[2].middleCols(6, 4).norm(), 0.5);
    // The SRMTP's Jacobians are the model's ones mapped by T^-1: J_model = J_srmtp T.
    MatX T;
    srmtp.coordinateTransform(model_, ws_, T);
    const std::vector<TaskSpec> specs = caseStudy(2, 2);
    for (int i = 0; i < 3; ++i)
      EXPECT_MATRIX_NEAR(MatX(J[static_cast<size_t>(i)] * T),
                         modelJacobian(specs[static_cast<size_t>(i)], c), 1e-12);
  }
}

// Strict priority: J_1 (zeta_r(all) - zeta_r(task 1 only)) = 0, in both null-space modes and
// both coordinate choices; in the stacked mode also J_2 (zeta_r(1,2,3) - zeta_r(1,2)) = 0.
TEST_F(SrmtpCaseStudy, LowerPriorityNeverChangesHigherTaskVelocities) {
  struct Variant {
    NullSpaceMode mode;
    int coordinate_link;
  };
  const Variant variants[] = {{NullSpaceMode::kPerLevel, kCentre},
                              {NullSpaceMode::kStacked, kCentre},
                              {NullSpaceMode::kPerLevel, -1},
                              {NullSpaceMode::kStacked, -1}};
  for (const Variant& v : variants) {
    SCOPED_TRACE("coordinate link " + std::to_string(v.coordinate_link) + " mode " +
                 std::to_string(static_cast<int>(v.mode)));
    const bool stacked = v.mode == NullSpaceMode::kStacked;
    const std::vector<TaskSpec> all = caseStudy(2, stacked ? 3 : 2);
    const Srmtp srmtp_all = make(all, v.mode, v.coordinate_link);
    const Srmtp srmtp_1 = make({all[0]}, v.mode, v.coordinate_link);
    const Srmtp srmtp_12 = make({all[0], all[1]}, v.mode, v.coordinate_link);
    SrmtpWorkspace work_all(srmtp_all), work_1(srmtp_1), work_12(srmtp_12);
    for (int n = 0; n < 6; ++n) {
      const Configuration c = randomConfiguration(model_, rng_, 1.0);
      const std::vector<VecX> d = desiredNear(all, c, 0.4);
      const VecX z_all = solve(srmtp_all, work_all, c, d);
      const VecX z_1 = solve(srmtp_1, work_1, c, {d[0]});
      const VecX z_12 = solve(srmtp_12, work_12, c, {d[0], d[1]});
      const MatX J1 = modelJacobian(all[0], c);
      const MatX J2 = modelJacobian(all[1], c);
      EXPECT_MATRIX_NEAR(VecX(J1 * (z_all - z_1)), VecX::Zero(6), 1e-10);
      EXPECT_MATRIX_NEAR(VecX(J1 * (z_12 - z_1)), VecX::Zero(6), 1e-10);
      if (stacked) {
        EXPECT_MATRIX_NEAR(VecX(J2 * (z_all - z_12)), VecX::Zero(2), 1e-10);
      }
      // The lower tasks do contribute (the check is not vacuous).
      EXPECT_GT((z_all - z_1).norm(), 1e-3);
      EXPECT_GT((z_all - z_12).norm(), 1e-3);
    }
  }
}

// Eq. 34 (tasks 2 and 3 both projected by N_1 only) equals eq. 7 (task 3 projected by N_12).
// Why: in centre-link coordinates J_1 = [I 0], so N_1 = diag(0, I) removes the centre twist.
// J_3^+ = J_3^T (J_3 J_3^T + l^2 I)^-1 lies in the span of J_3's non-zero columns (centre twist
// and joints 1-4), so N_1 J_3^+ x moves joints 1-4 only. J_2 has zero columns for joints 1-4, so
// such a vector is in the null space of J_A = [J_1; J_2] as well and N_12 N_1 J_3^+ x =
// N_1 J_3^+ x; with N_12 = N_12 N_1 (null(J_A) within null(J_1)) that is N_12 J_3^+ x. The
// tasks act on disjoint joints once the centre twist is removed.
TEST_F(SrmtpCaseStudy, Eq34EqualsEq7ForTheCaseStudyTasks) {
  const Srmtp eq34 = make(caseStudy(2, 2), NullSpaceMode::kPerLevel, kCentre);
  const Srmtp eq7 = make(caseStudy(2, 3), NullSpaceMode::kStacked, kCentre);
  SrmtpWorkspace w34(eq34), w7(eq7);
  // Contrast: with an overlapping task 3 (link7 shares joints 5 and 6 with the front end) the
  // two forms differ, so the comparison can tell them apart.
  std::vector<TaskSpec> overlap34 = caseStudy(2, 2), overlap7 = caseStudy(2, 3);
  overlap34[2].link = 6;
  overlap7[2].link = 6;
  const Srmtp o34 = make(overlap34, NullSpaceMode::kPerLevel, kCentre);
  const Srmtp o7 = make(overlap7, NullSpaceMode::kStacked, kCentre);
  SrmtpWorkspace wo34(o34), wo7(o7);
  for (int n = 0; n < 8; ++n) {
    const Configuration c = randomConfiguration(model_, rng_, 1.0);
    const std::vector<VecX> d = desiredNear(caseStudy(2, 2), c, 0.4);
    const VecX a = solve(eq34, w34, c, d), b = solve(eq7, w7, c, d);
    EXPECT_MATRIX_NEAR(a, b, 1e-9);
    EXPECT_GT(a.norm(), 1e-2);
    const std::vector<VecX> od = desiredNear(overlap34, c, 0.4);
    EXPECT_GT((solve(o34, wo34, c, od) - solve(o7, wo7, c, od)).norm(), 1e-4);
  }
}

// Task 1 alone: in centre coordinates zeta_c = [Lambda e; 0]; in model coordinates (task 1's
// Jacobian the centre link's full body Jacobian) zeta = J_1^+ Lambda e. Both solve
// J_1 zeta = Lambda e exactly, so they give the same centre twist. They are not the same zeta:
// the minimum-norm solution depends on the coordinates' metric (in model coordinates it moves the
// joints as well); the two differ by a vector in the null space of J_1.
TEST_F(SrmtpCaseStudy, ModelAndCentreCoordinatesAgreeForTheCentreTaskAlone) {
  const int nv = model_.numVelocities();
  const Srmtp centre = make({centreTask()}, NullSpaceMode::kPerLevel, kCentre);
  const Srmtp model = make({centreTask()}, NullSpaceMode::kPerLevel, -1);
  SrmtpWorkspace centre_work(centre), model_work(model);
  for (int n = 0; n < 6; ++n) {
    const Configuration c = randomConfiguration(model_, rng_, 1.0);
    const std::vector<VecX> d = desiredNear({centreTask()}, c, 0.5);
    std::vector<VecX> e_c, e_m;
    SrmtpDiagnostics diag;
    const VecX z_c = solve(centre, centre_work, c, d, &e_c);
    const VecX z_m = solve(model, model_work, c, d, &e_m, &diag);
    EXPECT_EQ(diag.task_damping_squared[0], 0.0);
    // Model coordinates: task 1's Jacobian is the centre link's body Jacobian.
    MatX Jc(6, nv);
    linkJacobian(model_, ws_, kCentre, Jc);
    EXPECT_MATRIX_NEAR(model_work.lastJacobians()[0], Jc, 1e-14);
    EXPECT_MATRIX_NEAR(e_c[0], e_m[0], 0.0);
    const VecX target = centreTask().gain.cwiseProduct(e_c[0]);
    EXPECT_MATRIX_NEAR(VecX(Jc * z_c), target, 1e-12);
    EXPECT_MATRIX_NEAR(VecX(Jc * z_m), target, 1e-12);
    // Centre coordinates: no joint motion. Model coordinates: the minimum-norm zeta.
    EXPECT_MATRIX_NEAR(VecX(z_c.tail(nv - 6)), VecX::Zero(nv - 6), 1e-14);
    const MatX Jc_pinv = Jc.completeOrthogonalDecomposition().pseudoInverse();
    EXPECT_MATRIX_NEAR(z_m, VecX(Jc_pinv * target), 1e-12);
    const VecX diff = z_m - z_c;
    EXPECT_MATRIX_NEAR(VecX(nullSpaceProjector(Jc, nv, 1e-9) * diff), diff, 1e-12);
  }
}

// Diagnostics at moderately bent configurations: task 1 has sigma_min = 1 (J_1 = [I 0]); tasks
// 2 and 3 have J J^T = I + B B^T (their centre-twist block is two orthonormal rows of a rotation)
// so sigma_min >= 1; no damping; lambda_min(sym P) > 0, and it bounds sigma~^T J zeta_r from
// below (eq. 15: sigma~^T J zeta_r = sigma~^T P sigma~ >= lambda_min |sigma~|^2).
TEST_F(SrmtpCaseStudy, DiagnosticsAreSensibleAtModeratelyBentConfigurations) {
  const std::vector<TaskSpec> specs = caseStudy(2, 2);
  const Srmtp srmtp = make(specs, NullSpaceMode::kPerLevel, kCentre);
  SrmtpWorkspace work(srmtp);
  for (int n = 0; n < 8; ++n) {
    const Configuration c = randomConfiguration(model_, rng_, 0.5);
    const std::vector<VecX> d = desiredNear(specs, c, 0.3);
    std::vector<VecX> err;
    SrmtpDiagnostics diag;
    const VecX z = solve(srmtp, work, c, d, &err, &diag);
    ASSERT_EQ(diag.task_sigma_min.size(), 3);
    EXPECT_NEAR(diag.task_sigma_min[0], 1.0, 1e-9);
    EXPECT_GE(diag.task_sigma_min[1], 1.0 - 1e-9);
    EXPECT_GE(diag.task_sigma_min[2], 1.0 - 1e-9);
    EXPECT_LT(diag.task_sigma_min[1], 10.0);
    EXPECT_EQ(diag.task_damping_squared.size(), 3);
    EXPECT_EQ(diag.task_damping_squared.maxCoeff(), 0.0);
    EXPECT_GT(diag.stacked_sigma_min, 0.1);
    EXPECT_LE(diag.stacked_sigma_min, 1.0 + 1e-9);
    EXPECT_GT(diag.p_min_eigenvalue, 0.0);
    EXPECT_LE(diag.p_min_eigenvalue, 0.1 + 1e-9);  // P's (1,1) block is Lambda_1 (min 0.1)
    // P of eq. 16 built here from its definition in centre coordinates, where J_1^+ = [I; 0]
    // and N_1 = diag(0_6, I_8) exactly (tasks 2 and 3 share the level: both use N_1).
    const std::vector<MatX>& J = work.lastJacobians();
    const int nv = model_.numVelocities();
    MatX N1 = MatX::Zero(nv, nv);
    N1.bottomRightCorner(nv - 6, nv - 6).setIdentity();
    MatX J1p = MatX::Zero(nv, 6);
    J1p.topRows<6>().setIdentity();
    const MatX J2p = J[1].transpose() * (J[1] * J[1].transpose()).inverse();
    const MatX J3p = J[2].transpose() * (J[2] * J[2].transpose()).inverse();
    const MatX L1 = specs[0].gain.asDiagonal(), L2 = specs[1].gain.asDiagonal(),
               L3 = specs[2].gain.asDiagonal();
    MatX P = MatX::Zero(10, 10);
    P.block(0, 0, 6, 6) = L1;
    P.block(6, 0, 2, 6) = J[1] * J1p * L1;
    P.block(6, 6, 2, 2) = J[1] * N1 * J2p * L2;
    P.block(6, 8, 2, 2) = J[1] * N1 * J3p * L3;
    P.block(8, 0, 2, 6) = J[2] * J1p * L1;
    P.block(8, 6, 2, 2) = J[2] * N1 * J2p * L2;
    P.block(8, 8, 2, 2) = J[2] * N1 * J3p * L3;
    const MatX S = 0.5 * (P + P.transpose());
    EXPECT_NEAR(diag.p_min_eigenvalue,
                Eigen::SelfAdjointEigenSolver<MatX>(S).eigenvalues().minCoeff(), 1e-9);
    VecX stacked_err(10), stacked_rate(10);
    for (int i = 0, k = 0; i < 3; ++i) {
      const MatX Jm = modelJacobian(specs[static_cast<size_t>(i)], c);
      const int m = static_cast<int>(Jm.rows());
      stacked_err.segment(k, m) = err[static_cast<size_t>(i)];
      stacked_rate.segment(k, m) = Jm * z;
      k += m;
    }
    EXPECT_GE(stacked_err.dot(stacked_rate),
              diag.p_min_eigenvalue * stacked_err.squaredNorm() - 1e-12);
  }
}

// Kinematic-only closed loop zeta = zeta_r (explicit steps of integrateConfiguration) from
// random starting configurations to compatible set-points: the centre link at a displaced pose,
// the front and back ends a few degrees off the centre's pitch and yaw.
TEST_F(SrmtpCaseStudy, KinematicOnlyLoopConvergesFromRandomStarts) {
  constexpr double h = 0.01, t_max = 100.0, tol = 1e-4;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  struct Variant {
    NullSpaceMode mode;
    int coordinate_link;
    int starts;
  };
  const Variant variants[] = {{NullSpaceMode::kPerLevel, kCentre, 3},
                              {NullSpaceMode::kPerLevel, -1, 2},
                              {NullSpaceMode::kStacked, -1, 1}};
  const std::vector<TaskSpec> specs = caseStudy(2, 2);
  for (const Variant& v : variants) {
    std::vector<TaskSpec> s = specs;
    if (v.mode == NullSpaceMode::kStacked) s[2].priority = 3;
    const Srmtp srmtp = make(s, v.mode, v.coordinate_link);
    SrmtpWorkspace work(srmtp);
    for (int start = 0; start < v.starts; ++start) {
      SCOPED_TRACE("coordinate link " + std::to_string(v.coordinate_link) + " start " +
                   std::to_string(start));
      Configuration c = randomStart(model_, rng_, 0.5);
      updateKinematics(model_, ws_, c);
      std::vector<VecX> d(3);
      d[0] = VecX(6);
      d[0].head<3>() = ws_.T_world_link[kCentre].p + randomVector(rng_, 3, 1.0);
      const Vec3 rpy(0.3 * u(rng_), 0.4 * u(rng_), M_PI * u(rng_));
      d[0].tail<3>() = rpy;
      d[1] = VecX(2);
      d[2] = VecX(2);
      d[1] << rpy[1] + 0.1 * u(rng_), wrapToPi(rpy[2] + 0.1 * u(rng_));
      d[2] << rpy[1] + 0.1 * u(rng_), wrapToPi(rpy[2] + 0.1 * u(rng_));
      std::vector<VecX> err;
      double worst = 0.0, t = 0.0;
      for (; t <= t_max; t += h) {
        const VecX z = solve(srmtp, work, c, d, &err);
        worst = 0.0;
        for (const VecX& e : err)
          worst = std::max(worst, e.cwiseAbs().maxCoeff());
        if (worst < tol) break;
        c = integrateConfiguration(c, z, h);
      }
      EXPECT_LT(worst, tol) << "after " << t << " s";
      EXPECT_GT(t, 1.0);  // it had something to do
    }
  }
}

// Feed-forward (eq. 7's sigma_dot_d) in the rows of the task Jacobian. The centre link tracks a
// set-point moving at constant rates, starting on it, kinematic-only. If the feed-forward is
// expressed like the Jacobian rows, the error stays at the discretisation level:
//  - link-frame position rows are body velocities: the feed-forward is R^T p_dot_d, and then
//    p_dot = R (Lambda R^T (p_d - p) + R^T p_dot_d) = Lambda (p_d - p) + p_dot_d (isotropic
//    Lambda), so delta = p_d - p obeys delta_dot = -Lambda delta;
//  - body-rate rows of all three Euler angles: omega_ff = T(Theta)^-1 Theta_dot_d, and then
//    Theta~_dot = Theta_dot_d - T (Lambda Theta~ + T^-1 Theta_dot_d) = -T Lambda Theta~;
//  - inertial position rows and analytic Euler-rate rows take sigma_dot_d as it is.
// Adding the inertial rates unrotated would leave a steady error (I - R) p_dot_d / 0.5 (about
// 0.3 m here) and a similar one in the angles.
TEST_F(SrmtpCaseStudy, FeedforwardTracksAMovingSetPoint) {
  constexpr double h = 0.005, t_end = 20.0;
  TaskSpec inertial = centreTask();
  inertial.position_frame = PositionErrorFrame::kInertial;
  inertial.orientation_jacobian = OrientationJacobian::kAnalytic;
  struct Variant {
    TaskSpec spec;
    int coordinate_link;
  };
  const Variant variants[] = {{centreTask(), kCentre}, {centreTask(), -1}, {inertial, kCentre}};
  VecX rate(6);
  rate << 0.3, -0.2, 0.1, 0.02, 0.03, -0.05;
  for (const Variant& v : variants) {
    SCOPED_TRACE("frame " + std::to_string(static_cast<int>(v.spec.position_frame)) +
                 " coordinate link " + std::to_string(v.coordinate_link));
    std::vector<Task> tasks = {Task(model_, v.spec)};
    SrmtpSettings settings;
    settings.coordinate_link = v.coordinate_link;
    settings.feedforward = true;
    const Srmtp srmtp(model_, std::move(tasks), settings);
    SrmtpWorkspace work(srmtp);
    Configuration c = randomStart(model_, rng_, 0.4);
    const VecX start = desiredNear({v.spec}, c, 0.0)[0];
    double worst = 0.0;
    std::vector<VecX> err;
    for (double t = 0.0; t <= t_end; t += h) {
      updateKinematics(model_, ws_, c);
      VecX zeta_r;
      srmtp.compute(model_, ws_, work, c, {VecX(start + t * rate)}, {rate}, zeta_r, &err);
      worst = std::max(worst, err[0].cwiseAbs().maxCoeff());
      c = integrateConfiguration(c, zeta_r, h);
    }
    EXPECT_LT(worst, 1e-3);
  }
}

// The hot path (QR projections, Cholesky inverses) and the explicit path (SVD projectors and
// pseudo-inverses, used for the diagnostics) are two algorithms for the same zeta_r: they agree
// for every null-space mode and coordinate choice, with overlapping tasks, a joint task, and at
// the straight (singular: rank-deficient end-task Jacobians stacked) configuration, where the
// damping and the projectors' rank decisions are exercised.
TEST_F(SrmtpCaseStudy, FastPathEqualsExplicitPath) {
  TaskSpec joints;
  joints.name = "joints";
  joints.type = TaskType::kJointConfiguration;
  joints.components = {0, 3, 7};
  joints.gain = VecX::Constant(3, 0.2);
  joints.priority = 4;
  std::vector<TaskSpec> overlap = caseStudy(2, 3);
  overlap[2].link = 6;
  overlap.push_back(joints);
  struct Variant {
    std::vector<TaskSpec> specs;
    NullSpaceMode mode;
    int coordinate_link;
  };
  const Variant variants[] = {{caseStudy(2, 2), NullSpaceMode::kPerLevel, kCentre},
                              {caseStudy(2, 2), NullSpaceMode::kPerLevel, -1},
                              {caseStudy(2, 3), NullSpaceMode::kStacked, kCentre},
                              {overlap, NullSpaceMode::kStacked, -1},
                              {overlap, NullSpaceMode::kPerLevel, kCentre}};
  int v_index = 0;
  for (const Variant& v : variants) {
    SCOPED_TRACE("variant " + std::to_string(v_index++));
    const Srmtp srmtp = make(v.specs, v.mode, v.coordinate_link);
    SrmtpWorkspace work(srmtp);
    for (int n = 0; n < 6; ++n) {
      const Configuration c =
          n == 0 ? Configuration::zero(model_) : randomConfiguration(model_, rng_, 1.0);
      const std::vector<VecX> d = desiredNear(v.specs, c, 0.4);
      SrmtpDiagnostics diag;
      const VecX fast = solve(srmtp, work, c, d), slow = solve(srmtp, work, c, d, nullptr, &diag);
      EXPECT_GT(fast.norm(), 1e-3);
      EXPECT_MATRIX_NEAR(fast, slow, 1e-10 * std::max(1.0, slow.norm()));
    }
  }
}

// The hot path allocates nothing once the workspace exists (it runs at every right-hand side).
TEST_F(SrmtpCaseStudy, FastPathDoesNotAllocate) {
  AIAUV_SKIP_IF_ASAN();
  std::vector<TaskSpec> specs = caseStudy(2, 3);
  const Srmtp srmtp = make(specs, NullSpaceMode::kStacked, kCentre);
  SrmtpWorkspace work(srmtp);
  const Configuration c = randomConfiguration(model_, rng_, 1.0);
  const std::vector<VecX> d = desiredNear(specs, c, 0.4);
  std::vector<VecX> errors;
  VecX zeta_r;
  updateKinematics(model_, ws_, c);
  srmtp.compute(model_, ws_, work, c, d, {}, zeta_r, &errors);  // sizes zeta_r and errors
  const AllocationCounts counts =
      countAllocations([&] { srmtp.compute(model_, ws_, work, c, d, {}, zeta_r, &errors); });
  EXPECT_EQ(counts.total(), 0);
  EXPECT_GT(zeta_r.norm(), 1e-3);
}

// Set-points of the wrong size are rejected (not read out of bounds).
TEST_F(SrmtpCaseStudy, DesiredOfTheWrongSizeIsRejected) {
  const Srmtp srmtp = make(caseStudy(2, 2), NullSpaceMode::kPerLevel, kCentre);
  SrmtpWorkspace work(srmtp);
  const Configuration c = Configuration::zero(model_);
  updateKinematics(model_, ws_, c);
  VecX zeta_r;
  const std::vector<VecX> good = {VecX::Zero(6), VecX::Zero(2), VecX::Zero(2)};
  EXPECT_NO_THROW(srmtp.compute(model_, ws_, work, c, good, {}, zeta_r));
  EXPECT_THROW(srmtp.compute(model_, ws_, work, c, {VecX::Zero(6), VecX::Zero(2)}, {}, zeta_r),
               std::invalid_argument);
  EXPECT_THROW(srmtp.compute(model_, ws_, work, c, {VecX::Zero(6), VecX::Zero(3), VecX::Zero(2)},
                             {}, zeta_r),
               std::invalid_argument);
  SrmtpSettings ff;
  ff.coordinate_link = kCentre;
  ff.feedforward = true;
  const Srmtp with_ff = makeSrmtp(model_, caseStudy(2, 2), ff);
  SrmtpWorkspace ff_work(with_ff);
  // No rates (or an empty rate for a task) = zero rate; a rate of the wrong size is an error.
  EXPECT_NO_THROW(with_ff.compute(model_, ws_, ff_work, c, good, {}, zeta_r));
  EXPECT_NO_THROW(with_ff.compute(model_, ws_, ff_work, c, good,
                                  {VecX::Zero(6), VecX(), VecX::Zero(2)}, zeta_r));
  EXPECT_THROW(with_ff.compute(model_, ws_, ff_work, c, good,
                               {VecX::Zero(6), VecX::Zero(1), VecX::Zero(2)}, zeta_r),
               std::invalid_argument);
  SrmtpSettings bad;
  bad.coordinate_link = -2;
  EXPECT_THROW(makeSrmtp(model_, caseStudy(2, 2), bad), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Damped least squares and projectors.

MatX randomOrthogonal(std::mt19937& rng, int n) {
  const MatX A =
      MatX::NullaryExpr(n, n, [&] { return std::normal_distribution<double>(0.0, 1.0)(rng); });
  return Eigen::HouseholderQR<MatX>(A).householderQ() * MatX::Identity(n, n);
}

double spectralNorm(const MatX& A) {
  return Eigen::JacobiSVD<MatX>(A).singularValues()(0);
}

// The exact bound of the damped inverse's norm along the direction of the smallest singular
// value s, with Chiaverini's damping l^2(s) = (1 - s^2/eps^2) l_max^2 for s < eps:
//   g(s) = s / (s^2 + l^2(s)) = s / (l_max^2 + c s^2),  c = 1 - l_max^2/eps^2.
// For s >= eps, g = 1/s <= 1/eps. On [0, eps): if c > 0, g'(s) = 0 at s* = l_max/sqrt(c), and
// s* < eps iff l_max < eps/sqrt(2); then max g = 1/(2 l_max sqrt(c)) = eps/(2 l_max
// sqrt(eps^2 - l_max^2)) (slightly above 1/(2 l_max): the damping fades as s grows). Otherwise
// g increases on [0, eps) and sup g = g(eps) = 1/eps.
double dampedBound(double l_max, double eps) {
  if (l_max < eps / std::sqrt(2.0))
    return eps / (2.0 * l_max * std::sqrt(eps * eps - l_max * l_max));
  return 1.0 / eps;
}

// A 2 x 5 Jacobian J = U diag(2, s) V^T whose smallest singular value s sweeps through 0: the
// plain pseudo-inverse's norm 1/|s| blows up, the damped one stays below the exact bound (and
// attains it), with zero damping at and above the threshold.
TEST(SrmtpDampedInverse, StaysBoundedThroughASingularity) {
  std::mt19937 rng(4242u);
  const MatX U = randomOrthogonal(rng, 2), V = randomOrthogonal(rng, 5);
  struct Setting {
    double l_max, eps;
  };
  for (const Setting& st : {Setting{0.1, 0.05}, Setting{0.02, 0.1}, Setting{0.05, 0.05}}) {
    SCOPED_TRACE("lambda_max " + std::to_string(st.l_max) + " eps " + std::to_string(st.eps));
    const double bound = dampedBound(st.l_max, st.eps);
    double largest = 0.0, plain_largest = 0.0;
    for (int k = -400; k <= 400; ++k) {
      const double s = 0.25 * k / 400.0;  // through 0 exactly at k = 0
      const MatX J = U * Eigen::Vector2d(2.0, s).asDiagonal() * V.topRows(2);
      double sigma_min = -1.0, damping = -1.0;
      const MatX Jp = dampedPseudoInverse(J, st.l_max, st.eps, &sigma_min, &damping);
      ASSERT_TRUE(Jp.allFinite());
      const double a = std::abs(s);
      EXPECT_NEAR(sigma_min, a, 1e-7);
      const double l2 = a < st.eps ? (1.0 - a * a / (st.eps * st.eps)) * st.l_max * st.l_max : 0.0;
      EXPECT_NEAR(damping, l2, 1e-9);
      EXPECT_EQ(damping, dampingSquared(sigma_min, st.eps, st.l_max));  // the one law, bitwise
      // Exactly V diag(2/(4+l^2), s/(s^2+l^2)) U^T.
      const MatX expected = V.topRows(2).transpose() *
                            Eigen::Vector2d(2.0 / (4.0 + l2), s / (s * s + l2)).asDiagonal() *
                            U.transpose();
      EXPECT_MATRIX_NEAR(Jp, expected, 1e-7);
      const double norm = spectralNorm(Jp);
      EXPECT_LE(norm, bound * (1.0 + 1e-9));
      largest = std::max(largest, norm);
      if (a >= st.eps) {
        // At s = eps the computed sigma_min may sit an ulp below eps (damping ~1e-16).
        if (a > st.eps * (1.0 + 1e-9)) {
          EXPECT_EQ(damping, 0.0);
        } else {
          EXPECT_LT(damping, 1e-12);
        }
        EXPECT_MATRIX_NEAR(MatX(J * Jp), MatX::Identity(2, 2), 1e-10);  // the exact inverse
      }
      if (k != 0) {
        const MatX plain = J.completeOrthogonalDecomposition().pseudoInverse();
        plain_largest = std::max(plain_largest, spectralNorm(plain));
      }
    }
    EXPECT_GT(largest, 0.99 * bound);  // the bound is tight
    EXPECT_GT(plain_largest, 1.5e3);   // 1/|s| = 1600 at the steps next to s = 0
  }
  // The brief's guess 1/(2 l_max) is exceeded when the damping fades (l_max < eps/sqrt 2).
  EXPECT_GT(dampedBound(0.02, 0.1), 1.0 / (2.0 * 0.02));
}

// No damping configured (l_max = 0): the minimum-norm pseudo-inverse, also at rank loss.
TEST(SrmtpDampedInverse, UndampedIsTheMinimumNormInverse) {
  std::mt19937 rng(99u);
  const MatX A = randomVector(rng, 6, 1.0).reshaped(3, 2);
  const MatX B = randomVector(rng, 14, 1.0).reshaped(2, 7);
  const MatX J = A * B;  // 3 x 7, rank 2
  double s_min = -1.0, damping = -1.0;
  const MatX Jp = dampedPseudoInverse(J, 0.0, 0.05, &s_min, &damping);
  EXPECT_EQ(damping, 0.0);
  EXPECT_LT(s_min, 1e-6);
  EXPECT_MATRIX_NEAR(Jp, MatX(J.completeOrthogonalDecomposition().pseudoInverse()), 1e-9);
  EXPECT_MATRIX_NEAR(MatX(J * Jp * J), J, 1e-9);
}

// Undamped and well conditioned: J^T (J J^T)^-1, the same inverse as the complete orthogonal
// decomposition's to rounding.
TEST(SrmtpDampedInverse, UndampedWellConditionedIsTheRightInverse) {
  std::mt19937 rng(4711u);
  const MatX J = randomVector(rng, 6 * 14, 1.0).reshaped(6, 14);
  double s_min = -1.0, damping = -1.0;
  const MatX Jp = dampedPseudoInverse(J, 0.0, 0.05, &s_min, &damping);
  EXPECT_EQ(damping, 0.0);
  EXPECT_MATRIX_NEAR(MatX(J * Jp), MatX::Identity(6, 6), 1e-13);
  EXPECT_MATRIX_NEAR(Jp, MatX(J.completeOrthogonalDecomposition().pseudoInverse()), 1e-13);
}

// sigma_min from the Gram's eigenvalues agrees with the SVD's, wide or tall; near rank loss,
// where the Gram would give ~sqrt(eps) sigma_max, it is the SVD's.
TEST(SrmtpSmallestSingularValue, AgreesWithTheSvdAlsoNearRankLoss) {
  std::mt19937 rng(2718u);
  auto svdMin = [](const MatX& J) {
    return Eigen::JacobiSVD<MatX>(J).singularValues().minCoeff();
  };
  for (int trial = 0; trial < 5; ++trial) {
    const MatX wide = randomVector(rng, 10 * 14, 1.0).reshaped(10, 14);
    EXPECT_NEAR(smallestSingularValue(wide), svdMin(wide), 1e-13);
    const MatX tall = wide.transpose();
    EXPECT_NEAR(smallestSingularValue(tall), svdMin(tall), 1e-13);
    Eigen::JacobiSVD<MatX> svd(wide, Eigen::ComputeThinU | Eigen::ComputeThinV);
    for (double ratio : {2e-3, 1e-5, 1e-12, 0.0}) {
      VecX s = svd.singularValues();
      s[9] = ratio * s[0];
      const MatX J = svd.matrixU() * s.asDiagonal() * svd.matrixV().transpose();
      EXPECT_NEAR(smallestSingularValue(J), s[9], 1e-12 * s[0]) << "ratio " << ratio;
    }
  }
  EXPECT_EQ(smallestSingularValue(MatX(0, 14)), 0.0);
  EXPECT_EQ(smallestSingularValue(MatX::Zero(3, 14)), 0.0);
}

void expectExactProjector(const MatX& J, const MatX& N, int rank) {
  const int n = static_cast<int>(N.rows());
  EXPECT_MATRIX_NEAR(MatX(N * N), N, 1e-12);
  EXPECT_MATRIX_NEAR(N, MatX(N.transpose()), 1e-15);
  if (J.rows() > 0) {
    EXPECT_MATRIX_NEAR(MatX(J * N), MatX::Zero(J.rows(), n), 1e-12 * std::max(1.0, J.norm()));
  }
  EXPECT_NEAR(N.trace(), n - rank, 1e-10);
}

TEST(SrmtpProjector, IsAnExactProjectorIncludingRankDeficientJacobians) {
  std::mt19937 rng(5150u);
  const int n = 14;
  for (int trial = 0; trial < 5; ++trial) {
    // Full row rank.
    const MatX J = MatX(randomVector(rng, 4 * n, 1.0).reshaped(4, n));
    expectExactProjector(J, nullSpaceProjector(J, n, 1e-9), 4);
    // Rank 3 with 6 rows (repeated and combined rows, as when stacked tasks conflict).
    const MatX A = MatX(randomVector(rng, 18, 1.0).reshaped(6, 3));
    const MatX B = MatX(randomVector(rng, 3 * n, 1.0).reshaped(3, n));
    const MatX Jd = A * B;
    expectExactProjector(Jd, nullSpaceProjector(Jd, n, 1e-9), 3);
    // A direction with a tiny singular value (below the relative threshold) is dropped: it is
    // projected as rank loss, and the result is still an exact projector.
    Eigen::JacobiSVD<MatX> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
    VecX s = svd.singularValues();
    s[3] = 1e-12 * s[0];
    const MatX Jt = svd.matrixU() * s.asDiagonal() * svd.matrixV().transpose();
    expectExactProjector(Jt, nullSpaceProjector(Jt, n, 1e-9), 3);
  }
  // A case-study-like Jacobian: [I 0] and [I 0; I 0] (repeated task).
  MatX J1 = MatX::Zero(6, n);
  J1.leftCols<6>().setIdentity();
  MatX J11(12, n);
  J11 << J1, J1;
  MatX expected = MatX::Zero(n, n);
  expected.bottomRightCorner(n - 6, n - 6).setIdentity();
  EXPECT_MATRIX_NEAR(nullSpaceProjector(J1, n, 1e-9), expected, 1e-14);
  EXPECT_MATRIX_NEAR(nullSpaceProjector(J11, n, 1e-9), expected, 1e-14);
  // No rows or a zero Jacobian: the identity.
  EXPECT_MATRIX_NEAR(nullSpaceProjector(MatX(0, n), n, 1e-9), MatX::Identity(n, n), 0.0);
  EXPECT_MATRIX_NEAR(nullSpaceProjector(MatX::Zero(3, n), n, 1e-9), MatX::Identity(n, n), 0.0);
}

}  // namespace
}  // namespace aiauv::test
