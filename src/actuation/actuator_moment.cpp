#include "aiauv/actuation/actuator_moment.hpp"

namespace aiauv {

void addPureMomentColumn(const RobotModel& model, const DynamicsWorkspace& ws,
                         const ThrusterModel& actuator, Eigen::Ref<VecX> column) {
  // A couple does no work on translations: only rotation rates see it, each joint by the
  // component along its axis (the point on the axis does not matter).
  const Vec3 m_world = ws.T_world_link[actuator.link].R * actuator.moment_per_input;
  column.segment<3>(3) += ws.T_world_link[model.baseLink()].R.transpose() * m_world;
  model.forEachSupportingJoint(
      actuator.link, [&](int j) { column[6 + j] += ws.joint_axis_world[j].dot(m_world); });
}

}  // namespace aiauv
