#pragma once
// Generalized forces of eq. (1b), each computed by one recursive pass over the tree: link
// wrenches in link frames are projected onto zeta by a backward sweep (sum_i J_i^T f_i).
// All require updateKinematics and updateVelocities.
#include "aiauv/dynamics/workspace.hpp"

namespace aiauv {

/// C(q, zeta) zeta: Kirchhoff rigid-body and added-mass Coriolis/centripetal terms (with the
/// Munk moment), added-mass terms on velocities relative to the current. -> ws.bias_force
void computeBiasForce(const RobotModel& model, DynamicsWorkspace& ws);
/// D(q, zeta) zeta from the strip-theory drag of every link on relative velocities.
/// -> ws.drag_force
void computeDragForce(const RobotModel& model, DynamicsWorkspace& ws);
/// g(q, R): gravity and buoyancy (needs updateKinematics only). -> ws.restoring_force, and
/// the link wrenches before the projection -> ws.restoring_link_wrench
void computeRestoringForce(const RobotModel& model, DynamicsWorkspace& ws);
/// C zeta + D zeta + g in a single backward pass. -> ws.nonlinear_force
void computeNonlinearForce(const RobotModel& model, DynamicsWorkspace& ws);
/// The link wrenches that computeNonlinearForce projects, before the projection: per link the
/// Kirchhoff terms at the velocity-product acceleration, drag and restoring (link frame, about
/// the link origin). -> ws.bias_link_wrench. The restoring wrenches are taken from
/// ws.restoring_link_wrench when that stage is current (computeRestoringForce of this
/// configuration), the same values to the bit, and formed in place otherwise.
void computeNonlinearLinkWrenches(const RobotModel& model, DynamicsWorkspace& ws);

/// Recursive Newton-Euler inverse dynamics: tau = M zeta_dot + C zeta + D zeta + g.
/// Requires updateKinematics and updateVelocities. zeta_dot, tau: dim nv (may not alias).
/// Overwrites ws.bias_link_wrench, ws.link_accel and ws.link_wrench.
void inverseDynamics(const RobotModel& model, DynamicsWorkspace& ws,
                     const Eigen::Ref<const VecX>& zeta_dot, Eigen::Ref<VecX> tau);
/// inverseDynamics with ws.bias_link_wrench already current (computeNonlinearLinkWrenches of
/// this state): the O(n) part left, tau = sum_i J_i^T (I_i J_i zeta_dot + w_i), without M.
/// Leaves ws.bias_link_wrench as it was, so the articulated-body algorithm may reuse it.
void inverseDynamicsWithBias(const RobotModel& model, DynamicsWorkspace& ws,
                             const Eigen::Ref<const VecX>& zeta_dot, Eigen::Ref<VecX> tau);

/// sum_i J_i^T f_i for link wrenches f_i (link frame, about the link origin), dim numLinks.
/// Overwrites ws.link_wrench. tau: dim nv.
void projectLinkWrenches(const RobotModel& model, DynamicsWorkspace& ws, Eigen::Ref<VecX> tau);

}  // namespace aiauv
