#include "aiauv/kinematic_control/task.hpp"

#include <cmath>
#include <stdexcept>

#include "aiauv/dynamics/jacobian_rates.hpp"
#include "aiauv/dynamics/jacobians.hpp"
#include "aiauv/kinematic_control/task_function.hpp"
#include "aiauv/math/rotation.hpp"
#include "kinematic_control/euler_rates.hpp"

namespace aiauv {
namespace {
constexpr int kPosition = 0, kOrientation = 1, kJoint = 2, kPluginComponent = 3;

// d/dt of eulerRateMatrix(Theta) (dTheta/dt = E omega_body) for the Euler rates Theta_dot.
Mat3 eulerRateMatrixRate(const Vec3& rpy, const Vec3& rpy_dot) {
  const double sphi = std::sin(rpy.x()), cphi = std::cos(rpy.x());
  const double sth = std::sin(rpy.y()), cth = std::cos(rpy.y()), tth = std::tan(rpy.y());
  const double sec2 = 1.0 / (cth * cth);
  Mat3 d_phi, d_theta;
  d_phi << 0.0, cphi * tth, -sphi * tth, 0.0, -sphi, -cphi, 0.0, cphi / cth, -sphi / cth;
  d_theta << 0.0, sphi * sec2, cphi * sec2, 0.0, 0.0, 0.0, 0.0, sphi * sth * sec2,
      cphi * sth * sec2;
  return rpy_dot.x() * d_phi + rpy_dot.y() * d_theta;
}

// T(Theta)^-1 (omega_body = T^-1 Theta_dot), as in feedforward().
Mat3 inverseEulerRateMatrix(const Vec3& rpy) {
  const double sphi = std::sin(rpy.x()), cphi = std::cos(rpy.x());
  const double sth = std::sin(rpy.y()), cth = std::cos(rpy.y());
  Mat3 T_inv;
  T_inv << 1.0, 0.0, -sth, 0.0, cphi, sphi * cth, 0.0, -sphi, cphi * cth;
  return T_inv;
}

// Its rate for the Euler rates Theta_dot.
Mat3 inverseEulerRateMatrixRate(const Vec3& rpy, const Vec3& rpy_dot) {
  const double sphi = std::sin(rpy.x()), cphi = std::cos(rpy.x());
  const double sth = std::sin(rpy.y()), cth = std::cos(rpy.y());
  Mat3 d_phi, d_theta;
  d_phi << 0.0, 0.0, 0.0, 0.0, -sphi, cphi * cth, 0.0, -cphi, -sphi * cth;
  d_theta << 0.0, 0.0, -cth, 0.0, 0.0, -sphi * sth, 0.0, 0.0, -cphi * sth;
  return rpy_dot.x() * d_phi + rpy_dot.y() * d_theta;
}

// The link's body angular velocity (link frame; updateVelocities).
Vec3 bodyOmega(const DynamicsWorkspace& ws, int link) { return ws.nu_link[link].tail<3>(); }

}  // namespace

const std::vector<std::string>& taskTypeNames() {
  static const std::vector<std::string> names = {"link_pose", "link_position",
                                                 "link_orientation", "joint_configuration",
                                                 "plugin"};
  return names;
}

const std::string& toString(TaskType type) {
  return taskTypeNames().at(static_cast<size_t>(type));
}

std::vector<std::string> taskComponentNames(TaskType type, const RobotModel& model) {
  switch (type) {
    case TaskType::kLinkPose:
      return {"x", "y", "z", "roll", "pitch", "yaw"};
    case TaskType::kLinkPosition:
      return {"x", "y", "z"};
    case TaskType::kLinkOrientation:
      return {"roll", "pitch", "yaw"};
    case TaskType::kJointConfiguration:
      break;
    case TaskType::kPlugin:
      return {};
  }
  std::vector<std::string> joints;
  for (const JointModel& j : model.joints())
    joints.push_back(j.name);
  return joints;
}

Task::Task(const RobotModel& model, TaskSpec spec) : spec_(std::move(spec)) {
  const auto bad = [&](const std::string& why) {
    throw std::invalid_argument("task '" + spec_.name + "': " + why);
  };
  if (spec_.type == TaskType::kPlugin) {
    initPlugin(model);
    return;
  }
  if (spec_.plugin) bad("only a task of type plugin has a plug-in");
  const bool link_task = spec_.type != TaskType::kJointConfiguration;
  if (link_task && (spec_.link < 0 || spec_.link >= model.numLinks())) bad("unknown link");
  int available = 0;
  switch (spec_.type) {
    case TaskType::kLinkPose:
      available = 6;
      break;
    case TaskType::kLinkPosition:
    case TaskType::kLinkOrientation:
      available = 3;
      break;
    case TaskType::kJointConfiguration:
      available = model.numJoints();
      break;
    case TaskType::kPlugin:
      break;
  }
  std::vector<int> selection = spec_.components;
  if (selection.empty())
    for (int i = 0; i < available; ++i)
      selection.push_back(i);
  std::vector<bool> seen(static_cast<size_t>(available), false);
  for (int c : selection) {
    if (c < 0 || c >= available) bad("component " + std::to_string(c) + " out of range");
    if (seen[static_cast<size_t>(c)]) bad("component " + std::to_string(c) + " given twice");
    seen[static_cast<size_t>(c)] = true;
    switch (spec_.type) {
      case TaskType::kLinkPose:
        components_.push_back({c < 3 ? kPosition : kOrientation, c % 3});
        break;
      case TaskType::kLinkPosition:
        components_.push_back({kPosition, c});
        break;
      case TaskType::kLinkOrientation:
        components_.push_back({kOrientation, c});
        break;
      case TaskType::kJointConfiguration:
        components_.push_back({kJoint, c});
        break;
      case TaskType::kPlugin:
        break;
    }
  }
  spec_.components = selection;
  if (dimension() == 0) bad("selects no components");
  for (const Component& c : components_)
    point_blocks_ |= c.kind == kPosition ? static_cast<int>(JacobianBlocks::kLinear)
                     : c.kind == kOrientation ? static_cast<int>(JacobianBlocks::kAngular)
                                              : 0;
  const std::vector<std::string> available_names = taskComponentNames(spec_.type, model);
  for (int c : selection)
    component_names_.push_back(available_names.at(static_cast<size_t>(c)));
  // R^T (p_d - p) needs all of p_d: with part of the position selected, filling the rest with
  // zero error gives an error that can vanish away from the set-point and disagrees with the
  // body-velocity Jacobian rows.
  int position_components = 0;
  for (const Component& c : components_)
    position_components += c.kind == kPosition ? 1 : 0;
  if (spec_.position_frame == PositionErrorFrame::kLink && position_components != 0 &&
      position_components != 3)
    bad("a link-frame position error needs all three position components (x y z); select "
        "them all or use the inertial error frame");
  checkGainAndPriority();
}

void Task::checkGainAndPriority() const {
  const auto bad = [&](const std::string& why) {
    throw std::invalid_argument("task '" + spec_.name + "': " + why);
  };
  if (spec_.gain.size() != dimension())
    bad("gain has " + std::to_string(spec_.gain.size()) + " entries, the task " +
        std::to_string(dimension()) + " components");
  if (!(spec_.gain.array() > 0.0).all()) bad("gains must be positive");
  if (spec_.priority < 1) bad("priority must be at least 1");
}

void Task::initPlugin(const RobotModel& model) {
  const auto bad = [&](const std::string& why) {
    throw std::invalid_argument("task '" + spec_.name + "': " + why);
  };
  if (!spec_.plugin) bad("a task of type plugin needs its plug-in");
  if (spec_.link != -1) bad("a plug-in task has no link");
  const int m = spec_.plugin->dimension();
  if (m < 1) bad("the plug-in declares " + std::to_string(m) + " components");
  // All of the plug-in's components, in its order (recorded as the selection, as built-in
  // tasks record theirs); a spec copied from a Task already holds them.
  std::vector<int> all(static_cast<size_t>(m));
  for (int i = 0; i < m; ++i)
    all[static_cast<size_t>(i)] = i;
  if (!spec_.components.empty() && spec_.components != all)
    bad("a plug-in task selects no components (its parameters choose them)");
  spec_.components = all;
  for (int i = 0; i < m; ++i) {
    components_.push_back({kPluginComponent, i});
    const char* name = spec_.plugin->componentName(i);
    if (!name || !*name) bad("the plug-in's component " + std::to_string(i) + " has no name");
    component_names_.emplace_back(name);
  }
  (void)model;
  checkGainAndPriority();
}

bool Task::hasRates() const { return !spec_.plugin || spec_.plugin->hasRates(); }

bool Task::rowsCopyPointJacobian() const {
  if (spec_.plugin) return false;
  // The rows jacobianFromPointJacobian combines: inertial positions and analytic Euler rates.
  for (const Component& c : components_) {
    if (c.kind == kPosition && spec_.position_frame == PositionErrorFrame::kInertial) return false;
    if (c.kind == kOrientation && spec_.orientation_jacobian == OrientationJacobian::kAnalytic)
      return false;
  }
  return true;
}

bool Task::isAngular(int i) const {
  // Joint angles are not wrapped: a joint with limits cannot take the short way through +-pi.
  if (spec_.plugin) return spec_.plugin->isWrapped(components_.at(static_cast<size_t>(i)).index);
  return components_.at(static_cast<size_t>(i)).kind == kOrientation;
}

const char* Task::componentUnit(int i) const {
  if (spec_.plugin)
    return spec_.plugin->isAngle(components_.at(static_cast<size_t>(i)).index) ? "rad" : "m";
  return components_.at(static_cast<size_t>(i)).kind == kPosition ? "m" : "rad";
}

const char* Task::componentRateUnit(int i) const {
  if (spec_.plugin)
    return spec_.plugin->isAngle(components_.at(static_cast<size_t>(i)).index) ? "rad/s" : "m/s";
  return components_.at(static_cast<size_t>(i)).kind == kPosition ? "m/s" : "rad/s";
}

void Task::value(const DynamicsWorkspace& ws, const Configuration& config,
                 Eigen::Ref<VecX> sigma) const {
  if (spec_.plugin) return spec_.plugin->value(ws, config, sigma);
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
  if (spec_.plugin) return spec_.plugin->error(ws, desired, sigma, err);
  // Position components need all three to rotate into the link frame (the constructor requires
  // all three for a link-frame error): rebuild the inertial difference from the selected ones.
  Vec3 dp = Vec3::Zero();
  for (int i = 0; i < dimension(); ++i) {
    const Component& c = components_[static_cast<size_t>(i)];
    if (c.kind == kPosition) dp[c.index] = desired[i] - sigma[i];
  }
  if (spec_.position_frame == PositionErrorFrame::kLink &&
      spec_.type != TaskType::kJointConfiguration)
    dp = ws.T_world_link[spec_.link].R.transpose() * dp;
  for (int i = 0; i < dimension(); ++i) {
    const Component& c = components_[static_cast<size_t>(i)];
    err[i] = c.kind == kPosition      ? dp[c.index]
             : c.kind == kOrientation ? wrapToPi(desired[i] - sigma[i])
                                      : desired[i] - sigma[i];
  }
}

void Task::feedforward(const DynamicsWorkspace& ws, const Eigen::Ref<const VecX>& desired_rate,
                       Eigen::Ref<VecX> out) const {
  if (spec_.plugin) {  // J's rows are d/dt sigma: the set-point rate as given
    out = desired_rate;
    return;
  }
  Vec3 p_dot = Vec3::Zero(), euler_dot = Vec3::Zero();
  int orientation_components = 0;
  for (int i = 0; i < dimension(); ++i) {
    const Component& c = components_[static_cast<size_t>(i)];
    if (c.kind == kPosition) p_dot[c.index] = desired_rate[i];
    if (c.kind == kOrientation) {
      euler_dot[c.index] = desired_rate[i];
      ++orientation_components;
    }
  }
  Vec3 p_rows = p_dot, w_rows = euler_dot;
  if (spec_.type != TaskType::kJointConfiguration) {
    const Mat3& R = ws.T_world_link[spec_.link].R;
    // Link-frame rows are body velocities (all three components selected, see the constructor).
    if (spec_.position_frame == PositionErrorFrame::kLink) p_rows = R.transpose() * p_dot;
    // Body-rate rows: omega = T(Theta)^-1 Theta_dot when all three angles are given. With a
    // partial selection the unselected Euler rates are unknown: the rates are used as they are
    // (the paper's mixed form, like its Euler-angle errors on body-rate rows).
    if (spec_.orientation_jacobian == OrientationJacobian::kBodyRates &&
        orientation_components == 3) {
      const Vec3 rpy = eulerZYXFromRotation(R);
      const double sphi = std::sin(rpy.x()), cphi = std::cos(rpy.x());
      const double sth = std::sin(rpy.y()), cth = std::cos(rpy.y());
      Mat3 T_inv;
      T_inv << 1.0, 0.0, -sth, 0.0, cphi, sphi * cth, 0.0, -sphi, cphi * cth;
      w_rows = T_inv * euler_dot;
    }
  }
  for (int i = 0; i < dimension(); ++i) {
    const Component& c = components_[static_cast<size_t>(i)];
    out[i] = c.kind == kPosition      ? p_rows[c.index]
             : c.kind == kOrientation ? w_rows[c.index]
                                      : desired_rate[i];
  }
}

void Task::jacobian(const RobotModel& model, const DynamicsWorkspace& ws, Eigen::Ref<MatX> J,
                    Eigen::Ref<MatX> scratch) const {
  if (spec_.plugin) return spec_.plugin->jacobian(model, ws, J);
  if (spec_.type != TaskType::kJointConfiguration)
    pointJacobian(model, ws, spec_.link, spec_.point_m, scratch);  // body frame of the link
  jacobianFromPointJacobian(ws, scratch, J);
}

namespace {

// The rows of a link task's J (or J_dot) as combinations of the point Jacobian's rows: row i is
// row source[i] of J_point (a copy) or, if combined[i], w_i^T of the three rows from source[i]
// (rate: also w_dot_i^T of the point Jacobian's). At most six rows (link_pose).
struct RowCombination {
  int source[6];
  bool combined[6];
  double w[6][3], w_dot[6][3];
};

}  // namespace

void Task::jacobianFromLink(const RobotModel& model, const DynamicsWorkspace& ws, int root,
                            Eigen::Ref<MatX> J, Eigen::Ref<MatX> scratch) const {
  if (spec_.type != TaskType::kJointConfiguration)
    pointJacobianFromLink(model, ws, root, spec_.link, spec_.point_m, scratch,
                          static_cast<JacobianBlocks>(point_blocks_));
  jacobianFromPointJacobian(ws, scratch, J);
}

void Task::jacobianFromPointJacobian(const DynamicsWorkspace& ws,
                                     const Eigen::Ref<const MatX>& J_point,
                                     Eigen::Ref<MatX> J) const {
  if (spec_.type == TaskType::kJointConfiguration) {
    J.setZero();
    for (int i = 0; i < dimension(); ++i)
      J(i, 6 + components_[static_cast<size_t>(i)].index) = 1.0;
    return;
  }
  const Mat3& R = ws.T_world_link[spec_.link].R;
  const bool analytic = spec_.orientation_jacobian == OrientationJacobian::kAnalytic;
  Mat3 T_euler = Mat3::Identity();
  if (analytic) T_euler = eulerRateMatrix(eulerZYXFromRotation(R));
  // Link-frame positions are the body linear velocity rows and body-rate orientations the
  // body angular rows: copies. Inertial positions (R) and analytic Euler rates (T(Theta))
  // combine three rows, as a0 x0 + a1 x1 + a2 x2. Column by column, as J and J_point are
  // stored: Eigen's strided row expressions cost several times this arithmetic.
  RowCombination rows;
  const int m = dimension();
  for (int i = 0; i < m; ++i) {
    const Component& c = components_[static_cast<size_t>(i)];
    const bool position = c.kind == kPosition;
    rows.combined[i] = position ? spec_.position_frame == PositionErrorFrame::kInertial : analytic;
    rows.source[i] = (position ? 0 : 3) + (rows.combined[i] ? 0 : c.index);
    const Mat3& W = position ? R : T_euler;
    for (int k = 0; k < 3; ++k)
      rows.w[i][k] = W(c.index, k);
  }
  for (Eigen::Index col = 0; col < J.cols(); ++col) {
    const double* p = J_point.col(col).data();
    double* out = J.col(col).data();
    for (int i = 0; i < m; ++i) {
      const double* x = p + rows.source[i];
      const double* w = rows.w[i];
      out[i] = rows.combined[i] ? w[0] * x[0] + w[1] * x[1] + w[2] * x[2] : x[0];
    }
  }
}

}  // namespace aiauv

namespace aiauv {

void Task::errorRate(const DynamicsWorkspace& ws, const Eigen::Ref<const VecX>& zeta,
                     const Eigen::Ref<const VecX>& desired_dot, const Eigen::Ref<const VecX>& error,
                     Eigen::Ref<VecX> error_dot) const {
  if (spec_.plugin) return spec_.plugin->errorRate(ws, zeta, desired_dot, error, error_dot);
  Vec3 p_dot = Vec3::Zero(), euler_dot = Vec3::Zero(), omega = Vec3::Zero();
  Mat3 R = Mat3::Identity();
  if (spec_.type != TaskType::kJointConfiguration) {
    R = ws.T_world_link[spec_.link].R;
    const Vec6& nu = ws.nu_link[spec_.link];
    omega = nu.tail<3>();
    p_dot = R * (nu.head<3>() + omega.cross(spec_.point_m));  // inertial velocity of the point
    euler_dot = task_detail::eulerZYXRates(R, omega);
  }
  // The inertial difference's rate from the selected components (all three for a link frame).
  Vec3 dp_dot = Vec3::Zero(), e_p = Vec3::Zero();
  for (int i = 0; i < dimension(); ++i) {
    const Component& c = components_[static_cast<size_t>(i)];
    if (c.kind == kPosition) {
      dp_dot[c.index] = desired_dot[i] - p_dot[c.index];
      e_p[c.index] = error[i];
    }
  }
  // Link frame: e_p = R^T dp, so e_p_dot = R^T dp_dot - omega x e_p (R_dot = R [omega]x).
  if (spec_.position_frame == PositionErrorFrame::kLink &&
      spec_.type != TaskType::kJointConfiguration)
    dp_dot = R.transpose() * dp_dot - omega.cross(e_p);
  for (int i = 0; i < dimension(); ++i) {
    const Component& c = components_[static_cast<size_t>(i)];
    error_dot[i] = c.kind == kPosition      ? dp_dot[c.index]
                   : c.kind == kOrientation ? desired_dot[i] - euler_dot[c.index]
                                            : desired_dot[i] - zeta[6 + c.index];
  }
}

void Task::feedforwardRate(const DynamicsWorkspace& ws, const Eigen::Ref<const VecX>& desired_rate,
                           const Eigen::Ref<const VecX>& desired_rate_dot,
                           Eigen::Ref<VecX> out) const {
  if (spec_.plugin) {
    out = desired_rate_dot;
    return;
  }
  Vec3 p_dot = Vec3::Zero(), p_ddot = Vec3::Zero(), euler_dot = Vec3::Zero(),
       euler_ddot = Vec3::Zero();
  int orientation_components = 0;
  for (int i = 0; i < dimension(); ++i) {
    const Component& c = components_[static_cast<size_t>(i)];
    if (c.kind == kPosition) {
      p_dot[c.index] = desired_rate[i];
      p_ddot[c.index] = desired_rate_dot[i];
    }
    if (c.kind == kOrientation) {
      euler_dot[c.index] = desired_rate[i];
      euler_ddot[c.index] = desired_rate_dot[i];
      ++orientation_components;
    }
  }
  Vec3 p_rows = p_ddot, w_rows = euler_ddot;
  if (spec_.type != TaskType::kJointConfiguration) {
    const Mat3& R = ws.T_world_link[spec_.link].R;
    const Vec3 omega = bodyOmega(ws, spec_.link);
    // d/dt (R^T p_dot_d) = R^T p_ddot_d - omega x (R^T p_dot_d).
    if (spec_.position_frame == PositionErrorFrame::kLink)
      p_rows = R.transpose() * p_ddot - omega.cross(R.transpose() * p_dot);
    // d/dt (T(Theta)^-1 Theta_dot_d) with Theta the link's own angles, moving at E omega.
    if (spec_.orientation_jacobian == OrientationJacobian::kBodyRates &&
        orientation_components == 3) {
      const Vec3 rpy = eulerZYXFromRotation(R);
      const Vec3 rpy_dot = eulerRateMatrix(rpy) * omega;
      w_rows = inverseEulerRateMatrix(rpy) * euler_ddot +
               inverseEulerRateMatrixRate(rpy, rpy_dot) * euler_dot;
    }
  }
  for (int i = 0; i < dimension(); ++i) {
    const Component& c = components_[static_cast<size_t>(i)];
    out[i] = c.kind == kPosition      ? p_rows[c.index]
             : c.kind == kOrientation ? w_rows[c.index]
                                      : desired_rate_dot[i];
  }
}

void Task::jacobianWithRate(const RobotModel& model, const DynamicsWorkspace& ws,
                            Eigen::Ref<MatX> J, Eigen::Ref<MatX> J_dot, Eigen::Ref<MatX> scratch,
                            Eigen::Ref<MatX> scratch_dot) const {
  if (spec_.plugin) {
    spec_.plugin->jacobian(model, ws, J);
    spec_.plugin->jacobianRate(model, ws, J_dot);
    return;
  }
  jacobian(model, ws, J, scratch);  // scratch: the point Jacobian (link tasks)
  if (spec_.type != TaskType::kJointConfiguration)
    pointJacobianRate(model, ws, spec_.link, spec_.point_m, scratch_dot);
  jacobianRateRows(ws, scratch, scratch_dot, J_dot);
}

void Task::jacobianWithRateFromLink(const RobotModel& model, const DynamicsWorkspace& ws,
                                    int root, Eigen::Ref<MatX> J, Eigen::Ref<MatX> J_dot,
                                    Eigen::Ref<MatX> scratch, Eigen::Ref<MatX> scratch_dot) const {
  if (spec_.type != TaskType::kJointConfiguration) {
    const auto blocks = static_cast<JacobianBlocks>(point_blocks_);
    pointJacobianFromLink(model, ws, root, spec_.link, spec_.point_m, scratch, blocks);
    pointJacobianFromLinkRate(model, ws, root, spec_.link, spec_.point_m, scratch_dot, blocks);
  }
  jacobianFromPointJacobian(ws, scratch, J);
  jacobianRateRows(ws, scratch, scratch_dot, J_dot);
}

void Task::jacobianWithRateFromPointJacobian(const DynamicsWorkspace& ws,
                                             const Eigen::Ref<const MatX>& J_point,
                                             const Eigen::Ref<const MatX>& J_point_dot,
                                             Eigen::Ref<MatX> J, Eigen::Ref<MatX> J_dot) const {
  jacobianFromPointJacobian(ws, J_point, J);
  jacobianRateRows(ws, J_point, J_point_dot, J_dot);
}

void Task::jacobianRateRows(const DynamicsWorkspace& ws, const Eigen::Ref<const MatX>& J_point,
                            const Eigen::Ref<const MatX>& J_point_dot,
                            Eigen::Ref<MatX> J_dot) const {
  if (spec_.type == TaskType::kJointConfiguration) {  // constant rows
    J_dot.setZero();
    return;
  }
  const Mat3& R = ws.T_world_link[spec_.link].R;
  const Vec3 omega = bodyOmega(ws, spec_.link);
  const Mat3 R_dot = R * skew(omega);
  const bool analytic = spec_.orientation_jacobian == OrientationJacobian::kAnalytic;
  Mat3 T_euler = Mat3::Identity(), T_euler_dot = Mat3::Zero();
  if (analytic) {
    const Vec3 rpy = eulerZYXFromRotation(R);
    T_euler = eulerRateMatrix(rpy);
    T_euler_dot = eulerRateMatrixRate(rpy, T_euler * omega);
  }
  // As jacobianFromPointJacobian: copied rows move with the point Jacobian's rate; combined
  // rows w^T x move at w^T x_dot + w_dot^T x, summed as (a0 + b0) + (a1 + b1) + (a2 + b2).
  RowCombination rows;
  const int m = dimension();
  for (int i = 0; i < m; ++i) {
    const Component& c = components_[static_cast<size_t>(i)];
    const bool position = c.kind == kPosition;
    rows.combined[i] = position ? spec_.position_frame == PositionErrorFrame::kInertial : analytic;
    rows.source[i] = (position ? 0 : 3) + (rows.combined[i] ? 0 : c.index);
    const Mat3& W = position ? R : T_euler;
    const Mat3& W_dot = position ? R_dot : T_euler_dot;
    for (int k = 0; k < 3; ++k) {
      rows.w[i][k] = W(c.index, k);
      rows.w_dot[i][k] = W_dot(c.index, k);
    }
  }
  for (Eigen::Index col = 0; col < J_dot.cols(); ++col) {
    const double* p = J_point.col(col).data();
    const double* p_dot = J_point_dot.col(col).data();
    double* out = J_dot.col(col).data();
    for (int i = 0; i < m; ++i) {
      const int s = rows.source[i];
      if (!rows.combined[i]) {
        out[i] = p_dot[s];
        continue;
      }
      const double* w = rows.w[i];
      const double* w_dot = rows.w_dot[i];
      out[i] = ((w[0] * p_dot[s] + w_dot[0] * p[s]) + (w[1] * p_dot[s + 1] + w_dot[1] * p[s + 1])) +
               (w[2] * p_dot[s + 2] + w_dot[2] * p[s + 2]);
    }
  }
}

}  // namespace aiauv
