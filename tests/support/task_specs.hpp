#pragma once
// TaskSpec and Srmtp builders for the kinematic-layer tests (kinematic_control/test_srmtp_fast_paths.cpp,
// kinematic_control/test_zeta_r_rate.cpp, kinematic_control/test_srmtp.cpp).
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/kinematic_control/srmtp.hpp"
#include "aiauv/kinematic_control/task.hpp"
#include "support/test_robots.hpp"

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

/// Set-points near configuration c: each task's current value plus a random offset of `scale`.
/// Runs updateKinematics(model, ws, c).
inline std::vector<VecX> desiredNear(const RobotModel& model, DynamicsWorkspace& ws,
                                     const std::vector<TaskSpec>& specs, const Configuration& c,
                                     std::mt19937& rng, double scale) {
  updateKinematics(model, ws, c);
  std::vector<VecX> d;
  for (const TaskSpec& s : specs) {
    const Task t(model, s);
    VecX sigma(t.dimension());
    t.value(ws, c, sigma);
    d.push_back(sigma + randomVector(rng, t.dimension(), scale));
  }
  return d;
}

}  // namespace aiauv::test
