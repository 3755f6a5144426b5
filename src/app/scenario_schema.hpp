#pragma once
// The declared keys of a scenario file (docs/scenario.md): its top level and every section of
// plain settings, each key once (app/config_schema.hpp), read by the scenario loader and
// printed by `aiauv-sim schema scenario`. The plausibility bounds of the keys the loader reads
// by their own structure (docs/scenario.md, "Plausibility ranges") are here too.
#include <string>
#include <vector>

#include "aiauv/app/scenario.hpp"
#include "app/config_schema.hpp"

namespace aiauv::app {

// Plausibility ranges: generous bounds, so that a typo such as 1e308 is an error at its key
// rather than a run with non-finite results.
constexpr double kMaxDuration_s = 1e7;
constexpr double kMaxTolerance = 1.0;
constexpr double kMaxInput = 1e15;    // scheduled thrusts, torques and forces (N, N m)
constexpr double kMaxSetpoint = 1e6;  // m and rad
constexpr double kMaxFilterFrequency_rad_s = 1e4;
constexpr double kMaxTimeConstant_s = 1e4;
constexpr double kMaxNoise = 1e3;

const SectionSchema<Scenario>& scenarioTopLevelSchema();
const SectionSchema<IntegratorConfig>& integratorSchema();
const SectionSchema<ControlTimingConfig>& controlTimingSchema();
/// actuator_dynamics (its one key fills ClosedLoopOptions::thruster_time_constant_s; the
/// context's model is the plant).
const SectionSchema<ClosedLoopOptions>& actuatorDynamicsSchema();
const SectionSchema<MeasurementNoiseConfig>& measurementNoiseSchema();
const SectionSchema<OutputConfig>& outputSchema();
const SectionSchema<DivergenceLimits>& divergenceGuardSchema();
/// kinematic_control's SRMTP settings and its task list (read by the loader, each task by
/// taskSchema of app/task_schema.hpp); the context's model is the controller's robot.
const SectionSchema<KinematicControlConfig>& kinematicControlSchema();

/// Every declared section in the order of docs/scenario.md ("top" is the top level), those of
/// app/task_schema.hpp included.
std::vector<SectionInfo> scenarioSections();

/// The JSON Schema (draft 2020-12) of a scenario file.
Json scenarioJsonSchema();

}  // namespace aiauv::app
