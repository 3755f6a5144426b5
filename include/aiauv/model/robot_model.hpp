#pragma once
// The immutable robot model: links, joints and thrusters with every derived quantity (spatial
// inertias, added mass, drag constants) and the kinematic tree re-rooted at the reference link.
// Built once from a RobotDescription; algorithms take it by const reference and keep all
// mutable data in a DynamicsWorkspace (see dynamics/workspace.hpp).
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "aiauv/math/spatial.hpp"
#include "aiauv/model/robot_description.hpp"
#include "aiauv/model/robot_validation.hpp"

namespace aiauv {

/// Per-link constants of the strip-theory drag model (docs/model.md, "Drag").
struct LinkDragConstants {
  double length_m = 0.0;
  double surge_quadratic = 0.0;     ///< 1/2 rho pi r^2 C_d
  double roll_quadratic = 0.0;      ///< 1/2 rho pi l r^4 C_d_delta
  double crossflow = 0.0;           ///< c = rho r C_d_beta
  double linear = 0.0;              ///< k_L = rho r l C_d_gamma (1 m/s)
  double linear_surge_ratio = 0.0;  ///< beta
  double linear_roll_r2 = 0.0;      ///< gamma r^2
  int points = 10;                  ///< trapezoid stations
  CrossflowLeverArm lever_arm = CrossflowLeverArm::kPhysical;
};

/// A hull's damping coefficients (HullDescription) at its reference point, link frame.
struct HullDampingModel {
  Vec3 origin_m = Vec3::Zero();           ///< reference point of D_l and D_q, link frame
  Mat6 linear = Mat6::Zero();             ///< D_l
  Mat6 quadratic = Mat6::Zero();          ///< D_q
  bool quadratic_diagonal = true;         ///< D_q diagonal: skip the full product
};

struct LinkModel {
  std::string name;
  int parent = -1;  ///< parent in the description's tree (-1 for its root)
  double length_m = 0.0, radius_m = 0.0, mass_kg = 0.0;
  Vec3 cg_m = Vec3::Zero(), cb_m = Vec3::Zero();  ///< link frame
  /// cb_m - cg_m along the link's z axis [m]: the restoring lever of a level link (m g d sin phi)
  double cb_above_cg_m = 0.0;
  double displaced_volume_m3 = 0.0;
  /// Restoring wrench in the link frame from the link-frame gravity g_l (derived, with the
  /// fluid's density rho): force -(m - rho V) g_l, moment -(m r_g - rho V r_b) x g_l.
  double net_mass_kg = 0.0;               ///< m - rho V
  Vec3 net_first_moment_kg_m = Vec3::Zero();  ///< m r_g - rho V r_b, link frame
  Mat6 rigid_body_inertia = Mat6::Zero();  ///< M_RB about the link origin
  Mat6 added_mass = Mat6::Zero();          ///< M_A about the link origin
  Mat6 inertia = Mat6::Zero();             ///< M_RB + M_A
  HydrodynamicModel hydrodynamic_model = HydrodynamicModel::kCylinder;
  LinkDragConstants drag;                  ///< kCylinder only
  HullDampingModel hull_damping;           ///< kHull only
  HydroCoefficients hydrodynamics;
};

struct JointModel {
  std::string name;
  int parent_link = -1;  ///< as described (the joint's angle rotates child relative to parent)
  int child_link = -1;
  Vec3 axis = Vec3::UnitZ();     ///< unit axis in the joint frame
  Transform placement;           ///< joint frame in the parent link frame
  double torque_limit_nm = 0.0;  ///< 0 = unlimited
};

/// One actuator input of `thrusters` (a thruster, a rotor or a torque source). Per unit input
/// it applies the force `direction` at `position_m` (not a torque source) plus the pure moment
/// `moment_per_input` (link frame).
struct ThrusterModel {
  std::string name;
  int link = -1;
  ActuatorType type = ActuatorType::kThruster;
  Vec3 position_m = Vec3::Zero();  ///< link frame
  Vec3 direction = Vec3::UnitX();  ///< unit, link frame
  double max_thrust_n = 0.0;       ///< |f| limit [N]; 0 for a torque source
  double max_torque_nm = 0.0;      ///< |u| limit of a torque source [N m]; 0 otherwise
  /// Pure moment per unit input, link frame: zero for a thruster, -spin k direction [m] for a
  /// rotor, direction [1] for a torque source.
  Vec3 moment_per_input = Vec3::Zero();

  bool appliesForce() const { return type != ActuatorType::kTorque; }
  bool appliesPureMoment() const { return type != ActuatorType::kThruster; }
  /// The |u| limit in the input's unit (inputUnit()).
  double inputLimit() const { return appliesForce() ? max_thrust_n : max_torque_nm; }
  /// "N" for thrusters and rotors, "N m" for torque sources.
  const char* inputUnit() const { return appliesForce() ? "N" : "N m"; }
};

/// The file's name of an actuator type: "thruster", "rotor", "torque".
const char* actuatorTypeName(ActuatorType type);

/// One edge of the kinematic tree rooted at the reference (base) link. The transform from the
/// tree parent's frame to the link's frame is  pre * Rot(axis, q_joint) * post.  Edges that run
/// against the description's parent direction (between the base link and the description's root)
/// have pre = I, axis = -joint axis, post = placement^-1, so q keeps the description's sign.
struct TreeEdge {
  int link = -1;         ///< the child side of the edge
  int tree_parent = -1;  ///< -1 for the base link
  int joint = -1;        ///< index into q; -1 for the base link
  Transform pre, post;
  Vec3 axis = Vec3::UnitZ();
  bool has_post = false;
  bool pre_rotation_identity = true;  ///< pre.R == I: skip a 3x3 product per evaluation
  /// 0/1/2 when axis is +-x/+-y/+-z (with axis_sign), -1 for a general axis: coordinate-axis
  /// joints (all of the Eelume's) get their rotation without Rodrigues' formula.
  int coordinate_axis = -1;
  double axis_sign = 1.0;
  Vec6 motion_subspace = Vec6::Zero();  ///< S: relative twist per unit joint rate, link frame
  /// The structure of the parent -> link transform: a plane rotation about coordinate_axis
  /// when pre.R = I and there is no post (the Eelume's joints), an offset along x when also
  /// pre.p = (p_x, 0, 0).
  TransformShape shape;
};

class RobotModel {
 public:
  explicit RobotModel(RobotDescription description);

  const std::string& name() const { return description_.name; }
  const RobotDescription& description() const { return description_; }

  int numLinks() const { return static_cast<int>(links_.size()); }
  int numJoints() const { return static_cast<int>(joints_.size()); }
  int numThrusters() const { return static_cast<int>(thrusters_.size()); }
  /// Dimension of zeta: the base link's body twist (6) plus the joint rates.
  int numVelocities() const { return 6 + numJoints(); }
  /// Number of actuator inputs u = [thrusts; joint torques].
  int numInputs() const { return numThrusters() + numJoints(); }

  const LinkModel& link(int i) const { return links_.at(i); }
  const JointModel& joint(int j) const { return joints_.at(j); }
  const ThrusterModel& thruster(int k) const { return thrusters_.at(k); }
  const std::vector<LinkModel>& links() const { return links_; }
  const std::vector<JointModel>& joints() const { return joints_; }
  const std::vector<ThrusterModel>& thrusters() const { return thrusters_; }
  /// |u| limit per input [N, N m]: inputLimit() of each actuator, then each joint's
  /// torque_limit_nm, +infinity where a joint is unlimited (saturateInputs).
  const VecX& inputLimits() const { return input_limits_; }

  /// Link whose body twist forms zeta[0:6].
  int baseLink() const { return base_link_; }
  /// Tree edges in traversal order: the base link first, every parent before its children.
  const std::vector<TreeEdge>& tree() const { return tree_; }
  /// Position of link i in tree().
  int treeIndexOfLink(int i) const { return tree_index_of_link_.at(i); }
  /// Joints on the path from the base link to link i, base side first (built by walking the
  /// tree: O(depth); the hot paths use forEachSupportingJoint, which allocates nothing).
  std::vector<int> supportingJoints(int i) const;
  /// Number of joints on the path from the base link to link i.
  int supportDepth(int i) const { return support_depth_.at(i); }
  /// Calls f(joint) for each joint on the path from link i to the base link, link side first.
  /// A model stores no path per link: that was quadratic in memory for a chain.
  template <typename F>
  void forEachSupportingJoint(int i, F&& f) const {
    for (const TreeEdge* e = &tree_[static_cast<std::size_t>(treeIndexOfLink(i))]; e->joint >= 0;
         e = &tree_[static_cast<std::size_t>(treeIndexOfLink(e->tree_parent))])
      f(e->joint);
  }

  /// Link index by name, or -1.
  int findLink(const std::string& name) const;
  int findJoint(const std::string& name) const;

  const FluidDescription& fluid() const { return description_.fluid; }
  bool hasCurrent() const { return has_current_; }
  /// Gravity vector in the inertial frame (z up) [m/s^2].
  Vec3 gravityWorld() const { return {0.0, 0.0, -description_.fluid.gravity_m_s2}; }

 private:
  void buildTree();

  RobotDescription description_;
  std::vector<LinkModel> links_;
  std::vector<JointModel> joints_;
  std::vector<ThrusterModel> thrusters_;
  std::vector<TreeEdge> tree_;
  std::vector<int> tree_index_of_link_;
  std::vector<int> support_depth_;
  VecX input_limits_;
  int base_link_ = 0;
  bool has_current_ = false;
};

}  // namespace aiauv
