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

/// The 3-row blocks of a point Jacobian: linear velocity rows 0-2, angular rows 3-5.
enum class JacobianBlocks { kLinear = 1, kAngular = 2, kBoth = 3 };
/// Whether `blocks` includes `part` (kLinear or kAngular).
inline bool hasBlock(JacobianBlocks blocks, JacobianBlocks part) {
  return (static_cast<int>(blocks) & static_cast<int>(part)) != 0;
}

/// J: 6 x nv, the body Jacobian of the frame at point r_link_m of link `link` with respect to
/// zeta_c = [nu_root; q_dot], nu_root the body twist of link `root` (its frame, its origin): the
/// tree re-rooted at `root`. It is pointJacobian(link) T^-1 for the coordinate change
/// zeta_c = T zeta, T = [[linkJacobian(root)]; [0 I]], without either product: its base columns
/// are root's twist carried to the point, its joint columns those of the joints between the two
/// links (the joints supporting root only with the opposite sign), the others zero. Only the
/// rows of `blocks` are formed; the others are zero.
void pointJacobianFromLink(const RobotModel& model, const DynamicsWorkspace& ws, int root,
                           int link, const Vec3& r_link_m, Eigen::Ref<MatX> J,
                           JacobianBlocks blocks = JacobianBlocks::kBoth);

}  // namespace aiauv
