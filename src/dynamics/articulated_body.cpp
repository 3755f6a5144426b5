#include "aiauv/dynamics/articulated_body.hpp"

#include <cmath>

#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/math/small_spd.hpp"
#include "aiauv/math/spatial.hpp"

namespace aiauv {

void articulatedBodyForwardDynamics(const RobotModel& model, DynamicsWorkspace& ws,
                                    const Eigen::Ref<const VecX>& tau, Eigen::Ref<VecX> zeta_dot) {
  computeNonlinearLinkWrenches(model, ws);
  articulatedBodyForwardDynamicsWithBias(model, ws, tau, zeta_dot);
}

void articulatedBodyForwardDynamicsWithBias(const RobotModel& model, DynamicsWorkspace& ws,
                                            const Eigen::Ref<const VecX>& tau,
                                            Eigen::Ref<VecX> zeta_dot) {
  const auto& tree = model.tree();
  const int n_edges = static_cast<int>(tree.size());
  const int base = model.baseLink();
  // The link wrenches at zero generalized acceleration (velocity products, drag, restoring):
  // with a_i = J_i zeta_dot the acceleration from zeta_dot alone, link i needs
  // f_i = I_i a_i + w_i, so the recursion runs on a_i with bias wrenches w_i and no
  // velocity-product terms of its own.
  for (int i = 0; i < model.numLinks(); ++i) {
    ws.articulated_inertia[i] = model.link(i).inertia;
    ws.articulated_bias[i] = ws.bias_link_wrench[i];
  }
  // Backward: each subtree's articulated inertia and bias, with its joint's motion eliminated,
  // carried to the parent. Children come after their parents in the traversal.
  for (int k = n_edges - 1; k >= 1; --k) {
    const TreeEdge& e = tree[k];
    const Vec6& S = e.motion_subspace;
    const Mat6& I_A = ws.articulated_inertia[e.link];
    Vec6& p_A = ws.articulated_bias[e.link];
    Vec6& U = ws.articulated_U[e.joint];
    double D = 0.0, u = tau[6 + e.joint];
    if (e.has_post) {
      U.noalias() = I_A * S;
      D = S.dot(U);
      u -= S.dot(p_A);
    } else if (e.coordinate_axis >= 0) {
      // A coordinate-axis joint at the link origin, S = s e_c: U is a column of I^A, D and
      // S^T p^A single entries (the products with S's zeros added nothing).
      const int c = 3 + e.coordinate_axis;
      const double s = S[c];
      U = s * I_A.col(c);
      D = s * U[c];
      u -= s * p_A[c];
    } else {
      // A joint at the link origin: S = [0; axis], half the products.
      const Vec3 axis = S.tail<3>();
      U.noalias() = I_A.rightCols<3>() * axis;
      D = axis.dot(U.tail<3>());
      u -= axis.dot(p_A.tail<3>());
    }
    if (!(D > 0.0) || !std::isfinite(D))
      throw NumericalError("articulated inertia is not positive definite (non-finite state?)");
    const double D_inv = 1.0 / D;
    ws.articulated_D_inv[e.joint] = D_inv;
    ws.articulated_u[e.joint] = u;
    p_A.noalias() += (u * D_inv) * U;
    // I^A - D^-1 U U^T carried to the parent in one pass (the downdated matrix is not stored).
    // Edges without fixed rotations rotate about their (coordinate) joint axis only.
    const Transform& T = ws.T_parent_link[e.link];
    addDowndatedInertiaToParent(T, I_A, U, D_inv, e.shape.axis,
                                ws.articulated_inertia[e.tree_parent]);
    ws.articulated_bias[e.tree_parent] += wrenchToParent(T, p_A, e.shape);
  }
  // The floating base: I^A_b a_b = tau_b - p^A_b (the factor overwrites I^A_b, scratch).
  Vec6& a_base = ws.link_accel[base];
  a_base = tau.head<6>() - ws.articulated_bias[base];
  if (!solveSpd6InPlace(ws.articulated_inertia[base], a_base))
    throw NumericalError("base articulated inertia is not positive definite (non-finite state?)");
  zeta_dot.head<6>() = a_base;
  // Forward: each joint's acceleration from its parent's, then the link's.
  for (int k = 1; k < n_edges; ++k) {
    const TreeEdge& e = tree[k];
    // The link's acceleration is formed in registers and stored once, as whole packets (an
    // in-place a.tail<3>() += ... stalled on store forwarding, as does reading it back).
    const Vec6 a_joint =
        twistToChild(ws.T_parent_link[e.link], ws.link_accel[e.tree_parent], e.shape);
    const double q_ddot = (ws.articulated_u[e.joint] - ws.articulated_U[e.joint].dot(a_joint)) *
                          ws.articulated_D_inv[e.joint];
    zeta_dot[6 + e.joint] = q_ddot;
    const Vec6& S = e.motion_subspace;
    if (e.has_post)
      ws.link_accel[e.link] = a_joint + q_ddot * S;
    else
      ws.link_accel[e.link] = spatial_detail::plusAngular(a_joint, q_ddot * S.tail<3>());
  }
}

}  // namespace aiauv
