#pragma once
// A scenario: everything one run needs, as plain structs (docs/scenario.md documents every key
// and default). Loaded and validated by app/scenario_loader.hpp; the robots are already parsed.
#include <optional>
#include <string>
#include <vector>

#include "aiauv/control/dynamic_control.hpp"
#include "aiauv/dynamics/plant_state.hpp"
#include "aiauv/kinematic_control/kinematic_controller.hpp"
#include "aiauv/model/robot_description.hpp"
#include "aiauv/sim/closed_loop.hpp"
#include "aiauv/sim/divergence_guard.hpp"
#include "aiauv/sim/integrator.hpp"
#include "aiauv/sim/open_loop_control.hpp"
#include "aiauv/sim/sliding_mode_integrator.hpp"

namespace aiauv {

struct IntegratorConfig {
  /// A registered integrator (src/app/integrator_registry.cpp): rk4, cvode_bdf, cvode_adams,
  /// sliding_mode.
  std::string method = "rk4";
  double step_s = 1e-4;  ///< the fixed step of rk4 and sliding_mode (the paper's for RK4)
  CvodeSettings cvode;   ///< CVODE tolerances and limits (method set from `method`)
  /// sliding_mode's own settings (its step is step_s).
  SlidingModeSettings sliding_mode;
  /// Base-quaternion renormalisation threshold; 0 = method default (1e-9 RK4, 1e-6 CVODE).
  double quaternion_tolerance = 0.0;
};

struct ControlTimingConfig {
  bool sampled = false;     ///< false: control law at every RHS evaluation (continuous)
  double rate_hz = 1000.0;  ///< zero-order-hold rate in sampled-data mode
};

struct OutputConfig {
  std::string path;  ///< HDF5 file; relative paths are relative to the working directory
  double rate_hz = 100.0;
  bool links = true;  ///< record every link's pose
  int chunk_samples = 512;
  int compression = 1;  ///< deflate level 0-9 (1: docs/output.md, "Compression")
};

/// Open-loop actuation as read from the file (schedules are built once the robot is known).
struct OpenLoopScheduleConfig {
  Interpolation interpolation = Interpolation::kStep;
  std::vector<ScheduleKnot> thrust_n, joint_torque_nm, generalized_force;
};

/// What computes the actuator commands. The dynamic velocity controllers (SMC, GSTA, PID,
/// feedback linearisation) come on top of the kinematic layer.
enum class ControllerType {
  kOpenLoop,       ///< scheduled thrusts / joint torques / generalized forces (open_loop)
  kKinematicOnly,  ///< zeta = zeta_r of the SRMTP, no dynamics (the kinematic baseline)
  kDynamic,        ///< SRMTP + a velocity-control law + thruster allocation (paper eq. 13)
};

/// How one file reference of a scenario was found (docs/scenario.md, "Config files").
struct ConfigResolution {
  std::string key;        ///< the scenario key: "robot", "controller", ...
  std::string reference;  ///< as written in the scenario
  std::string path;       ///< the absolute path read
  std::string origin;     ///< where in the search order it was found
  bool fallback = false;  ///< found only in the build's own configs/ (announced by the CLI)
};

/// The velocity-law plug-in a `type: plugin` controller loaded (docs/extending.md), recorded in
/// the run file (docs/output.md).
struct VelocityLawPluginRecord {
  /// "library" (a shared library, `type: plugin`) or "python" (a law written in Python,
  /// docs/python.md, "Velocity laws in Python": `library` is then the class's source file).
  std::string kind = "library";
  std::string reference;  ///< `library` as written
  std::string library;    ///< the absolute path loaded
  std::string fnv1a64;    ///< FNV-1a 64 of the library file's bytes, 16 hex digits
  std::string name;       ///< the plug-in's name
  int interface_version = 0;
  std::string compiler;  ///< the compiler it was built with (__VERSION__)
};

/// One entry of a `type: python` controller's `gains` map, handed to the Python law's factory
/// as a float (`scalar`) or a list of floats.
struct PythonLawParameter {
  std::string name;
  std::vector<double> values;
  bool scalar = true;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source_file;    ///< the scenario file as given on the command line
  std::string resolved_yaml;  ///< the scenario after --set overrides, as stored in outputs

  RobotDescription robot;             ///< the plant
  std::string robot_source;           ///< resolved path, or "inline"
  RobotDescription controller_robot;  ///< the controllers' model (defaults to the plant)
  std::string controller_robot_source;

  PlantState initial_state;
  double duration_s = 0.0;
  IntegratorConfig integrator;
  ControlTimingConfig control_timing;
  OpenLoopScheduleConfig open_loop;
  ControllerType controller = ControllerType::kOpenLoop;
  /// The registered controller type (src/app/controller_registry.cpp): open_loop,
  /// kinematic_only or a velocity law's name; the output's "controller" attribute.
  std::string controller_name = "open_loop";
  /// Tasks, set-points, filters and SRMTP settings, with link and joint indices of the
  /// controller's robot. Required by every controller but open_loop.
  std::optional<KinematicControlConfig> kinematic_control;
  std::string kinematic_control_source;  ///< "inline" or the resolved file
  /// The velocity-control law, its gains and the allocation (controller type kDynamic).
  DynamicControlConfig dynamic_control;
  std::string controller_source;  ///< "inline" or the resolved file
  /// Set for controller type plugin: the library the law came from.
  std::optional<VelocityLawPluginRecord> velocity_law_plugin;
  /// Controller type python: the gains for the Python law's factory, in file order. The law
  /// itself (dynamic_control.law) stays unset: only the Python package's in-process run sets
  /// it (docs/python.md); runScenario refuses the scenario without it.
  std::vector<PythonLawParameter> python_law_gains;
  /// First-order thruster dynamics and measurement noise (both off by default).
  ClosedLoopOptions plant_options;
  OutputConfig output;
  /// Every file reference, in the order it was resolved.
  std::vector<ConfigResolution> resolved_files;
  DivergenceLimits divergence;  ///< the `divergence_guard` section (defaults: on)
};

/// Load-time limits on the amount of work a scenario asks for (docs/scenario.md), so that a
/// typo such as rate_hz: 1e300 is an input error, not a run that never ends.
namespace scenario_limits {
constexpr double kMinPeriodS = 1e-9;         ///< output and control sample periods, RK4 step
constexpr double kMaxOutputSamples = 1e8;    ///< duration_s * output.rate_hz
constexpr double kMaxControlSamples = 1e11;  ///< duration_s * control_timing.rate_hz (sampled)
constexpr double kMaxRk4Steps = 1e12;        ///< duration_s / integrator.step_s
}  // namespace scenario_limits

}  // namespace aiauv
