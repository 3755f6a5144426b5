#pragma once
#include "aiauv/dynamics/workspace.hpp"

namespace aiauv {

/// Composite-rigid-body algorithm: ws.mass_matrix = M(q) including added mass (symmetric,
/// both triangles filled). Requires updateKinematics.
void computeMassMatrix(const RobotModel& model, DynamicsWorkspace& ws);

}  // namespace aiauv
