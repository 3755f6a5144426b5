#pragma once
// Plain configuration structs for a vehicle-manipulator system, as read from a robot YAML file
// (see docs/robot-format.md). Optional fields are defaulted by RobotModel, not by the loader,
// so a description built in code gets the same defaults as one read from a file.
#include <optional>
#include <string>
#include <vector>

#include "aiauv/math/types.hpp"

namespace aiauv {

/// Strip-theory hydrodynamic coefficients of a cylindrical link (paper Table 2).
struct HydroCoefficients {
  double added_mass_coefficient = 1.0;  ///< C_a, cross-section added-mass coefficient
  double added_mass_ratio_surge = 0.2;  ///< alpha, surge added mass as a fraction of cross-flow
  double drag_surge = 0.2;              ///< C_d, nonlinear surge drag
  double drag_roll = 0.1;               ///< C_d_delta, nonlinear roll drag
  double drag_crossflow = 0.5;          ///< C_d_beta, nonlinear cross-flow drag
  double drag_linear_crossflow = 0.1;   ///< C_d_gamma, linear cross-sectional drag
  double linear_drag_surge = 0.1;       ///< beta, linear surge drag parameter
  double linear_drag_roll = 0.1;        ///< gamma, linear roll drag parameter
};

/// Lever arm of the rotation rates in the cross-flow drag integrals (docs/model.md, "Drag").
enum class CrossflowLeverArm {
  kPhysical,    ///< velocity at station s is v + s r (default)
  kNormalised,  ///< compatibility with the original MATLAB code: s/l in [0,1] replaces s
};

/// How the fluid acts on a link (docs/robot-format.md, `hydrodynamic_model`).
enum class HydrodynamicModel {
  kCylinder,  ///< strip-theory cylinder from length, radius and the coefficients (default)
  kHull,      ///< constant 6x6 added mass and linear + quadratic damping (Fossen), `hull`
  kNone,      ///< out of the fluid: no added mass, no drag, no buoyancy (gravity still acts)
};

/// Fossen-style coefficients of a rigid hull, about a point of the link frame with axes
/// parallel to it. Damping acts on the twist relative to the current at that point:
/// force = -(D_l nu_r + D_q (|nu_r| .* nu_r)).
struct HullDescription {
  Vec3 origin_m = Vec3::Zero();                ///< reference point of the coefficients, link frame
  Mat6 added_mass = Mat6::Zero();              ///< M_A [kg, kg m, kg m^2], symmetric PSD
  Mat6 linear_damping = Mat6::Zero();          ///< D_l [N s/m, N s, N m s]
  Mat6 quadratic_damping = Mat6::Zero();       ///< D_q [N s^2/m^2, N s^2/m, N m s^2]
};

struct JointDescription {
  std::string name;
  Vec3 axis = Vec3::UnitZ();              ///< rotation axis in the joint frame (normalised later)
  std::optional<Vec3> origin_m;           ///< joint frame origin in the parent link frame;
                                          ///< default (parent length, 0, 0)
  Vec3 rpy_rad = Vec3::Zero();            ///< joint frame orientation in the parent frame (ZYX)
  std::optional<double> torque_limit_nm;  ///< |u_q| limit for allocation; none = unlimited
};

struct LinkDescription {
  std::string name;
  std::string parent;  ///< parent link name; empty for the root of the tree
  double length_m = 0.0;
  double radius_m = 0.0;
  double mass_kg = 0.0;
  std::optional<Vec3> cb_m;  ///< centre of buoyancy, link frame; default (l/2,0,0), the centroid
  /// Centre of gravity, link frame; default cb_m - (0, 0, cb_above_cg_m). Exclusive with
  /// cb_above_cg_m on the same link.
  std::optional<Vec3> cg_m;
  /// Height of the centre of buoyancy above the centre of gravity along the link's z axis [m]
  /// (> 0: passively stable in roll and pitch); default the robot-wide value.
  std::optional<double> cb_above_cg_m;
  std::optional<double> displaced_volume_m3;  ///< buoyancy = rho g V; default mass/rho (neutral)
  std::optional<Mat6> rigid_body_inertia;     ///< about link origin; default solid cylinder
  std::optional<Mat6> added_mass;             ///< about link origin; default strip theory
  std::optional<HydroCoefficients> hydrodynamics;  ///< default: the robot-wide coefficients
  HydrodynamicModel hydrodynamic_model = HydrodynamicModel::kCylinder;
  std::optional<HullDescription> hull;  ///< required iff hydrodynamic_model == kHull
  JointDescription joint;                          ///< joint to the parent (ignored for the root)
};

/// What an entry of `thrusters` is (docs/robot-format.md, `type`).
enum class ActuatorType {
  kThruster,  ///< a force along `direction` at `position_m` (default)
  kRotor,     ///< a thruster whose drag torque reacts on its link: -spin k f about `direction`
  kTorque,    ///< an ideal torque source (reaction wheel, magnetorquer): a pure moment
};

struct ThrusterDescription {
  std::string name;
  std::string link;
  ActuatorType type = ActuatorType::kThruster;
  Vec3 position_m = Vec3::Zero();  ///< point of application in the link frame (not for kTorque)
  Vec3 direction = Vec3::UnitX();  ///< force (or moment) direction, link frame (normalised later)
  double max_thrust_n = 100.0;     ///< symmetric saturation limit |f| <= max (not for kTorque)
  double reaction_torque_m = 0.0;  ///< kRotor: k, reaction torque per unit thrust [N m / N]
  int spin = 1;                    ///< kRotor: +1 or -1, the sign of the reaction torque
  std::optional<double> max_torque_nm;  ///< kTorque (required): |u| <= max [N m]
};

struct FluidDescription {
  double density_kg_m3 = 1000.0;
  double gravity_m_s2 = 9.81;
  Vec3 current_world_m_s = Vec3::Zero();  ///< constant irrotational current, inertial frame
};

/// Robot-wide restoring options (docs/robot-format.md, `restoring`).
struct RestoringDescription {
  /// CB above CG along each link's z axis [m], for every link that gives neither cg_m nor its
  /// own cb_above_cg_m; 0 keeps CG = CB (the paper's literal reading: docs/model.md,
  /// "Restoring forces").
  double cb_above_cg_m = 0.0;
};

struct RobotDescription {
  std::string name;
  FluidDescription fluid;
  RestoringDescription restoring;
  HydroCoefficients hydrodynamics;
  int crossflow_points = 10;  ///< trapezoid-rule stations of the cross-flow drag integrals
  CrossflowLeverArm crossflow_lever_arm = CrossflowLeverArm::kPhysical;
  std::string base_link;  ///< reference link of zeta; empty = the root of the tree
  std::vector<LinkDescription> links;
  std::vector<ThrusterDescription> thrusters;
};

/// Whether two descriptions give the same model: every field but the robot's `name` is equal
/// (whatever file, if any, they came from).
bool sameModelContent(const RobotDescription& a, const RobotDescription& b);

}  // namespace aiauv
