#pragma once
// The plant side of actuation: thrust and joint-torque saturation at the limits of the robot
// description (actuation/saturation.hpp), then tau_applied = B(q) u_saturated (or the ideal
// generalized force).
#include "aiauv/dynamics/workspace.hpp"
#include "aiauv/system/control_system.hpp"

namespace aiauv {

struct AppliedActuation {
  VecX u;            ///< [thrusts; joint torques] after saturation (dim k + n)
  VecX tau;          ///< generalized force applied to the plant (dim nv)
  VecX tau_command;  ///< generalized force commanded (cmd.tau, or B u_cmd without it)
  void resize(int nv, int nu) {
    u = VecX::Zero(nu);
    tau = VecX::Zero(nv);
    tau_command = VecX::Zero(nv);
  }
};

/// B(q) of ws's configuration is ensured (computed unless current, dynamics/stages.hpp). out
/// must be sized.
void applyActuators(const RobotModel& model, DynamicsWorkspace& ws, const ActuatorCommand& cmd,
                    AppliedActuation& out);

}  // namespace aiauv
