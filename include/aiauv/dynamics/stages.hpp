#pragma once
// Asking a workspace for the dynamics stages of its state (the stages and their order:
// workspace.hpp). A consumer writes the state it evaluates (DynamicsWorkspace::setConfiguration,
// setVelocity) and ensures the stages it reads: each is computed, after the earlier stages it
// requires, only when its stamp is not the state's, and reused otherwise, whoever computed it.
// The stage functions themselves (updateKinematics, computeRestoringForce, ...) always compute
// and stamp what they computed.
#include "aiauv/dynamics/workspace.hpp"

namespace aiauv {

/// Computes stage s for ws's state unless it is current. Stages of higher layers
/// (kActuationMatrix: actuation/stages.hpp) are refused with std::invalid_argument.
void computeStage(const RobotModel& model, DynamicsWorkspace& ws, Stage s);

inline void ensure(const RobotModel& model, DynamicsWorkspace& ws, Stage s) {
  if (!ws.isCurrent(s)) computeStage(model, ws, s);
}

}  // namespace aiauv
