#pragma once
// TaskSpec and Srmtp builders for the kinematic-layer tests (test_srmtp_fast_paths.cpp,
// test_zeta_r_rate.cpp, test_kinematic_srmtp.cpp).
#include <string>
#include <utility>
#include <vector>

#include "aiauv/kinematic_control/srmtp.hpp"
#include "aiauv/kinematic_control/task.hpp"

namespace aiauv::test {

/// A task of `type` on `link` (-1 for a joint task) with the given components (empty: all of
/// the type's, 6 for a pose and 3 otherwise), the point r on the link, and gains spread over
/// [0.3, 0.9] so that no two rows share one.
inline TaskSpec taskSpec(const std::string& name, TaskType type, int link,
                         std::vector<int> components, PositionErrorFrame frame,
                         OrientationJacobian rows, int priority,
                         const Vec3& point_m = Vec3::Zero()) {
  TaskSpec s;
  s.name = name;
  s.type = type;
  s.link = link;
  s.components = std::move(components);
  s.position_frame = frame;
  s.orientation_jacobian = rows;
  s.point_m = point_m;
  const int dim = s.components.empty() ? (type == TaskType::kLinkPose ? 6 : 3)
                                       : static_cast<int>(s.components.size());
  s.gain = VecX::LinSpaced(dim, 0.3, 0.9);
  s.priority = priority;
  return s;
}

/// An SRMTP of the tasks `specs` on `model` with the given settings (the tests' one way to
/// build one from specs).
inline Srmtp makeSrmtp(const RobotModel& model, const std::vector<TaskSpec>& specs,
                       const SrmtpSettings& settings) {
  std::vector<Task> tasks;
  for (const TaskSpec& s : specs)
    tasks.emplace_back(model, s);
  return Srmtp(model, std::move(tasks), settings);
}

}  // namespace aiauv::test
