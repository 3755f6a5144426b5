#pragma once
// Body Jacobians of links and of points on links: nu = J zeta, with nu the twist of a frame
// attached to the link at point r (link frame), axes parallel to the link frame, expressed in
// that frame. Requires updateKinematics.
#include "aiauv/dynamics/workspace.hpp"

namespace aiauv {

/// J: 6 x model.numVelocities(), body Jacobian of link `link` at its origin.
void linkJacobian(const RobotModel& model, const DynamicsWorkspace& ws, int link,
                  Eigen::Ref<MatX> J);

/// J: 6 x model.numVelocities(), body Jacobian of the frame at point r_link_m of link `link`.
void pointJacobian(const RobotModel& model, const DynamicsWorkspace& ws, int link,
                   const Vec3& r_link_m, Eigen::Ref<MatX> J);

}  // namespace aiauv
