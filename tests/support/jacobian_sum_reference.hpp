#pragma once
// Independent reference for the equations of motion of docs/model.md, written as the
// Jacobian sums that define them:
//
//   M   = sum_i J_i^T M_i J_i
//   C z = sum_i J_i^T [ M_RB,i a_i + nu_i x* (M_RB,i nu_i)
//                      + M_A,i (a_i - a_c,i) + nu_r,i x* (M_A,i nu_r,i) ]   at zeta_dot = 0
//   D z = sum_i J_i^T d_i(nu_r,i),   g = sum_i J_i^T g_i(R_i)
//
// with a_i = J_dot_i zeta, nu x* h = [w x h_v; w x h_w + v x h_v] (Kirchhoff, including the
// Munk moment), relative twist nu_r,i = nu_i - [R_i^T v_c; 0] for a constant irrotational
// current v_c (inertial frame), and a_c,i = [-w_i x R_i^T v_c; 0] the body-frame rate of change
// of [R_i^T v_c; 0] (so that M_A,i (a_i - a_c,i) = M_A,i d/dt nu_r,i). The rigid-body part uses
// absolute velocities, every hydrodynamic term the relative ones. Without current this reduces to
// J_i^T [M_i a_i + nu_i x* (M_i nu_i)].
//
// Nothing here calls the library's multibody algorithms (kinematics, Jacobians, CRBA, RNEA,
// forward dynamics). It uses the RobotModel's data (links, joints, thrusters, inertias, drag
// constants), the math functions and the per-link functions linkDragWrench/hullDampingWrench/
// linkRestoringWrench.
// Forward kinematics walks the tree of JointModel::parent_link/child_link from
// model.baseLink() in both directions; q keeps the description's sign (the child frame is
// parent * placement * Rot(axis, q)). All geometry is built in the inertial frame.
#include <vector>

#include "aiauv/dynamics/plant_state.hpp"
#include "aiauv/math/types.hpp"
#include "aiauv/model/robot_model.hpp"

namespace aiauv::test {

struct ReferenceKinematics {
  std::vector<Mat3> R_world_link;  ///< per link index
  std::vector<Vec3> p_world_link;  ///< per link index, link origin [m]
  std::vector<MatX> J;             ///< body Jacobians 6 x nv, [linear; angular], link frame
  std::vector<Vec6> nu;            ///< J_i zeta
  std::vector<Vec6> J_dot_zeta;    ///< J_dot_i zeta, analytic
};

/// Poses, body Jacobians, twists and analytic J_dot zeta of every link.
ReferenceKinematics referenceKinematics(const RobotModel& model, const Configuration& config,
                                        const VecX& zeta);

struct ReferenceDynamics {
  MatX M;          ///< nv x nv
  VecX bias;       ///< C(q, zeta) zeta (with current terms as in the header comment)
  VecX drag;       ///< D(q, zeta) zeta
  VecX restoring;  ///< g(q, R)
  MatX thrusters;  ///< nv x numThrusters: columns J_i^T [e_k; r_k x e_k + m_k] (m_k: the pure
                   ///< moment per input of a rotor or torque source; e_k = 0 for the latter)
};

ReferenceDynamics referenceDynamics(const RobotModel& model, const Configuration& config,
                                    const VecX& zeta);

/// tau = M zeta_dot + C zeta + D zeta + g from the sums.
VecX referenceInverseDynamics(const RobotModel& model, const Configuration& config,
                              const VecX& zeta, const VecX& zeta_dot);

/// The matrix C(q, zeta) = sum_i J_i^T (M_i J_dot_i + C_i(nu_i) J_i) with
/// C_i(nu) = [0, -S(h_v); -S(h_v), -S(h_w)], h = M_i nu (no current terms), J_dot_i from central
/// differences of J_i along zeta with step h. Used for the skew-symmetry property.
MatX referenceCoriolisMatrix(const RobotModel& model, const Configuration& config, const VecX& zeta,
                             double h = 1e-6);

/// A curve through config with tangent zeta (own implementation, for finite differences):
/// p(t) = p + R v_b t, R(t) = R exp(S(w_b) t), q(t) = q + qdot t.
Configuration referenceAdvance(const Configuration& config, const VecX& zeta, double t);

}  // namespace aiauv::test
