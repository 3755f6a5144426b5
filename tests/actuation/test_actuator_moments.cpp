// Rotors and torque sources in B(q): each column against the virtual work of the actuator's
// wrench (finite differences of the library's kinematics), and the wrench itself against the
// rate of change of a free-floating robot's momentum (a direct wrench computation from the
// description's position, direction, reaction coefficient and spin).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/math/rotation.hpp"
#include "support/jacobian_sum_reference.hpp"
#include "support/momentum.hpp"
#include "support/plant_rk4.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

/// The wrench of one unit of input of actuator `t` of description d, on its link, link frame:
/// force and pure moment (the moment of the force about the link origin not included).
struct UnitWrench {
  Vec3 force = Vec3::Zero(), couple = Vec3::Zero(), point = Vec3::Zero();
};

UnitWrench unitWrench(const ThrusterDescription& t) {
  const Vec3 e = t.direction.normalized();
  UnitWrench w;
  switch (t.type) {
    case ActuatorType::kThruster:
      w.force = e;
      w.point = t.position_m;
      break;
    case ActuatorType::kRotor:
      w.force = e;
      w.point = t.position_m;
      w.couple = -static_cast<double>(t.spin) * t.reaction_torque_m * e;
      break;
    case ActuatorType::kTorque:
      w.couple = e;
      break;
  }
  return w;
}

Vec3 vee(const Mat3& S) {
  return Vec3(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1)) / 2.0;
}

std::vector<RobotCase> actuatorCases() {
  return {
      {"Uvms", [] { return uvmsWithHull(); }},
      {"UvmsGripperBase", [] { return withBaseLink(uvmsWithHull(), "gripper"); }},
      {"SpaceRobot", [] { return spaceRobot(); }},
      {"SpaceRobotArmBase", [] { return withBaseLink(spaceRobot(), "left2"); }},
      {"AerialManipulator", [] { return aerialManipulator(); }},
      {"AerialArmBase", [] { return withBaseLink(aerialManipulator(), "arm2"); }},
  };
}

class DynamicsActuators : public ::testing::TestWithParam<RobotCase> {
 protected:
  DynamicsActuators() : description_(GetParam().make()), model_(description_), ws_(model_) {}
  RobotDescription description_;
  RobotModel model_;
  DynamicsWorkspace ws_;
};

// (B^T zeta)_k is the power of actuator k's unit wrench: force . (velocity of its point) +
// couple . (angular velocity of its link), both from central differences of the library's
// forward kinematics along zeta.
TEST_P(DynamicsActuators, ColumnsAreTheVirtualWorkOfEachActuator) {
  std::mt19937 rng(61u);
  const double h = 1e-6;
  const int nt = model_.numThrusters();
  ASSERT_EQ(nt, static_cast<int>(description_.thrusters.size()));
  for (int n = 0; n < 6; ++n) {
    const PlantState s = randomState(model_, rng);
    std::vector<Vec3> p_plus, p_minus;
    std::vector<Mat3> R_plus, R_minus;
    for (const double t : {h, -h}) {
      updateKinematics(model_, ws_, integrateConfiguration(s.config, s.zeta, t));
      for (int k = 0; k < nt; ++k) {
        const Transform& T = ws_.T_world_link[static_cast<std::size_t>(model_.thruster(k).link)];
        (t > 0 ? p_plus : p_minus).push_back(T.apply(unitWrench(description_.thrusters[static_cast<std::size_t>(k)]).point));
        (t > 0 ? R_plus : R_minus).push_back(T.R);
      }
    }
    updateKinematics(model_, ws_, s.config);
    computeActuationMatrix(model_, ws_);
    const VecX power = ws_.actuation_matrix.leftCols(nt).transpose() * s.zeta;
    for (int k = 0; k < nt; ++k) {
      const auto uk = static_cast<std::size_t>(k);
      const UnitWrench w = unitWrench(description_.thrusters[uk]);
      const Mat3& R = ws_.T_world_link[static_cast<std::size_t>(model_.thruster(k).link)].R;
      const Vec3 velocity = (p_plus[uk] - p_minus[uk]) / (2.0 * h);
      const Vec3 omega = vee((R_plus[uk] - R_minus[uk]) / (2.0 * h) * R.transpose());
      const double expected = (R * w.force).dot(velocity) + (R * w.couple).dot(omega);
      EXPECT_NEAR(power[k], expected, 1e-7 * (1.0 + std::abs(expected)))
          << description_.thrusters[uk].name;
    }
    // The joint block stays [0; I].
    EXPECT_TRUE(ws_.actuation_matrix.bottomRightCorner(model_.numJoints(), model_.numJoints())
                    .isIdentity(0.0));
  }
}

// The same columns from the Jacobian sums J_i^T [f; p x f + m] (tests/support).
TEST_P(DynamicsActuators, ColumnsMatchTheJacobianSum) {
  std::mt19937 rng(62u);
  for (int n = 0; n < 4; ++n) {
    const PlantState s = randomState(model_, rng);
    updateKinematics(model_, ws_, s.config);
    computeActuationMatrix(model_, ws_);
    const ReferenceDynamics ref = referenceDynamics(model_, s.config, s.zeta);
    EXPECT_MATRIX_NEAR(ws_.actuation_matrix.leftCols(model_.numThrusters()), ref.thrusters, 1e-13);
  }
}

// tau = B u through B's block structure [T 0; T_q I] (applyActuationMatrix) against the dense
// product: the structure holds for every actuator type, and the sums differ by rounding only.
TEST_P(DynamicsActuators, StructuredProductIsTheDenseProduct) {
  std::mt19937 rng(63u);
  for (int n = 0; n < 4; ++n) {
    const PlantState s = randomState(model_, rng);
    updateKinematics(model_, ws_, s.config);
    computeActuationMatrix(model_, ws_);
    const VecX u = randomVector(rng, model_.numInputs(), 50.0);
    VecX tau = VecX::Constant(model_.numVelocities(), 7.0);  // every entry is overwritten
    applyActuationMatrix(ws_.actuation_matrix, model_.numThrusters(), u, tau);
    const VecX dense = ws_.actuation_matrix * u;
    EXPECT_MATRIX_NEAR(tau, dense, 1e-13 * (1.0 + dense.cwiseAbs().maxCoeff()));
  }
}

INSTANTIATE_TEST_SUITE_P(Dynamics, DynamicsActuators, ::testing::ValuesIn(actuatorCases()),
                         RobotCaseName());


// Out of the fluid and gravity, the rate of the momentum is the applied external wrench. One
// actuator at a time, at unit input: d/dt [P; L_O] = [R f; (R p + o) x R f + R m], from a
// central difference of two short RK4 integrations (forward and backward) with tau = B e_k.
TEST(DynamicsActuatorWrench, MomentumRateIsTheActuatorWrench) {
  RobotDescription aerial = aerialManipulator();
  aerial.fluid.gravity_m_s2 = 0.0;
  for (const RobotDescription& d : {spaceRobot(), aerial}) {
    const RobotModel model(d);
    DynamicsWorkspace ws(model);
    Rk4 rk4(model);
    std::mt19937 rng(63u);
    const PlantState s = randomState(model, rng, 0.5);
    const VecX x0 = packed(model, s);
    updateKinematics(model, ws, s.config);
    computeActuationMatrix(model, ws);
    const MatX B = ws.actuation_matrix;
    for (int k = 0; k < model.numThrusters(); ++k) {
      const ThrusterDescription& td = d.thrusters[static_cast<std::size_t>(k)];
      const UnitWrench w = unitWrench(td);
      const Transform& T = ws.T_world_link[static_cast<std::size_t>(model.findLink(td.link))];
      Vec6 expected;
      expected.head<3>() = T.R * w.force;
      expected.tail<3>() = T.apply(w.point).cross(T.R * w.force) + T.R * w.couple;
      const VecX tau = B.col(k);
      const double h = 1e-4;
      VecX xp = x0, xm = x0;
      rk4.step(xp, tau, h);
      rk4.step(xm, tau, -h);
      // Without input the momentum is constant, so its rate is the input's alone.
      const Vec6 rate = (worldMomentum(model, xp) - worldMomentum(model, xm)) / (2.0 * h);
      EXPECT_MATRIX_NEAR(rate, expected, 1e-6) << d.name << " " << td.name;
    }
  }
}

}  // namespace
}  // namespace aiauv::test
