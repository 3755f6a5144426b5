// The rigid-hull body model (hydrodynamic_model hull): its added-mass Coriolis force against
// Fossen's closed form C_A(nu) nu, its damping against the closed form D_l nu + D_q |nu| nu, the
// transport of both from the hull's reference point, and the energy of a robot that mixes a hull
// with cylinder links.
#include <cmath>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"
#include "aiauv/math/rotation.hpp"
#include "aiauv/math/spatial.hpp"
#include "support/plant_rk4.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

// A full symmetric positive definite M_A (every coupling non-zero).
Mat6 fullAddedMass() {
  Mat6 A;
  A << 40.0, 1.0, -2.0, 0.2, 1.5, -0.5,  //
      1.0, 120.0, 3.0, -4.0, 0.3, 8.0,   //
      -2.0, 3.0, 150.0, 0.5, -9.0, 0.4,  //
      0.2, -4.0, 0.5, 6.0, 0.1, 0.2,     //
      1.5, 0.3, -9.0, 0.1, 18.0, 0.3,    //
      -0.5, 8.0, 0.4, 0.2, 0.3, 16.0;
  return A;
}

/// One hull body "vehicle" with the given coefficients, out of gravity (g = 0).
RobotDescription singleHull(const HullDescription& hull) {
  RobotDescription d;
  d.name = "single_hull";
  d.fluid.gravity_m_s2 = 0.0;
  LinkDescription l;
  l.name = "vehicle";
  l.length_m = 1.2;
  l.radius_m = 0.3;
  l.mass_kg = 150.0;
  l.hydrodynamic_model = HydrodynamicModel::kHull;
  l.hull = hull;
  d.links.push_back(l);
  return d;
}

/// Fossen 2011, eq. 6.43: C_A(nu) = [0, -S(A11 v + A12 w); -S(A11 v + A12 w), -S(A21 v + A22 w)]
/// for a full M_A = [A11 A12; A21 A22], times nu.
Vec6 fossenAddedMassCoriolis(const Mat6& M_A, const Vec6& nu) {
  const Vec3 v = nu.head<3>(), w = nu.tail<3>();
  const Vec3 a1 = M_A.topLeftCorner<3, 3>() * v + M_A.topRightCorner<3, 3>() * w;
  const Vec3 a2 = M_A.bottomLeftCorner<3, 3>() * v + M_A.bottomRightCorner<3, 3>() * w;
  Mat6 C = Mat6::Zero();
  C.topRightCorner<3, 3>() = -skew(a1);
  C.bottomLeftCorner<3, 3>() = -skew(a1);
  C.bottomRightCorner<3, 3>() = -skew(a2);
  return C * nu;
}

/// Fossen's system transformation matrix H(r) (Fossen 2011): nu_r = H(r) nu_o for the
/// velocity at a point r of the body, H = [I, S(r)^T; 0, I].
Mat6 fossenH(const Vec3& r) {
  Mat6 H = Mat6::Identity();
  H.topRightCorner<3, 3>() = skew(r).transpose();
  return H;
}

struct HullBody {
  explicit HullBody(const RobotDescription& d) : model(d), ws(model) {}
  /// Bias, drag and mass matrix at a random orientation and base twist nu.
  void evaluate(const Vec6& nu, std::mt19937& rng) {
    std::uniform_real_distribution<double> angle(-3.0, 3.0);
    Configuration c = Configuration::zero(model);
    c.q_world_base = Quat(rotationFromEulerZYX(Vec3(angle(rng), 0.5 * angle(rng), angle(rng))));
    evaluate(nu, c);
  }
  void evaluate(const Vec6& nu, const Configuration& c) {
    updateKinematics(model, ws, c);
    updateVelocities(model, ws, nu);
    computeBiasForce(model, ws);
    computeDragForce(model, ws);
    computeMassMatrix(model, ws);
  }
  RobotModel model;
  DynamicsWorkspace ws;
};

TEST(DynamicsHull, AddedMassCoriolisIsFossensClosedForm) {
  for (const Vec3& origin : {Vec3(0.0, 0.0, 0.0), Vec3(0.6, -0.05, 0.12)}) {
    HullDescription hull;
    hull.origin_m = origin;
    hull.added_mass = fullAddedMass();
    HullBody with(singleHull(hull));
    hull.added_mass.setZero();
    HullBody without(singleHull(hull));
    // M_A about the link origin, by Fossen's transformation: H^T M_A H.
    const Mat6 H = fossenH(origin);
    const Mat6 M_A_origin = H.transpose() * fullAddedMass() * H;
    EXPECT_MATRIX_NEAR(with.model.link(0).added_mass, M_A_origin, 1e-13);
    std::mt19937 rng(41u);
    for (int n = 0; n < 20; ++n) {
      const Vec6 nu = randomVector(rng, 6, 1.5);
      const Configuration c = randomConfiguration(with.model, rng);
      with.evaluate(nu, c);
      without.evaluate(nu, c);
      // The bias is linear in the inertia: with minus without M_A is C_A(nu) nu alone.
      const Vec6 c_a = with.ws.bias_force - without.ws.bias_force;
      EXPECT_MATRIX_NEAR(c_a, fossenAddedMassCoriolis(M_A_origin, nu), 1e-12) << "origin " << origin.transpose();
      // ... and at the hull's point the same force is Fossen's form with the original M_A:
      // the wrench transported there, H^-T f, is C_A(H nu) H nu.
      const Vec6 at_point = H.transpose().inverse() * c_a;
      EXPECT_MATRIX_NEAR(at_point, fossenAddedMassCoriolis(fullAddedMass(), H * nu), 1e-11);
      // The mass matrix of a single body is M_RB + M_A.
      EXPECT_MATRIX_NEAR(with.ws.mass_matrix,
                         with.model.link(0).rigid_body_inertia + M_A_origin, 1e-13);
      EXPECT_TRUE(with.ws.drag_force.isZero(0.0));
    }
  }
}

TEST(DynamicsHull, AddedMassCoriolisDoesNoWork) {
  // nu^T C_A(nu) nu = 0 (Fossen's C_A is skew-symmetric): the bias of a single hull does no work.
  HullDescription hull;
  hull.origin_m = Vec3(0.3, 0.1, -0.2);
  hull.added_mass = fullAddedMass();
  HullBody body(singleHull(hull));
  std::mt19937 rng(42u);
  for (int n = 0; n < 20; ++n) {
    const Vec6 nu = randomVector(rng, 6, 2.0);
    body.evaluate(nu, rng);
    EXPECT_NEAR(nu.dot(body.ws.bias_force), 0.0, 1e-10 * body.ws.bias_force.norm());
  }
}

Vec6 closedFormDamping(const Mat6& D_l, const Mat6& D_q, const Vec3& origin, const Vec6& nu_r) {
  const Mat6 H = fossenH(origin);
  const Vec6 nu_h = H * nu_r;
  Vec6 abs_nu_nu;
  for (int i = 0; i < 6; ++i)
    abs_nu_nu[i] = std::abs(nu_h[i]) * nu_h[i];
  return H.transpose() * (D_l * nu_h + D_q * abs_nu_nu);
}

TEST(DynamicsHull, DampingIsTheClosedForm) {
  const Vec6 linear(30.0, 60.0, 80.0, 5.0, 12.0, 10.0);
  const Vec6 quadratic(60.0, 180.0, 200.0, 4.0, 25.0, 20.0);
  Mat6 full_quadratic = Mat6(quadratic.asDiagonal());
  full_quadratic(1, 5) = 6.0;
  full_quadratic(5, 1) = 2.0;
  full_quadratic(2, 4) = -5.0;
  Mat6 full_linear = Mat6(linear.asDiagonal());
  full_linear(0, 4) = 3.0;
  full_linear(4, 0) = -3.0;
  struct Case {
    Mat6 D_l, D_q;
    Vec3 origin;
  };
  const Case cases[] = {
      {Mat6(linear.asDiagonal()), Mat6(quadratic.asDiagonal()), Vec3::Zero()},
      {Mat6(linear.asDiagonal()), Mat6(quadratic.asDiagonal()), Vec3(0.6, -0.05, 0.12)},
      {full_linear, full_quadratic, Vec3(-0.2, 0.3, 0.1)},
  };
  const Vec3 current(0.4, -0.2, 0.1);
  for (const Case& c : cases) {
    HullDescription hull;
    hull.origin_m = c.origin;
    hull.added_mass = fullAddedMass();
    hull.linear_damping = c.D_l;
    hull.quadratic_damping = c.D_q;
    for (const bool with_current : {false, true}) {
      RobotDescription d = singleHull(hull);
      if (with_current) d = withCurrent(d, current);
      HullBody body(d);
      std::mt19937 rng(43u);
      for (int n = 0; n < 20; ++n) {
        const Vec6 nu = randomVector(rng, 6, 1.5);
        body.evaluate(nu, rng);
        // The twist relative to the water, body frame (constant current, inertial frame).
        Vec6 nu_r = nu;
        nu_r.head<3>() -= body.ws.T_world_link[0].R.transpose() * d.fluid.current_world_m_s;
        EXPECT_MATRIX_NEAR(body.ws.drag_force, closedFormDamping(c.D_l, c.D_q, c.origin, nu_r),
                           1e-12);
        // Diagonal and skew-coupled damping dissipates: nu_r^T d > 0.
        if (c.D_q == Mat6(quadratic.asDiagonal())) {
          EXPECT_GT(nu_r.dot(body.ws.drag_force), 0.0);
        }
      }
    }
  }
}

TEST(DynamicsHull, KineticEnergyOfHullAndCylindersIsConservedWithoutDragAndGravity) {
  // A hull (full M_A at an offset point), three cylinder links and a dry gripper, no drag, no
  // gravity, no actuation: 1/2 zeta^T M zeta with M = sum of rigid + added inertias stays
  // constant, which holds only if the Kirchhoff bias of every added mass is exact.
  RobotDescription d = withoutDrag(uvmsWithHull());
  d.fluid.gravity_m_s2 = 0.0;
  const RobotModel model(d);
  DynamicsWorkspace ws(model);
  Rk4 rk4(model);
  std::mt19937 rng(44u);
  VecX x = packed(model, randomState(model, rng, 0.8));
  const VecX q0 = unpacked(model, x).config.joint_angles_rad;
  const VecX tau = VecX::Zero(model.numVelocities());
  auto kinetic = [&](const VecX& state) {
    const PlantState s = unpacked(model, state);
    updateKinematics(model, ws, s.config);
    computeMassMatrix(model, ws);
    return 0.5 * s.zeta.dot(ws.mass_matrix * s.zeta);
  };
  const double e0 = kinetic(x);
  ASSERT_GT(e0, 1.0);
  double worst = 0.0;
  for (int k = 1; k <= 3000; ++k) {
    rk4.step(x, tau, 1e-3);
    if (k % 50 == 0) worst = std::max(worst, std::abs(kinetic(x) - e0) / e0);
  }
  std::ostringstream drift;
  drift << std::scientific << worst;
  RecordProperty("relative_energy_drift", drift.str());
  EXPECT_LE(worst, 1e-8);
  // The motion is not trivial: the arm moved.
  EXPECT_GT((unpacked(model, x).config.joint_angles_rad - q0).norm(), 0.1);
}

}  // namespace
}  // namespace aiauv::test
