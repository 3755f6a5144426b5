#include "aiauv/dynamics/generalized_forces.hpp"

#include "aiauv/model/hull_physics.hpp"
#include "aiauv/model/link_physics.hpp"

namespace aiauv {
namespace {

// Inertial wrench of link i at body acceleration a (link frame): Kirchhoff's equations for the
// rigid body on absolute velocities and for the added mass on velocities relative to the
// current. For a constant irrotational current u_c (link frame), d/dt of the relative twist
// is a - a_c with a_c = [-w x u_c; 0] (Fossen 2011, section 8.3).
__attribute__((always_inline)) inline Vec6 inertialWrench(const RobotModel& model,
                                                          const DynamicsWorkspace& ws, int i,
                                                          const Vec6& a) {
  const LinkModel& link = model.link(i);
  const Vec6& nu = ws.nu_link[i];
  if (!model.hasCurrent()) return link.inertia * a + forceCross(nu, link.inertia * nu);
  const Vec6& nu_r = ws.nu_rel_link[i];
  const Vec3 u_c = nu.head<3>() - nu_r.head<3>();
  Vec6 a_c;
  a_c << -nu.tail<3>().cross(u_c), Vec3::Zero();
  return link.inertia * a + forceCross(nu, link.rigid_body_inertia * nu) - link.added_mass * a_c +
         forceCross(nu_r, link.added_mass * nu_r);
}

__attribute__((always_inline)) inline Vec6 dragWrench(const RobotModel& model,
                                                      const DynamicsWorkspace& ws, int i) {
  const LinkModel& link = model.link(i);
  switch (link.hydrodynamic_model) {
    case HydrodynamicModel::kCylinder:
      break;
    case HydrodynamicModel::kHull:
      return hullDampingWrench(link.hull_damping, ws.nu_rel_link[i]);
    case HydrodynamicModel::kNone:
      return Vec6::Zero();
  }
  return linkDragWrench(link.drag, ws.nu_rel_link[i]);
}

// linkRestoringWrench from the link's net mass and first moment (LinkModel), with gravity
// along -z: g_l = R^T g is the third row of R times -g (the products with g's zeros dropped).
__attribute__((always_inline)) inline Vec6 restoringWrench(const RobotModel& model,
                                                           const DynamicsWorkspace& ws, int i) {
  const LinkModel& link = model.link(i);
  const Vec3 g_link = ws.T_world_link[i].R.row(2).transpose() * -model.fluid().gravity_m_s2;
  Vec6 out;
  out.head<3>() = -link.net_mass_kg * g_link;
  out.tail<3>() = g_link.cross(link.net_first_moment_kg_m);  // -(r x g_l)
  return out;
}

// f += restoringWrench(model, ws, i), entry by entry from scalars (the same products and sums).
// Formed as a Vec6 temporary, GCC packs g_l's components into vectors through the stack: a
// store-forwarding stall per link (perf: 6.5 % of the plant's time).
__attribute__((always_inline)) inline void addRestoringWrench(const RobotModel& model,
                                                              const DynamicsWorkspace& ws, int i,
                                                              Vec6& f) {
  const LinkModel& link = model.link(i);
  const Mat3& R = ws.T_world_link[i].R;
  const double minus_g = -model.fluid().gravity_m_s2;
  const double gx = R(2, 0) * minus_g, gy = R(2, 1) * minus_g, gz = R(2, 2) * minus_g;
  const double minus_m = -link.net_mass_kg;
  const Vec3& c = link.net_first_moment_kg_m;
  f[0] += minus_m * gx;
  f[1] += minus_m * gy;
  f[2] += minus_m * gz;
  f[3] += gy * c.z() - gz * c.y();
  f[4] += gz * c.x() - gx * c.z();
  f[5] += gx * c.y() - gy * c.x();
}

}  // namespace

void projectLinkWrenches(const RobotModel& model, DynamicsWorkspace& ws, Eigen::Ref<VecX> tau) {
  const auto& tree = model.tree();
  for (size_t k = tree.size() - 1; k >= 1; --k) {
    const TreeEdge& e = tree[k];
    const Vec6& f = ws.link_wrench[e.link];
    tau[6 + e.joint] = e.motion_subspace.dot(f);
    ws.link_wrench[e.tree_parent] += wrenchToParent(ws.T_parent_link[e.link], f, e.shape);
  }
  tau.head<6>() = ws.link_wrench[model.baseLink()];
}

void computeBiasForce(const RobotModel& model, DynamicsWorkspace& ws) {
  for (int i = 0; i < model.numLinks(); ++i)
    ws.link_wrench[i] = inertialWrench(model, ws, i, ws.nu_dot_bias_link[i]);
  projectLinkWrenches(model, ws, ws.bias_force);
}

void computeDragForce(const RobotModel& model, DynamicsWorkspace& ws) {
  for (int i = 0; i < model.numLinks(); ++i)
    ws.link_wrench[i] = dragWrench(model, ws, i);
  projectLinkWrenches(model, ws, ws.drag_force);
}

void computeRestoringForce(const RobotModel& model, DynamicsWorkspace& ws) {
  for (int i = 0; i < model.numLinks(); ++i) {
    ws.restoring_link_wrench[i] = restoringWrench(model, ws, i);
    ws.link_wrench[i] = ws.restoring_link_wrench[i];
  }
  projectLinkWrenches(model, ws, ws.restoring_force);
  ws.markComputed(Stage::kRestoringWrenches);
}

void computeNonlinearLinkWrenches(const RobotModel& model, DynamicsWorkspace& ws) {
  // The restoring wrenches of this configuration, if computed, give the same sums.
  const bool restoring_ready = ws.isCurrent(Stage::kRestoringWrenches);
  for (int i = 0; i < model.numLinks(); ++i) {
    Vec6& f = ws.bias_link_wrench[i];
    f = inertialWrench(model, ws, i, ws.nu_dot_bias_link[i]) + dragWrench(model, ws, i);
    if (restoring_ready)
      f += ws.restoring_link_wrench[i];
    else
      addRestoringWrench(model, ws, i, f);
  }
  ws.markComputed(Stage::kBiasWrenches);
}

void computeNonlinearForce(const RobotModel& model, DynamicsWorkspace& ws) {
  computeNonlinearLinkWrenches(model, ws);
  ws.link_wrench = ws.bias_link_wrench;  // same size: no allocation
  projectLinkWrenches(model, ws, ws.nonlinear_force);
}

void inverseDynamics(const RobotModel& model, DynamicsWorkspace& ws,
                     const Eigen::Ref<const VecX>& zeta_dot, Eigen::Ref<VecX> tau) {
  computeNonlinearLinkWrenches(model, ws);
  inverseDynamicsWithBias(model, ws, zeta_dot, tau);
}

void inverseDynamicsWithBias(const RobotModel& model, DynamicsWorkspace& ws,
                             const Eigen::Ref<const VecX>& zeta_dot, Eigen::Ref<VecX> tau) {
  const auto& tree = model.tree();
  const int base = model.baseLink();
  // a_i = J_i zeta_dot + J_dot_i zeta, and the link wrench is linear in a_i: f_i = I_i J_i
  // zeta_dot + w_i with w_i the bias wrench at J_dot_i zeta. Propagate J_i zeta_dot only.
  ws.link_accel[base] = zeta_dot.head<6>();
  for (size_t k = 1; k < tree.size(); ++k) {
    const TreeEdge& e = tree[k];
    Vec6& a = ws.link_accel[e.link];
    a = twistToChild(ws.T_parent_link[e.link], ws.link_accel[e.tree_parent], e.shape);
    if (e.has_post)
      a.noalias() += e.motion_subspace * zeta_dot[6 + e.joint];
    else
      a.tail<3>() += e.motion_subspace.tail<3>() * zeta_dot[6 + e.joint];
  }
  for (int i = 0; i < model.numLinks(); ++i)
    ws.link_wrench[i] = model.link(i).inertia * ws.link_accel[i] + ws.bias_link_wrench[i];
  projectLinkWrenches(model, ws, tau);
}

}  // namespace aiauv
