// The actuation matrix B(q) of eq. (32) (docs/model.md, "Actuators and B(q)").
#include <random>

#include <gtest/gtest.h>
#include <Eigen/SVD>

#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/plant_state.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

std::vector<RobotCase> thrusterCases() {
  return {
      {"Eelume", [] { return eelumeTable1(); }},
      {"EelumeCentreBase", [] { return withBaseLink(eelumeTable1(), "link5"); }},
      {"EelumeOffsets", [] { return withBaseLink(eelumeWithOffsets(), "link9"); }},
      {"Tree", [] { return branchedTree(); }},
      {"TreeArmBase", [] { return withBaseLink(branchedTree(), "b2"); }},
  };
}

class DynamicsThruster : public ::testing::TestWithParam<RobotCase> {
 protected:
  DynamicsThruster() : model_(GetParam().make()), ws_(model_) {}
  RobotModel model_;
  DynamicsWorkspace ws_;
};

// Virtual work: the power of a unit force along e_k at thruster k's point equals
// (B^T zeta)_k = e_k . (velocity of the point), the velocity from central differences of the
// library's forward kinematics along zeta.
TEST_P(DynamicsThruster, ColumnsAreTheVirtualWorkOfEachThruster) {
  std::mt19937 rng(21u);
  const double h = 1e-6;
  const int nt = model_.numThrusters();
  ASSERT_GT(nt, 0);
  for (int n = 0; n < 6; ++n) {
    const PlantState s = randomState(model_, rng);
    auto points = [&](double t) {
      updateKinematics(model_, ws_, integrateConfiguration(s.config, s.zeta, t));
      std::vector<Vec3> out;
      for (const ThrusterModel& th : model_.thrusters()) {
        out.push_back(ws_.T_world_link[static_cast<std::size_t>(th.link)].apply(th.position_m));
      }
      return out;
    };
    const std::vector<Vec3> pp = points(h), pm = points(-h);
    updateKinematics(model_, ws_, s.config);
    computeActuationMatrix(model_, ws_);
    const VecX power = ws_.actuation_matrix.leftCols(nt).transpose() * s.zeta;
    for (int k = 0; k < nt; ++k) {
      const ThrusterModel& th = model_.thruster(k);
      const Vec3 e_world = ws_.T_world_link[static_cast<std::size_t>(th.link)].R * th.direction;
      const auto uk = static_cast<std::size_t>(k);
      const double expected = e_world.dot((pp[uk] - pm[uk]) / (2.0 * h));
      EXPECT_NEAR(power[k], expected, 1e-7 * (1.0 + std::abs(expected))) << th.name;
    }
  }
}

TEST_P(DynamicsThruster, JointBlockIsZeroOverIdentity) {
  std::mt19937 rng(22u);
  const int nv = model_.numVelocities(), nt = model_.numThrusters(), nj = model_.numJoints();
  updateKinematics(model_, ws_, randomConfiguration(model_, rng));
  computeActuationMatrix(model_, ws_);
  ASSERT_EQ(ws_.actuation_matrix.rows(), nv);
  ASSERT_EQ(ws_.actuation_matrix.cols(), model_.numInputs());
  EXPECT_TRUE(ws_.actuation_matrix.topRightCorner(6, nj).isZero(0.0));
  EXPECT_TRUE(ws_.actuation_matrix.bottomRightCorner(nj, nj).isIdentity(0.0));
  // Unit thrust limits come from the description.
  for (int k = 0; k < nt; ++k)
    EXPECT_EQ(model_.thruster(k).max_thrust_n, 100.0);
}

INSTANTIATE_TEST_SUITE_P(Dynamics, DynamicsThruster, ::testing::ValuesIn(thrusterCases()),
                         RobotCaseName());

int rankAt(const RobotModel& model, DynamicsWorkspace& ws, const VecX& q) {
  Configuration c = Configuration::zero(model);
  c.joint_angles_rad = q;
  updateKinematics(model, ws, c);
  computeActuationMatrix(model, ws);
  return thrusterMatrixRank(model, ws);
}

TEST(DynamicsThrusterRank, StraightEelumeCannotRoll) {
  for (const std::string& base : {std::string(), std::string("link5")}) {
    const RobotModel model(withBaseLink(eelumeTable1(), base));
    DynamicsWorkspace ws(model);
    EXPECT_EQ(rankAt(model, ws, VecX::Zero(8)), 5) << "base " << base;
    // The missing direction is roll about the body axis: the roll row of T vanishes.
    const MatX T = ws.actuation_matrix.topLeftCorner(6, model.numThrusters());
    EXPECT_LE(T.row(3).cwiseAbs().maxCoeff(), 1e-14) << T;
    const Eigen::JacobiSVD<MatX> svd(T);
    EXPECT_GT(svd.singularValues()[4], 1e-3 * svd.singularValues()[0]);
  }
}

TEST(DynamicsThrusterRank, BentEelumeIsFullyActuated) {
  const RobotModel model(eelumeTable1());
  DynamicsWorkspace ws(model);
  VecX q(8);
  q << 0.3, -0.4, 0.2, 0.5, -0.3, 0.4, 0.2, -0.2;
  EXPECT_EQ(rankAt(model, ws, q), 6);
  std::mt19937 rng(23u);
  for (int n = 0; n < 5; ++n)
    EXPECT_EQ(rankAt(model, ws, randomVector(rng, 8, 0.8)), 6);
  // Pitching one joint is enough to give roll authority (the stern thrusters leave the axis).
  VecX q_one = VecX::Zero(8);
  q_one[3] = 0.4;  // joint 4 (pitch) between link4 and link5
  EXPECT_EQ(rankAt(model, ws, q_one), 6);
}

}  // namespace
}  // namespace aiauv::test
