// Input saturation (actuation/saturation.hpp), the one definition behind the allocation's u and
// the plant's applied inputs: closed forms at, inside and beyond the limits, unlimited joints,
// in-place use, and both callers giving the same inputs as saturateInputs.
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "aiauv/actuation/allocation.hpp"
#include "aiauv/actuation/saturation.hpp"
#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/sim/actuators.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

const std::string kTable1 = std::string(AIAUV_SOURCE_DIR) + "/configs/robots/eelume_table1.yaml";

/// Table 1 robot (7 thrusters of 100 N) with a 20 N m limit on joints 0 and 3, the others
/// unlimited.
RobotModel limitedRobot() {
  RobotDescription d = loadRobotDescription(kTable1);
  d.links[1].joint.torque_limit_nm = 20.0;
  d.links[4].joint.torque_limit_nm = 20.0;
  return RobotModel(d);
}

TEST(Saturation, ClampsEachInputAtItsLimit) {
  const RobotModel model = limitedRobot();
  ASSERT_EQ(model.numThrusters(), 7);
  ASSERT_EQ(model.numJoints(), 8);
  ASSERT_EQ(model.thruster(0).max_thrust_n, 100.0);
  ASSERT_EQ(model.joint(0).torque_limit_nm, 20.0);
  ASSERT_EQ(model.joint(3).torque_limit_nm, 20.0);
  ASSERT_EQ(model.joint(1).torque_limit_nm, 0.0);
  VecX u_command(15), expected(15);
  const double inf = std::numeric_limits<double>::infinity();
  u_command << 50.0, 100.0, 100.5, -250.0, -100.0, inf, 0.0,   // thrusts
      -35.0, -35.0, 19.0, 21.0, 1e6, -1e6, 0.0, -20.0;         // joint torques
  expected << 50.0, 100.0, 100.0, -100.0, -100.0, 100.0, 0.0,  //
      -20.0, -35.0, 19.0, 20.0, 1e6, -1e6, 0.0, -20.0;
  VecX u = VecX::Constant(15, 7.0);
  saturateInputs(model, u_command, u);
  EXPECT_MATRIX_NEAR(u, expected, 0.0);
  // In place.
  saturateInputs(model, u_command, u_command);
  EXPECT_MATRIX_NEAR(u_command, expected, 0.0);
}

TEST(Saturation, RejectsWrongSizes) {
  const RobotModel model = limitedRobot();
  VecX u(15);
  EXPECT_THROW(saturateInputs(model, VecX::Zero(14), u), std::invalid_argument);
  VecX short_u(7);
  EXPECT_THROW(saturateInputs(model, VecX::Zero(15), short_u), std::invalid_argument);
}

// The allocation's saturated inputs and the plant's applied inputs are saturateInputs of their
// commands, to the bit.
TEST(Saturation, AllocationAndPlantActuatorsUseIt) {
  const RobotModel model = limitedRobot();
  DynamicsWorkspace ws(model);
  std::mt19937 rng(5u);
  updateKinematics(model, ws, randomConfiguration(model, rng, 0.8));
  computeActuationMatrix(model, ws);
  ThrusterAllocator alloc(model);
  AllocationResult r = alloc.makeResult();
  VecX expected(model.numInputs());
  int clipped = 0;
  for (int m = 0; m < 20; ++m) {
    alloc.allocate(model, ws, randomVector(rng, model.numVelocities(), 400.0), r);
    saturateInputs(model, r.u_command, expected);
    EXPECT_MATRIX_NEAR(r.u, expected, 0.0);
    clipped += (r.u - r.u_command).cwiseAbs().maxCoeff() > 0.0 ? 1 : 0;

    ActuatorCommand cmd;
    cmd.resize(model.numVelocities(), model.numInputs());
    cmd.u = randomVector(rng, model.numInputs(), 150.0);
    AppliedActuation applied;
    applied.resize(model.numVelocities(), model.numInputs());
    applyActuators(model, ws, cmd, applied);
    saturateInputs(model, cmd.u, expected);
    EXPECT_MATRIX_NEAR(applied.u, expected, 0.0);
    EXPECT_MATRIX_NEAR(applied.tau, ws.actuation_matrix * expected, 1e-12);
  }
  EXPECT_GT(clipped, 5);  // the commands did reach the limits
}

}  // namespace
}  // namespace aiauv::test
