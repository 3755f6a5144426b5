#include "aiauv/sim/actuators.hpp"

#include <algorithm>

#include "aiauv/actuation/thruster_map.hpp"

namespace aiauv {

void applyActuators(const RobotModel& model, DynamicsWorkspace& ws, const ActuatorCommand& cmd,
                    AppliedActuation& out) {
  if (cmd.ideal) {
    out.u.setZero();
    out.tau = cmd.tau;
    out.tau_command = cmd.tau;
    return;
  }
  const int k = model.numThrusters();
  for (int i = 0; i < k; ++i) {
    const double limit = model.thruster(i).max_thrust_n;
    out.u[i] = std::clamp(cmd.u[i], -limit, limit);
  }
  for (int j = 0; j < model.numJoints(); ++j) {
    const double limit = model.joint(j).torque_limit_nm;
    const double value = cmd.u[k + j];
    out.u[k + j] = limit > 0.0 ? std::clamp(value, -limit, limit) : value;
  }
  computeActuationMatrix(model, ws);
  out.tau.noalias() = ws.actuation_matrix * out.u;
  if (cmd.has_tau)
    out.tau_command = cmd.tau;
  else
    out.tau_command.noalias() = ws.actuation_matrix * cmd.u;
}

}  // namespace aiauv
