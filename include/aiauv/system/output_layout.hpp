#pragma once
// The layout of a run file (docs/output.md), declared once: every dataset and group path, its
// shape in terms of the robot and the controller, its unit, its column names, who writes it
// and when a file holds it, and the attributes readers rely on. The recorder, the controllers
// and the runner write through it; the HDF5 writer, `summary`, `compare`, the replay and the
// Python package read through it; `aiauv-sim schema output` exports it as JSON
// (outputLayoutJson). A dataset path is spelled here and nowhere else.
//
// Adding a dataset: a value in OutputDataset and its row in output_table::kDatasets, in the
// same order (a static_assert checks it), then write it with declareOutput or
// writeOutputArray/writeOutputStrings (docs/architecture.md, "Add a dataset").
//
//   ch_.time = declareOutput(sink, OutputDataset::kTime, sizes);
//   file.readDoubles(outputPath(OutputDataset::kTaskError, "centre_pose"));
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "aiauv/system/record_sink.hpp"

namespace aiauv {

/// One dimension of a shape: a symbol of docs/output.md's notation or a fixed size.
enum class OutputExtent {
  kNone,             ///< an unused slot: the rank is the number of extents before the first
  kJoints,           ///< n
  kLinks,            ///< L
  kThrusters,        ///< k: the robot's thrusters, rotors and torque sources
  kVelocities,       ///< 6 + n: the dimension of zeta and tau
  kInputs,           ///< k + n: [thrusters; joints]
  kTwiceVelocities,  ///< 2 (6 + n): a law's two states per velocity (GSTA's z and k1)
  kTaskDimension,    ///< m_i: the task's dimension
  kTasks,            ///< T: the number of tasks
  kOverrides,        ///< o: the --set overrides
  kOne,              ///< 1
  kThree,            ///< 3
  kFour,             ///< 4
};

/// What the symbols stand for in one file.
struct OutputSizes {
  int joints = 0, links = 0, thrusters = 0, task_dimension = 0, tasks = 0, overrides = 0;
};

enum class OutputKind {
  kSeries,   ///< a time series: N x shape, 64-bit floats, chunked and compressed
  kArray,    ///< a numeric array written once
  kStrings,  ///< a dataset of variable-length UTF-8 strings written once
};

/// How a dataset's `units` string is formed.
enum class OutputUnits {
  kFixed,      ///< the table's units
  kActuators,  ///< from the actuators: N (forces), N m (torques), per block of equal unit
  kTask,       ///< the task's component units: the one unit, else the list
  kTaskRate,   ///< the same for the rates (m/s, rad/s)
};

/// Where the names (and units) of a time series' columns, its last axis, come from.
enum class OutputComponents {
  kNone,                ///< not named
  kXyz,                 ///< x y z
  kWxyz,                ///< w x y z
  kRollPitchYaw,        ///< roll pitch yaw
  kTwist,               ///< u v w p q r, then the joint names (units: linear, angular)
  kWrench,              ///< X Y Z K M N, then the joint names (units: force, moment)
  kJoints,              ///< the joint names
  kThrusters,           ///< the thruster names, each column's unit in `component_units`
  kThrustersAndJoints,  ///< the thruster names, then the joint names
  kTaskComponents,      ///< the task group's `component_names`, units in its `units`
  kTaskRateComponents,  ///< the same, units in its `rate_units`
  kTaskNames,           ///< the tasks, in the controller's stack order
};

/// Who writes a dataset.
enum class OutputWriter {
  kRecorder,             ///< every run (sim/recorder.cpp)
  kKinematicController,  ///< every controller built on the kinematic layer
  kDynamicController,    ///< the velocity-control laws (control/dynamic_control.cpp)
  kGsta,                 ///< the adaptive GSTA law
  kPid,                  ///< the PID law
  kRunner,               ///< the scenario runner (app/scenario_runner.cpp)
};

enum class OutputDataset {
  kTime,
  kBasePosition,
  kBaseQuaternion,
  kBaseEuler,
  kJointAngle,
  kJointRate,
  kVelocity,
  kLinkPosition,
  kLinkEuler,
  kLinkQuaternion,
  kTauCommand,
  kTauApplied,
  kTauError,
  kThrustCommand,
  kThrust,
  kJointTorqueCommand,
  kJointTorque,
  kSaturated,
  kLinkNames,
  kJointNames,
  kThrusterNames,
  kThrustLimits,
  kTaskValuePlant,
  kTaskValue,
  kTaskSetpoint,
  kTaskReference,
  kTaskReferenceRate,
  kTaskError,
  kTaskComponentIndices,
  kTaskGain,
  kZetaRef,
  kTaskSigmaMin,
  kTaskDamping,
  kStackedSigmaMin,
  kPMinEigenvalue,
  kSlidingVariable,
  kZetaRefRate,
  kGstaState,
  kGstaK2,
  kPidIntegral,
  kThrustRequired,
  kAllocationSigmaMin,
  kRobotFile,
  kControllerRobotFile,
  kControllerFile,
  kKinematicControlFile,
  kOverrides,
  kCount
};

struct OutputDatasetSpec {
  OutputDataset id;
  const char* key;   ///< a stable name for scripts ("task_error"): the JSON's and Python's key
  const char* path;  ///< "/time"; "<task>" stands for a task's name ("/tasks/<task>/error")
  OutputKind kind;
  /// One sample of a series (N comes first in the file); the whole array or string dataset.
  std::array<OutputExtent, 2> shape;
  const char* units;  ///< the `units` attribute (kFixed), or what it holds (the other rules)
  OutputUnits units_rule;
  OutputComponents components;
  const char* description;  ///< the `description` attribute of a series
  OutputWriter writer;
  const char* present;  ///< when a file holds it
  bool fixed;           ///< docs/output.md's "fixed": scripts and CI may rely on name and shape
};

/// The groups of a run file.
enum class OutputGroup {
  kBase,
  kJoints,
  kLinks,
  kControl,
  kActuators,
  kTasks,
  kTask,
  kKinematics,
  kModel,
  kProvenance,
  kCount
};

struct OutputGroupSpec {
  OutputGroup id;
  const char* path;  ///< "/tasks"; "/tasks/<task>"
  const char* content;
};

/// Where an attribute sits.
enum class OutputObject {
  kRoot,    ///< "/"
  kSeries,  ///< every time series
  kThrust,  ///< the thrust datasets (kThrustCommand, kThrust)
  kTask,    ///< each task group /tasks/<task>
};

enum class OutputValueType { kString, kStrings, kFloat, kInteger };

/// The root attributes come in sections (docs/output.md, "Root attributes").
enum class OutputSection { kDataset, kTask, kStatus, kProvenance, kIntegrator };

enum class OutputAttribute {
  kUnits,
  kDescription,
  kActuatorTypes,
  kComponentUnits,
  kTaskType,
  kTaskComponentNames,
  kTaskUnits,
  kTaskRateUnits,
  kTaskLink,
  kTaskPriority,
  kTaskStackIndex,
  kTaskPluginName,
  kTaskPluginLibrary,
  kTaskPluginLibraryFnv1a64,
  kTaskPluginInterfaceVersion,
  kTaskPluginCompiler,
  kStatus,
  kStatusMessage,
  kInterruptSignal,
  kEndTime,
  kSamples,
  kDuration,
  kWallTime,
  kCpuTime,
  kRealTimeFactor,
  kVersion,
  kGitRevision,
  kBuildType,
  kScenario,
  kScenarioName,
  kRunName,
  kScenarioFile,
  kCommandLine,
  kCreatedUtc,
  kLibraries,
  kRobotSource,
  kRobotName,
  kControllerRobotName,
  kControllerRobotSource,
  kController,
  kActuation,
  kControllerSource,
  kPluginKind,
  kPluginName,
  kPluginLibrary,
  kPluginLibraryFnv1a64,
  kPluginInterfaceVersion,
  kPluginCompiler,
  kKinematicControlSource,
  kControlTiming,
  kControlRate,
  kOutputRate,
  kIntegrator,
  kIntegratorStep,
  kIntegratorRtol,
  kIntegratorAtol,
  kIntegratorMaxStep,
  kIntegratorMinMeanStep,
  kIntegratorMeanStepWindow,
  kIntegratorGainInterval,
  kIntegratorNewtonTolerance,
  kIntegratorReachingRatio,
  kIntegratorReachingSubsteps,
  kIntegratorSteps,
  kRhsEvaluations,
  kErrorTestFailures,
  kNonlinearIterations,
  kNonlinearConvergenceFailures,
  kJacobianEvaluations,
  kIntegratorResets,
  kReachingSubsteps,
  kCount
};

struct OutputAttributeSpec {
  OutputAttribute id;
  OutputObject object;
  const char* name;
  OutputValueType type;
  OutputSection section;
  const char* content;
};

/// What OutputComponents stands for: literal names, then the entries of up to two string
/// datasets; the units of the columns from a two-block units string (linear, angular) or from
/// a per-column string-array attribute of the dataset or the task group.
struct OutputComponentRule {
  OutputComponents id;
  const char* names;  ///< leading names, space-separated ("u v w p q r"); "" for none
  OutputDataset then_first, then_second;  ///< string datasets whose entries follow; kCount: none
  int unit_split;  ///< > 0: a two-block units string, the first block for this many columns
  OutputAttribute group_names, group_units;  ///< attributes of /tasks/<task>; kCount: none
  OutputAttribute own_units;                 ///< the dataset's per-column units; kCount: none
  bool task_names;                           ///< the columns are the tasks in stack order
};

namespace output_table {
using D = OutputDataset;
using E = OutputExtent;
using K = OutputKind;
using U = OutputUnits;
using C = OutputComponents;
using W = OutputWriter;
using G = OutputGroup;
using A = OutputAttribute;
using O = OutputObject;
using V = OutputValueType;
using S = OutputSection;

// clang-format off
// id, key, path, kind, shape, units, units rule, components, description, writer, present, fixed
inline constexpr OutputDatasetSpec kDatasets[] = {
  {D::kTime, "time", "/time", K::kSeries, {}, "s", U::kFixed, C::kNone,
   "simulated time", W::kRecorder, "always", true},
  {D::kBasePosition, "base_position", "/base/position", K::kSeries, {E::kThree}, "m", U::kFixed,
   C::kXyz, "base link origin, inertial frame (z up)", W::kRecorder, "always", true},
  {D::kBaseQuaternion, "base_quaternion", "/base/quaternion", K::kSeries, {E::kFour}, "1",
   U::kFixed, C::kWxyz, "base link to inertial, w x y z", W::kRecorder, "always", true},
  {D::kBaseEuler, "base_euler", "/base/euler", K::kSeries, {E::kThree}, "rad", U::kFixed,
   C::kRollPitchYaw, "base link roll, pitch, yaw (ZYX)", W::kRecorder, "always", true},
  {D::kJointAngle, "joint_angle", "/joints/angle", K::kSeries, {E::kJoints}, "rad", U::kFixed,
   C::kJoints, "joint angles q", W::kRecorder, "always", true},
  {D::kJointRate, "joint_rate", "/joints/rate", K::kSeries, {E::kJoints}, "rad/s", U::kFixed,
   C::kJoints, "joint rates q_dot", W::kRecorder, "always", true},
  {D::kVelocity, "velocity", "/velocity", K::kSeries, {E::kVelocities}, "m/s, rad/s", U::kFixed,
   C::kTwist, "zeta = [base body twist (u v w p q r); q_dot]", W::kRecorder, "always", true},
  {D::kLinkPosition, "link_position", "/links/position", K::kSeries, {E::kLinks, E::kThree}, "m",
   U::kFixed, C::kXyz, "link frame origins, inertial", W::kRecorder,
   "unless output.links is false", true},
  {D::kLinkEuler, "link_euler", "/links/euler", K::kSeries, {E::kLinks, E::kThree}, "rad",
   U::kFixed, C::kRollPitchYaw, "link roll, pitch, yaw (ZYX)", W::kRecorder,
   "unless output.links is false", true},
  {D::kLinkQuaternion, "link_quaternion", "/links/quaternion", K::kSeries,
   {E::kLinks, E::kFour}, "1", U::kFixed, C::kWxyz, "link to inertial, w x y z", W::kRecorder,
   "unless output.links is false", false},
  {D::kTauCommand, "tau_command", "/control/tau_command", K::kSeries, {E::kVelocities}, "N, N m",
   U::kFixed, C::kWrench, "generalized force commanded by the control system", W::kRecorder,
   "always", true},
  {D::kTauApplied, "tau_applied", "/control/tau_applied", K::kSeries, {E::kVelocities}, "N, N m",
   U::kFixed, C::kWrench,
   "generalized force applied to the plant (after allocation and saturation)", W::kRecorder,
   "always", true},
  {D::kTauError, "tau_error", "/control/tau_error", K::kSeries, {E::kVelocities}, "N, N m",
   U::kFixed, C::kWrench, "tau_applied - tau_command", W::kRecorder, "always", false},
  {D::kThrustCommand, "thrust_command", "/actuators/thrust_command", K::kSeries,
   {E::kThrusters}, "N for thrusters and rotors, N m for torque sources", U::kActuators,
   C::kThrusters, "thrusts before saturation", W::kRecorder, "always", true},
  {D::kThrust, "thrust", "/actuators/thrust", K::kSeries, {E::kThrusters},
   "N for thrusters and rotors, N m for torque sources", U::kActuators, C::kThrusters,
   "thrusts after saturation", W::kRecorder, "always", true},
  {D::kJointTorqueCommand, "joint_torque_command", "/actuators/joint_torque_command", K::kSeries,
   {E::kJoints}, "N m", U::kFixed, C::kJoints, "joint torques before saturation",
   W::kRecorder, "always", false},
  {D::kJointTorque, "joint_torque", "/actuators/joint_torque", K::kSeries, {E::kJoints}, "N m",
   U::kFixed, C::kJoints, "joint torques applied", W::kRecorder, "always", true},
  {D::kSaturated, "saturated", "/actuators/saturated", K::kSeries, {E::kInputs}, "1", U::kFixed,
   C::kThrustersAndJoints, "1 where an input is at its limit, else 0 ([thrusters; joints])",
   W::kRecorder, "always", false},
  {D::kLinkNames, "link_names", "/model/link_names", K::kStrings, {E::kLinks}, "", U::kFixed,
   C::kNone, "link names, in the order of the /links/* datasets", W::kRecorder, "always", true},
  {D::kJointNames, "joint_names", "/model/joint_names", K::kStrings, {E::kJoints}, "", U::kFixed,
   C::kNone, "joint names, in the order of q", W::kRecorder, "always", true},
  {D::kThrusterNames, "thruster_names", "/model/thruster_names", K::kStrings, {E::kThrusters},
   "", U::kFixed, C::kNone, "thruster names, in the order of the thrust datasets", W::kRecorder,
   "always", true},
  {D::kThrustLimits, "thrust_limits", "/model/thrust_limits", K::kArray, {E::kThrusters},
   "N for thrusters and rotors, N m for torque sources", U::kActuators, C::kNone,
   "max_thrust_n of each thruster and rotor, max_torque_nm of each torque source", W::kRecorder,
   "when the robot has thrusters", true},
  {D::kTaskValuePlant, "task_value_plant", "/tasks/<task>/value_plant", K::kSeries,
   {E::kTaskDimension}, "per component", U::kTask, C::kTaskComponents,
   "task value of the true configuration, plant model (the controller's model gives /value)",
   W::kRecorder, "when the controller's robot differs from the plant's", false},
  {D::kTaskValue, "task_value", "/tasks/<task>/value", K::kSeries, {E::kTaskDimension},
   "per component", U::kTask, C::kTaskComponents, "task value sigma",
   W::kKinematicController, "with a kinematic controller", true},
  {D::kTaskSetpoint, "task_setpoint", "/tasks/<task>/setpoint", K::kSeries, {E::kTaskDimension},
   "per component", U::kTask, C::kTaskComponents, "raw set-point", W::kKinematicController,
   "with a kinematic controller", true},
  {D::kTaskReference, "task_reference", "/tasks/<task>/reference", K::kSeries,
   {E::kTaskDimension}, "per component", U::kTask, C::kTaskComponents,
   "filtered set-point sigma_d (reference filter output)", W::kKinematicController,
   "with a kinematic controller", true},
  {D::kTaskReferenceRate, "task_reference_rate", "/tasks/<task>/reference_rate", K::kSeries,
   {E::kTaskDimension}, "per component, /s", U::kTaskRate, C::kTaskRateComponents,
   "rate of the filtered set-point", W::kKinematicController, "with a kinematic controller",
   true},
  {D::kTaskError, "task_error", "/tasks/<task>/error", K::kSeries, {E::kTaskDimension},
   "per component", U::kTask, C::kTaskComponents,
   "sigma_d - sigma (angles wrapped; link-frame positions rotated)", W::kKinematicController,
   "with a kinematic controller", true},
  {D::kTaskComponentIndices, "task_components", "/tasks/<task>/components", K::kArray,
   {E::kTaskDimension}, "", U::kFixed, C::kNone, "the selected component indices",
   W::kKinematicController, "with a kinematic controller", true},
  {D::kTaskGain, "task_gain", "/tasks/<task>/gain", K::kArray, {E::kTaskDimension}, "1/s",
   U::kFixed, C::kNone, "the task gains Lambda_i", W::kKinematicController,
   "with a kinematic controller", true},
  {D::kZetaRef, "zeta_ref", "/control/zeta_ref", K::kSeries, {E::kVelocities}, "m/s, rad/s",
   U::kFixed, C::kTwist, "reference velocity zeta_r of the SRMTP (model coordinates)",
   W::kKinematicController, "with a kinematic controller", false},
  {D::kTaskSigmaMin, "task_sigma_min", "/kinematics/task_sigma_min", K::kSeries, {E::kTasks},
   "1", U::kFixed, C::kTaskNames, "smallest singular value of each task Jacobian",
   W::kKinematicController, "with a kinematic controller", false},
  {D::kTaskDamping, "task_damping", "/kinematics/task_damping", K::kSeries, {E::kTasks}, "1",
   U::kFixed, C::kTaskNames, "damping lambda^2 of each task's damped least-squares inverse",
   W::kKinematicController, "with a kinematic controller", false},
  {D::kStackedSigmaMin, "stacked_sigma_min", "/kinematics/stacked_sigma_min", K::kSeries, {},
   "1", U::kFixed, C::kNone, "smallest singular value of the stacked task Jacobian",
   W::kKinematicController, "with a kinematic controller", false},
  {D::kPMinEigenvalue, "p_min_eigenvalue", "/kinematics/p_min_eigenvalue", K::kSeries, {},
   "1/s", U::kFixed, C::kNone, "smallest eigenvalue of sym(P), paper eq. 16",
   W::kKinematicController, "with a kinematic controller", false},
  {D::kSlidingVariable, "sliding_variable", "/control/s", K::kSeries, {E::kVelocities},
   "m/s, rad/s", U::kFixed, C::kTwist, "sliding variable s = zeta - zeta_r",
   W::kDynamicController, "with a velocity-control law", false},
  {D::kZetaRefRate, "zeta_ref_rate", "/control/zeta_ref_rate", K::kSeries, {E::kVelocities},
   "m/s^2, rad/s^2", U::kFixed, C::kTwist,
   "d/dt zeta_r along the motion", W::kDynamicController, "with a velocity-control law", false},
  {D::kGstaState, "gsta_state", "/control/gsta_state", K::kSeries, {E::kTwiceVelocities},
   "N, N m / 1", U::kFixed, C::kNone, "GSTA internal states [z (6+n); k1 (6+n)]", W::kGsta,
   "with the gsta law", false},
  {D::kGstaK2, "gsta_k2", "/control/gsta_k2", K::kSeries, {E::kVelocities}, "1", U::kFixed,
   C::kNone, "algebraic gain k2 = 2 eps k1 + lambda + 4 eps^2", W::kGsta, "with the gsta law",
   false},
  {D::kPidIntegral, "pid_integral", "/control/pid_integral", K::kSeries, {E::kVelocities},
   "m, rad", U::kFixed, C::kTwist, "PID integral of s", W::kPid, "with the pid law", false},
  {D::kThrustRequired, "thrust_required", "/actuators/thrust_required", K::kSeries,
   {E::kThrusters}, "N", U::kFixed, C::kThrusters,
   "thrusts the commanded body wrench needs through the exact (undamped) pseudo-inverse of T, "
   "no limits: f = T+ tau_b (controller's model); |f| > max_thrust_n means infeasible",
   W::kDynamicController, "with a velocity-control law", false},
  {D::kAllocationSigmaMin, "allocation_sigma_min", "/actuators/allocation_sigma_min", K::kSeries,
   {}, "N/N, N m/N", U::kFixed, C::kNone, "smallest singular value of T (controller's model)",
   W::kDynamicController, "with a velocity-control law", false},
  {D::kRobotFile, "robot_file", "/provenance/robot_file", K::kStrings, {E::kOne}, "", U::kFixed,
   C::kNone, "the text of the plant's robot file", W::kRunner, "unless the robot is inline",
   false},
  {D::kControllerRobotFile, "controller_robot_file", "/provenance/controller_robot_file",
   K::kStrings, {E::kOne}, "", U::kFixed, C::kNone, "the text of the controller's robot file",
   W::kRunner, "when the controller's robot is another file", false},
  {D::kControllerFile, "controller_file", "/provenance/controller_file", K::kStrings, {E::kOne},
   "", U::kFixed, C::kNone, "the text of the controller file", W::kRunner,
   "with a velocity-control law from a file", false},
  {D::kKinematicControlFile, "kinematic_control_file", "/provenance/kinematic_control_file",
   K::kStrings, {E::kOne}, "", U::kFixed, C::kNone, "the text of the kinematic-control file",
   W::kRunner, "with a kinematic controller from a file", false},
  {D::kOverrides, "overrides", "/provenance/overrides", K::kStrings, {E::kOverrides}, "",
   U::kFixed, C::kNone, "the run's --set overrides as given, KEY.PATH=VALUE, in order",
   W::kRunner, "with --set", false},
};

inline constexpr OutputGroupSpec kGroups[] = {
  {G::kBase, "/base", "the base link's pose"},
  {G::kJoints, "/joints", "the joints' angles and rates"},
  {G::kLinks, "/links", "every link's pose"},
  {G::kControl, "/control", "generalized forces and the controllers' signals"},
  {G::kActuators, "/actuators", "thrusts and joint torques"},
  {G::kTasks, "/tasks", "one group per task of the kinematic controller"},
  {G::kTask, "/tasks/<task>", "one task: its series, and attributes that say what it is"},
  {G::kKinematics, "/kinematics", "the SRMTP's diagnostics"},
  {G::kModel, "/model", "the names of links, joints and thrusters, the thrust limits"},
  {G::kProvenance, "/provenance", "the texts of the input files and the overrides"},
};

// id, names, then (string datasets), unit split, group names, group units, own units, tasks
inline constexpr OutputComponentRule kComponents[] = {
  {C::kNone, "", D::kCount, D::kCount, 0, A::kCount, A::kCount, A::kCount, false},
  {C::kXyz, "x y z", D::kCount, D::kCount, 0, A::kCount, A::kCount, A::kCount, false},
  {C::kWxyz, "w x y z", D::kCount, D::kCount, 0, A::kCount, A::kCount, A::kCount, false},
  {C::kRollPitchYaw, "roll pitch yaw", D::kCount, D::kCount, 0, A::kCount, A::kCount, A::kCount,
   false},
  {C::kTwist, "u v w p q r", D::kJointNames, D::kCount, 3, A::kCount, A::kCount, A::kCount,
   false},
  {C::kWrench, "X Y Z K M N", D::kJointNames, D::kCount, 3, A::kCount, A::kCount, A::kCount,
   false},
  {C::kJoints, "", D::kJointNames, D::kCount, 0, A::kCount, A::kCount, A::kCount, false},
  {C::kThrusters, "", D::kThrusterNames, D::kCount, 0, A::kCount, A::kCount, A::kComponentUnits,
   false},
  {C::kThrustersAndJoints, "", D::kThrusterNames, D::kJointNames, 0, A::kCount, A::kCount,
   A::kCount, false},
  {C::kTaskComponents, "", D::kCount, D::kCount, 0, A::kTaskComponentNames, A::kTaskUnits,
   A::kCount, false},
  {C::kTaskRateComponents, "", D::kCount, D::kCount, 0, A::kTaskComponentNames,
   A::kTaskRateUnits, A::kCount, false},
  {C::kTaskNames, "", D::kCount, D::kCount, 0, A::kCount, A::kCount, A::kCount, true},
};

// id, object, name, type, section, content
inline constexpr OutputAttributeSpec kAttributes[] = {
  {A::kUnits, O::kSeries, "units", V::kString, S::kDataset, "units per block of the vector"},
  {A::kDescription, O::kSeries, "description", V::kString, S::kDataset, "what the series holds"},
  {A::kActuatorTypes, O::kThrust, "actuator_types", V::kStrings, S::kDataset,
   "thruster, rotor or torque, per column"},
  {A::kComponentUnits, O::kThrust, "component_units", V::kStrings, S::kDataset,
   "N or N m, per column"},
  {A::kTaskType, O::kTask, "type", V::kString, S::kTask, "the task type as in the scenario"},
  {A::kTaskComponentNames, O::kTask, "component_names", V::kStrings, S::kTask,
   "the selected components in column order"},
  {A::kTaskUnits, O::kTask, "units", V::kStrings, S::kTask, "the unit of each column"},
  {A::kTaskRateUnits, O::kTask, "rate_units", V::kStrings, S::kTask,
   "the unit of each column of reference_rate"},
  {A::kTaskLink, O::kTask, "link", V::kString, S::kTask, "link tasks: the link's name"},
  {A::kTaskPriority, O::kTask, "priority", V::kInteger, S::kTask, "1 is the highest"},
  {A::kTaskStackIndex, O::kTask, "stack_index", V::kInteger, S::kTask,
   "the task's place in the controller's stack, 0 first"},
  {A::kTaskPluginName, O::kTask, "plugin_name", V::kString, S::kTask, "plug-in tasks: its name"},
  {A::kTaskPluginLibrary, O::kTask, "plugin_library", V::kString, S::kTask,
   "plug-in tasks: the library"},
  {A::kTaskPluginLibraryFnv1a64, O::kTask, "plugin_library_fnv1a64", V::kString, S::kTask,
   "plug-in tasks: FNV-1a 64 of the library"},
  {A::kTaskPluginInterfaceVersion, O::kTask, "plugin_interface_version", V::kInteger, S::kTask,
   "plug-in tasks: the interface version"},
  {A::kTaskPluginCompiler, O::kTask, "plugin_compiler", V::kString, S::kTask,
   "plug-in tasks: the compiler"},
  {A::kStatus, O::kRoot, "status", V::kString, S::kStatus,
   "completed, failed or interrupted (running while it runs)"},
  {A::kStatusMessage, O::kRoot, "status_message", V::kString, S::kStatus,
   "why the run failed or stopped; empty when completed"},
  {A::kInterruptSignal, O::kRoot, "interrupt_signal", V::kString, S::kStatus,
   "SIGINT, SIGTERM or SIGHUP: the signal that stopped an interrupted run"},
  {A::kEndTime, O::kRoot, "end_time_s", V::kFloat, S::kStatus, "simulated time reached"},
  {A::kSamples, O::kRoot, "samples", V::kInteger, S::kStatus, "N"},
  {A::kDuration, O::kRoot, "duration_s", V::kFloat, S::kStatus, "the scenario's duration"},
  {A::kWallTime, O::kRoot, "wall_time_s", V::kFloat, S::kStatus,
   "wall-clock time of the integration"},
  {A::kCpuTime, O::kRoot, "cpu_time_s", V::kFloat, S::kStatus, "CPU time of the integration"},
  {A::kRealTimeFactor, O::kRoot, "real_time_factor", V::kFloat, S::kStatus,
   "end_time_s / wall_time_s"},
  {A::kVersion, O::kRoot, "version", V::kString, S::kProvenance, "aiauv-sim version"},
  {A::kGitRevision, O::kRoot, "git_revision", V::kString, S::kProvenance,
   "git describe of the source tree at build time"},
  {A::kBuildType, O::kRoot, "build_type", V::kString, S::kProvenance, "CMake build type"},
  {A::kScenario, O::kRoot, "scenario", V::kString, S::kProvenance,
   "the resolved scenario YAML"},
  {A::kScenarioName, O::kRoot, "scenario_name", V::kString, S::kProvenance,
   "the scenario's name"},
  {A::kRunName, O::kRoot, "run_name", V::kString, S::kProvenance, "the run's displayed name"},
  {A::kScenarioFile, O::kRoot, "scenario_file", V::kString, S::kProvenance,
   "the scenario file as given"},
  {A::kCommandLine, O::kRoot, "command_line", V::kString, S::kProvenance, "the command line"},
  {A::kCreatedUtc, O::kRoot, "created_utc", V::kString, S::kProvenance, "start time of the run"},
  {A::kLibraries, O::kRoot, "libraries", V::kString, S::kProvenance,
   "versions of Eigen, SUNDIALS, HDF5 and yaml-cpp"},
  {A::kRobotSource, O::kRoot, "robot_source", V::kString, S::kProvenance,
   "the plant's robot file, or inline"},
  {A::kRobotName, O::kRoot, "robot_name", V::kString, S::kProvenance, "the plant robot's name"},
  {A::kControllerRobotName, O::kRoot, "controller_robot_name", V::kString, S::kProvenance,
   "the controller robot's name"},
  {A::kControllerRobotSource, O::kRoot, "controller_robot_source", V::kString, S::kProvenance,
   "the controller's robot file, or inline"},
  {A::kController, O::kRoot, "controller", V::kString, S::kProvenance,
   "the controller type or velocity law"},
  {A::kActuation, O::kRoot, "actuation", V::kString, S::kProvenance,
   "velocity laws: allocation or ideal"},
  {A::kControllerSource, O::kRoot, "controller_source", V::kString, S::kProvenance,
   "velocity laws: the controller file, or inline"},
  {A::kPluginKind, O::kRoot, "plugin_kind", V::kString, S::kProvenance,
   "library or python, for a law from outside the project"},
  {A::kPluginName, O::kRoot, "plugin_name", V::kString, S::kProvenance, "the plug-in law's name"},
  {A::kPluginLibrary, O::kRoot, "plugin_library", V::kString, S::kProvenance,
   "the plug-in library"},
  {A::kPluginLibraryFnv1a64, O::kRoot, "plugin_library_fnv1a64", V::kString, S::kProvenance,
   "FNV-1a 64 of the library file"},
  {A::kPluginInterfaceVersion, O::kRoot, "plugin_interface_version", V::kInteger,
   S::kProvenance, "the plug-in interface version"},
  {A::kPluginCompiler, O::kRoot, "plugin_compiler", V::kString, S::kProvenance,
   "the compiler the plug-in was built with"},
  {A::kKinematicControlSource, O::kRoot, "kinematic_control_source", V::kString,
   S::kProvenance, "the kinematic-control file, or inline"},
  {A::kControlTiming, O::kRoot, "control_timing", V::kString, S::kProvenance,
   "continuous or sampled"},
  {A::kControlRate, O::kRoot, "control_rate_hz", V::kFloat, S::kProvenance,
   "zero-order-hold rate (sampled mode only)"},
  {A::kOutputRate, O::kRoot, "output_rate_hz", V::kFloat, S::kProvenance,
   "sample rate of the datasets"},
  {A::kIntegrator, O::kRoot, "integrator", V::kString, S::kIntegrator,
   "rk4, cvode_bdf, cvode_adams or sliding_mode"},
  {A::kIntegratorStep, O::kRoot, "integrator_step_s", V::kFloat, S::kIntegrator,
   "fixed step (rk4, sliding_mode)"},
  {A::kIntegratorRtol, O::kRoot, "integrator_rtol", V::kFloat, S::kIntegrator, "CVODE rtol"},
  {A::kIntegratorAtol, O::kRoot, "integrator_atol", V::kFloat, S::kIntegrator, "CVODE atol"},
  {A::kIntegratorMaxStep, O::kRoot, "integrator_max_step_s", V::kFloat, S::kIntegrator,
   "CVODE maximum step, 0 = unlimited"},
  {A::kIntegratorMinMeanStep, O::kRoot, "integrator_min_mean_step_s", V::kFloat,
   S::kIntegrator, "CVODE stall guard, 0 = off"},
  {A::kIntegratorMeanStepWindow, O::kRoot, "integrator_mean_step_window", V::kFloat,
   S::kIntegrator, "CVODE stall guard window (a whole number)"},
  {A::kIntegratorGainInterval, O::kRoot, "integrator_gain_interval_s", V::kFloat,
   S::kIntegrator, "sliding_mode: the gain interval"},
  {A::kIntegratorNewtonTolerance, O::kRoot, "integrator_newton_tolerance", V::kFloat,
   S::kIntegrator, "sliding_mode: the Newton tolerance"},
  {A::kIntegratorReachingRatio, O::kRoot, "integrator_reaching_ratio", V::kFloat,
   S::kIntegrator, "sliding_mode: the reaching ratio"},
  {A::kIntegratorReachingSubsteps, O::kRoot, "integrator_reaching_substeps", V::kFloat,
   S::kIntegrator, "sliding_mode: the parts of a reaching step (a whole number)"},
  {A::kIntegratorSteps, O::kRoot, "integrator_steps", V::kInteger, S::kIntegrator,
   "steps taken over the whole run"},
  {A::kRhsEvaluations, O::kRoot, "rhs_evaluations", V::kInteger, S::kIntegrator,
   "right-hand-side evaluations"},
  {A::kErrorTestFailures, O::kRoot, "error_test_failures", V::kInteger, S::kIntegrator,
   "CVODE local error test failures"},
  {A::kNonlinearIterations, O::kRoot, "nonlinear_iterations", V::kInteger, S::kIntegrator,
   "CVODE nonlinear solver iterations"},
  {A::kNonlinearConvergenceFailures, O::kRoot, "nonlinear_convergence_failures", V::kInteger,
   S::kIntegrator, "CVODE nonlinear convergence failures"},
  {A::kJacobianEvaluations, O::kRoot, "jacobian_evaluations", V::kInteger, S::kIntegrator,
   "CVODE BDF Jacobian evaluations"},
  {A::kIntegratorResets, O::kRoot, "integrator_resets", V::kInteger, S::kIntegrator,
   "restarts of the integrator after its start"},
  {A::kReachingSubsteps, O::kRoot, "reaching_substeps", V::kInteger, S::kIntegrator,
   "sliding_mode: steps taken in parts while s reached its dead band"},
};
// clang-format on

/// Each table lists its ids in order, so that an id indexes its row.
template <typename Row, std::size_t N, typename Id>
constexpr bool inIdOrder(const Row (&rows)[N], Id count) {
  if (N != static_cast<std::size_t>(count)) return false;
  for (std::size_t i = 0; i < N; ++i)
    if (static_cast<std::size_t>(rows[i].id) != i) return false;
  return true;
}
static_assert(inIdOrder(kDatasets, D::kCount), "kDatasets: one row per OutputDataset, in order");
static_assert(inIdOrder(kGroups, G::kCount), "kGroups: one row per OutputGroup, in order");
static_assert(inIdOrder(kComponents, static_cast<std::size_t>(C::kTaskNames) + 1),
              "kComponents: one row per OutputComponents, in order");
static_assert(inIdOrder(kAttributes, A::kCount),
              "kAttributes: one row per OutputAttribute, in order");
}  // namespace output_table

constexpr const OutputDatasetSpec& outputDataset(OutputDataset id) {
  return output_table::kDatasets[static_cast<std::size_t>(id)];
}
constexpr const OutputGroupSpec& outputGroup(OutputGroup id) {
  return output_table::kGroups[static_cast<std::size_t>(id)];
}
constexpr const char* outputAttributeName(OutputAttribute id) {
  return output_table::kAttributes[static_cast<std::size_t>(id)].name;
}

/// The path of a dataset or group; `task` replaces "<task>" (and must be given for it).
/// Throws std::logic_error for a task path without a task or a task given to another path.
std::string outputPath(OutputDataset id, const std::string& task = "");
std::string outputPath(OutputGroup id, const std::string& task = "");

/// The dimensions of a dataset (one sample of a series) for the given sizes.
std::vector<int> outputShape(OutputDataset id, const OutputSizes& sizes);
/// The size one extent stands for.
int outputExtentSize(OutputExtent extent, const OutputSizes& sizes);
/// "N", "n", "6+n", "m_i", "3", ...: the notation of docs/output.md.
const char* outputExtentSymbol(OutputExtent extent);

/// The dataset whose path (pattern) matches `path` ("/tasks/a/error" is kTaskError), with the
/// task's name in *task; false when none does.
bool findOutputDataset(const std::string& path, OutputDataset* id, std::string* task = nullptr);

/// Declares a series of the table on a sink with its shape, units and description. `units`
/// is required for a dataset whose units the table does not fix (the actuators', the tasks')
/// and refused for the others; `detail` is appended to the description in parentheses.
struct OutputDeclaration {
  std::string task;    ///< the task of a /tasks/<task>/... series
  std::string units;   ///< units of a series the table does not fix
  std::string detail;  ///< e.g. how zeta_ref_rate is computed
};
int declareOutput(RecordSink& sink, OutputDataset id, const OutputSizes& sizes,
                  const OutputDeclaration& declaration = {});
/// Writes a fixed numeric array of the table (shape from the sizes, checked against data).
void writeOutputArray(RecordSink& sink, OutputDataset id, const OutputSizes& sizes,
                      const std::vector<double>& data, const OutputDeclaration& declaration = {});
/// Writes a string dataset of the table.
void writeOutputStrings(RecordSink& sink, OutputDataset id, const std::vector<std::string>& values,
                        const std::string& task = "");

/// The whole layout as JSON (`aiauv-sim schema output`, the Python package's reader).
std::string outputLayoutJson();

}  // namespace aiauv
