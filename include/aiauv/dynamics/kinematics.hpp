#pragma once
// Forward kinematics and link velocities (stages 1 and 2 of every dynamics evaluation).
#include "aiauv/dynamics/plant_state.hpp"
#include "aiauv/dynamics/workspace.hpp"

namespace aiauv {

/// Poses of every link, joint axes and points in the inertial frame (fills stage 1).
void updateKinematics(const RobotModel& model, DynamicsWorkspace& ws, const Configuration& config);

/// Body twists of every link, relative twists to the current and the velocity-product
/// accelerations J_dot zeta (fills stage 2). Requires updateKinematics.
/// zeta: dim model.numVelocities().
void updateVelocities(const RobotModel& model, DynamicsWorkspace& ws,
                      const Eigen::Ref<const VecX>& zeta);

}  // namespace aiauv
