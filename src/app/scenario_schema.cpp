#include "app/scenario_schema.hpp"

#include <limits>

#include "aiauv/model/robot_model.hpp"
#include "app/controller_schema.hpp"
#include "app/integrator_registry.hpp"
#include "app/task_schema.hpp"
#include "app/yaml_values.hpp"
#include "io/robot_schema.hpp"
#include "io/robot_yaml.hpp"
#include "io/state_schema.hpp"

namespace aiauv::app {

namespace {

using io::YamlNode;

Json object() {
  return Json::object().set("type", "object");
}

/// A file reference (a path) or the section itself.
Json pathOr(Json section) {
  Json options = Json::array();
  options.push(Json::object().set("type", "string").set("minLength", 1));
  options.push(std::move(section));
  return Json::object().set("anyOf", std::move(options));
}

/// The message of a rate whose sample count is limited: a sampled controller's or the output's.
double readControlRate(const YamlNode& node, const ControlTimingConfig& c,
                       const ReadContext& context) {
  return readRate(
      node, context.scenario->duration_s,
      c.sampled ? scenario_limits::kMaxControlSamples : std::numeric_limits<double>::infinity(),
      "control samples");
}

SectionSchema<IntegratorConfig> makeIntegrator() {
  using C = IntegratorConfig;
  SectionSchema<C> s("integrator");
  std::vector<std::pair<std::string, std::string>> methods;
  for (const std::string& name : integratorRegistry().names())
    methods.emplace_back(name, name);
  s.choice("method", at(&C::method), methods,
           "fixed-step classical Runge-Kutta; SUNDIALS CVODE with BDF and a dense Newton solver "
           "(stiff problems); CVODE with Adams-Moulton and fixed-point iteration (non-stiff); "
           "fixed-step implicit (Moreau-type) stepping of the exact GSTA's set-valued terms with "
           "the trapezoidal rule for the rest ([integrators.md](integrators.md); Heun's method "
           "with any other law)");
  s.custom<double>("step_s", at(&C::step_s), FieldType::kNumber, "s", positive(),
                   "RK4 and `sliding_mode` step, at most 1e12 steps (`duration_s / step_s`, "
                   "checked for the default step too). Ignored by CVODE",
                   [](const YamlNode& v, const C&, const ReadContext& context) {
                     const double step_s = v.asPositiveDouble();
                     if (step_s > context.scenario->duration_s)
                       v.fail("the step must not exceed duration_s");
                     if (step_s < scenario_limits::kMinPeriodS)
                       v.fail("the step is below the limit of " +
                              formatNumber(scenario_limits::kMinPeriodS) + " s");
                     return step_s;
                   })
      .typeText("number in [1e-9, `duration_s`]")
      .defaultText("1e-4 (the paper's step)");
  s.number("rtol", at(&C::cvode, &CvodeSettings::rtol), "", positive(kMaxTolerance),
           "CVODE relative tolerance");
  s.number("atol", at(&C::cvode, &CvodeSettings::atol), "", positive(kMaxTolerance),
           "CVODE absolute tolerance (every state component)");
  s.number("max_step_s", at(&C::cvode, &CvodeSettings::max_step_s), "s",
           nonNegative(kMaxDuration_s), "CVODE maximum step")
      .defaultText("0 (unlimited)");
  s.number("initial_step_s", at(&C::cvode, &CvodeSettings::initial_step_s), "s",
           nonNegative(kMaxDuration_s), "CVODE first step")
      .defaultText("0 (CVODE's estimate)");
  s.integer("max_num_steps", at(&C::cvode, &CvodeSettings::max_num_steps), atLeast(1),
            "CVODE's limit on steps between two stops of the run loop (output samples, events, "
            "control samples); hitting it fails the run");
  s.integer("max_order", at(&C::cvode, &CvodeSettings::max_order), inRange(1, 12),
            "maximum method order (1 to 5 for `cvode_bdf`)")
      .defaultText("0 (CVODE's default: 5 for BDF, 12 for Adams)");
  s.number("quaternion_tolerance", at(&C::quaternion_tolerance), "", positive(kMaxTolerance),
           "the base quaternion is renormalised (and the integrator restarted) when its norm "
           "differs from 1 by more than this, checked at every stop of the run loop")
      .defaultText("1e-9 for `rk4` and `sliding_mode`, 1e-6 for CVODE");
  s.number("min_mean_step_s", at(&C::cvode, &CvodeSettings::min_mean_step_s), "s", nonNegative(1.0),
           "the stall guard: the run fails (`CVODE stalled: ...`) once `mean_step_window` "
           "consecutive CVODE steps have covered less than `mean_step_window × min_mean_step_s` "
           "of simulated time; 0 turns it off");
  s.integer("mean_step_window", at(&C::cvode, &CvodeSettings::mean_step_window),
            inRange(1, 10000000),
            "the number of consecutive steps the stall guard averages over; the window spans "
            "output samples and is cleared when the integrator restarts (events, control "
            "samples)");
  s.number("gain_interval_s", at(&C::sliding_mode, &SlidingModeSettings::gain_interval_s), "s",
           positive(kMaxDuration_s),
           "`sliding_mode`: how often G = M⁻¹ B S A (the law's authority over s) is formed "
           "again, at the first step that starts this long or longer after the last time (no "
           "right-hand side). Ignored by the others");
  s.number("reaching_ratio", at(&C::sliding_mode, &SlidingModeSettings::reaching_ratio), "",
           nonNegative(1e12),
           "`sliding_mode`: a step that starts with some |sᵢ| above this many αₘ,ᵢ (the "
           "adaptation's dead band) is taken in `reaching_substeps` equal parts "
           "(docs/integrators.md, \"Reaching\"); 0 never divides. Ignored by the others");
  s.integer("reaching_substeps", at(&C::sliding_mode, &SlidingModeSettings::reaching_substeps),
            inRange(1, 1000), "`sliding_mode`: the parts of such a step (1 never divides)");
  s.finally([](const YamlNode& node, C& c, const ReadContext&) {
    integratorRegistry().at(c.method).configure(node, c);
  });
  return s;
}

SectionSchema<ControlTimingConfig> makeControlTiming() {
  using C = ControlTimingConfig;
  SectionSchema<C> s("control_timing");
  s.choice<bool>("mode", at(&C::sampled), {{"continuous", false}, {"sampled", true}},
                 "`continuous`: the control law is evaluated at every right-hand-side evaluation "
                 "(every RK4 stage). `sampled`: it is evaluated at t = k / `rate_hz` only and "
                 "its output is held in between (zero-order hold), as on a real vehicle "
                 "computer");
  s.custom<double>("rate_hz", at(&C::rate_hz), FieldType::kNumber, "Hz", positive(),
                   "control rate in sampled mode (ignored in continuous mode); the period "
                   "1/rate_hz at least 1e-9 s, and in sampled mode at most 1e11 control samples "
                   "(`duration_s · rate_hz`)",
                   &readControlRate);
  return s;
}

SectionSchema<ClosedLoopOptions> makeActuatorDynamics() {
  using C = ClosedLoopOptions;
  SectionSchema<C> s("actuator_dynamics");
  s.custom<VecX>("thruster_time_constant_s", at(&C::thruster_time_constant_s),
                 FieldType::kNumberOrList, "s", nonNegative(kMaxTimeConstant_s),
                 "one time constant for all thrusters or one per thruster (robot-file order); "
                 "0 = instantaneous",
                 [](const YamlNode& tc, const C&, const ReadContext& context) {
                   const int k = context.model->numThrusters();
                   VecX values =
                       tc.isSequence()
                           ? tc.asVecXBounded(k, kMaxTimeConstant_s, "one per thruster")
                           : VecX::Constant(k, tc.asNonNegativeDoubleAtMost(kMaxTimeConstant_s));
                   if (!(values.array() >= 0.0).all()) tc.fail("time constants must be >= 0");
                   return values;
                 })
      .typeText("number or k numbers in [0, 1e4]")
      .required();
  return s;
}

SectionSchema<MeasurementNoiseConfig> makeMeasurementNoise() {
  using C = MeasurementNoiseConfig;
  SectionSchema<C> s("measurement_noise");
  s.number("position_m", at(&C::position_m), "m", nonNegative(kMaxNoise),
           "each component of the base position (inertial frame)");
  s.angle("orientation_rad", at(&C::orientation_rad), "angle deviation",
          nonNegative(YamlNode::kMaxAngle_rad),
          "each component of a body-frame rotation vector composed with the base orientation");
  s.angle("joint_angle_rad", at(&C::joint_angle_rad), "angle deviation",
          nonNegative(YamlNode::kMaxAngle_rad), "each joint angle");
  s.number("linear_velocity_m_s", at(&C::linear_velocity_m_s), "m/s", nonNegative(kMaxNoise),
           "u, v, w of the base");
  s.angularRate("angular_velocity_rad_s", at(&C::angular_velocity_rad_s), nonNegative(kMaxNoise),
                "p, q, r of the base");
  s.angularRate("joint_rate_rad_s", at(&C::joint_rate_rad_s), nonNegative(kMaxNoise),
                "each joint rate");
  s.integer("seed", at(&C::seed), atLeast(0),
            "the noise stream: draws are a function of (seed, "
            "control sample)");
  s.finally([](const YamlNode& node, C& n, const ReadContext& context) {
    if (n.enabled() && !context.scenario->control_timing.sampled)
      node.fail(
          "measurement noise needs control_timing.mode: sampled (one draw per control "
          "sample; a continuous controller would see a new value at every RK4 stage)");
  });
  return s;
}

SectionSchema<OutputConfig> makeOutput() {
  using C = OutputConfig;
  SectionSchema<C> s("output");
  s.string("path", at(&C::path), true,
           "the HDF5 file; a relative path is relative to the working directory of `aiauv-sim` "
           "(not the scenario's directory); missing directories are created. `-o` on the "
           "command line overrides it")
      .defaultText("`<name>.h5`");
  s.custom<double>("rate_hz", at(&C::rate_hz), FieldType::kNumber, "Hz", positive(),
                   "sample rate of the recorded datasets; samples at t = k / rate_hz and at "
                   "`duration_s`. The period must be at least 1e-9 s and `duration_s · rate_hz` "
                   "at most 1e8 samples (the default rate included), so a typo such as `1e300` "
                   "is an input error instead of a run that never ends",
                   [](const YamlNode& v, const C&, const ReadContext& context) {
                     return readRate(v, context.scenario->duration_s,
                                     scenario_limits::kMaxOutputSamples, "output samples");
                   });
  s.boolean("links", at(&C::links), "record every link's pose (`/links/*`, the largest datasets)");
  s.integer("chunk_samples", at(&C::chunk_samples), inRange(1, 1 << 20),
            "samples per HDF5 chunk of each time series");
  s.integer("compression", at(&C::compression), inRange(0, 9), "deflate level (why 1: docs/output.md, \"Storage and reproducibility\")");
  return s;
}

SectionSchema<DivergenceLimits> makeDivergenceGuard() {
  using C = DivergenceLimits;
  SectionSchema<C> s("divergence_guard");
  s.boolean("enabled", at(&C::enabled), "false switches every check off");
  s.number("max_linear_speed_m_s", at(&C::max_linear_speed_m_s), "m/s", positive(),
           "each of |u|, |v|, |w| (ζ of the base link)")
      .acceptsNone();
  s.angularRate("max_angular_speed_rad_s", at(&C::max_angular_speed_rad_s), positive(),
                "each of |p|, |q|, |r|")
      .acceptsNone();
  s.angularRate("max_joint_rate_rad_s", at(&C::max_joint_rate_rad_s), positive(),
                "each joint rate |q̇_i|")
      .acceptsNone();
  s.number("max_distance_m", at(&C::max_distance_m), "m", positive(),
           "the base origin's distance from its initial position")
      .acceptsNone();
  s.number("max_generalized_force", at(&C::max_generalized_force), "N, N m", positive(),
           "each component of the commanded and applied generalized force "
           "(`/control/tau_command`, `tau_applied`); feedback controllers only")
      .acceptsNone();
  s.number("max_thrust_command_n", at(&C::max_thrust_command_n), "N, N m", positive(),
           "each actuator command before saturation (thrusts, joint torques); feedback "
           "controllers only")
      .acceptsNone();
  s.number("max_sliding_variable", at(&C::max_sliding_variable), "m/s, rad/s", positive(),
           "each component of s = ζ − ζ_r (`/control/s`) of the dynamic controllers")
      .acceptsNone();
  return s;
}

SectionSchema<KinematicControlConfig> makeKinematicControl() {
  using C = KinematicControlConfig;
  SectionSchema<C> s("kinematic_control");
  s.custom<int>("coordinate_link", at(&C::srmtp, &SrmtpSettings::coordinate_link),
                FieldType::kStructure, "", anyValue(),
                "the SRMTP works in the coordinates [twist of this link; q̇] (the case study: "
                "`link5`, so that the centre link's pose task has J = [I 0]); ζ_r is mapped back "
                "to the model's ζ",
                [](const YamlNode& v, const C&, const ReadContext& context) {
                  return linkIndex(v, *context.model);
                })
      .typeText("link name or 1-based number")
      .defaultText("none (the model's ζ)")
      .json(Json::object().set("anyOf",
                               Json::array()
                                   .push(Json::object().set("type", "string").set("minLength", 1))
                                   .push(Json::object().set("type", "integer").set("minimum", 1))));
  s.choice<NullSpaceMode>(
      "null_space", at(&C::srmtp, &SrmtpSettings::null_space),
      {{"stacked", NullSpaceMode::kStacked}, {"per_level", NullSpaceMode::kPerLevel}},
      "`stacked` (eq. 7): one task per priority, each projected onto the null space of the "
      "stacked Jacobian of all tasks above it; `per_level` (eq. 34): tasks may share a priority "
      "level and are projected by the levels above only");
  s.boolean("feedforward", at(&C::srmtp, &SrmtpSettings::feedforward),
            "add the filtered set-points' rates σ̇_d (eq. 7); eq. 34 has none");
  s.number("damping_max", at(&C::srmtp, &SrmtpSettings::damping_max), "", nonNegative(kMaxDamping),
           "λ_max, the largest damping factor (not squared: λ_max² = 0.01 by default) of the "
           "damped least-squares task inverses");
  s.number("singular_threshold", at(&C::srmtp, &SrmtpSettings::singular_threshold), "",
           positive(kMaxDamping),
           "ε: the damping grows from 0 as the smallest singular value of a task Jacobian drops "
           "below ε, λ² = (1 − (σ_min/ε)²) λ_max²");
  s.number("projector_tolerance", at(&C::srmtp, &SrmtpSettings::projector_tolerance), "",
           inRange(0.0, 1.0),
           "relative singular-value threshold of the null-space projectors (undamped, exact)");
  s.structure("tasks", "list", taskListJsonSchema(), "the tasks, see [Tasks](#tasks)").required();
  return s;
}

/// A robot file, a robot description inline, or a variant of a robot file (its `name` and
/// `restoring` replaced: io::applyRobotVariant).
Json robotReference() {
  Json variant = object()
                     .set("properties",
                          Json::object()
                              .set("file", Json::object().set("type", "string").set("minLength", 1))
                              .set("name", jsonSchema(io::robotTopLevelSchema().info().fields[0]))
                              .set("restoring", jsonSchema(io::restoringSchema().info())))
                     .set("required", Json::strings({"file"}))
                     .set("additionalProperties", false);
  Json options = Json::array();
  options.push(Json::object().set("type", "string").set("minLength", 1));
  options.push(io::robotDescriptionJsonSchema());
  options.push(std::move(variant));
  return Json::object().set("anyOf", std::move(options));
}

SectionSchema<Scenario> makeTopLevel() {
  using C = Scenario;
  SectionSchema<C> s("top");
  // The order of the keys is the order of the allowed-key list in messages.
  s.structure("controller", "path or map", pathOr(controllerJsonSchema()),
              "see [`controller`](#controller)")
      .defaultText("`{type: open_loop}`");
  s.structure("kinematic_control", "path or map",
              pathOr(jsonSchema(kinematicControlSchema().info())),
              "tasks, set-points, reference filters and SRMTP settings; see "
              "[`kinematic_control`](#kinematic_control)")
      .defaultText("none");
  s.string("name", at(&C::name), true, "name of the run; the default output file is `<name>.h5`")
      .defaultText("the file name without its extension");
  s.string("description", at(&C::description), false, "free text");
  s.structure("robot", "path or map", robotReference(),
              "the plant's robot: a robot file (see [Robot files](#robot-files)), the robot "
              "description itself, inline, in the format of `docs/robot-format.md`, or a "
              "**variant** of a robot file: `{file: robots/eelume_table1.yaml, name: "
              "eelume_cb3cm, restoring: {cb_above_cg_m: 0.03}}` — the file's robot with its "
              "`name` and `restoring` section replaced by the ones given (the only keys a "
              "variant takes besides `file`)")
      .required();
  s.structure("controller_robot", "path or map", robotReference(),
              "the robot model the controllers use (the paper's Section 5.2.2 simulates the "
              "Table 3 robot with a Table 1 model); must have the plant's numbers of joints and "
              "thrusters. Loaded, checked and recorded in the output; the open-loop drive does "
              "not use it")
      .defaultText("`robot`");
  s.custom<PlantState>("initial_state", at(&C::initial_state), FieldType::kStructure, "",
                       anyValue(), "see [`initial_state`](#initial_state)",
                       [](const YamlNode& n, const C&, const ReadContext& context) {
                         return io::readPlantState(n, *context.model);
                       })
      .typeText("map")
      .json(io::stateSectionJsonSchema())
      .defaultText("at rest at the origin");
  s.number("duration_s", at(&C::duration_s), "s", positive(kMaxDuration_s),
           "simulated time; the run covers [0, duration_s]")
      .required();
  s.structure("integrator", "map", jsonSchema(integratorSchema().info()),
              "see [`integrator`](#integrator)")
      .defaultText("RK4, h = 1e-4 s");
  s.structure("control_timing", "map", jsonSchema(controlTimingSchema().info()),
              "see [`control_timing`](#control_timing)")
      .defaultText("continuous");
  s.structure("open_loop", "map", jsonSchema(openLoopSchema().info()),
              "see [`open_loop`](#open_loop)")
      .defaultText("all inputs zero");
  s.structure("output", "map", jsonSchema(outputSchema().info()), "see [`output`](#output)")
      .defaultText("see below");
  s.structure("actuator_dynamics", "map", jsonSchema(actuatorDynamicsSchema().info()),
              "first-order thruster dynamics, see [`actuator_dynamics`](#actuator_dynamics)")
      .defaultText("none");
  s.structure("measurement_noise", "map", jsonSchema(measurementNoiseSchema().info()),
              "noise on the controller's inputs, see [`measurement_noise`](#measurement_noise)")
      .defaultText("none");
  s.structure("divergence_guard", "map", jsonSchema(divergenceGuardSchema().info()),
              "limits that end a diverging run `failed`, see "
              "[`divergence_guard`](#divergence_guard)")
      .defaultText("on, with the defaults below");
  return s;
}

}  // namespace

const SectionSchema<IntegratorConfig>& integratorSchema() {
  static const SectionSchema<IntegratorConfig> s = makeIntegrator();
  return s;
}
const SectionSchema<ControlTimingConfig>& controlTimingSchema() {
  static const SectionSchema<ControlTimingConfig> s = makeControlTiming();
  return s;
}
const SectionSchema<ClosedLoopOptions>& actuatorDynamicsSchema() {
  static const SectionSchema<ClosedLoopOptions> s = makeActuatorDynamics();
  return s;
}
const SectionSchema<MeasurementNoiseConfig>& measurementNoiseSchema() {
  static const SectionSchema<MeasurementNoiseConfig> s = makeMeasurementNoise();
  return s;
}
const SectionSchema<OutputConfig>& outputSchema() {
  static const SectionSchema<OutputConfig> s = makeOutput();
  return s;
}
const SectionSchema<DivergenceLimits>& divergenceGuardSchema() {
  static const SectionSchema<DivergenceLimits> s = makeDivergenceGuard();
  return s;
}
const SectionSchema<KinematicControlConfig>& kinematicControlSchema() {
  static const SectionSchema<KinematicControlConfig> s = makeKinematicControl();
  return s;
}
const SectionSchema<Scenario>& scenarioTopLevelSchema() {
  static const SectionSchema<Scenario> s = makeTopLevel();
  return s;
}

std::vector<SectionInfo> scenarioSections() {
  return {scenarioTopLevelSchema().info(),
          integratorSchema().info(),
          controlTimingSchema().info(),
          openLoopSchema().info(),
          knotSchema().info(),
          kinematicControlSchema().info(),
          taskSchema().info(),
          filterSchema().info(),
          actuatorDynamicsSchema().info(),
          measurementNoiseSchema().info(),
          outputSchema().info(),
          divergenceGuardSchema().info()};
}

Json scenarioJsonSchema() {
  Json s = Json::object()
               .set("$schema", "https://json-schema.org/draft/2020-12/schema")
               .set("title", "aiauv-sim scenario")
               .set("description",
                    "A scenario file of aiauv-sim (docs/scenario.md), generated by `aiauv-sim "
                    "schema scenario` from the loader's declarations");
  return s.merge(jsonSchema(scenarioTopLevelSchema().info()));
}

}  // namespace aiauv::app
