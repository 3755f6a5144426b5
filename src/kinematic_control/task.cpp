#include "aiauv/kinematic_control/task.hpp"

#include <stdexcept>

#include "aiauv/dynamics/jacobians.hpp"
#include "aiauv/math/rotation.hpp"

namespace aiauv {
namespace {
constexpr int kPosition = 0, kOrientation = 1, kJoint = 2;
}

Task::Task(const RobotModel& model, TaskSpec spec) : spec_(std::move(spec)) {
  const auto bad = [&](const std::string& why) {
    throw std::invalid_argument("task '" + spec_.name + "': " + why);
  };
  const bool link_task = spec_.type != TaskType::kJointConfiguration;
  if (link_task && (spec_.link < 0 || spec_.link >= model.numLinks())) bad("unknown link");
  int available = 0;
  switch (spec_.type) {
    case TaskType::kLinkPose: available = 6; break;
    case TaskType::kLinkPosition:
    case TaskType::kLinkOrientation: available = 3; break;
    case TaskType::kJointConfiguration: available = model.numJoints(); break;
  }
  std::vector<int> selection = spec_.components;
  if (selection.empty())
    for (int i = 0; i < available; ++i) selection.push_back(i);
  std::vector<bool> seen(static_cast<size_t>(available), false);
  for (int c : selection) {
    if (c < 0 || c >= available) bad("component " + std::to_string(c) + " out of range");
    if (seen[static_cast<size_t>(c)]) bad("component " + std::to_string(c) + " given twice");
    seen[static_cast<size_t>(c)] = true;
    switch (spec_.type) {
      case TaskType::kLinkPose: components_.push_back({c < 3 ? kPosition : kOrientation, c % 3}); break;
      case TaskType::kLinkPosition: components_.push_back({kPosition, c}); break;
      case TaskType::kLinkOrientation: components_.push_back({kOrientation, c}); break;
      case TaskType::kJointConfiguration: components_.push_back({kJoint, c}); break;
    }
  }
  spec_.components = selection;
  if (spec_.gain.size() != dimension())
    bad("gain has " + std::to_string(spec_.gain.size()) + " entries, the task " +
        std::to_string(dimension()) + " components");
  if (!(spec_.gain.array() > 0.0).all()) bad("gains must be positive");
  if (spec_.priority < 1) bad("priority must be at least 1");
}

bool Task::isAngular(int i) const {
  // Joint angles are not wrapped: a joint with limits cannot take the short way through +-pi.
  return components_.at(static_cast<size_t>(i)).kind == kOrientation;
}

void Task::value(const DynamicsWorkspace& ws, const Configuration& config,
                 Eigen::Ref<VecX> sigma) const {
  Vec3 p = Vec3::Zero(), euler = Vec3::Zero();
  if (spec_.type != TaskType::kJointConfiguration) {
    const Transform& T = ws.T_world_link[spec_.link];
    p = T.apply(spec_.point_m);
    euler = eulerZYXFromRotation(T.R);
  }
  for (int i = 0; i < dimension(); ++i) {
    const Component& c = components_[static_cast<size_t>(i)];
    sigma[i] = c.kind == kPosition      ? p[c.index]
               : c.kind == kOrientation ? euler[c.index]
                                        : config.joint_angles_rad[c.index];
  }
}

void Task::error(const DynamicsWorkspace& ws, const Eigen::Ref<const VecX>& desired,
                 const Eigen::Ref<const VecX>& sigma, Eigen::Ref<VecX> err) const {
  // Position components need all three to rotate into the link frame: rebuild the full
  // inertial difference from the selected ones (unselected components count as zero error).
  Vec3 dp = Vec3::Zero();
  for (int i = 0; i < dimension(); ++i) {
    const Component& c = components_[static_cast<size_t>(i)];
    if (c.kind == kPosition) dp[c.index] = desired[i] - sigma[i];
  }
  if (spec_.position_frame == PositionErrorFrame::kLink && spec_.type != TaskType::kJointConfiguration)
    dp = ws.T_world_link[spec_.link].R.transpose() * dp;
  for (int i = 0; i < dimension(); ++i) {
    const Component& c = components_[static_cast<size_t>(i)];
    err[i] = c.kind == kPosition      ? dp[c.index]
             : c.kind == kOrientation ? wrapToPi(desired[i] - sigma[i])
                                      : desired[i] - sigma[i];
  }
}

void Task::jacobian(const RobotModel& model, const DynamicsWorkspace& ws, Eigen::Ref<MatX> J,
                    Eigen::Ref<MatX> scratch) const {
  J.setZero();
  if (spec_.type == TaskType::kJointConfiguration) {
    for (int i = 0; i < dimension(); ++i) J(i, 6 + components_[static_cast<size_t>(i)].index) = 1.0;
    return;
  }
  pointJacobian(model, ws, spec_.link, spec_.point_m, scratch);  // body frame of the link
  const Mat3& R = ws.T_world_link[spec_.link].R;
  Mat3 T_euler = Mat3::Identity();
  if (spec_.orientation_jacobian == OrientationJacobian::kAnalytic)
    T_euler = eulerRateMatrix(eulerZYXFromRotation(R));
  for (int i = 0; i < dimension(); ++i) {
    const Component& c = components_[static_cast<size_t>(i)];
    if (c.kind == kPosition) {
      // Link-frame error: body linear velocity rows; inertial error: rotate them.
      if (spec_.position_frame == PositionErrorFrame::kLink)
        J.row(i) = scratch.row(c.index);
      else
        J.row(i) = R.row(c.index) * scratch.topRows<3>();
    } else {
      J.row(i) = T_euler.row(c.index) * scratch.bottomRows<3>();
    }
  }
}

}  // namespace aiauv
