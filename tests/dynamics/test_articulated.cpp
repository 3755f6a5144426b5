// The articulated-body algorithm (forward dynamics without M) against CRBA + Cholesky and
// against the equations of motion themselves, on every test robot (chains, trees, hulls,
// currents, robots out of any fluid).
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "aiauv/dynamics/articulated_body.hpp"
#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"
#include "support/same_bits.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

constexpr int kSamples = 8;

class ArticulatedBody : public ::testing::TestWithParam<RobotCase> {
 protected:
  ArticulatedBody() : model_(GetParam().make()), ws_(model_) {}

  /// Random state and generalized force; every other sample far from rest (fast motion, large
  /// joint angles), one at the straight configuration.
  PlantState sample(int n, VecX& tau) {
    PlantState s = randomState(model_, rng_, n % 2 == 0 ? 1.0 : 4.0);
    if (n == 0) s.config.joint_angles_rad.setZero();
    tau = randomVector(rng_, model_.numVelocities(), n % 3 == 0 ? 1.0 : 50.0);
    return s;
  }

  /// sample(n, tau) with its kinematics and velocities already in ws_.
  PlantState sampleWithVelocities(int n, VecX& tau) {
    PlantState s = sample(n, tau);
    updateKinematics(model_, ws_, s.config);
    updateVelocities(model_, ws_, s.zeta);
    return s;
  }

  RobotModel model_;
  DynamicsWorkspace ws_;
  std::mt19937 rng_{777u};
};

TEST_P(ArticulatedBody, MatchesCompositeRigidBodyAndCholesky) {
  const int nv = model_.numVelocities();
  VecX tau(nv), zeta_dot_aba(nv), zeta_dot_crba(nv);
  for (int n = 0; n < kSamples; ++n) {
    const PlantState s = sampleWithVelocities(n, tau);
    articulatedBodyForwardDynamics(model_, ws_, tau, zeta_dot_aba);
    computeMassMatrix(model_, ws_);
    computeNonlinearForce(model_, ws_);
    forwardDynamicsFromTerms(ws_, tau, zeta_dot_crba);
    EXPECT_MATRIX_NEAR(zeta_dot_aba, zeta_dot_crba, 1e-12) << "sample " << n;
  }
}

// M zeta_dot + n = tau with M and n of the CRBA and the RNEA-style pass: a residual test that
// does not depend on the conditioning of M.
TEST_P(ArticulatedBody, SatisfiesTheEquationsOfMotion) {
  const int nv = model_.numVelocities();
  VecX tau(nv), zeta_dot(nv);
  for (int n = 0; n < kSamples; ++n) {
    const PlantState s = sampleWithVelocities(n, tau);
    articulatedBodyForwardDynamics(model_, ws_, tau, zeta_dot);
    computeMassMatrix(model_, ws_);
    computeNonlinearForce(model_, ws_);
    const VecX lhs = ws_.mass_matrix * zeta_dot + ws_.nonlinear_force;
    const double scale = tau.cwiseAbs().maxCoeff() + ws_.nonlinear_force.cwiseAbs().maxCoeff() +
                         (ws_.mass_matrix.cwiseAbs() * zeta_dot.cwiseAbs()).maxCoeff();
    EXPECT_LE((lhs - tau).cwiseAbs().maxCoeff(), 1e-14 * scale) << "sample " << n;
  }
}

// forwardDynamics is the articulated-body path and inverts inverse dynamics (RNEA).
TEST_P(ArticulatedBody, ForwardDynamicsInvertsInverseDynamics) {
  const int nv = model_.numVelocities();
  VecX tau(nv), zeta_dot(nv);
  for (int n = 0; n < kSamples; ++n) {
    VecX unused;
    const PlantState s = sample(n, unused);
    const VecX zeta_dot_in = randomVector(rng_, nv, 3.0);
    updateKinematics(model_, ws_, s.config);
    updateVelocities(model_, ws_, s.zeta);
    inverseDynamics(model_, ws_, zeta_dot_in, tau);
    forwardDynamics(model_, ws_, s, tau, zeta_dot);
    // As DynamicsProperties: 1e-10 (the arm-tip bases are ill-conditioned, ~1e-11 seen).
    EXPECT_MATRIX_NEAR(zeta_dot, zeta_dot_in, 1e-10) << "sample " << n;
  }
}

// RNEA (inverseDynamicsWithBias, feedback linearisation's path) is M a + n with M by CRBA and
// n by the projection of the same bias link wrenches, to rounding relative to the terms' scale.
TEST_P(ArticulatedBody, InverseDynamicsEqualsMassMatrixTimesAccelerationPlusN) {
  const int nv = model_.numVelocities();
  VecX unused, tau(nv);
  for (int n = 0; n < kSamples; ++n) {
    const PlantState s = sample(n, unused);
    const VecX a = randomVector(rng_, nv, n % 2 == 0 ? 1.0 : 20.0);
    updateKinematics(model_, ws_, s.config);
    updateVelocities(model_, ws_, s.zeta);
    computeMassMatrix(model_, ws_);
    computeNonlinearForce(model_, ws_);
    const VecX expected = ws_.mass_matrix * a + ws_.nonlinear_force;
    computeNonlinearLinkWrenches(model_, ws_);
    inverseDynamicsWithBias(model_, ws_, a, tau);
    const double scale = ws_.nonlinear_force.cwiseAbs().maxCoeff() +
                         (ws_.mass_matrix.cwiseAbs() * a.cwiseAbs()).maxCoeff();
    EXPECT_LE((tau - expected).cwiseAbs().maxCoeff(), 1e-14 * scale) << "sample " << n;
    // inverseDynamics (which computes the bias wrenches itself) is the same arithmetic.
    VecX tau_full(nv);
    inverseDynamics(model_, ws_, a, tau_full);
    EXPECT_EQ(tau_full, tau) << "sample " << n;
  }
}

// The plant reuses the bias link wrenches a controller's inverse dynamics computed (the
// workspace loan): the inverse dynamics leaves them as they were, so ABA from them is ABA to
// the bit; and the restoring link wrenches of computeRestoringForce are the ones
// computeNonlinearLinkWrenches would compute.
TEST_P(ArticulatedBody, ReusedLinkWrenchesGiveTheSameForwardDynamics) {
  const int nv = model_.numVelocities();
  VecX tau(nv), expected(nv), reused(nv), tau_id(nv);
  for (int n = 0; n < kSamples; ++n) {
    const PlantState s = sampleWithVelocities(n, tau);
    articulatedBodyForwardDynamics(model_, ws_, tau, expected);
    computeNonlinearLinkWrenches(model_, ws_);
    inverseDynamicsWithBias(model_, ws_, randomVector(rng_, nv, 1.0), tau_id);
    articulatedBodyForwardDynamicsWithBias(model_, ws_, tau, reused);
    EXPECT_EQ(reused, expected) << "sample " << n;
    computeRestoringForce(model_, ws_);
    ASSERT_TRUE(ws_.isCurrent(Stage::kRestoringWrenches));  // reused by the bias pass
    computeNonlinearLinkWrenches(model_, ws_);
    articulatedBodyForwardDynamicsWithBias(model_, ws_, tau, reused);
    EXPECT_EQ(reused, expected) << "sample " << n;
  }
}

// The bias pass adds each link's restoring wrench entry by entry from scalars (no Vec6
// temporary); computeRestoringForce forms it as a Vec6. Both give the same bias link
// wrenches, bit for bit.
TEST_P(ArticulatedBody, RestoringAddedInPlaceEqualsTheRestoringLinkWrenches) {
  VecX tau(model_.numVelocities());
  for (int n = 0; n < kSamples; ++n) {
    sampleWithVelocities(n, tau);
    ASSERT_FALSE(ws_.isCurrent(Stage::kRestoringWrenches));  // a new configuration
    computeNonlinearLinkWrenches(model_, ws_);
    const std::vector<Vec6> in_place = ws_.bias_link_wrench;
    computeRestoringForce(model_, ws_);
    ASSERT_TRUE(ws_.isCurrent(Stage::kRestoringWrenches));
    computeNonlinearLinkWrenches(model_, ws_);
    for (int i = 0; i < model_.numLinks(); ++i)
      for (int k = 0; k < 6; ++k)
        EXPECT_EQ(in_place[i][k], ws_.bias_link_wrench[i][k]) << "sample " << n << " link " << i;
  }
}

// ABA's forward pass forms each link's acceleration in registers from packet pairs (no
// store-forwarding stalls). Replayed from the backward pass's results the plain way (general
// twistToChild, the joint's term added in place), it gives the same link accelerations and
// joint accelerations to the bit.
TEST_P(ArticulatedBody, ForwardPassEqualsTheInPlaceRecursionBitForBit) {
  const int nv = model_.numVelocities();
  VecX tau(nv), zeta_dot(nv);
  for (int n = 0; n < kSamples; ++n) {
    sampleWithVelocities(n, tau);
    articulatedBodyForwardDynamics(model_, ws_, tau, zeta_dot);
    std::vector<Vec6> a(model_.numLinks(), Vec6::Zero());
    a[model_.baseLink()] = ws_.link_accel[model_.baseLink()];
    VecX expected(nv);
    expected.head<6>() = zeta_dot.head<6>();
    for (size_t k = 1; k < model_.tree().size(); ++k) {
      const TreeEdge& e = model_.tree()[k];
      Vec6& a_link = a[e.link];
      a_link = twistToChild(ws_.T_parent_link[e.link], a[e.tree_parent]);
      const double q_ddot = (ws_.articulated_u[e.joint] - ws_.articulated_U[e.joint].dot(a_link)) *
                            ws_.articulated_D_inv[e.joint];
      expected[6 + e.joint] = q_ddot;
      if (e.has_post)
        a_link += q_ddot * e.motion_subspace;
      else
        a_link.tail<3>() += q_ddot * e.motion_subspace.tail<3>();
    }
    for (int j = 0; j < nv; ++j) EXPECT_EQ(zeta_dot[j], expected[j]) << "sample " << n;
    for (int i = 0; i < model_.numLinks(); ++i)
      for (int r = 0; r < 6; ++r)
        EXPECT_EQ(ws_.link_accel[i][r], a[i][r]) << "sample " << n << " link " << i;
  }
}

// updateVelocities forms each link's twist and velocity-product acceleration as values in
// packet pairs; the plain in-place recursion gives them to the bit.
TEST_P(ArticulatedBody, VelocitiesEqualTheInPlaceRecursionBitForBit) {
  VecX tau;
  for (int n = 0; n < kSamples; ++n) {
    const PlantState s = sampleWithVelocities(n, tau);
    const int base = model_.baseLink();
    std::vector<Vec6> nu(model_.numLinks(), Vec6::Zero()), bias(model_.numLinks(), Vec6::Zero());
    nu[base] = s.zeta.head<6>();
    for (size_t k = 1; k < model_.tree().size(); ++k) {
      const TreeEdge& e = model_.tree()[k];
      const Transform& T = ws_.T_parent_link[e.link];
      nu[e.link] = twistToChild(T, nu[e.tree_parent]);
      bias[e.link] = twistToChild(T, bias[e.tree_parent]);
      const Vec6 joint_twist = e.motion_subspace * s.zeta[6 + e.joint];
      if (e.has_post) {
        nu[e.link] += joint_twist;
        bias[e.link] += motionCross(nu[e.link], joint_twist);
      } else {
        const Vec3 w_joint = joint_twist.tail<3>();
        nu[e.link].tail<3>() += w_joint;
        bias[e.link].head<3>() += nu[e.link].head<3>().cross(w_joint);
        bias[e.link].tail<3>() += nu[e.link].tail<3>().cross(w_joint);
      }
    }
    for (int i = 0; i < model_.numLinks(); ++i)
      for (int r = 0; r < 6; ++r) {
        EXPECT_EQ(ws_.nu_link[i][r], nu[i][r]) << "sample " << n << " link " << i;
        EXPECT_EQ(ws_.nu_dot_bias_link[i][r], bias[i][r]) << "sample " << n << " link " << i;
      }
  }
}

// As CRBA + Cholesky does: M depends on the joint angles only, so a NaN angle must throw.
TEST_P(ArticulatedBody, NonFiniteJointAngleThrows) {
  if (model_.numJoints() == 0) GTEST_SKIP() << "no joints";
  PlantState s = PlantState::zero(model_);
  s.config.joint_angles_rad[0] = std::numeric_limits<double>::quiet_NaN();
  const VecX tau = VecX::Zero(model_.numVelocities());
  VecX zeta_dot(model_.numVelocities());
  EXPECT_THROW(forwardDynamics(model_, ws_, s, tau, zeta_dot), NumericalError);
}

// updateKinematics composes the joints' plane rotations and offsets along x without the
// products with their zeros (TreeEdge::shape): every pose, joint point and axis equals the
// general composition T_world_parent * T_parent_link to the bit (+0 == -0).
TEST_P(ArticulatedBody, ShapedPosesEqualTheGeneralComposition) {
  VecX tau;
  for (int n = 0; n < kSamples; ++n) {
    const PlantState s = sample(n, tau);
    updateKinematics(model_, ws_, s.config);
    for (size_t k = 1; k < model_.tree().size(); ++k) {
      const TreeEdge& e = model_.tree()[k];
      const Transform& T_wp = ws_.T_world_link[e.tree_parent];
      const Transform T_wl = T_wp * ws_.T_parent_link[e.link];
      const Vec3 point = T_wp.apply(e.pre.p);
      const Vec3 axis = T_wp.R * (e.pre.R * e.axis);
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
          EXPECT_TRUE(sameBits(ws_.T_world_link[e.link].R(r, c), T_wl.R(r, c)))
              << "link " << e.link;
        EXPECT_TRUE(sameBits(ws_.T_world_link[e.link].p[r], T_wl.p[r])) << "link " << e.link;
        EXPECT_TRUE(sameBits(ws_.joint_point_world[e.joint][r], point[r])) << "joint " << e.joint;
        EXPECT_TRUE(sameBits(ws_.joint_axis_world[e.joint][r], axis[r])) << "joint " << e.joint;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Dynamics, ArticulatedBody, ::testing::ValuesIn(allRobotCases()),
                         RobotCaseName());

}  // namespace
}  // namespace aiauv::test
