#include "aiauv/dynamics/jacobian_rates.hpp"

#include "dynamics/tree_path.hpp"

namespace aiauv {
namespace {

// Velocity of link i's point p (inertial frame) and the link's angular velocity (inertial).
struct WorldMotion {
  Vec3 omega;  ///< angular velocity, inertial frame [rad/s]
  Vec3 v_origin;  ///< velocity of the link origin, inertial frame [m/s]
  Vec3 origin;    ///< link origin, inertial frame [m]
  Vec3 pointVelocity(const Vec3& point_world) const {
    return v_origin + omega.cross(point_world - origin);
  }
};

WorldMotion worldMotion(const DynamicsWorkspace& ws, int link) {
  const Transform& T = ws.T_world_link[link];
  const Vec6& nu = ws.nu_link[link];
  return {T.R * nu.tail<3>(), T.R * nu.head<3>(), T.p};
}

}  // namespace

void linkJacobianRate(const RobotModel& model, const DynamicsWorkspace& ws, int link,
                      Eigen::Ref<MatX> J_dot) {
  pointJacobianRate(model, ws, link, Vec3::Zero(), J_dot);
}

void pointJacobianRate(const RobotModel& model, const DynamicsWorkspace& ws, int link,
                       const Vec3& r_link_m, Eigen::Ref<MatX> J_dot) {
  pointJacobianFromLinkRate(model, ws, model.baseLink(), link, r_link_m, J_dot);
}

void pointJacobianFromLinkRate(const RobotModel& model, const DynamicsWorkspace& ws, int root,
                               int link, const Vec3& r_link_m, Eigen::Ref<MatX> J_dot,
                               JacobianBlocks blocks) {
  // pointJacobianFromLink forms each column in the inertial frame, (l_k; a_k) with
  // l_k = a_k x (p - o_k) for a rotation about the axis a_k through o_k and l_k = d_k for a
  // translation, and rotates it into the link frame: J = R^T J_w. Hence
  // J_dot = R^T (J_w_dot - omega_i x J_w) block by block, with a_dot = omega_c x a (the axis is
  // fixed in the body c that carries it), o_dot and p_dot the velocities of those points. The
  // root's axes R_c e_k move with omega_c, its origin with v_c; the joints between the two links
  // come with their signs.
  const bool linear = hasBlock(blocks, JacobianBlocks::kLinear);
  const bool angular = hasBlock(blocks, JacobianBlocks::kAngular);
  const Transform& T_wi = ws.T_world_link[link];
  const Mat3 Rt = T_wi.R.transpose();
  const WorldMotion mi = worldMotion(ws, link), mc = worldMotion(ws, root);
  const Vec3 p = T_wi.apply(r_link_m);
  const Vec3 p_dot = mi.pointVelocity(p);
  const Mat3& R_c = ws.T_world_link[root].R;
  const Vec3 d = p - mc.origin, d_dot = p_dot - mc.v_origin;
  J_dot.setZero();
  for (int k = 0; k < 3; ++k) {
    const Vec3 a = R_c.col(k), a_dot = mc.omega.cross(a);
    const Vec3 axis_rate = Rt * (a_dot - mi.omega.cross(a));  // d/dt (R_i^T a)
    if (linear) {
      J_dot.block<3, 1>(0, k) = axis_rate;  // translation along a
      const Vec3 l = a.cross(d);            // rotation about a through root's origin
      const Vec3 l_dot = a_dot.cross(d) + a.cross(d_dot);
      J_dot.block<3, 1>(0, 3 + k).noalias() = Rt * (l_dot - mi.omega.cross(l));
    }
    if (angular) J_dot.block<3, 1>(3, 3 + k) = axis_rate;
  }
  dynamics_detail::forEachJointBetween(model, link, root, [&](const TreeEdge& e, double sign) {
    const int j = e.joint;
    const WorldMotion m_axis = worldMotion(ws, e.link);  // the edge's child carries the axis
    const Vec3& a = ws.joint_axis_world[j];
    const Vec3 a_dot = m_axis.omega.cross(a);
    if (linear) {
      const Vec3& o = ws.joint_point_world[j];
      const Vec3 r = p - o, r_dot = p_dot - m_axis.pointVelocity(o);
      const Vec3 l = a.cross(r);
      const Vec3 l_dot = a_dot.cross(r) + a.cross(r_dot);
      J_dot.block<3, 1>(0, 6 + j).noalias() = sign * (Rt * (l_dot - mi.omega.cross(l)));
    }
    if (angular) J_dot.block<3, 1>(3, 6 + j).noalias() = sign * (Rt * (a_dot - mi.omega.cross(a)));
  });
}

}  // namespace aiauv
