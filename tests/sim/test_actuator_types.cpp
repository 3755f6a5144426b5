// Rotors and torque sources on the simulator side: the saturation at each input's own limit
// (N or N m) and how the recorder labels the thrust datasets' columns (docs/output.md).
#include <gtest/gtest.h>

#include "aiauv/actuation/saturation.hpp"
#include "aiauv/sim/open_loop_control.hpp"
#include "aiauv/sim/recorder.hpp"
#include "support/sim_support.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

TEST(ActuatorTypes, SaturationUsesEachInputsLimit) {
  // uvmsWithHull: surge (100 N), heave rotor (20 N), roll wheel (2 N m), arm rotor (20 N),
  // arm wheel (0.5 N m), then three joints without limits.
  const RobotModel model(uvmsWithHull());
  ASSERT_EQ(model.numInputs(), 8);
  VecX u_command(8), u(8);
  u_command << 150.0, -30.0, 3.0, 5.0, -0.7, 1.0, -2.0, 3.0;
  saturateInputs(model, u_command, u);
  VecX expected(8);
  expected << 100.0, -20.0, 2.0, 5.0, -0.5, 1.0, -2.0, 3.0;
  EXPECT_EQ(u, expected);
}

struct Recorded {
  explicit Recorded(const RobotDescription& d) : model(d), control(model, OpenLoopConfig{}) {
    Recorder recorder(model, control, sink, RecorderOptions{false, 0.0, {}});
    recorder.declare();
  }
  RobotModel model;
  OpenLoopControl control;
  MemorySink sink;
};

TEST(ActuatorTypes, RecorderLabelsEveryColumn) {
  Recorded uvms(uvmsWithHull());
  for (const char* path : {"/actuators/thrust", "/actuators/thrust_command"}) {
    EXPECT_EQ(uvms.sink.series(path).units, "N, N m, N, N m") << path;
    EXPECT_EQ(uvms.sink.stringsAttribute(path, "actuator_types"),
              (std::vector<std::string>{"thruster", "rotor", "torque", "rotor", "torque"}));
    EXPECT_EQ(uvms.sink.stringsAttribute(path, "component_units"),
              (std::vector<std::string>{"N", "N", "N m", "N", "N m"}));
  }
  Recorded space(spaceRobot());
  EXPECT_EQ(space.sink.series("/actuators/thrust").units, "N m");
  // The paper's robots keep "N" on every thrust dataset.
  Recorded eelume(eelumeTable1());
  EXPECT_EQ(eelume.sink.series("/actuators/thrust").units, "N");
  EXPECT_EQ(eelume.sink.stringsAttribute("/actuators/thrust", "actuator_types"),
            std::vector<std::string>(7, "thruster"));
}

}  // namespace
}  // namespace aiauv::test
