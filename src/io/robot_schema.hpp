#pragma once
// The declared keys of a robot file (docs/robot-format.md): each section's keys once
// (io/config_schema.hpp), with their units, plausibility ranges, defaults and meanings. The
// robot loader checks and reads the keys by these declarations; `aiauv-sim schema robot`
// prints them as a JSON Schema and the key tables of docs/robot-format.md.
#include <string>
#include <vector>

#include "aiauv/model/robot_description.hpp"
#include "io/config_schema.hpp"

namespace aiauv::io {

// Plausibility ranges: generous bounds for any vehicle, so that a typo such as 1e308 is an error
// at its key rather than a non-finite run.
constexpr double kMaxGravity_m_s2 = 100.0;
constexpr double kMaxDensity_kg_m3 = 2e4;
constexpr double kMaxCurrent_m_s = 100.0;
constexpr double kMaxHydroCoefficient = 1e3;
constexpr double kMinLength_m = 1e-4, kMaxLength_m = 1e3;
constexpr double kMinMass_kg = 1e-6, kMaxMass_kg = 1e7;
constexpr double kMaxVolume_m3 = 1e5;
constexpr double kMaxOffset_m = 1e3;           // centres, joint origins, thruster positions
constexpr double kMaxDirection = 1e6;          // axes and directions are normalised on load
constexpr double kMaxInertiaEntry = 1e15;      // also hull added mass
constexpr double kMaxDampingEntry = 1e12;      // hull D_l, D_q entries
constexpr double kMaxReactionTorque_m = 10.0;  // rotor torque per thrust, typically 0.01-0.05 m
constexpr double kMaxForce_n = 1e9;            // thrust and torque limits
constexpr int kMaxCrossflowPoints = 10000;

/// The top level (name and the keys of every section, read by the loader's own code).
const SectionSchema<RobotDescription>& robotTopLevelSchema();
const SectionSchema<FluidDescription>& fluidSchema();
/// The robot-wide `hydrodynamics` map and a link's own (the same keys).
const SectionSchema<HydroCoefficients>& hydrodynamicsSchema();
/// `crossflow` (its keys fill RobotDescription's crossflow_* members).
const SectionSchema<RobotDescription>& crossflowSchema();
const SectionSchema<RestoringDescription>& restoringSchema();
/// An element of `links` (parent, hydrodynamics, hull and joint read by the loader).
const SectionSchema<LinkDescription>& linkSchema();
/// A link's `hull` (the coefficient matrices: 6 numbers or a 6x6 matrix).
const SectionSchema<HullDescription>& hullSchema();
const SectionSchema<JointDescription>& jointSchema();
/// An element of `thrusters` (link read by the loader).
const SectionSchema<ThrusterDescription>& thrusterSchema();

/// A key of a `thrusters` entry that only some actuator types take, and whether those types
/// require it: the loader's check, the key tables and the JSON Schema's conditions.
struct ActuatorTypedKey {
  const char* key;
  bool thruster, rotor, torque;  ///< the types that take it
  bool required;                 ///< required by those types
  const char* types;             ///< the types in the loader's message
  bool takes(ActuatorType type) const {
    return type == ActuatorType::kThruster ? thruster
           : type == ActuatorType::kRotor  ? rotor
                                           : torque;
  }
};
const std::vector<ActuatorTypedKey>& actuatorTypedKeys();

/// The hull coefficient matrix of `node`: 6 numbers (the diagonal, each >= 0) or a 6x6 matrix.
Mat6 readHullMatrix(const YamlNode& node, bool added_mass);

/// Every declared section in the order of docs/robot-format.md ("top" is the top level).
std::vector<SectionInfo> robotSections();

/// The JSON Schema (draft 2020-12) of a robot description, without the document's header: what
/// a scenario's inline `robot` holds.
Json robotDescriptionJsonSchema();
/// The JSON Schema of a robot file.
Json robotJsonSchema();

}  // namespace aiauv::io
