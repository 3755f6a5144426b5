#pragma once
// Time derivatives of the body Jacobians of jacobians.hpp along the motion: J_dot such that
// d/dt J(q(t)) = J_dot for the configuration moving with the twists of updateVelocities. The
// columns are motion vectors of the joints (and of the base) seen from the link, so their rates
// are cross products of the link twists with them (Featherstone's S_dot = v x S). The kinematic
// controller needs the whole matrix (J_dot zeta alone is ws.nu_dot_bias_link) to differentiate
// the damped pseudo-inverses and projectors of the SRMTP (zeta_r_dot).
#include "aiauv/dynamics/jacobians.hpp"
#include "aiauv/dynamics/workspace.hpp"

namespace aiauv {

/// J_dot: 6 x model.numVelocities(), d/dt of pointJacobian(model, ws, link, r_link_m). Requires
/// updateKinematics and updateVelocities (ws.nu_link) of the same state. No allocation.
void pointJacobianRate(const RobotModel& model, const DynamicsWorkspace& ws, int link,
                       const Vec3& r_link_m, Eigen::Ref<MatX> J_dot);

/// d/dt of linkJacobian(model, ws, link): pointJacobianRate at the link's origin. Not on the
/// right-hand side (the SRMTP does not form T_dot); for callers and tests.
void linkJacobianRate(const RobotModel& model, const DynamicsWorkspace& ws, int link,
                      Eigen::Ref<MatX> J_dot);

/// d/dt of pointJacobianFromLink(model, ws, root, link, r_link_m, ., blocks) along the motion
/// (the rows of `blocks`; the others zero). Requires updateKinematics and updateVelocities.
void pointJacobianFromLinkRate(const RobotModel& model, const DynamicsWorkspace& ws, int root,
                               int link, const Vec3& r_link_m, Eigen::Ref<MatX> J_dot,
                               JacobianBlocks blocks = JacobianBlocks::kBoth);

/// pointJacobianFromLinkRate(model, ws, root, link, r_link_m, J_dot) * x (both blocks) without
/// forming J_dot: one rotation for the sum of the columns. No allocation.
Vec6 pointJacobianFromLinkRateTimes(const RobotModel& model, const DynamicsWorkspace& ws,
                                    int root, int link, const Vec3& r_link_m,
                                    const Eigen::Ref<const VecX>& x);

}  // namespace aiauv
