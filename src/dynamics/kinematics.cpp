#include "aiauv/dynamics/kinematics.hpp"

#include <cmath>

#include "aiauv/math/rotation.hpp"
#include "aiauv/math/sincos.hpp"

namespace aiauv {
namespace {

Mat3 jointRotation(const TreeEdge& e, double q) {
  if (e.coordinate_axis < 0) return axisAngleRotation(e.axis, q);
  double s = 0.0, c = 0.0;
  sinCos(q, s, c);  // inline (math/sincos.hpp): a third of libm's sincos per joint
  s *= e.axis_sign;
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
  ws.setConfiguration(config);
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
    Transform& T_wl = ws.T_world_link[e.link];
    if (e.shape.axis < 0) {
      T_wl = T_wp * T;
    } else {
      // T = [plane rotation about axis a, pre.p]: R_wp R mixes two of R_wp's columns and
      // keeps the third; with p along x, R_wp p is a scaled column (the same sums without
      // the products with T's zeros and ones).
      const int a = e.shape.axis, i = (a + 1) % 3, j = (a + 2) % 3;
      T_wl.R.col(a) = T_wp.R.col(a);
      T_wl.R.col(i) = T_wp.R.col(i) * T.R(i, i) + T_wp.R.col(j) * T.R(j, i);
      T_wl.R.col(j) = T_wp.R.col(i) * T.R(i, j) + T_wp.R.col(j) * T.R(j, j);
      if (e.shape.along_x)
        T_wl.p = T_wp.R.col(0) * T.p.x() + T_wp.p;
      else
        T_wl.p = T_wp.R * T.p + T_wp.p;
    }
    // The joint frame (after `pre`) holds the axis; its origin lies on the axis (without a
    // post transform, the link's origin).
    ws.joint_point_world[e.joint] = e.has_post ? T_wp.apply(e.pre.p) : T_wl.p;
    if (e.pre_rotation_identity && e.coordinate_axis >= 0)
      ws.joint_axis_world[e.joint] = T_wp.R.col(e.coordinate_axis) * e.axis[e.coordinate_axis];
    else
      ws.joint_axis_world[e.joint].noalias() =
          T_wp.R * (e.pre_rotation_identity ? e.axis : Vec3(e.pre.R * e.axis));
  }
  ws.markComputed(Stage::kKinematics);
}

void updateVelocities(const RobotModel& model, DynamicsWorkspace& ws,
                      const Eigen::Ref<const VecX>& zeta) {
  ws.setVelocity(zeta);
  const auto& tree = model.tree();
  const int base = model.baseLink();
  ws.nu_link[base] = zeta.head<6>();
  ws.nu_dot_bias_link[base].setZero();
  for (size_t k = 1; k < tree.size(); ++k) {
    const TreeEdge& e = tree[k];
    const Transform& T = ws.T_parent_link[e.link];
    // Both twists are formed as values and stored once, as whole packets: in-place updates of
    // their halves stalled on store forwarding (perf); the same sums.
    const Vec6 nu_carried = twistToChild(T, ws.nu_link[e.tree_parent], e.shape);
    const Vec6 bias_carried = twistToChild(T, ws.nu_dot_bias_link[e.tree_parent], e.shape);
    if (e.has_post) {
      const Vec6 joint_twist = e.motion_subspace * zeta[6 + e.joint];
      const Vec6 nu = nu_carried + joint_twist;
      ws.nu_link[e.link] = nu;
      ws.nu_dot_bias_link[e.link] = bias_carried + motionCross(nu, joint_twist);
    } else {
      // A joint at the link origin, S = [0; axis]: the zero half adds nothing (the same sums).
      const Vec3 w_joint = e.motion_subspace.tail<3>() * zeta[6 + e.joint];
      const Vec6 nu = spatial_detail::plusAngular(nu_carried, w_joint);
      ws.nu_link[e.link] = nu;
      Vec3 v, w, bias_v, bias_w;
      spatial_detail::toHalves(nu, v, w);
      spatial_detail::toHalves(bias_carried, bias_v, bias_w);
      ws.nu_dot_bias_link[e.link] =
          spatial_detail::fromHalves(bias_v + v.cross(w_joint), bias_w + w.cross(w_joint));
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
  ws.markComputed(Stage::kVelocities);
}

}  // namespace aiauv
