#include "aiauv/dynamics/jacobians.hpp"

#include "aiauv/math/spatial.hpp"
#include "dynamics/tree_path.hpp"

namespace aiauv {

void linkJacobian(const RobotModel& model, const DynamicsWorkspace& ws, int link,
                  Eigen::Ref<MatX> J) {
  pointJacobian(model, ws, link, Vec3::Zero(), J);
}

void pointJacobian(const RobotModel& model, const DynamicsWorkspace& ws, int link,
                   const Vec3& r_link_m, Eigen::Ref<MatX> J) {
  // The geometric Jacobian is the re-rooted one with the base as the root: the base's twist
  // carried to the point plus every joint supporting the link (all with sign +1).
  pointJacobianFromLink(model, ws, model.baseLink(), link, r_link_m, J);
}

void pointJacobianFromLink(const RobotModel& model, const DynamicsWorkspace& ws, int root,
                           int link, const Vec3& r_link_m, Eigen::Ref<MatX> J,
                           JacobianBlocks blocks) {
  // As pointJacobian with the root link in the base's place: its twist carried to the point,
  // then the joints between the two links, in the inertial frame, rotated into the link frame.
  const bool linear = hasBlock(blocks, JacobianBlocks::kLinear);
  const bool angular = hasBlock(blocks, JacobianBlocks::kAngular);
  const Transform& T_wi = ws.T_world_link[link];
  const Transform& T_wc = ws.T_world_link[root];
  const Vec3 p = T_wi.apply(r_link_m);
  const Mat3 Rt = T_wi.R.transpose();
  dynamics_detail::setZero(J);
  const Mat3 R_ic = Rt * T_wc.R;
  if (linear) {
    J.topLeftCorner<3, 3>() = R_ic;
    J.block<3, 3>(0, 3).noalias() = -Rt * skew(p - T_wc.p) * T_wc.R;
  }
  if (angular) J.block<3, 3>(3, 3) = R_ic;
  dynamics_detail::forEachJointBetween(model, link, root, [&](const TreeEdge& e, double sign) {
    const int j = e.joint;
    const Vec3& a = ws.joint_axis_world[j];
    if (linear)
      J.block<3, 1>(0, 6 + j).noalias() = sign * (Rt * a.cross(p - ws.joint_point_world[j]));
    if (angular) J.block<3, 1>(3, 6 + j).noalias() = sign * (Rt * a);
  });
}

}  // namespace aiauv
