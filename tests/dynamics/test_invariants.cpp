// Invariants of the plant model along integrated trajectories: energy, momentum, rest, and the
// drift with a current. The packed state is integrated by the tests' own fixed-step RK4
// (support/plant_rk4.hpp).
#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"
#include "aiauv/dynamics/plant_state.hpp"
#include "support/jacobian_sum_reference.hpp"
#include "support/momentum.hpp"
#include "support/plant_rk4.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

std::string sci(double v) {
  std::ostringstream os;
  os << std::scientific << std::setprecision(3) << v;
  return os.str();
}

/// Kinetic energy 1/2 zeta^T M zeta (library M) plus the potential of gravity and buoyancy
/// sum_i g (m_i z_cg,i - rho V_i z_cb,i) (reference poses).
double totalEnergy(const RobotModel& model, DynamicsWorkspace& ws, const VecX& x) {
  const PlantState s = unpacked(model, x);
  updateKinematics(model, ws, s.config);
  computeMassMatrix(model, ws);
  double e = 0.5 * s.zeta.dot(ws.mass_matrix * s.zeta);
  const ReferenceKinematics k = referenceKinematics(model, s.config, s.zeta);
  const double g = model.fluid().gravity_m_s2, rho = model.fluid().density_kg_m3;
  for (int i = 0; i < model.numLinks(); ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const LinkModel& l = model.link(i);
    const double z_cg = (k.R_world_link[ui] * l.cg_m + k.p_world_link[ui]).z();
    const double z_cb = (k.R_world_link[ui] * l.cb_m + k.p_world_link[ui]).z();
    e += g * (l.mass_kg * z_cg - rho * l.displaced_volume_m3 * z_cb);
  }
  return e;
}


std::vector<RobotCase> energyCases() {
  std::vector<RobotCase> cases = neutralRobotCases();
  cases.push_back({"EelumeOffsets", [] { return eelumeWithOffsets(); }});
  cases.push_back({"Uvms", [] { return uvmsWithHull(); }});  // hull, cylinders, a dry gripper
  return cases;
}

class DynamicsInvariant : public ::testing::TestWithParam<RobotCase> {};

TEST_P(DynamicsInvariant, EnergyIsConservedWithoutDrag) {
  const RobotModel model(withoutDrag(GetParam().make()));
  ASSERT_FALSE(model.hasCurrent());
  DynamicsWorkspace ws(model);
  Rk4 rk4(model);
  std::mt19937 rng(11u);
  VecX x = packed(model, randomState(model, rng, 0.5));
  const VecX tau = VecX::Zero(model.numVelocities());
  const double e0 = totalEnergy(model, ws, x);  // leaves M(q(0)) in ws
  const VecX zeta0 = unpacked(model, x).zeta;
  const double kinetic0 = 0.5 * zeta0.dot(ws.mass_matrix * zeta0);
  ASSERT_GT(kinetic0, 0.0);
  double worst = 0.0;
  for (int k = 1; k <= 3000; ++k) {
    rk4.step(x, tau, 1e-3);
    if (k % 50 == 0) worst = std::max(worst, std::abs(totalEnergy(model, ws, x) - e0) / kinetic0);
  }
  RecordProperty("relative_energy_drift", sci(worst));
  EXPECT_LE(worst, 1e-6) << "relative energy drift over 3 s (kinetic energy " << kinetic0 << ")";
}

TEST_P(DynamicsInvariant, EnergyDecreasesMonotonicallyWithDrag) {
  const RobotModel model(GetParam().make());
  ASSERT_FALSE(model.hasCurrent());
  DynamicsWorkspace ws(model);
  Rk4 rk4(model);
  std::mt19937 rng(12u);
  VecX x = packed(model, randomState(model, rng, 0.8));
  const VecX tau = VecX::Zero(model.numVelocities());
  const double e_start = totalEnergy(model, ws, x);
  double e = e_start;
  int increases = 0;
  for (int k = 1; k <= 1000; ++k) {
    rk4.step(x, tau, 2e-3);
    const double e_new = totalEnergy(model, ws, x);
    if (e_new > e + 1e-12 * std::abs(e)) ++increases;
    e = e_new;
  }
  EXPECT_EQ(increases, 0);
  EXPECT_LT(e, e_start);
}

INSTANTIATE_TEST_SUITE_P(Dynamics, DynamicsInvariant, ::testing::ValuesIn(energyCases()),
                         RobotCaseName());

// Neutrally buoyant robots with CG = CB (no restoring wrench at all).
class DynamicsInvariantNeutral : public ::testing::TestWithParam<RobotCase> {};

TEST_P(DynamicsInvariantNeutral, MomentumIsConservedWithoutAddedMassAndDrag) {
  const RobotModel model(withoutAddedMass(withoutDrag(GetParam().make())));
  for (const LinkModel& l : model.links())
    ASSERT_TRUE(l.added_mass.isZero(0.0)) << l.name;
  Rk4 rk4(model);
  std::mt19937 rng(13u);
  VecX x = packed(model, randomState(model, rng, 0.8));
  const VecX tau = VecX::Zero(model.numVelocities());
  const Vec6 h0 = worldMomentum(model, x);
  const double p_scale = h0.head<3>().norm(), l_scale = h0.tail<3>().norm() + 5.0 * p_scale;
  ASSERT_GT(p_scale, 0.0);
  double worst_p = 0.0, worst_l = 0.0;
  for (int k = 1; k <= 2000; ++k) {
    rk4.step(x, tau, 1e-3);
    if (k % 50 == 0) {
      const Vec6 h = worldMomentum(model, x);
      worst_p = std::max(worst_p, (h - h0).head<3>().norm() / p_scale);
      worst_l = std::max(worst_l, (h - h0).tail<3>().norm() / l_scale);
    }
  }
  RecordProperty("relative_momentum_drift", sci(worst_p) + " / " + sci(worst_l));
  EXPECT_LE(worst_p, 1e-6) << "linear momentum " << h0.head<3>().transpose();
  EXPECT_LE(worst_l, 1e-6) << "angular momentum " << h0.tail<3>().transpose();
}

TEST_P(DynamicsInvariantNeutral, NeutralRobotAtRestStaysAtRest) {
  const RobotModel model(GetParam().make());
  DynamicsWorkspace ws(model);
  std::mt19937 rng(14u);
  PlantState s = PlantState::zero(model);
  s.config = randomConfiguration(model, rng);
  const VecX tau = VecX::Zero(model.numVelocities());
  VecX zeta_dot(model.numVelocities());
  forwardDynamics(model, ws, s, tau, zeta_dot);
  EXPECT_LE(zeta_dot.cwiseAbs().maxCoeff(), 1e-14) << zeta_dot.transpose();
  RecordProperty("exactly_zero", zeta_dot.isZero(0.0) ? "yes" : "no");

  Rk4 rk4(model);
  VecX x = packed(model, s);
  const VecX x0 = x;
  for (int k = 0; k < 500; ++k)
    rk4.step(x, tau, 0.02);
  EXPECT_MATRIX_NEAR(x, x0, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Dynamics, DynamicsInvariantNeutral,
                         ::testing::ValuesIn(neutralRobotCases()), RobotCaseName());

// A neutrally buoyant robot with no thrust, starting at rest in a constant current, ends up
// moving with the water: every hydrodynamic force acts on the relative velocity.
void expectDriftWithCurrent(const RobotDescription& description, double duration_s,
                            double rel_tol) {
  const Vec3 current(0.3, -0.1, 0.05);
  const RobotModel model(withCurrent(description, current));
  Rk4 rk4(model);
  std::mt19937 rng(15u);
  PlantState s = PlantState::zero(model);
  s.config = randomConfiguration(model, rng, 0.3);
  VecX x = packed(model, s);
  const VecX tau = VecX::Zero(model.numVelocities());
  const double h = 0.01;
  const int steps = static_cast<int>(duration_s / h);
  for (int k = 0; k < steps; ++k)
    rk4.step(x, tau, h);
  s = unpacked(model, x);
  const Vec3 v_world = s.config.q_world_base.toRotationMatrix() * s.zeta.head<3>();
  ::testing::Test::RecordProperty("relative_velocity_error",
                                  sci((v_world - current).norm() / current.norm()));
  EXPECT_LE((v_world - current).norm(), rel_tol * current.norm())
      << "base velocity in I " << v_world.transpose() << " after " << duration_s << " s";
  EXPECT_LE(s.zeta.tail(s.zeta.size() - 3).norm(), rel_tol * current.norm())
      << "angular and joint rates " << s.zeta.tail(s.zeta.size() - 3).transpose();
}

TEST(DynamicsInvariantCurrent, EelumeDriftsWithTheCurrent) {
  expectDriftWithCurrent(eelumeTable1(), 60.0, 0.03);
}

TEST(DynamicsInvariantCurrent, CylinderDriftsWithTheCurrent) {
  expectDriftWithCurrent(singleCylinder(), 90.0, 0.03);
}

}  // namespace
}  // namespace aiauv::test
