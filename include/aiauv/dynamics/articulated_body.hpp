#pragma once
// Forward dynamics by the articulated-body algorithm (Featherstone 2008, ch. 7): O(n), without
// forming M or factorising it. Link inertias are general symmetric positive definite 6x6 (rigid
// body plus added mass at the link origin); the velocity-dependent and restoring link wrenches
// are the ones computeNonlinearForce projects (computeNonlinearLinkWrenches), so the result is
// that of M^-1 (tau - C zeta - D zeta - g) up to rounding.
#include "aiauv/dynamics/workspace.hpp"

namespace aiauv {

/// zeta_dot = M^-1 (tau - n) with n = C zeta + D zeta + g, by the articulated-body algorithm.
/// Requires updateKinematics and updateVelocities. Overwrites ws.bias_link_wrench,
/// ws.link_accel and the articulated_* scratch; leaves ws.mass_matrix and ws.nonlinear_force
/// as they were.
/// Throws NumericalError (forward_dynamics.hpp) if an articulated inertia is not positive
/// definite (a non-finite state). tau, zeta_dot: dim nv.
void articulatedBodyForwardDynamics(const RobotModel& model, DynamicsWorkspace& ws,
                                    const Eigen::Ref<const VecX>& tau, Eigen::Ref<VecX> zeta_dot);
/// The same with ws.bias_link_wrench already current (computeNonlinearLinkWrenches of this
/// state, e.g. by a controller's inverse dynamics on the same model and state).
void articulatedBodyForwardDynamicsWithBias(const RobotModel& model, DynamicsWorkspace& ws,
                                            const Eigen::Ref<const VecX>& tau,
                                            Eigen::Ref<VecX> zeta_dot);

}  // namespace aiauv
