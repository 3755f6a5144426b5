#include "aiauv/dynamics/kinematics.hpp"

#include <cmath>

#include "aiauv/math/rotation.hpp"

namespace aiauv {
namespace {

Mat3 jointRotation(const TreeEdge& e, double q) {
  if (e.coordinate_axis < 0) return axisAngleRotation(e.axis, q);
  const double s = e.axis_sign * std::sin(q), c = std::cos(q);
  Mat3 R;
  switch (e.coordinate_axis) {
    case 0:
      R << 1, 0, 0, 0, c, -s, 0, s, c;
      break;
    case 1:
      R << c, 0, s, 0, 1, 0, -s, 0, c;
      break;
    default:
      R << c, -s, 0, s, c, 0, 0, 0, 1;
      break;
  }
  return R;
}

}  // namespace

void updateKinematics(const RobotModel& model, DynamicsWorkspace& ws, const Configuration& config) {
  const auto& tree = model.tree();
  const int base = model.baseLink();
  ws.T_parent_link[base] = Transform::identity();
  ws.T_world_link[base].R = config.q_world_base.toRotationMatrix();
  ws.T_world_link[base].p = config.p_world_base_m;
  for (size_t k = 1; k < tree.size(); ++k) {
    const TreeEdge& e = tree[k];
    const Mat3 R_joint = jointRotation(e, config.joint_angles_rad[e.joint]);
    Transform& T = ws.T_parent_link[e.link];
    if (e.pre_rotation_identity)
      T.R = R_joint;
    else
      T.R.noalias() = e.pre.R * R_joint;
    T.p = e.pre.p;
    if (e.has_post) T = T * e.post;
    const Transform& T_wp = ws.T_world_link[e.tree_parent];
    ws.T_world_link[e.link] = T_wp * T;
    // The joint frame (after `pre`) holds the axis; its origin lies on the axis.
    ws.joint_point_world[e.joint] = T_wp.apply(e.pre.p);
    ws.joint_axis_world[e.joint].noalias() =
        T_wp.R * (e.pre_rotation_identity ? e.axis : Vec3(e.pre.R * e.axis));
  }
}

void updateVelocities(const RobotModel& model, DynamicsWorkspace& ws,
                      const Eigen::Ref<const VecX>& zeta) {
  const auto& tree = model.tree();
  const int base = model.baseLink();
  ws.nu_link[base] = zeta.head<6>();
  ws.nu_dot_bias_link[base].setZero();
  for (size_t k = 1; k < tree.size(); ++k) {
    const TreeEdge& e = tree[k];
    const Transform& T = ws.T_parent_link[e.link];
    Vec6& nu = ws.nu_link[e.link];
    Vec6& nu_dot_bias = ws.nu_dot_bias_link[e.link];
    nu = twistToChild(T, ws.nu_link[e.tree_parent]);
    nu_dot_bias = twistToChild(T, ws.nu_dot_bias_link[e.tree_parent]);
    if (e.has_post) {
      const Vec6 joint_twist = e.motion_subspace * zeta[6 + e.joint];
      nu += joint_twist;
      nu_dot_bias += motionCross(nu, joint_twist);
    } else {
      // A joint at the link origin, S = [0; axis]: the zero half adds nothing (the same sums).
      const Vec3 w_joint = e.motion_subspace.tail<3>() * zeta[6 + e.joint];
      nu.tail<3>() += w_joint;
      nu_dot_bias.head<3>() += nu.head<3>().cross(w_joint);
      nu_dot_bias.tail<3>() += nu.tail<3>().cross(w_joint);
    }
  }
  // Hydrodynamics sees the twist relative to the water: a constant, irrotational current only
  // shifts the linear part, by the current expressed in each link's frame.
  const Vec3& current = model.fluid().current_world_m_s;
  for (int i = 0; i < model.numLinks(); ++i) {
    ws.nu_rel_link[i] = ws.nu_link[i];
    if (model.hasCurrent())
      ws.nu_rel_link[i].head<3>() -= ws.T_world_link[i].R.transpose() * current;
  }
}

}  // namespace aiauv
