#include "aiauv/sim/actuators.hpp"

#include "aiauv/actuation/saturation.hpp"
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
  saturateInputs(model, cmd.u, out.u);
  ensureActuationMatrix(model, ws);
  applyActuationMatrix(ws.actuation_matrix, model.numThrusters(), out.u, out.tau);
  if (cmd.has_tau)
    out.tau_command = cmd.tau;
  else
    applyActuationMatrix(ws.actuation_matrix, model.numThrusters(), cmd.u, out.tau_command);
}

}  // namespace aiauv
