#include "aiauv/dynamics/jacobian_rates.hpp"

#include "dynamics/tree_path.hpp"

namespace aiauv {

void linkJacobianRate(const RobotModel& model, const DynamicsWorkspace& ws, int link,
                      Eigen::Ref<MatX> J_dot) {
  pointJacobianRate(model, ws, link, Vec3::Zero(), J_dot);
}

void pointJacobianRate(const RobotModel& model, const DynamicsWorkspace& ws, int link,
                       const Vec3& r_link_m, Eigen::Ref<MatX> J_dot) {
  pointJacobianFromLinkRate(model, ws, model.baseLink(), link, r_link_m, J_dot);
}

namespace {

// The columns of d/dt pointJacobianFromLink before their rotation into the link frame:
// emit(col, sign, l_rel, a_rel) for each column that can be non-zero, J_dot's column being
// sign R^T (l_rel; a_rel) (l_rel only with `linear`). pointJacobianFromLink forms each column
// in the inertial frame, (l; a) with l = a x r for a rotation about the axis a through o
// (r = p - o) and l = a for a translation along it, and rotates it into the link frame:
// J = R^T J_w. Hence J_dot = R^T (J_w_dot - w_i x J_w) column by column, with a_dot = w_c x a
// (the axis is fixed in the body c that carries it, angular velocity w_c): the angular part is
// (w_c - w_i) x a, and with the Jacobi identity the linear part l_dot - w_i x l =
// ((w_c - w_i) x a) x r + a x (r_dot - w_i x r). The root's axes R_c e_k move with the root
// (through its origin), the joints between the two links come with their signs.
template <typename Emit>
void forEachRateColumn(const RobotModel& model, const DynamicsWorkspace& ws, int root, int link,
                       const Vec3& r_link_m, bool linear, Emit&& emit) {
  const Transform& T_wi = ws.T_world_link[link];
  const Vec6& nu_i = ws.nu_link[link];
  const Vec3 w_i = T_wi.R * nu_i.tail<3>();
  const Vec3 p = T_wi.apply(r_link_m);
  const Vec3 p_dot = T_wi.R * (nu_i.head<3>() + nu_i.tail<3>().cross(r_link_m));
  const auto column = [&](Eigen::Index col, double sign, const Vec3& a, const Vec3& w,
                          const Vec3& r, const Vec3& r_dot) {
    const Vec3 a_rel = (w - w_i).cross(a);  // a_dot - w_i x a
    if (linear)
      emit(col, sign, Vec3(a_rel.cross(r) + a.cross(r_dot - w_i.cross(r))), a_rel);
    else
      emit(col, sign, Vec3::Zero(), a_rel);
  };
  {
    const Transform& T_wc = ws.T_world_link[root];
    const Vec6& nu_c = ws.nu_link[root];
    const Vec3 w_c = T_wc.R * nu_c.tail<3>();
    const Vec3 d = p - T_wc.p, d_dot = p_dot - T_wc.R * nu_c.head<3>();
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = T_wc.R.col(k);
      if (linear) emit(k, 1.0, Vec3((w_c - w_i).cross(a)), Vec3::Zero());  // along a: l = a
      column(3 + k, 1.0, a, w_c, d, d_dot);  // about a through the root's origin
    }
  }
  dynamics_detail::forEachJointBetween(model, link, root, [&](const TreeEdge& e, double sign) {
    const int j = e.joint;
    const Transform& T_we = ws.T_world_link[e.link];  // the edge's child carries the axis
    const Vec6& nu_e = ws.nu_link[e.link];
    const Vec3 w_e = T_we.R * nu_e.tail<3>();
    const Vec3& a = ws.joint_axis_world[j];
    if (!linear) {
      column(6 + j, sign, a, w_e, Vec3::Zero(), Vec3::Zero());
      return;
    }
    const Vec3& o = ws.joint_point_world[j];
    const Vec3 o_dot = T_we.R * nu_e.head<3>() + w_e.cross(o - T_we.p);
    column(6 + j, sign, a, w_e, p - o, p_dot - o_dot);
  });
}

}  // namespace

void pointJacobianFromLinkRate(const RobotModel& model, const DynamicsWorkspace& ws, int root,
                               int link, const Vec3& r_link_m, Eigen::Ref<MatX> J_dot,
                               JacobianBlocks blocks) {
  const bool linear = hasBlock(blocks, JacobianBlocks::kLinear);
  const bool angular = hasBlock(blocks, JacobianBlocks::kAngular);
  const Mat3& R = ws.T_world_link[link].R;
  dynamics_detail::setZero(J_dot);
  forEachRateColumn(model, ws, root, link, r_link_m, linear,
                    [&](Eigen::Index col, double sign, const Vec3& l_rel, const Vec3& a_rel) {
                      double* out = J_dot.col(col).data();
                      if (linear) Eigen::Map<Vec3>(out).noalias() = sign * (R.transpose() * l_rel);
                      if (angular)
                        Eigen::Map<Vec3>(out + 3).noalias() = sign * (R.transpose() * a_rel);
                    });
}

Vec6 pointJacobianFromLinkRateTimes(const RobotModel& model, const DynamicsWorkspace& ws,
                                    int root, int link, const Vec3& r_link_m,
                                    const Eigen::Ref<const VecX>& x) {
  // sum_col sign x_col R^T (l_rel; a_rel) = R^T sum_col ...: one rotation for the product.
  Vec3 l_sum = Vec3::Zero(), a_sum = Vec3::Zero();
  forEachRateColumn(model, ws, root, link, r_link_m, true,
                    [&](Eigen::Index col, double sign, const Vec3& l_rel, const Vec3& a_rel) {
                      const double weight = sign * x[col];
                      l_sum += weight * l_rel;
                      a_sum += weight * a_rel;
                    });
  const Mat3& R = ws.T_world_link[link].R;
  Vec6 out;
  out.head<3>().noalias() = R.transpose() * l_sum;
  out.tail<3>().noalias() = R.transpose() * a_sum;
  return out;
}

}  // namespace aiauv
