#include "aiauv/dynamics/jacobians.hpp"

#include "aiauv/math/spatial.hpp"

namespace aiauv {

void linkJacobian(const RobotModel& model, const DynamicsWorkspace& ws, int link,
                  Eigen::Ref<MatX> J) {
  pointJacobian(model, ws, link, Vec3::Zero(), J);
}

void pointJacobian(const RobotModel& model, const DynamicsWorkspace& ws, int link,
                   const Vec3& r_link_m, Eigen::Ref<MatX> J) {
  // Geometric Jacobian in the inertial frame, rotated into the link frame at the end.
  const Transform& T_wi = ws.T_world_link[link];
  const Transform& T_wb = ws.T_world_link[model.baseLink()];
  const Vec3 p = T_wi.apply(r_link_m);
  const Mat3 Rt = T_wi.R.transpose();
  J.setZero();
  const Mat3 R_ib = Rt * T_wb.R;
  J.topLeftCorner<3, 3>() = R_ib;
  J.block<3, 3>(0, 3).noalias() = -Rt * skew(p - T_wb.p) * T_wb.R;
  J.block<3, 3>(3, 3) = R_ib;
  for (int j : model.supportingJoints(link)) {
    const Vec3& a = ws.joint_axis_world[j];
    J.block<3, 1>(0, 6 + j).noalias() = Rt * a.cross(p - ws.joint_point_world[j]);
    J.block<3, 1>(3, 6 + j).noalias() = Rt * a;
  }
}

}  // namespace aiauv
