// Closed-form motions of a single neutrally buoyant cylinder (docs/model.md, "Added mass of a
// cylinder", "Kirchhoff and Munk terms").
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/jacobians.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/math/rotation.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

struct CylinderCase {
  double length, radius, ca, alpha;
};

struct CylinderCaseName {
  std::string operator()(const ::testing::TestParamInfo<CylinderCase>& p) const {
    return p.index == 0 ? std::string("Table2") : std::string("Other");
  }
};

class DynamicsClosedForm : public ::testing::TestWithParam<CylinderCase> {
 protected:
  DynamicsClosedForm() : model_(make()), ws_(model_) {}

  static RobotDescription make() {
    const CylinderCase& c = GetParam();
    RobotDescription d = singleCylinder(c.length, c.radius);
    d.hydrodynamics.added_mass_coefficient = c.ca;
    d.hydrodynamics.added_mass_ratio_surge = c.alpha;
    return d;
  }
  double mass() const { return model_.link(0).mass_kg; }
  /// rho pi r^2 l C_a: the cross-flow added mass.
  double crossflowAddedMass() const {
    const CylinderCase& c = GetParam();
    return model_.fluid().density_kg_m3 * M_PI * c.radius * c.radius * c.length * c.ca;
  }
  PlantState restingState(std::mt19937& rng) const {
    PlantState s = PlantState::zero(model_);
    s.config.p_world_base_m = randomVector(rng, 3, 5.0);
    s.config.q_world_base = Quat(rotationFromEulerZYX(randomVector(rng, 3, 3.0)));
    return s;
  }

  RobotModel model_;
  DynamicsWorkspace ws_;
};

TEST_P(DynamicsClosedForm, SurgeForceAlongTheAxis) {
  std::mt19937 rng(1u);
  const double F = 37.0;
  const double expected = F / (mass() + GetParam().alpha * crossflowAddedMass());
  for (int n = 0; n < 3; ++n) {
    const PlantState s = restingState(rng);
    VecX tau = VecX::Zero(6), zeta_dot(6);
    tau[0] = F;
    forwardDynamics(model_, ws_, s, tau, zeta_dot);
    VecX expected_zeta_dot = VecX::Zero(6);
    expected_zeta_dot[0] = expected;
    EXPECT_MATRIX_NEAR(zeta_dot, expected_zeta_dot, 1e-12);
  }
}

TEST_P(DynamicsClosedForm, SurgeForceFromRestGivesUniformAcceleration) {
  // Along the axis, no drag: u(t) = a t, x(t) = a t^2 / 2 exactly (the Munk moment vanishes
  // for a pure surge velocity). Euler on zeta is exact for a constant acceleration, and the
  // trapezoidal position update is exact for a linear velocity.
  RobotDescription d = withoutDrag(make());
  const RobotModel model(d);
  DynamicsWorkspace ws(model);
  const double F = 20.0;
  const double a = F / (mass() + GetParam().alpha * crossflowAddedMass());
  PlantState s = PlantState::zero(model);
  s.config.q_world_base = Quat(rotationFromEulerZYX(Vec3(0.3, -0.2, 1.0)));
  const Mat3 R = s.config.q_world_base.toRotationMatrix();
  VecX tau = VecX::Zero(6), zeta_dot(6);
  tau[0] = F;
  const double h = 0.01;
  for (int k = 0; k < 100; ++k) {
    forwardDynamics(model, ws, s, tau, zeta_dot);
    const VecX zeta_old = s.zeta;
    s.zeta += h * zeta_dot;
    s.config = integrateConfiguration(s.config, VecX(0.5 * (zeta_old + s.zeta)), h);
  }
  EXPECT_NEAR(s.zeta[0], a * 1.0, 1e-12);
  EXPECT_LE(s.zeta.tail<5>().cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_MATRIX_NEAR(s.config.p_world_base_m, Vec3(R.col(0) * 0.5 * a), 1e-12);
}

TEST_P(DynamicsClosedForm, SwayForceThroughTheCentre) {
  std::mt19937 rng(2u);
  const double F = -12.5, l = GetParam().length;
  const double a = F / (mass() + crossflowAddedMass());
  MatX J(6, 6);
  for (int n = 0; n < 3; ++n) {
    const PlantState s = restingState(rng);
    // Generalized force of a point force F e_y at the centre (l/2, 0, 0).
    updateKinematics(model_, ws_, s.config);
    pointJacobian(model_, ws_, 0, Vec3(l / 2.0, 0.0, 0.0), J);
    Vec6 f = Vec6::Zero();
    f[1] = F;
    const VecX tau = J.transpose() * f;
    VecX expected_tau = VecX::Zero(6);
    expected_tau[1] = F;
    expected_tau[5] = F * l / 2.0;
    EXPECT_MATRIX_NEAR(tau, expected_tau, 1e-14);
    VecX zeta_dot(6);
    forwardDynamics(model_, ws_, s, tau, zeta_dot);
    // Centre acceleration = origin acceleration (no angular acceleration, zero velocity).
    VecX expected = VecX::Zero(6);
    expected[1] = a;
    EXPECT_MATRIX_NEAR(zeta_dot, expected, 1e-12);
    EXPECT_NEAR(zeta_dot.tail<3>().norm(), 0.0, 1e-12);
  }
}

TEST_P(DynamicsClosedForm, HeaveForceThroughTheCentre) {
  std::mt19937 rng(3u);
  const double F = 8.0, l = GetParam().length;
  const PlantState s = restingState(rng);
  VecX tau = VecX::Zero(6), zeta_dot(6);
  tau[2] = F;
  tau[4] = -F * l / 2.0;  // (l/2, 0, 0) x (0, 0, F)
  forwardDynamics(model_, ws_, s, tau, zeta_dot);
  VecX expected = VecX::Zero(6);
  expected[2] = F / (mass() + crossflowAddedMass());
  EXPECT_MATRIX_NEAR(zeta_dot, expected, 1e-12);
}

TEST_P(DynamicsClosedForm, MunkMomentOfATranslatingCylinder) {
  // nu = [u, v, 0, 0, 0, 0]: C zeta = [0; v x (M_tl v)] = (m_22 - m_11) u v e_z with
  // m_22 - m_11 = (1 - alpha) rho pi r^2 l C_a (the rigid-body parts cancel).
  std::mt19937 rng(4u);
  PlantState s = restingState(rng);
  const double u = 0.7, v = -0.4;
  s.zeta[0] = u;
  s.zeta[1] = v;
  updateKinematics(model_, ws_, s.config);
  updateVelocities(model_, ws_, s.zeta);
  computeBiasForce(model_, ws_);
  VecX expected = VecX::Zero(6);
  expected[5] = (1.0 - GetParam().alpha) * crossflowAddedMass() * u * v;
  EXPECT_MATRIX_NEAR(ws_.bias_force, expected, 1e-13);
}

INSTANTIATE_TEST_SUITE_P(Dynamics, DynamicsClosedForm,
                         ::testing::Values(CylinderCase{0.8, 0.09, 1.0, 0.2},
                                           CylinderCase{1.7, 0.2, 0.7, 0.35}),
                         CylinderCaseName());

}  // namespace
}  // namespace aiauv::test
