// Thruster allocation of eq. (32) (docs/control.md, "Thruster allocation").
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "aiauv/actuation/allocation.hpp"
#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/plant_state.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/math/damping.hpp"
#include "support/allocation_counter.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

const std::string kTable1 = std::string(AIAUV_SOURCE_DIR) + "/configs/robots/eelume_table1.yaml";

VecX bentAngles() {
  VecX q(8);
  q << 0.3, -0.4, 0.2, 0.5, -0.3, 0.4, 0.2, -0.2;
  return q;
}

class Allocation : public ::testing::Test {
 protected:
  Allocation() : model_(loadRobotModel(kTable1)), ws_(model_) {}

  void setAngles(const VecX& q) {
    Configuration c = Configuration::zero(model_);
    c.joint_angles_rad = q;
    updateKinematics(model_, ws_, c);
    computeActuationMatrix(model_, ws_);
  }
  int nt() const { return model_.numThrusters(); }
  int nj() const { return model_.numJoints(); }
  MatX T() const { return ws_.actuation_matrix.topLeftCorner(6, nt()); }
  double sigmaMin() const {
    const Eigen::JacobiSVD<MatX> svd(T());
    return svd.singularValues()[5];
  }
  /// Inputs within the limits: thrusts in [-30, 30] N (so the minimum-norm thrusts, of no
  /// larger 2-norm, are within 100 N too), joint torques in [-50, 50] Nm.
  VecX feasibleInputs(std::mt19937& rng) const {
    VecX u(model_.numInputs());
    u.head(nt()) = randomVector(rng, nt(), 30.0);
    u.tail(nj()) = randomVector(rng, nj(), 50.0);
    return u;
  }
  static AllocationOptions constant(double q) {
    AllocationOptions o;
    o.mode = AllocationDamping::kConstant;
    o.damping_squared = q;
    return o;
  }
  static AllocationOptions variable(double q_max = 0.02, double threshold = 0.05) {
    AllocationOptions o;
    o.mode = AllocationDamping::kVariable;
    o.damping_squared = q_max;
    o.singular_threshold = threshold;
    return o;
  }

  RobotModel model_;
  DynamicsWorkspace ws_;
};

// Variable damping with a well-conditioned T (rank 6, sigma_min above the threshold): q = 0 and
// a feasible command is reproduced exactly, without saturation.
TEST_F(Allocation, VariableDampingMeetsFeasibleCommandExactlyWhenFullRank) {
  std::mt19937 rng(31u);
  const double threshold = 0.01;
  ThrusterAllocator alloc(model_, variable(0.02, threshold));
  AllocationResult r = alloc.makeResult();
  int poses = 0;
  for (int n = 0; n < 12; ++n) {
    setAngles(n == 0 ? bentAngles() : randomVector(rng, 8, 0.8));
    if (sigmaMin() <= 1.1 * threshold) continue;
    ++poses;
    for (int m = 0; m < 5; ++m) {
      const VecX u = feasibleInputs(rng);
      const VecX tau = ws_.actuation_matrix * u;
      alloc.allocate(model_, ws_, tau, r);
      EXPECT_EQ(r.damping_squared, 0.0);
      EXPECT_NEAR(r.min_singular_value, sigmaMin(), 1e-8);
      EXPECT_MATRIX_NEAR(r.u, r.u_command, 0.0);  // nothing saturated
      EXPECT_MATRIX_NEAR(r.tau_achievable, tau, 1e-9);
      EXPECT_MATRIX_NEAR(r.tau_applied, tau, 1e-9);
      // Minimum-norm thrusts: no larger than those that generated the command.
      EXPECT_LE(r.u.head(nt()).norm(), u.head(nt()).norm() + 1e-9);
    }
  }
  EXPECT_GE(poses, 8);
}

// Below the threshold the variable factor grows smoothly to q_max (reached at rank loss).
TEST_F(Allocation, VariableDampingFactor) {
  const double q_max = 0.02, threshold = 0.05;
  ThrusterAllocator alloc(model_, variable(q_max, threshold));
  AllocationResult r = alloc.makeResult();
  const VecX tau = VecX::Zero(model_.numVelocities());
  setAngles(bentAngles());
  const double s = sigmaMin();
  ASSERT_LT(s, threshold);
  alloc.allocate(model_, ws_, tau, r);
  EXPECT_NEAR(r.damping_squared, q_max * (1.0 - (s / threshold) * (s / threshold)), 1e-10);
  // The law of math/damping.hpp with lambda_max^2 = q_max, to the bit.
  EXPECT_EQ(r.damping_squared, q_max * dampingFraction(r.min_singular_value, threshold));
  EXPECT_GT(r.damping_squared, 0.0);
  EXPECT_LT(r.damping_squared, q_max);
  setAngles(VecX::Zero(8));
  alloc.allocate(model_, ws_, tau, r);
  EXPECT_NEAR(r.min_singular_value, 0.0, 1e-7);
  EXPECT_NEAR(r.damping_squared, q_max, 1e-12);
}

// Straight robot: T has rank 5 and its roll row is zero, so roll cannot be produced; the gap is
// the whole roll command, and the other components are still met closely.
TEST_F(Allocation, StraightRobotCannotProduceRoll) {
  setAngles(VecX::Zero(8));
  ASSERT_EQ(thrusterMatrixRank(model_, ws_), 5);
  std::mt19937 rng(32u);
  for (const AllocationOptions& opt : {constant(0.02), variable(), constant(1e-6)}) {
    ThrusterAllocator alloc(model_, opt);
    AllocationResult r = alloc.makeResult();
    for (int m = 0; m < 5; ++m) {
      VecX tau = ws_.actuation_matrix * feasibleInputs(rng);
      const double roll = 5.0 + m;
      tau[3] += roll;
      alloc.allocate(model_, ws_, tau, r);
      const VecX gap = r.tau_applied - tau;
      EXPECT_NEAR(gap[3], -roll, 1e-9);
      EXPECT_MATRIX_NEAR(r.u, r.u_command, 0.0);
      // Joint part exactly; the other body components within q-dependent tolerance.
      EXPECT_LE(gap.tail(nj()).cwiseAbs().maxCoeff(), 1e-9);
      VecX others = gap.head(6);
      others[3] = 0.0;
      const double scale = tau.head(6).norm();
      const double tol = opt.damping_squared < 1e-3 ? 1e-4 : 0.02;
      EXPECT_LE(others.cwiseAbs().maxCoeff(), tol * scale) << "q " << opt.damping_squared << "\n"
                                                           << gap.transpose();
    }
  }
}

// Constant damping on a full-rank T: a small, non-zero gap for q = 0.02 that shrinks
// monotonically with q (to the exact solution at q = 0).
TEST_F(Allocation, ConstantDampingGapShrinksWithQ) {
  std::mt19937 rng(33u);
  setAngles(bentAngles());
  ASSERT_EQ(thrusterMatrixRank(model_, ws_), 6);
  for (int m = 0; m < 5; ++m) {
    const VecX tau = ws_.actuation_matrix * feasibleInputs(rng);
    const double scale = tau.head(6).norm();
    double previous = std::numeric_limits<double>::infinity();
    for (double q : {0.02, 2e-3, 2e-4, 2e-5, 0.0}) {
      ThrusterAllocator alloc(model_, constant(q));
      AllocationResult r = alloc.makeResult();
      alloc.allocate(model_, ws_, tau, r);
      EXPECT_EQ(r.damping_squared, q);
      const VecX gap = r.tau_applied - tau;
      EXPECT_LE(gap.tail(nj()).cwiseAbs().maxCoeff(), 1e-9);  // joints are always met
      const double g = gap.norm();
      if (q == 0.02) {
        EXPECT_GT(g, 1e-4 * scale);
        EXPECT_LT(g, 0.05 * scale);
      }
      if (q > 0.0) {
        EXPECT_LT(g, previous) << "q " << q;
      } else {
        EXPECT_LE(g, 1e-8 * std::max(1.0, scale));
      }
      previous = g;
    }
  }
}

// Random large commands with joint-torque limits on some joints: no input exceeds its limit,
// the applied force is B u, and the commanded inputs did exceed the limits.
TEST_F(Allocation, SaturationNeverExceedsALimit) {
  RobotDescription d = loadRobotDescription(kTable1);
  int limited = 0;
  for (LinkDescription& link : d.links) {
    if (link.name == "link2" || link.name == "link5" || link.name == "link8") {
      link.joint.torque_limit_nm = 20.0;
      ++limited;
    }
  }
  ASSERT_EQ(limited, 3);
  const RobotModel model(d);
  DynamicsWorkspace ws(model);
  const int k = model.numThrusters(), n = model.numJoints();
  int limited_joints = 0;
  for (int j = 0; j < n; ++j)
    limited_joints += model.joint(j).torque_limit_nm > 0.0 ? 1 : 0;
  ASSERT_EQ(limited_joints, 3);
  std::mt19937 rng(34u);
  int thrust_saturations = 0, torque_saturations = 0;
  for (const AllocationOptions& opt : {constant(0.02), variable()}) {
    ThrusterAllocator alloc(model, opt);
    AllocationResult r = alloc.makeResult();
    for (int m = 0; m < 200; ++m) {
      updateKinematics(model, ws, randomConfiguration(model, rng));
      computeActuationMatrix(model, ws);
      const VecX tau = randomVector(rng, model.numVelocities(), m % 2 == 0 ? 1e4 : 300.0);
      alloc.allocate(model, ws, tau, r);
      for (int i = 0; i < k; ++i) {
        const double limit = model.thruster(i).max_thrust_n;
        EXPECT_LE(std::abs(r.u[i]), limit);
        if (std::abs(r.u_command[i]) > limit) {
          ++thrust_saturations;
          EXPECT_EQ(std::abs(r.u[i]), limit);
        } else {
          EXPECT_EQ(r.u[i], r.u_command[i]);
        }
      }
      for (int j = 0; j < n; ++j) {
        const double limit = model.joint(j).torque_limit_nm;
        const double v = r.u[k + j];
        if (limit > 0.0) {
          EXPECT_LE(std::abs(v), limit);
          if (std::abs(r.u_command[k + j]) > limit) ++torque_saturations;
        } else {
          EXPECT_EQ(v, r.u_command[k + j]);  // unlimited joints pass through
        }
      }
      EXPECT_MATRIX_NEAR(r.tau_applied, ws.actuation_matrix * r.u, 1e-12);
      EXPECT_MATRIX_NEAR(r.tau_achievable, ws.actuation_matrix * r.u_command, 1e-12);
    }
  }
  EXPECT_GT(thrust_saturations, 100);
  EXPECT_GT(torque_saturations, 100);
}

// Before saturation: f = T^T (T T^T + q I)^-1 tau_b (checked with an LU inverse) and
// u_q = tau_q - T_q f.
TEST_F(Allocation, JointTorquesAreTheRemainingGeneralizedForce) {
  std::mt19937 rng(35u);
  for (const AllocationOptions& opt : {constant(0.02), constant(0.5), variable()}) {
    ThrusterAllocator alloc(model_, opt);
    AllocationResult r = alloc.makeResult();
    for (int m = 0; m < 10; ++m) {
      setAngles(m == 0 ? VecX::Zero(8) : randomVector(rng, 8, 1.0));
      const VecX tau = randomVector(rng, model_.numVelocities(), 200.0);
      alloc.allocate(model_, ws_, tau, r);
      const MatX Tm = T();
      const MatX Tq = ws_.actuation_matrix.bottomLeftCorner(nj(), nt());
      const MatX gram = Tm * Tm.transpose() + r.damping_squared * MatX::Identity(6, 6);
      const VecX f = Tm.transpose() * gram.partialPivLu().solve(VecX(tau.head(6)));
      EXPECT_MATRIX_NEAR(r.u_command.head(nt()), f, 1e-9);
      const VecX uq = tau.tail(nj()) - Tq * r.u_command.head(nt());
      EXPECT_MATRIX_NEAR(r.u_command.tail(nj()), uq, 1e-12);
      EXPECT_MATRIX_NEAR(r.tau_achievable.tail(nj()), tau.tail(nj()), 1e-9);
    }
  }
}

TEST_F(Allocation, ZeroCommandGivesZero) {
  std::mt19937 rng(36u);
  for (const AllocationOptions& opt : {constant(0.02), variable(), constant(0.0)}) {
    ThrusterAllocator alloc(model_, opt);
    AllocationResult r = alloc.makeResult();
    setAngles(opt.damping_squared == 0.0 ? bentAngles() : VecX::Zero(8));
    alloc.allocate(model_, ws_, VecX::Zero(model_.numVelocities()), r);
    EXPECT_TRUE(r.u_command.isZero(0.0)) << r.u_command.transpose();
    EXPECT_TRUE(r.u.isZero(0.0));
    EXPECT_TRUE(r.tau_achievable.isZero(0.0));
    EXPECT_TRUE(r.tau_applied.isZero(0.0));
  }
}

TEST_F(Allocation, DoesNotAllocateAfterConstruction) {
  AIAUV_SKIP_IF_ASAN();
  std::mt19937 rng(37u);
  setAngles(bentAngles());
  const VecX tau = randomVector(rng, model_.numVelocities(), 500.0);
  for (const AllocationOptions& opt : {constant(0.02), variable()}) {
    ThrusterAllocator alloc(model_, opt);
    AllocationResult r = alloc.makeResult();
    alloc.allocate(model_, ws_, tau, r);  // warm-up
    const AllocationCounts c = countAllocations([&] { alloc.allocate(model_, ws_, tau, r); });
    EXPECT_EQ(c.news, 0);
    EXPECT_EQ(c.mallocs, 0);
  }
}

// The fixed-size path (lower-triangle Gram from B's columns, unpivoted 6 x 6 LDL^T, f and u_q
// column by column) against eq. (32) written out with Eigen's general products and a
// full-pivoting LU, on random bent configurations and commands; allocateCommand gives
// allocate()'s numbers, and allocate()'s products are B u_command and B u.
TEST_F(Allocation, MatchesTheDenseFormula) {
  std::mt19937 rng(38u);
  for (const AllocationOptions& opt : {constant(0.02), variable(0.02, 0.5), constant(0.0)}) {
    ThrusterAllocator alloc(model_, opt);
    AllocationResult r = alloc.makeResult(), c = alloc.makeResult();
    for (int m = 0; m < 20; ++m) {
      setAngles(randomVector(rng, nj(), 0.8));
      const VecX tau = randomVector(rng, model_.numVelocities(), 300.0);
      alloc.allocate(model_, ws_, tau, r);
      const MatX T_ = T();
      const MatX gram = T_ * T_.transpose() + r.damping_squared * MatX::Identity(6, 6);
      const VecX f = T_.transpose() * gram.fullPivLu().solve(VecX(tau.head(6)));
      const VecX uq = tau.tail(nj()) - ws_.actuation_matrix.bottomLeftCorner(nj(), nt()) * f;
      const double scale = 1.0 + r.u_command.cwiseAbs().maxCoeff();
      // Two solves of the Gram differ by ~eps cond(Gram) (large for lambda^2 = 0 near a
      // singular T).
      const Eigen::JacobiSVD<MatX> svd(gram);
      const double cond = svd.singularValues()[0] / svd.singularValues()[5];
      const double tol = std::max(1e-12, 1e-15 * cond) * scale;
      EXPECT_LE((r.u_command.head(nt()) - f).cwiseAbs().maxCoeff(), tol) << "cond " << cond;
      EXPECT_LE((r.u_command.tail(nj()) - uq).cwiseAbs().maxCoeff(), tol) << "cond " << cond;
      const VecX achievable = ws_.actuation_matrix * r.u_command;
      const VecX applied = ws_.actuation_matrix * r.u;
      EXPECT_LE((r.tau_achievable - achievable).cwiseAbs().maxCoeff(), 1e-13 * scale);
      EXPECT_LE((r.tau_applied - applied).cwiseAbs().maxCoeff(), 1e-13 * scale);
      alloc.allocateCommand(ws_, tau, c);
      EXPECT_MATRIX_NEAR(c.u_command, r.u_command, 0.0);
      EXPECT_EQ(c.damping_squared, r.damping_squared);
    }
  }
}

// lambda^2 = 0 on the straight robot (rank-5 T): the Gram is singular, the unpivoted LDL^T
// meets a zero pivot and the allocation falls back to the pivoted LDL^T; the result is finite
// and meets the five producible components.
TEST_F(Allocation, UndampedRankDeficientFallsBackToPivotedSolve) {
  setAngles(VecX::Zero(8));
  ASSERT_EQ(thrusterMatrixRank(model_, ws_), 5);
  std::mt19937 rng(39u);
  ThrusterAllocator alloc(model_, constant(0.0));
  AllocationResult r = alloc.makeResult();
  const VecX tau = ws_.actuation_matrix * feasibleInputs(rng);
  alloc.allocate(model_, ws_, tau, r);
  ASSERT_TRUE(r.u_command.allFinite()) << r.u_command.transpose();
  const VecX gap = r.tau_achievable - tau;
  EXPECT_LE(gap.cwiseAbs().maxCoeff(), 1e-6 * tau.norm()) << gap.transpose();
}

TEST_F(Allocation, RejectsBadOptions) {
  EXPECT_THROW(ThrusterAllocator(model_, constant(-0.1)), std::invalid_argument);
  EXPECT_THROW(ThrusterAllocator(model_, constant(std::numeric_limits<double>::quiet_NaN())),
               std::invalid_argument);
  EXPECT_THROW(ThrusterAllocator(model_, variable(0.02, 0.0)), std::invalid_argument);
  EXPECT_NO_THROW(ThrusterAllocator(model_, constant(0.0)));
  ThrusterAllocator alloc(model_);
  AllocationResult r = alloc.makeResult();
  setAngles(VecX::Zero(8));
  EXPECT_THROW(alloc.allocate(model_, ws_, VecX::Zero(5), r), std::invalid_argument);
}

}  // namespace
}  // namespace aiauv::test
