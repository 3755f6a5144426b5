#pragma once
// Kinematic tasks (paper Section 3, eq. 3-5): a task maps the configuration to a value sigma
// (dimension m), has a Jacobian J with sigma_dot ~ J zeta (with respect to the model's zeta),
// and an error against its set-point, sigma_tilde = sigma_d - sigma (docs/control.md, "Tasks").
//
// Types:
//   link_pose         position (x y z) and ZYX Euler angles (roll pitch yaw) of a link: the
//                     paper's task 1 when the link is the centre link
//   link_position     some components of a link point's position
//   link_orientation  some ZYX Euler components of a link (tasks 2 and 3: pitch and yaw)
//   joint_configuration  some joint angles
//   plugin            a task from a shared library (control/task_plugin.hpp): its TaskFunction (task_function.hpp) gives
//                     the value, error and Jacobian (and, optionally, their rates)
// Position errors are expressed in the inertial frame or in the link's frame (the paper's
// task 1: p_tilde = R^T (p_d - p), with the body-velocity Jacobian rows; the link frame needs
// all three position components selected). Orientation rows are
// the link's body angular rates (the paper's form, "rows 5-6 of the body Jacobian") or the
// analytic Euler-rate rows T(Theta) J_omega; the error is ssa(Theta_d - Theta) either way.
#include <memory>
#include <string>
#include <vector>

#include "aiauv/dynamics/plant_state.hpp"
#include "aiauv/dynamics/workspace.hpp"

namespace aiauv {

enum class TaskType {
  kLinkPose,
  kLinkPosition,
  kLinkOrientation,
  kJointConfiguration,
  kPlugin
};
class TaskFunction;
enum class PositionErrorFrame { kInertial, kLink };
enum class OrientationJacobian { kBodyRates, kAnalytic };

/// The scenario YAML's names of the task types, in the order of TaskType: "link_pose",
/// "link_position", "link_orientation", "joint_configuration", "plugin".
const std::vector<std::string>& taskTypeNames();
const std::string& toString(TaskType type);
/// The components a task of `type` can select, by component index: x y z roll pitch yaw
/// (link_pose), x y z (link_position), roll pitch yaw (link_orientation), the model's joint
/// names (joint_configuration); none for plugin (its TaskFunction names them).
std::vector<std::string> taskComponentNames(TaskType type, const RobotModel& model);

struct TaskSpec {
  std::string name;
  TaskType type = TaskType::kLinkPose;
  int link = -1;                ///< link tasks
  Vec3 point_m = Vec3::Zero();  ///< position components: the point, link frame
  PositionErrorFrame position_frame = PositionErrorFrame::kLink;
  OrientationJacobian orientation_jacobian = OrientationJacobian::kBodyRates;
  /// Selected components: link_pose 0-5 (x y z roll pitch yaw), link_position 0-2,
  /// link_orientation 0-2 (roll pitch yaw), joint_configuration joint indices. Empty = all.
  std::vector<int> components;
  VecX gain;         ///< diagonal of Lambda_i, one positive entry per selected component
  int priority = 1;  ///< 1 is the highest
  /// plugin: the task (type kPlugin; link, point_m, frames and components do not apply).
  std::shared_ptr<const TaskFunction> plugin;
};

class Task {
 public:
  /// Validates the spec against the model (throws std::invalid_argument).
  Task(const RobotModel& model, TaskSpec spec);

  const TaskSpec& spec() const { return spec_; }
  const std::string& name() const { return spec_.name; }
  int dimension() const { return static_cast<int>(components_.size()); }
  /// The plug-in's task (type plugin), else null.
  const TaskFunction* plugin() const { return spec_.plugin.get(); }
  /// Whether errorRate, feedforwardRate and jacobianWithRate are available (the exact
  /// zeta_r_dot): always for the built-in types, for a plug-in when it implements its rates.
  bool hasRates() const;
  /// Whether component i is an angle (errors wrapped, reference filters take the short way).
  bool isAngular(int i) const;
  /// Selected component i by name ("x", "pitch", a joint's name) and unit of its value and
  /// error ("m" for positions, "rad" for angles and joint angles) and of its rate.
  const std::string& componentName(int i) const {
    return component_names_.at(static_cast<size_t>(i));
  }
  const char* componentUnit(int i) const;
  const char* componentRateUnit(int i) const;

  /// sigma: inertial position [m], Euler angles [rad] or joint angles [rad] of the selection.
  /// Requires updateKinematics on ws for the same configuration.
  void value(const DynamicsWorkspace& ws, const Configuration& config,
             Eigen::Ref<VecX> sigma) const;
  /// sigma_tilde = sigma_d - sigma: angles wrapped to [-pi, pi), link-frame positions rotated.
  void error(const DynamicsWorkspace& ws, const Eigen::Ref<const VecX>& desired,
             const Eigen::Ref<const VecX>& sigma, Eigen::Ref<VecX> error) const;
  /// The set-point rate sigma_dot_d expressed like the Jacobian rows (the feed-forward of eq. 7):
  /// link-frame position rows R^T p_dot_d; body-rate rows T(Theta)^-1 Theta_dot_d when all three
  /// Euler angles are selected (as given otherwise); inertial, analytic and joint rows as given.
  void feedforward(const DynamicsWorkspace& ws, const Eigen::Ref<const VecX>& desired_rate,
                   Eigen::Ref<VecX> out) const;
  /// Whether every row of J is a row of the point Jacobian as it is (link-frame positions,
  /// body-rate orientations) or a joint's column selection: then J is constant wherever the
  /// point Jacobian is (the SRMTP's coordinate link), and its rate zero.
  bool rowsCopyPointJacobian() const;
  /// J: dimension x nv with respect to the model's zeta. scratch: 6 x nv.
  void jacobian(const RobotModel& model, const DynamicsWorkspace& ws, Eigen::Ref<MatX> J,
                Eigen::Ref<MatX> scratch) const;
  /// J from a given 6 x nv body Jacobian of the task's point (the rows jacobian() forms from
  /// pointJacobian): in any velocity coordinates the point Jacobian is given in (the SRMTP's
  /// coordinate link: [X_r 0], constant). Joint tasks select joint columns and ignore it.
  void jacobianFromPointJacobian(const DynamicsWorkspace& ws,
                                 const Eigen::Ref<const MatX>& J_point,
                                 Eigen::Ref<MatX> J) const;

  // Rates along the motion (zeta_r_dot): d/dt of the quantities above while the configuration
  // moves with zeta and the set-points with their given rates. They require updateVelocities on
  // ws for the same zeta (link twists) besides updateKinematics, and do not allocate.
  /// d/dt sigma_tilde for d/dt of the desired values; `error` is this state's error (its
  /// link-frame position part rotates with the link). Angle errors: the rate of the unwrapped
  /// difference (the wrap is a jump, not a rate).
  void errorRate(const DynamicsWorkspace& ws, const Eigen::Ref<const VecX>& zeta,
                 const Eigen::Ref<const VecX>& desired_dot, const Eigen::Ref<const VecX>& error,
                 Eigen::Ref<VecX> error_dot) const;
  /// d/dt feedforward(ws, desired_rate) for d/dt desired_rate = desired_rate_dot.
  void feedforwardRate(const DynamicsWorkspace& ws, const Eigen::Ref<const VecX>& desired_rate,
                       const Eigen::Ref<const VecX>& desired_rate_dot,
                       Eigen::Ref<VecX> out) const;
  /// J as jacobian() (the same arithmetic) and its rate J_dot. scratch, scratch_dot: 6 x nv.
  void jacobianWithRate(const RobotModel& model, const DynamicsWorkspace& ws, Eigen::Ref<MatX> J,
                        Eigen::Ref<MatX> J_dot, Eigen::Ref<MatX> scratch,
                        Eigen::Ref<MatX> scratch_dot) const;
  /// J with respect to zeta_c = [nu_root; q_dot] (the SRMTP's centre-link coordinates, root the
  /// coordinate link): J_model T^-1 formed directly from the tree re-rooted at root
  /// (pointJacobianFromLink, only the point Jacobian's blocks the task's rows use).
  /// scratch: 6 x nv.
  void jacobianFromLink(const RobotModel& model, const DynamicsWorkspace& ws, int root,
                        Eigen::Ref<MatX> J, Eigen::Ref<MatX> scratch) const;
  /// The same and its rate J_dot = d/dt (J_model T^-1). scratch, scratch_dot: 6 x nv.
  void jacobianWithRateFromLink(const RobotModel& model, const DynamicsWorkspace& ws, int root,
                                Eigen::Ref<MatX> J, Eigen::Ref<MatX> J_dot,
                                Eigen::Ref<MatX> scratch, Eigen::Ref<MatX> scratch_dot) const;
  /// J and J_dot from a given point Jacobian and its rate (as jacobianFromPointJacobian).
  void jacobianWithRateFromPointJacobian(const DynamicsWorkspace& ws,
                                         const Eigen::Ref<const MatX>& J_point,
                                         const Eigen::Ref<const MatX>& J_point_dot,
                                         Eigen::Ref<MatX> J, Eigen::Ref<MatX> J_dot) const;

 private:
  // Each selected component as (kind, axis): 0 position, 1 orientation, 2 joint, 3 plug-in.
  struct Component {
    int kind;
    int index;
  };
  void initPlugin(const RobotModel& model);
  void checkGainAndPriority() const;
  /// J_dot's rows from the point Jacobian and its rate (jacobianWithRate's second half).
  void jacobianRateRows(const DynamicsWorkspace& ws, const Eigen::Ref<const MatX>& J_point,
                        const Eigen::Ref<const MatX>& J_point_dot,
                        Eigen::Ref<MatX> J_dot) const;

  TaskSpec spec_;
  std::vector<Component> components_;
  int point_blocks_ = 0;  ///< JacobianBlocks the rows read: 1 linear, 2 angular, 3 both
  std::vector<std::string> component_names_;
};

}  // namespace aiauv
