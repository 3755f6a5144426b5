// Robots out of any fluid (hydrodynamic_model none, density 0): a free-floating space robot
// conserves its linear and angular momentum about a fixed point exactly (to RK4 accuracy) with
// no actuation and with internal joint torques only, and a body under gravity alone falls
// freely with its joints at rest, whatever its shape.
#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"
#include "support/jacobian_sum_reference.hpp"
#include "support/momentum.hpp"
#include "support/plant_rk4.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {


struct MomentumDrift {
  double linear = 0.0, angular = 0.0;
  std::string text() const {
    std::ostringstream os;
    os << std::scientific << linear << " / " << angular;
    return os.str();
  }
};

/// Integrates 2 s with constant generalized force tau and returns the largest relative change
/// of the momentum.
MomentumDrift integrateMomentum(const RobotModel& model, const VecX& x0, const VecX& tau) {
  Rk4 rk4(model);
  VecX x = x0;
  const Vec6 h0 = worldMomentum(model, x);
  const double p_scale = h0.head<3>().norm(), l_scale = h0.tail<3>().norm() + 5.0 * p_scale;
  EXPECT_GT(p_scale, 0.0);
  MomentumDrift worst;
  for (int k = 1; k <= 2000; ++k) {
    rk4.step(x, tau, 1e-3);
    if (k % 50 == 0) {
      const Vec6 h = worldMomentum(model, x);
      worst.linear = std::max(worst.linear, (h - h0).head<3>().norm() / p_scale);
      worst.angular = std::max(worst.angular, (h - h0).tail<3>().norm() / l_scale);
    }
  }
  // The arms really moved relative to the base.
  EXPECT_GT((unpacked(model, x).config.joint_angles_rad - unpacked(model, x0).config.joint_angles_rad)
                .norm(),
            0.05);
  return worst;
}

class DynamicsVacuum : public ::testing::TestWithParam<RobotCase> {};

TEST_P(DynamicsVacuum, MomentumIsConservedWithoutActuation) {
  const RobotModel model(GetParam().make());
  std::mt19937 rng(51u);
  const VecX x0 = packed(model, randomState(model, rng, 0.8));
  const MomentumDrift d = integrateMomentum(model, x0, VecX::Zero(model.numVelocities()));
  RecordProperty("relative_momentum_drift", d.text());
  EXPECT_LE(d.linear, 1e-9);
  EXPECT_LE(d.angular, 1e-9);
}

TEST_P(DynamicsVacuum, MomentumIsConservedWithInternalJointTorquesOnly) {
  const RobotModel model(GetParam().make());
  std::mt19937 rng(52u);
  const VecX x0 = packed(model, randomState(model, rng, 0.3));
  // Joint torques only [N m], about 2 rad/s^2 on each joint's free-floating inertia: the
  // diagonal of the Schur complement M_qq - M_qb M_bb^-1 M_bq (the same for every base link).
  DynamicsWorkspace ws(model);
  updateKinematics(model, ws, unpacked(model, x0).config);
  computeMassMatrix(model, ws);
  const int n = model.numJoints();
  const MatX& M = ws.mass_matrix;
  const MatX free_floating =
      M.bottomRightCorner(n, n) -
      M.bottomLeftCorner(n, 6) * M.topLeftCorner(6, 6).ldlt().solve(M.topRightCorner(6, n));
  VecX tau = VecX::Zero(model.numVelocities());
  tau.tail(n) = randomVector(rng, n, 2.0).cwiseProduct(free_floating.diagonal());
  const MomentumDrift d = integrateMomentum(model, x0, tau);
  RecordProperty("relative_momentum_drift", d.text());
  EXPECT_LE(d.linear, 1e-9);
  EXPECT_LE(d.angular, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    Dynamics, DynamicsVacuum,
    ::testing::Values(RobotCase{"SpaceRobot", [] { return spaceRobot(); }},
                      RobotCase{"SpaceRobotArmBase", [] { return withBaseLink(spaceRobot(), "left2"); }},
                      RobotCase{"AerialWithoutGravity",
                                [] {
                                  RobotDescription d = aerialManipulator();
                                  d.fluid.gravity_m_s2 = 0.0;
                                  return d;
                                }}),
    RobotCaseName());

TEST(DynamicsVacuumGravity, EveryBodyFallsFreelyAndTheJointsStayAtRest) {
  // Uniform gravity and no fluid: every link accelerates at g, so the base's body acceleration
  // is R^T g and no joint accelerates, for any shape of the arm.
  for (const std::string& base : {std::string(), std::string("arm2")}) {
    const RobotModel model(withBaseLink(aerialManipulator(), base));
    DynamicsWorkspace ws(model);
    std::mt19937 rng(53u);
    for (int n = 0; n < 5; ++n) {
      PlantState s = PlantState::zero(model);
      s.config = randomConfiguration(model, rng);
      VecX zeta_dot(model.numVelocities());
      forwardDynamics(model, ws, s, VecX::Zero(model.numVelocities()), zeta_dot);
      const Mat3 R = ws.T_world_link[static_cast<std::size_t>(model.baseLink())].R;
      Vec6 expected = Vec6::Zero();
      expected.head<3>() = R.transpose() * model.gravityWorld();
      // Round-off relative to g (the Cholesky solve of a 2 kg body with 0.1 kg links).
      EXPECT_MATRIX_NEAR(zeta_dot.head<6>(), expected, 1e-12) << "base " << base;
      EXPECT_LE(zeta_dot.tail(model.numJoints()).cwiseAbs().maxCoeff(), 1e-12 * 9.81 * 10.0);
      // The restoring term is the weight alone: sum of g_i is m_total g in the world frame.
      computeRestoringForce(model, ws);
      double mass = 0.0;
      for (const LinkModel& l : model.links())
        mass += l.mass_kg;
      EXPECT_MATRIX_NEAR(Vec3(R * ws.restoring_force.head<3>()), Vec3(-mass * model.gravityWorld()),
                         1e-12);
    }
  }
}

}  // namespace
}  // namespace aiauv::test
