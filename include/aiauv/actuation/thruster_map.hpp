#pragma once
// The actuation matrix of eq. (32): tau = B(q) u, B = [T(q) 0; T_q(q) I], u = [f_thr; u_q].
#include "aiauv/dynamics/workspace.hpp"

namespace aiauv {

/// ws.actuation_matrix = B(q), dim nv x (thrusters + joints). Column k < thrusters is
/// sum_i J_i^T [e_k; r_k x e_k] for thruster k on link i. Requires updateKinematics.
void computeActuationMatrix(const RobotModel& model, DynamicsWorkspace& ws);
/// B(q) of ws's configuration (the stage Stage::kActuationMatrix, dynamics/stages.hpp):
/// computed, with the kinematics it requires, only when not current.
void ensureActuationMatrix(const RobotModel& model, DynamicsWorkspace& ws);

/// tau = B u for B = ws.actuation_matrix as computeActuationMatrix forms it: [T 0; T_q I] with
/// num_thrusters columns [T; T_q], so tau = [T f; T_q f + u_q] (the zero block and the identity
/// are not multiplied: 14 x 7 products instead of 14 x 15 for the Eelume). u: dim thrusters +
/// joints, tau: dim nv; tau must not alias u.
void applyActuationMatrix(const MatX& B, int num_thrusters, const Eigen::Ref<const VecX>& u,
                          Eigen::Ref<VecX> tau);

/// Rank of the 6 x thrusters block T(q) of ws.actuation_matrix (SVD, relative tolerance).
int thrusterMatrixRank(const RobotModel& model, const DynamicsWorkspace& ws, double rel_tol = 1e-9);

}  // namespace aiauv
