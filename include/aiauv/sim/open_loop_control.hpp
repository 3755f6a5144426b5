#pragma once
// Open-loop actuation: scheduled thrusts and joint torques (through saturation and B(q)), or a
// scheduled generalized force applied directly. Useful on its own (actuator and model tests,
// identification manoeuvres) and the baseline before any controller exists.
#include "aiauv/model/robot_model.hpp"
#include "aiauv/system/control_system.hpp"
#include "aiauv/system/schedule.hpp"

namespace aiauv {

struct OpenLoopConfig {
  Schedule thrust_n;           ///< dim numThrusters
  Schedule joint_torque_nm;    ///< dim numJoints
  Schedule generalized_force;  ///< dim numVelocities; if set, applied directly (ideal)
};

class OpenLoopControl final : public ControlSystem {
 public:
  OpenLoopControl(const RobotModel& model, OpenLoopConfig config);

  std::vector<double> eventTimes() const override;
  void evaluate(double t, const PlantState& measured, const Eigen::Ref<const VecX>& xc,
                ActuatorCommand& cmd, Eigen::Ref<VecX> xc_dot) override;

 private:
  int n_thrusters_, n_joints_;
  OpenLoopConfig config_;
};

}  // namespace aiauv
