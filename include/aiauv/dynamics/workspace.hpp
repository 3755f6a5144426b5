#pragma once
// Mutable workspace of the dynamics algorithms, sized once from a RobotModel (the Pinocchio
// Model/Data split). Nothing in the hot path allocates once a workspace exists. Per-link arrays
// are indexed by link index, per-joint arrays by joint index.
#include <vector>

#include "aiauv/math/spatial.hpp"
#include "aiauv/model/robot_model.hpp"

namespace aiauv {

struct DynamicsWorkspace {
  explicit DynamicsWorkspace(const RobotModel& model);

  // Stage 1, updateKinematics(): poses.
  std::vector<Transform> T_parent_link;  ///< tree parent frame -> link frame (base: identity)
  std::vector<Transform> T_world_link;   ///< link frame -> inertial frame
  std::vector<Vec3> joint_axis_world;    ///< tree-direction joint axis, inertial frame
  std::vector<Vec3> joint_point_world;   ///< a point on the joint axis, inertial frame [m]

  // Stage 2, updateVelocities(): twists.
  std::vector<Vec6> nu_link;           ///< body twist of each link, link frame
  std::vector<Vec6> nu_rel_link;       ///< body twist relative to the current, link frame
  std::vector<Vec6> nu_dot_bias_link;  ///< J_dot_i zeta: body acceleration at zeta_dot = 0

  // Scratch of the recursive algorithms.
  std::vector<Mat6> composite_inertia;  ///< CRBA composite inertia, link frame
  std::vector<Vec6> link_wrench;        ///< wrench accumulated on each link, link frame
  /// computeNonlinearLinkWrenches: each link's Kirchhoff terms at the velocity-product
  /// acceleration, drag and restoring, link frame (ABA's bias wrenches, RNEA's at zeta_dot = 0)
  std::vector<Vec6> bias_link_wrench;
  std::vector<Vec6> restoring_link_wrench;  ///< computeRestoringForce: gravity and buoyancy
  std::vector<Vec6> link_accel;         ///< body accelerations (inverse and ABA forward dynamics)
  std::vector<Mat6> articulated_inertia;  ///< ABA: articulated-body inertia, link frame
  std::vector<Vec6> articulated_bias;     ///< ABA: articulated bias wrench, link frame
  std::vector<Vec6> articulated_U;        ///< ABA, per joint: U = I^A S
  VecX articulated_D_inv;                 ///< ABA, per joint: 1 / (S^T U)
  VecX articulated_u;                     ///< ABA, per joint: tau_j - S^T p^A

  // Results.
  MatX mass_matrix;       ///< M(q), dim nv x nv
  VecX bias_force;        ///< C(q, zeta) zeta
  VecX drag_force;        ///< D(q, zeta) zeta
  VecX restoring_force;   ///< g(q, R)
  VecX nonlinear_force;   ///< C zeta + D zeta + g
  MatX actuation_matrix;  ///< B(q), dim nv x (thrusters + joints)
  VecX rhs;               ///< scratch for forward dynamics
  MatX mass_cholesky;     ///< lower triangle: Cholesky factor L of M (forward dynamics)
};

}  // namespace aiauv
