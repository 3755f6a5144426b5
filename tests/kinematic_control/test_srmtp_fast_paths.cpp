// The SRMTP hot path's closed forms and bounds (src/kinematic_control/small_gram.hpp, srmtp.cpp),
// each against the general algorithm it replaces: the eigenvalue bound from a Cholesky factor
// against the eigen-solver, T^-1's top rows from the re-rooted tree against a general inverse on
// every test robot, the closed-form Jacobians of tasks on the coordinate link against
// J_model T^-1, selections against the general forms, and the whole fast path (Gram projection while well conditioned, QR beyond; the damping decided by the
// bound, the eigenvalues near the threshold) against the explicit SVD path on full-rank,
// near-singular and rank-deficient stacks in both null-space modes.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "aiauv/dynamics/jacobian_rates.hpp"
#include "aiauv/dynamics/jacobians.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/kinematic_control/srmtp.hpp"
#include "aiauv/math/dense_cholesky.hpp"
#include "aiauv/math/rotation.hpp"
#include "kinematic_control/euler_rates.hpp"
#include "kinematic_control/small_gram.hpp"
#include "support/task_specs.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

using srmtp_detail::gramFromTransposed;
using srmtp_detail::inverseFrobeniusSquared;

const std::string kTable1 = std::string(AIAUV_SOURCE_DIR) + "/configs/robots/eelume_table1.yaml";
constexpr int kCentre = 4, kFront = 8, kBack = 0;

// A random SPD matrix with eigenvalues spread over `decades` decades.
MatX randomSpd(std::mt19937& rng, int n, double decades) {
  const MatX Q = MatX(randomVector(rng, n * n, 1.0).reshaped(n, n)).householderQr().householderQ();
  VecX d(n);
  for (int k = 0; k < n; ++k)
    d[k] = std::pow(10.0, -decades * k / std::max(1, n - 1));
  return Q * d.asDiagonal() * Q.transpose();
}

TEST(SrmtpSmallGram, GramFromTransposedIsTheLowerTriangleOfAAt) {
  std::mt19937 rng(11u);
  for (int m : {1, 2, 6, 9}) {
    const MatX A = MatX(randomVector(rng, m * 14, 1.0).reshaped(m, 14));
    MatX G = MatX::Zero(m, m);
    gramFromTransposed(A.transpose(), G);
    const MatX expected = A * A.transpose();
    EXPECT_MATRIX_NEAR(MatX(G.triangularView<Eigen::Lower>()),
                       MatX(expected.triangularView<Eigen::Lower>()), 1e-14);
  }
}

// The Cholesky loops with the size fixed at compile time (1-6: the SRMTP's Grams, 14: the mass
// matrix) against Eigen's LLT at every size around them, on a strided block (the SRMTP factors
// blocks of larger scratch); a matrix that is not positive definite is refused at every size.
TEST(SrmtpSmallGram, CholeskyAtEverySmallSizeMatchesEigen) {
  std::mt19937 rng(14u);
  for (int n = 1; n <= 16; ++n) {
    const MatX G = randomSpd(rng, n, 3.0);
    MatX storage = MatX::Constant(n + 2, n, 7.0);
    auto A = storage.topRows(n);
    A = G;
    ASSERT_TRUE(choleskyFactorInPlace(A)) << n;
    const MatX L = MatX(A).triangularView<Eigen::Lower>();
    const Eigen::LLT<MatX> llt(G);
    EXPECT_MATRIX_NEAR(L, MatX(llt.matrixL()), 1e-12) << "n " << n;
    EXPECT_TRUE((storage.bottomRows(2).array() == 7.0).all()) << "n " << n;
    const VecX b = randomVector(rng, n, 1.0);
    VecX x = b;
    choleskySolveInPlace(A, x);
    EXPECT_LE((G * x - b).norm(), 1e-11 * b.norm() * 1e3) << "n " << n;
    MatX indefinite = G;
    indefinite(n - 1, n - 1) = -1.0;
    EXPECT_FALSE(choleskyFactorInPlace(indefinite)) << "n " << n;
  }
}

// The small products and Grams of the hot path against Eigen's, for short sizes 1-6 (unrolled)
// and beyond (Eigen's own path), each way of storing; the Gram is exact to the bit (the same
// sums in the same order).
TEST(SrmtpSmallGram, SmallProductsMatchEigen) {
  using srmtp_detail::Store;
  std::mt19937 rng(16u);
  const int n = 14;
  for (int m = 1; m <= 9; ++m) {
    const MatX J = MatX(randomVector(rng, m * n, 1.0).reshaped(m, n)), At = J.transpose();
    const VecX y = randomVector(rng, m, 1.0), x = randomVector(rng, n, 1.0);
    const VecX out_n = randomVector(rng, n, 1.0), out_m = randomVector(rng, m, 1.0);
    const double tol = 1e-14 * n;
    VecX o = out_n;
    srmtp_detail::wideTransposedProduct<Store::kSet>(J, y, o);
    EXPECT_MATRIX_NEAR(o, VecX(J.transpose() * y), tol) << m;
    o = out_n;
    srmtp_detail::wideTransposedProduct<Store::kAdd>(J, y, o);
    EXPECT_MATRIX_NEAR(o, VecX(out_n + J.transpose() * y), tol) << m;
    o = out_m;
    srmtp_detail::wideProduct<Store::kSubtract>(J, x, o);
    EXPECT_MATRIX_NEAR(o, VecX(out_m - J * x), tol) << m;
    o = out_m;
    srmtp_detail::tallTransposedProduct<Store::kSet>(At, x, o);
    EXPECT_MATRIX_NEAR(o, VecX(At.transpose() * x), tol) << m;
    o = out_m;
    srmtp_detail::tallTransposedProduct<Store::kAdd>(At, x, o);
    EXPECT_MATRIX_NEAR(o, VecX(out_m + At.transpose() * x), tol) << m;
    o = out_n;
    srmtp_detail::tallProduct<Store::kSubtract>(At, y, o);
    EXPECT_MATRIX_NEAR(o, VecX(out_n - At * y), tol) << m;
    MatX G = MatX::Constant(m, m, 3.0), reference = MatX::Zero(m, m);
    srmtp_detail::gramOfRows(J, G);
    for (Eigen::Index k = 0; k < n; ++k)  // the former loop: sums over the columns in order
      for (int b = 0; b < m; ++b)
        for (int a = b; a < m; ++a)
          reference(a, b) += J(a, k) * J(b, k);
    for (int b = 0; b < m; ++b)
      for (int a = b; a < m; ++a)
        EXPECT_EQ(G(a, b), reference(a, b)) << "m " << m << " (" << a << ", " << b << ")";
  }
}

// A J whose rows select distinct columns (the case study's centre pose [I 0], joint tasks):
// detected exactly, and the general forms on it reduce, to the bit, to a scatter (J^T y through
// the Cholesky factor of J J^T = I) and to zeroing the columns (the Gram projection).
TEST(SrmtpSmallGram, SelectionClosedFormsAreTheGeneralFormsExactly) {
  using srmtp_detail::Store;
  std::mt19937 rng(21u);
  const int n = 14;
  for (int m = 1; m <= 8; ++m) {
    std::vector<int> order(n);
    for (int k = 0; k < n; ++k)
      order[static_cast<size_t>(k)] = k;
    std::shuffle(order.begin(), order.end(), rng);
    const std::vector<int> columns(order.begin(), order.begin() + m);
    MatX J = MatX::Zero(m, n);
    for (int r = 0; r < m; ++r)
      J(r, columns[static_cast<size_t>(r)]) = 1.0;
    ASSERT_EQ(srmtp_detail::selectedColumns(J), columns) << m;
    MatX G = MatX::Zero(m, m);
    srmtp_detail::gramOfRows(J, G);
    ASSERT_TRUE(choleskyFactorInPlace(G));
    EXPECT_TRUE(G.triangularView<Eigen::Lower>().toDenseMatrix().isIdentity(0.0)) << m;
    const VecX rhs = randomVector(rng, m, 1.0);
    VecX y = rhs, general(n), closed(n);
    choleskySolveInPlace(G, y);
    srmtp_detail::wideTransposedProduct<Store::kSet>(J, y, general);
    srmtp_detail::scatterRows(columns, rhs, closed);
    for (int k = 0; k < n; ++k)
      EXPECT_EQ(general[k], closed[k]) << "m " << m << " entry " << k;
    // N v = v - J^T G^-1 J v, as projectThroughGram forms it.
    const MatX At = J.transpose();
    const VecX v = randomVector(rng, n, 1.0);
    VecX z(m), projected = v, zeroed = v;
    srmtp_detail::tallTransposedProduct<Store::kSet>(At, v, z);
    choleskySolveInPlace(G, z);
    srmtp_detail::tallProduct<Store::kSubtract>(At, z, projected);
    srmtp_detail::zeroEntries(columns, zeroed);
    for (int k = 0; k < n; ++k)
      EXPECT_EQ(projected[k], zeroed[k]) << "m " << m << " entry " << k;
  }
  // Not selections: another value, two entries in a row, a repeated column, a zero row.
  MatX J = MatX::Zero(2, 5);
  J(0, 1) = 1.0;
  J(1, 3) = 1.0;
  EXPECT_EQ(srmtp_detail::selectedColumns(J), (std::vector<int>{1, 3}));
  for (int variant = 0; variant < 5; ++variant) {
    MatX K = J;
    if (variant == 0) K(1, 3) = -1.0;
    if (variant == 1) K(1, 3) = 1.0 + 1e-16 * 4;
    if (variant == 2) K(0, 4) = 1.0;
    if (variant == 3) K.row(1) = K.row(0);
    if (variant == 4) K.row(1).setZero();
    EXPECT_TRUE(srmtp_detail::selectedColumns(K).empty()) << variant;
  }
}

// 1 / ||L^-1||_F^2 <= lambda_min <= n / ||L^-1||_F^2, and ||L^-1||_F^2 itself as formed from
// a general inverse.
TEST(SrmtpSmallGram, InverseFrobeniusBoundsTheSmallestEigenvalue) {
  std::mt19937 rng(12u);
  VecX scratch(9);
  for (int n : {1, 2, 3, 6, 9})
    for (double decades : {0.0, 2.0, 6.0, 10.0}) {
      const MatX G = randomSpd(rng, n, decades);
      MatX L = G;
      ASSERT_TRUE(choleskyFactorInPlace(L));
      const MatX Lower = L.triangularView<Eigen::Lower>();
      const double f = inverseFrobeniusSquared(L, scratch);
      const double general = Lower.inverse().squaredNorm();
      EXPECT_NEAR(f, general, 1e-12 * general) << "n " << n << " decades " << decades;
      const double lambda_min =
          Eigen::SelfAdjointEigenSolver<MatX>(G, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
      const double slack = 1e-14;  // the eigen-solver's absolute accuracy, ||G|| = 1
      EXPECT_LE(1.0 / f, lambda_min + slack) << "n " << n << " decades " << decades;
      EXPECT_GE(n / f, lambda_min - slack) << "n " << n << " decades " << decades;
    }
  // The identity (the case study's task 1 Gram): exact.
  MatX I = MatX::Identity(6, 6);
  ASSERT_TRUE(choleskyFactorInPlace(I));
  EXPECT_EQ(inverseFrobeniusSquared(I, scratch), 6.0);
}

// The Euler rates from R's last row against E(Theta) omega from the angles, over random
// rotations with |pitch| up to 1.5 rad (c_theta >= 0.07).
TEST(SrmtpSmallGram, EulerRatesFromTheRotationEqualTheAnglesRateMatrix) {
  std::mt19937 rng(23u);
  std::uniform_real_distribution<double> angle(-3.1, 3.1), pitch(-1.5, 1.5);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 rpy(angle(rng), pitch(rng), angle(rng));
    const Mat3 R = rotationFromEulerZYX(rpy);
    const Vec3 omega = randomVector(rng, 3, 2.0);
    const Vec3 expected = eulerRateMatrix(eulerZYXFromRotation(R)) * omega;
    const double scale = omega.norm() / std::pow(std::cos(rpy.y()), 2);
    EXPECT_MATRIX_NEAR(task_detail::eulerZYXRates(R, omega), expected, 1e-14 * scale)
        << trial;
  }
}

// T^-1's top rows as the SRMTP forms them, the base link's Jacobian in the tree re-rooted at
// the coordinate link, against the general inverse of T = [[J_root]; [0 I]] for every link of
// every test robot.
TEST(SrmtpSmallGram, BaseLinkReRootedJacobianIsTheTopOfTInverse) {
  std::mt19937 rng(13u);
  for (const RobotCase& rc : allRobotCases()) {
    const RobotModel model(rc.make());
    DynamicsWorkspace ws(model);
    const int nv = model.numVelocities();
    MatX J_b(6, nv);
    for (int trial = 0; trial < 3; ++trial) {
      updateKinematics(model, ws, randomConfiguration(model, rng, 1.0));
      for (int root = 0; root < model.numLinks(); ++root) {
        MatX T = MatX::Identity(nv, nv);
        linkJacobian(model, ws, root, T.topRows(6));
        pointJacobianFromLink(model, ws, root, model.baseLink(), Vec3::Zero(), J_b);
        EXPECT_MATRIX_NEAR(J_b, MatX(T.inverse().topRows(6)), 1e-12) << rc.name << " " << root;
      }
    }
  }
}

// The Jacobian of the tree re-rooted at a link (the SRMTP's end tasks in centre-link
// coordinates) against the product it replaces, J_model T^-1 with T = [[J_root]; [0 I]], for
// every pair of links on every test robot (chains, trees, other bases) at a point off the
// origin; each block alone leaves the other rows zero.
TEST(SrmtpSmallGram, ReRootedPointJacobianIsTheModelJacobianTimesTInverse) {
  std::mt19937 rng(15u);
  for (const RobotCase& rc : allRobotCases()) {
    const RobotModel model(rc.make());
    DynamicsWorkspace ws(model);
    const int nv = model.numVelocities();
    MatX T = MatX::Identity(nv, nv), J_model(6, nv), J(6, nv), J_block(6, nv);
    for (int trial = 0; trial < 2; ++trial) {
      updateKinematics(model, ws, randomConfiguration(model, rng, 1.0));
      for (int root = 0; root < model.numLinks(); ++root) {
        linkJacobian(model, ws, root, T.topRows(6));
        const MatX T_inv = T.inverse();
        for (int link = 0; link < model.numLinks(); ++link) {
          const Vec3 r = randomVector(rng, 3, 0.5);
          pointJacobian(model, ws, link, r, J_model);
          const MatX expected = J_model * T_inv;
          pointJacobianFromLink(model, ws, root, link, r, J);
          EXPECT_MATRIX_NEAR(J, expected, 1e-12) << rc.name << " root " << root << " link " << link;
          pointJacobianFromLink(model, ws, root, link, r, J_block, JacobianBlocks::kLinear);
          EXPECT_EQ(J_block.topRows(3), J.topRows(3)) << rc.name << " " << root << " " << link;
          EXPECT_TRUE(J_block.bottomRows(3).isZero(0.0));
          pointJacobianFromLink(model, ws, root, link, r, J_block, JacobianBlocks::kAngular);
          EXPECT_EQ(J_block.bottomRows(3), J.bottomRows(3))
              << rc.name << " " << root << " " << link;
          EXPECT_TRUE(J_block.topRows(3).isZero(0.0));
        }
      }
    }
  }
}

// J_dot x without J_dot (the SRMTP's [J_b_dot zeta_c; 0]) against the formed rate times x, for
// every pair of links on every test robot, moving at a random twist, at a point off the origin.
TEST(SrmtpSmallGram, ReRootedJacobianRateTimesAVectorIsTheFormedRateTimesIt) {
  std::mt19937 rng(24u);
  const Vec3 r(0.07, -0.03, 0.05);
  for (const RobotCase& rc : allRobotCases()) {
    const RobotModel model(rc.make());
    DynamicsWorkspace ws(model);
    const int nv = model.numVelocities();
    MatX J_dot(6, nv);
    for (int trial = 0; trial < 2; ++trial) {
      updateKinematics(model, ws, randomConfiguration(model, rng, 1.0));
      updateVelocities(model, ws, randomVector(rng, nv, 1.0));
      const VecX x = randomVector(rng, nv, 1.0);
      for (int root = 0; root < model.numLinks(); ++root)
        for (int link = 0; link < model.numLinks(); ++link) {
          pointJacobianFromLinkRate(model, ws, root, link, r, J_dot);
          EXPECT_MATRIX_NEAR(MatX(pointJacobianFromLinkRateTimes(model, ws, root, link, r, x)),
                             MatX(J_dot * x), 1e-13 * std::max(1.0, (J_dot * x).norm()))
              << rc.name << " root " << root << " link " << link;
        }
    }
  }
}

TaskSpec jointTask(std::vector<int> joints, int priority) {
  TaskSpec s;
  s.name = "joints";
  s.type = TaskType::kJointConfiguration;
  s.components = std::move(joints);
  s.gain = VecX::Constant(static_cast<int>(s.components.size()), 0.4);
  s.priority = priority;
  return s;
}

class SrmtpFastPath : public ::testing::Test {
 protected:
  SrmtpFastPath() : model_(loadRobotModel(kTable1)), ws_(model_) {}

  Srmtp make(const std::vector<TaskSpec>& specs, NullSpaceMode mode, int coordinate_link,
             double eps = 0.05, double lambda_max = 0.1) const {
    SrmtpSettings settings;
    settings.null_space = mode;
    settings.coordinate_link = coordinate_link;
    settings.singular_threshold = eps;
    settings.damping_max = lambda_max;
    return makeSrmtp(model_, specs, settings);
  }

  std::vector<VecX> desiredNear(const std::vector<TaskSpec>& specs, const Configuration& c) {
    return test::desiredNear(model_, ws_, specs, c, rng_, 0.4);
  }

  // Fast against explicit at c; returns |zeta_r|.
  double expectFastEqualsExplicit(const Srmtp& srmtp, SrmtpWorkspace& work,
                                  const std::vector<TaskSpec>& specs, const Configuration& c) {
    const std::vector<VecX> d = desiredNear(specs, c);
    updateKinematics(model_, ws_, c);
    VecX fast, slow;
    srmtp.compute(model_, ws_, work, c, d, {}, fast);
    SrmtpDiagnostics diag;
    srmtp.compute(model_, ws_, work, c, d, {}, slow, nullptr, &diag);
    EXPECT_MATRIX_NEAR(fast, slow, 1e-10 * std::max(1.0, slow.norm()));
    return slow.norm();
  }

  RobotModel model_;
  DynamicsWorkspace ws_;
  std::mt19937 rng_{4242u};
};

// Tasks on the coordinate link (every row form, a point offset) and joint tasks get their
// centre-coordinate Jacobian in closed form; it equals J_model T^-1 with a general inverse.
TEST_F(SrmtpFastPath, ClosedFormJacobiansEqualTheModelJacobianTimesTInverse) {
  using F = PositionErrorFrame;
  using O = OrientationJacobian;
  const Vec3 r(0.11, -0.05, 0.02);
  const std::vector<TaskSpec> specs = {
      taskSpec("pose_link", TaskType::kLinkPose, kCentre, {}, F::kLink, O::kBodyRates, 1),
      taskSpec("pose_inertial", TaskType::kLinkPose, kCentre, {0, 2, 3, 5}, F::kInertial,
               O::kAnalytic, 2, r),
      taskSpec("point", TaskType::kLinkPosition, kCentre, {}, F::kLink, O::kBodyRates, 3, r),
      taskSpec("rpy", TaskType::kLinkOrientation, kCentre, {0, 1}, F::kLink, O::kAnalytic, 4),
      taskSpec("front", TaskType::kLinkOrientation, kFront, {1, 2}, F::kLink, O::kBodyRates, 5),
      jointTask({1, 6}, 6)};
  const Srmtp srmtp = make(specs, NullSpaceMode::kStacked, kCentre);
  SrmtpWorkspace work(srmtp);
  MatX T, scratch(6, model_.numVelocities());
  for (int trial = 0; trial < 4; ++trial) {
    const Configuration c = randomConfiguration(model_, rng_, 1.0);
    const std::vector<VecX> d = desiredNear(specs, c);
    updateKinematics(model_, ws_, c);
    VecX zeta_r;
    srmtp.compute(model_, ws_, work, c, d, {}, zeta_r);
    srmtp.coordinateTransform(model_, ws_, T);
    const MatX T_inv = T.inverse();
    for (size_t i = 0; i < specs.size(); ++i) {
      const Task task(model_, specs[i]);
      MatX J_model(task.dimension(), model_.numVelocities());
      task.jacobian(model_, ws_, J_model, scratch);
      EXPECT_MATRIX_NEAR(work.lastJacobians()[i], MatX(J_model * T_inv), 1e-12)
          << specs[i].name << " trial " << trial;
    }
  }
}

// Full-rank stacks (Gram projections), near-singular ones (conditioned beyond the Gram's limit:
// the QR projects, full rank) and rank-deficient ones (the QR finds the rank), in both modes and
// both coordinates: the fast path equals the explicit one.
// The recorder's diagnostics from the last hot-path evaluation's tasks (diagnose) are the
// explicit path's, bit for bit, in model and in centre-link coordinates; a workspace of
// another Srmtp is refused.
TEST_F(SrmtpFastPath, DiagnoseAfterTheHotPathEqualsTheExplicitPathsDiagnostics) {
  using F = PositionErrorFrame;
  using O = OrientationJacobian;
  const std::vector<TaskSpec> specs = {
      taskSpec("pose_link", TaskType::kLinkPose, kCentre, {}, F::kLink, O::kBodyRates, 1),
      taskSpec("front", TaskType::kLinkOrientation, kFront, {1, 2}, F::kLink, O::kBodyRates, 2),
      jointTask({1, 6}, 2)};
  const NullSpaceMode mode = NullSpaceMode::kPerLevel;  // two tasks share priority 2
  for (int link : {-1, kCentre}) {
    const Srmtp srmtp = make(specs, mode, link);
    SrmtpWorkspace work(srmtp);
    for (int trial = 0; trial < 3; ++trial) {
      const Configuration c = randomConfiguration(model_, rng_, 1.0);
      const std::vector<VecX> d = desiredNear(specs, c);
      updateKinematics(model_, ws_, c);
      VecX zeta_r;
      SrmtpDiagnostics expected, got;
      srmtp.compute(model_, ws_, work, c, d, {}, zeta_r, nullptr, &expected);
      srmtp.compute(model_, ws_, work, c, d, {}, zeta_r);  // the hot path
      srmtp.diagnose(work, got);
      EXPECT_EQ(got.task_sigma_min, expected.task_sigma_min);
      EXPECT_EQ(got.task_damping_squared, expected.task_damping_squared);
      EXPECT_EQ(got.stacked_sigma_min, expected.stacked_sigma_min);
      EXPECT_EQ(got.p_min_eigenvalue, expected.p_min_eigenvalue);
    }
    const Srmtp other = make(specs, mode, link);
    SrmtpDiagnostics diag;
    EXPECT_THROW(other.diagnose(work, diag), std::invalid_argument);
  }
}

TEST_F(SrmtpFastPath, EqualsTheExplicitPathFromFullRankToRankDeficientStacks) {
  using F = PositionErrorFrame;
  using O = OrientationJacobian;
  // A point on the centre link at distance h: its position rows are v - h [e]x omega, so the
  // stack [pose; point] loses rank as h -> 0 (conditioned ~1/h).
  for (double h : {0.3, 1e-3, 1e-5, 1e-13, 0.0}) {
    for (NullSpaceMode mode : {NullSpaceMode::kPerLevel, NullSpaceMode::kStacked})
      for (int coordinate_link : {kCentre, -1}) {
        SCOPED_TRACE("h " + std::to_string(h) + " mode " + std::to_string(static_cast<int>(mode)) +
                     " coordinates " + std::to_string(coordinate_link));
        const bool per_level = mode == NullSpaceMode::kPerLevel;
        const std::vector<TaskSpec> specs = {
            taskSpec("pose", TaskType::kLinkPose, kCentre, {}, F::kLink, O::kBodyRates, 1),
            taskSpec("point", TaskType::kLinkPosition, kCentre, {}, F::kInertial, O::kBodyRates,
                     per_level ? 1 : 2, Vec3(0.0, h, 0.0)),
            taskSpec("front", TaskType::kLinkOrientation, kFront, {1, 2}, F::kLink, O::kAnalytic,
                     per_level ? 2 : 3),
            taskSpec("back", TaskType::kLinkPosition, kBack, {0, 2}, F::kInertial, O::kBodyRates,
                     per_level ? 2 : 4, Vec3(0.1, 0.0, 0.0)),
            jointTask({3, 7}, per_level ? 3 : 5)};
        const Srmtp srmtp = make(specs, mode, coordinate_link);
        SrmtpWorkspace work(srmtp);
        for (int trial = 0; trial < 3; ++trial) {
          const Configuration c = trial == 0 ? Configuration::zero(model_)
                                             : randomConfiguration(model_, rng_, 1.0);
          EXPECT_GT(expectFastEqualsExplicit(srmtp, work, specs, c), 1e-3);
        }
      }
  }
}

// The damping of a three-row task decided around its threshold: the bound from the Cholesky
// factor clears eps only with margin, the eigenvalues decide in between; damped and undamped
// alike equal the explicit path (which always takes sigma_min from the eigenvalues).
TEST_F(SrmtpFastPath, DampingAroundTheThresholdEqualsTheExplicitPath) {
  using F = PositionErrorFrame;
  using O = OrientationJacobian;
  const std::vector<TaskSpec> specs = {
      taskSpec("point", TaskType::kLinkPosition, kFront, {}, F::kInertial, O::kBodyRates, 1,
               Vec3(0.2, 0.0, 0.0)),
      taskSpec("rpy", TaskType::kLinkOrientation, kBack, {}, F::kLink, O::kAnalytic, 2),
      jointTask({0, 1, 2, 3, 4, 5, 6, 7}, 3)};
  for (int trial = 0; trial < 4; ++trial) {
    const Configuration c =
        trial == 0 ? Configuration::zero(model_) : randomConfiguration(model_, rng_, 1.0);
    updateKinematics(model_, ws_, c);
    // sigma_min of the first task in model coordinates.
    const Task first(model_, specs[0]);
    MatX J(3, model_.numVelocities()), scratch(6, model_.numVelocities());
    first.jacobian(model_, ws_, J, scratch);
    const double sigma = Eigen::JacobiSVD<MatX>(J).singularValues().minCoeff();
    for (double ratio : {0.2, 0.7, 0.99, 1.0, 1.01, 1.5, 5.0}) {
      SCOPED_TRACE("eps / sigma_min " + std::to_string(ratio));
      for (double lambda_max : {0.1, 0.0}) {
        const Srmtp srmtp = make(specs, NullSpaceMode::kStacked, -1, ratio * sigma, lambda_max);
        SrmtpWorkspace work(srmtp);
        expectFastEqualsExplicit(srmtp, work, specs, c);
      }
    }
  }
}

// Selection tasks (the centre pose in centre-link coordinates, joint tasks) and a level under
// them: the closed forms where these settings leave them undamped (eps below 1 / sqrt(m), or the
// eigenvalues' 1 beyond), the general path where the threshold damps them (eps > 1); either
// equals the explicit path, in both modes and both coordinates (model coordinates: the joint
// task alone is a selection).
TEST_F(SrmtpFastPath, SelectionTasksEqualTheExplicitPathUndampedAndDamped) {
  using F = PositionErrorFrame;
  using O = OrientationJacobian;
  for (NullSpaceMode mode : {NullSpaceMode::kPerLevel, NullSpaceMode::kStacked})
    for (int coordinate_link : {kCentre, -1})
      for (double eps : {0.05, 0.45, 0.9, 1.5}) {
        SCOPED_TRACE("mode " + std::to_string(static_cast<int>(mode)) + " coordinates " +
                     std::to_string(coordinate_link) + " eps " + std::to_string(eps));
        const bool per_level = mode == NullSpaceMode::kPerLevel;
        const std::vector<TaskSpec> specs = {
            taskSpec("pose", TaskType::kLinkPose, kCentre, {}, F::kLink, O::kBodyRates, 1),
            jointTask({2, 5}, per_level ? 1 : 2),
            taskSpec("front", TaskType::kLinkOrientation, kFront, {1, 2}, F::kLink,
                     O::kBodyRates, per_level ? 2 : 3),
            taskSpec("back", TaskType::kLinkOrientation, kBack, {1, 2}, F::kLink, O::kBodyRates,
                     per_level ? 2 : 4)};
        const Srmtp srmtp = make(specs, mode, coordinate_link, eps);
        SrmtpWorkspace work(srmtp);
        for (int trial = 0; trial < 3; ++trial) {
          const Configuration c = trial == 0 ? Configuration::zero(model_)
                                             : randomConfiguration(model_, rng_, 1.0);
          EXPECT_GT(expectFastEqualsExplicit(srmtp, work, specs, c), 1e-3);
        }
      }
}

}  // namespace
}  // namespace aiauv::test
