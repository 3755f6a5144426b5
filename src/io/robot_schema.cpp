#include "io/robot_schema.hpp"

#include <functional>
#include <string>
#include <utility>

#include "aiauv/io/input_error.hpp"
#include "aiauv/model/robot_model.hpp"

namespace aiauv::io {

namespace {

Json anyOfTwo(Json a, Json b) {
  return Json::object().set("anyOf", Json::array().push(std::move(a)).push(std::move(b)));
}

Json listOf(Json item, int min_items) {
  Json s = Json::object().set("type", "array").set("items", std::move(item));
  if (min_items > 0) s.set("minItems", min_items);
  return s;
}

/// A link by its name or its 1-based position in `links` (io/link_reference.hpp).
Json linkReference() {
  return anyOfTwo(Json::object().set("type", "string").set("minLength", 1),
                  Json::object().set("type", "integer").set("minimum", 1));
}

constexpr const char* kLinkReferenceText = "link name or 1-based number";

/// A hull matrix: the diagonal as 6 magnitudes, or 6 rows of 6.
Json hullMatrix(double bound) {
  const Json entry =
      Json::object().set("type", "number").set("minimum", -bound).set("maximum", bound);
  const Json magnitude =
      Json::object().set("type", "number").set("minimum", 0.0).set("maximum", bound);
  const auto six = [](Json item) {
    return Json::object()
        .set("type", "array")
        .set("items", std::move(item))
        .set("minItems", 6)
        .set("maxItems", 6);
  };
  return anyOfTwo(six(magnitude), six(six(entry)));
}

std::string hullMatrixText(double bound) {
  return "6 numbers in [0, " + docNumber(bound) + "] (the diagonal) or a 6×6 matrix, entries " +
         "|x| ≤ " + docNumber(bound);
}

SectionSchema<FluidDescription> makeFluid() {
  using C = FluidDescription;
  SectionSchema<C> s("fluid");
  s.number("density_kg_m3", at(&C::density_kg_m3), "kg/m³", nonNegative(kMaxDensity_kg_m3),
           "0 = no fluid (space, or air neglected): no buoyancy, no added mass or drag from the "
           "cylinder model, default volumes 0");
  s.number("gravity_m_s2", at(&C::gravity_m_s2), "m/s²", nonNegative(kMaxGravity_m_s2),
           "gravity, acting along −z");
  s.vec3("current_m_s", at(&C::current_world_m_s), "m/s", kMaxCurrent_m_s,
         "constant irrotational current, inertial frame");
  return s;
}

SectionSchema<HydroCoefficients> makeHydrodynamics() {
  using C = HydroCoefficients;
  SectionSchema<C> s("hydrodynamics");
  const Range r = nonNegative(kMaxHydroCoefficient);
  s.number("added_mass_coefficient", at(&C::added_mass_coefficient), "", r,
           "C_a: cross-section added-mass coefficient");
  s.number("added_mass_ratio_surge", at(&C::added_mass_ratio_surge), "", r,
           "α: surge added mass as a fraction of the cross-flow added mass");
  s.number("drag_surge", at(&C::drag_surge), "", r, "C_d: nonlinear surge drag");
  s.number("drag_roll", at(&C::drag_roll), "", r, "C_dδ: nonlinear roll drag");
  s.number("drag_crossflow", at(&C::drag_crossflow), "", r, "C_dβ: nonlinear cross-flow drag");
  s.number("drag_linear_crossflow", at(&C::drag_linear_crossflow), "", r,
           "C_dγ: linear cross-sectional drag");
  s.number("linear_drag_surge", at(&C::linear_drag_surge), "", r, "β: linear surge drag parameter");
  s.number("linear_drag_roll", at(&C::linear_drag_roll), "", r, "γ: linear roll drag parameter");
  return s;
}

SectionSchema<RobotDescription> makeCrossflow() {
  using C = RobotDescription;
  SectionSchema<C> s("crossflow");
  s.integer("points", at(&C::crossflow_points), within(2, kMaxCrossflowPoints),
            "trapezoid-rule stations along each link");
  s.choice<CrossflowLeverArm>(
      "lever_arm", at(&C::crossflow_lever_arm),
      {{"physical", CrossflowLeverArm::kPhysical}, {"normalised", CrossflowLeverArm::kNormalised}},
      "`physical`: the velocity at station s is v + s·r. `normalised`: s/l ∈ [0, 1] replaces s, "
      "as in the original MATLAB code ([model.md](model.md#drag))");
  return s;
}

SectionSchema<RestoringDescription> makeRestoring() {
  using C = RestoringDescription;
  SectionSchema<C> s("restoring");
  s.number("cb_above_cg_m", at(&C::cb_above_cg_m), "m", anyValue(),
           "d: the centre of buoyancy lies d above the centre of gravity, along each link's z "
           "axis, in every link that gives neither `cg_m` nor its own `cb_above_cg_m`; |d| < "
           "the link's radius");
  return s;
}

SectionSchema<HullDescription> makeHull() {
  using C = HullDescription;
  SectionSchema<C> s("hull");
  s.vec3("origin_m", at(&C::origin_m), "m", kMaxOffset_m,
         "the point about which the coefficients below are given, link frame (e.g. the hull's "
         "centre of buoyancy when the link origin is elsewhere)");
  const auto matrix = [&s](const char* key, Mat6 C::*member, const char* unit, double bound,
                           bool added_mass, const char* doc) -> Field<C>& {
    return s
        .custom<Mat6>(key, at(member), FieldType::kMatrix, unit, plausible(bound), doc,
                      [added_mass](const YamlNode& n, const C&, const NoContext&) {
                        return readHullMatrix(n, added_mass);
                      })
        .typeText(hullMatrixText(bound))
        .json(hullMatrix(bound));
  };
  matrix("added_mass", &C::added_mass, "kg, kg·m / kg·m, kg·m²", kMaxInertiaEntry, true,
         "M_A; symmetric positive semi-definite (diagonal: every entry ≥ 0)")
      .required();
  matrix("linear_damping", &C::linear_damping, "N·s/m, N·s / N·s, N·m·s", kMaxDampingEntry, false,
         "D_l: force on the hull −D_l ν_h; dissipative (its symmetric part positive "
         "semi-definite; diagonal: every entry ≥ 0)")
      .defaultText("zero");
  matrix("quadratic_damping", &C::quadratic_damping, "N·s²/m², N·s² / N·s²/m, N·m·s²",
         kMaxDampingEntry, false,
         "D_q: force −D_q (|ν_h| ∘ ν_h), i.e. −D_q,i |ν_h,i| ν_h,i for the diagonal form; "
         "symmetric part positive semi-definite (diagonal: every entry ≥ 0)")
      .defaultText("zero");
  return s;
}

SectionSchema<JointDescription> makeJoint() {
  using C = JointDescription;
  SectionSchema<C> s("joint");
  s.string("name", at(&C::name), true, "unique among joints")
      .defaultText("`joint<k>`, k = the joint's 1-based index");
  s.vec3("axis", at(&C::axis), "", kMaxDirection,
         "rotation axis in the joint frame; non-zero, normalised on load")
      .required();
  s.vec3("origin_m", at(&C::origin_m), "m", kMaxOffset_m,
         "joint frame origin in the parent link frame")
      .defaultText("[parent length_m, 0, 0] (the parent's front end)");
  s.angleList3("rpy_rad", at(&C::rpy_rad), {"roll", "pitch", "yaw"},
               "joint frame orientation in the parent frame, roll pitch yaw, R = Rz(yaw) "
               "Ry(pitch) Rx(roll)");
  s.number("torque_limit_nm", at(&C::torque_limit_nm), "N·m", positive(kMaxForce_n),
           "used by the allocation")
      .defaultText("unlimited");
  return s;
}

SectionSchema<LinkDescription> makeLink() {
  using C = LinkDescription;
  SectionSchema<C> s("links");
  // The order of the keys is the order of the allowed-key list in messages.
  s.string("name", at(&C::name), true, "unique among links").required();
  s.structure("parent", kLinkReferenceText, linkReference(),
              "the link this one is attached to ([Link references](#link-references))")
      .defaultText("none (the root)");
  s.number("length_m", at(&C::length_m), "m", within(kMinLength_m, kMaxLength_m),
           "the link spans x ∈ [0, length_m] of its frame")
      .required();
  s.number("radius_m", at(&C::radius_m), "m", within(kMinLength_m, kMaxLength_m),
           "the cylinder's radius (the default inertia, volume, added mass and drag)")
      .required();
  s.number("mass_kg", at(&C::mass_kg), "kg", within(kMinMass_kg, kMaxMass_kg),
           "sets the weight (at `cg_m`) and the default volume")
      .required();
  s.vec3("cg_m", at(&C::cg_m), "m", kMaxOffset_m,
         "centre of gravity, link frame; not together with the link's `cb_above_cg_m`")
      .defaultText(
          "`cb_m` − [0, 0, d], d the link's or the robot's `cb_above_cg_m` (default [length_m/2, "
          "0, 0])");
  s.vec3("cb_m", at(&C::cb_m), "m", kMaxOffset_m, "centre of buoyancy, link frame")
      .defaultText("[length_m/2, 0, 0]");
  s.number("cb_above_cg_m", at(&C::cb_above_cg_m), "m", anyValue(),
           "this link's CB–CG separation (see `restoring`); |d| < radius_m")
      .defaultText("the robot's `restoring.cb_above_cg_m`");
  s.number("displaced_volume_m3", at(&C::displaced_volume_m3), "m³", nonNegative(kMaxVolume_m3),
           "buoyancy = ρ g V at `cb_m`; not with `hydrodynamic_model: none`")
      .defaultText("mass_kg / density (neutral buoyancy); 0 if the density is 0");
  s.matrix6("rigid_body_inertia", at(&C::rigid_body_inertia), "kg, kg·m, kg·m²", kMaxInertiaEntry,
            "about the link origin, link frame; symmetric positive definite")
      .defaultText(
          "uniform solid cylinder of the link's length and radius whose centroid is at `cg_m` "
          "(see below)");
  s.matrix6("added_mass", at(&C::added_mass), "kg, kg·m, kg·m²", kMaxInertiaEntry,
            "about the link origin; symmetric positive semi-definite; cylinder links only")
      .defaultText(
          "strip theory from the coefficients "
          "([model.md](model.md#added-mass-of-a-cylinder-strip-theory))");
  s.structure("hydrodynamics", "map", jsonSchema(hydrodynamicsSchema().info()),
              "per-link coefficients, partial allowed (the keys of "
              "[`hydrodynamics`](#hydrodynamics-optional-every-key-optional)); cylinder links "
              "only")
      .defaultText("robot-wide values");
  s.choice<HydrodynamicModel>("hydrodynamic_model", at(&C::hydrodynamic_model),
                              {{"cylinder", HydrodynamicModel::kCylinder},
                               {"hull", HydrodynamicModel::kHull},
                               {"none", HydrodynamicModel::kNone}},
                              "how the fluid acts on the link, see [Hydrodynamic "
                              "models](#hydrodynamic-models)");
  s.structure("hull", "map", jsonSchema(hullSchema().info()),
              "the hull's coefficients, see "
              "[`hull`](#hull-inside-a-link-with-hydrodynamic_model-hull)")
      .defaultText("required with `hydrodynamic_model: hull`, not allowed otherwise");
  s.structure("joint", "map", jsonSchema(jointSchema().info()),
              "the joint to the parent, see [`joint`](#joint-inside-a-non-root-link)")
      .defaultText("required for every link except the root; not allowed on the root");
  return s;
}

/// "(thruster, rotor) " before the meaning of a key only some types take.
std::string typesPrefix(const std::string& key) {
  for (const ActuatorTypedKey& k : actuatorTypedKeys()) {
    if (key != k.key) continue;
    std::string types;
    for (const auto& [takes, name] : {std::pair{k.thruster, "thruster"},
                                      std::pair{k.rotor, "rotor"}, std::pair{k.torque, "torque"}})
      if (takes) types += (types.empty() ? "" : ", ") + std::string(name);
    return "(" + types + ") ";
  }
  return "";
}

/// Whether the entry's type requires `key` (actuatorTypedKeys): missing, an error at the entry.
std::function<bool(const ThrusterDescription&, const NoContext&)> typeRequires(
    const std::string& key) {
  return [key](const ThrusterDescription& t, const NoContext&) {
    for (const ActuatorTypedKey& k : actuatorTypedKeys())
      if (key == k.key && k.required && k.takes(t.type)) return true;
    return false;
  };
}

SectionSchema<ThrusterDescription> makeThruster() {
  using C = ThrusterDescription;
  SectionSchema<C> s("thrusters");
  const auto doc = [](const char* key, const char* text) { return typesPrefix(key) + text; };
  s.string("name", at(&C::name), true, "unique among thrusters")
      .defaultText("`thruster<k>`, k = 1-based position in the list");
  s.choice<ActuatorType>("type", at(&C::type),
                         {{"thruster", ActuatorType::kThruster},
                          {"rotor", ActuatorType::kRotor},
                          {"torque", ActuatorType::kTorque}},
                         "what one unit of input does, see above");
  // The keys only some types take: each names the types it is for.
  s.rule([](const YamlNode& node, C& t, const NoContext&) {
    for (const ActuatorTypedKey& k : actuatorTypedKeys()) {
      if (!k.takes(t.type) && node.has(k.key)) {
        throw InputError(node.file(), node.childPath(k.key), node.keyLine(k.key),
                         "key '" + std::string(k.key) + "' is for type " + k.types + ", not " +
                             actuatorTypeName(t.type));
      }
    }
  });
  s.structure("link", kLinkReferenceText, linkReference(), "the link carrying the actuator")
      .required();
  s.vec3("position_m", at(&C::position_m), "m", kMaxOffset_m,
         doc("position_m", "point of application, link frame"))
      .defaultText("required for thruster and rotor")
      .requiredWhen(typeRequires("position_m"));
  s.vec3("direction", at(&C::direction), "", kMaxDirection,
         "direction of positive thrust (or moment), link frame; non-zero, normalised on load")
      .required();
  s.number("max_thrust_n", at(&C::max_thrust_n), "N", positive(kMaxForce_n),
           doc("max_thrust_n", "symmetric limit, |f| ≤ max_thrust_n"));
  s.number("max_torque_nm", at(&C::max_torque_nm), "N·m", positive(kMaxForce_n),
           doc("max_torque_nm", "symmetric limit, |u| ≤ max_torque_nm"))
      .defaultText("required for torque")
      .requiredWhen(typeRequires("max_torque_nm"));
  s.number("reaction_torque_m", at(&C::reaction_torque_m), "m (N·m per N)",
           nonNegative(kMaxReactionTorque_m),
           doc("reaction_torque_m",
               "k, the rotor's drag torque per unit thrust (c_Q/c_T; typically 0.01–0.05 m)"));
  s.integer("spin", at(&C::spin), anyValue(),
            doc("spin",
                "the sign of the reaction torque: the torque on the body is −spin · k · f about "
                "`direction`, so a rotor that turns counter-clockwise about `direction` (spin "
                "+1) pushes its body clockwise"))
      .typeText("+1 or −1")
      .json(Json::object().set("enum", Json::array().push(1).push(-1)));
  return s;
}

/// The keys each actuator type requires and refuses (actuatorTypedKeys), as if/then conditions.
Json actuatorTypeConditions() {
  Json all = Json::array();
  for (const auto& [type, name] :
       {std::pair{ActuatorType::kThruster, "thruster"}, std::pair{ActuatorType::kRotor, "rotor"},
        std::pair{ActuatorType::kTorque, "torque"}}) {
    Json condition = Json::object().set(
        "properties", Json::object().set("type", Json::object().set("const", name)));
    // An entry without `type` is a thruster.
    if (type != ActuatorType::kThruster) condition.set("required", Json::strings({"type"}));
    Json refused = Json::object();
    std::vector<std::string> required;
    for (const ActuatorTypedKey& k : actuatorTypedKeys()) {
      // {not: {}} rather than false: validators report it at the key, not at the entry.
      if (!k.takes(type)) refused.set(k.key, Json::object().set("not", Json::object()));
      if (k.takes(type) && k.required) required.push_back(k.key);
    }
    Json then = Json::object().set("properties", std::move(refused));
    if (!required.empty()) then.set("required", Json::strings(required));
    all.push(Json::object().set("if", std::move(condition)).set("then", std::move(then)));
  }
  return all;
}

SectionSchema<RobotDescription> makeTopLevel() {
  using C = RobotDescription;
  SectionSchema<C> s("top");
  // The order of the keys is the order of the allowed-key list in messages.
  s.string("name", at(&C::name), true, "robot name, copied to outputs").required();
  s.structure("fluid", "map", jsonSchema(fluidSchema().info()),
              "water and gravity, see [`fluid`](#fluid-optional-every-key-optional)")
      .defaultText("see below");
  s.structure("hydrodynamics", "map", jsonSchema(hydrodynamicsSchema().info()),
              "strip-theory coefficients for every link, see "
              "[`hydrodynamics`](#hydrodynamics-optional-every-key-optional)")
      .defaultText("see below");
  s.structure("crossflow", "map", jsonSchema(crossflowSchema().info()),
              "evaluation of the cross-flow drag integrals, see "
              "[`crossflow`](#crossflow-optional-every-key-optional)")
      .defaultText("see below");
  s.structure("restoring", "map", jsonSchema(restoringSchema().info()),
              "where gravity and buoyancy act (CB above CG), see "
              "[`restoring`](#restoring-optional)")
      .defaultText("see below");
  s.structure("base_link", kLinkReferenceText, linkReference(),
              "link whose body twist forms ζ[0:6] (the paper uses link 1)")
      .defaultText("the root link");
  s.structure("links", "list of maps, non-empty", listOf(jsonSchema(linkSchema().info()), 1),
              "the links, see [`links`](#links-required-at-least-one)")
      .required();
  Json thruster = jsonSchema(thrusterSchema().info());
  thruster.set("allOf", actuatorTypeConditions());
  s.structure("thrusters", "list of maps", listOf(std::move(thruster), 0),
              "the actuators (thrusters, rotors, torque sources), see "
              "[`thrusters`](#thrusters-optional)")
      .defaultText("none");
  return s;
}

}  // namespace

const SectionSchema<FluidDescription>& fluidSchema() {
  static const SectionSchema<FluidDescription> s = makeFluid();
  return s;
}
const SectionSchema<HydroCoefficients>& hydrodynamicsSchema() {
  static const SectionSchema<HydroCoefficients> s = makeHydrodynamics();
  return s;
}
const SectionSchema<RobotDescription>& crossflowSchema() {
  static const SectionSchema<RobotDescription> s = makeCrossflow();
  return s;
}
const SectionSchema<RestoringDescription>& restoringSchema() {
  static const SectionSchema<RestoringDescription> s = makeRestoring();
  return s;
}
const SectionSchema<HullDescription>& hullSchema() {
  static const SectionSchema<HullDescription> s = makeHull();
  return s;
}
const SectionSchema<JointDescription>& jointSchema() {
  static const SectionSchema<JointDescription> s = makeJoint();
  return s;
}
const SectionSchema<LinkDescription>& linkSchema() {
  static const SectionSchema<LinkDescription> s = makeLink();
  return s;
}
const SectionSchema<ThrusterDescription>& thrusterSchema() {
  static const SectionSchema<ThrusterDescription> s = makeThruster();
  return s;
}
const SectionSchema<RobotDescription>& robotTopLevelSchema() {
  static const SectionSchema<RobotDescription> s = makeTopLevel();
  return s;
}

const std::vector<ActuatorTypedKey>& actuatorTypedKeys() {
  static const std::vector<ActuatorTypedKey> keys = {
      {"position_m", true, true, false, true, "thruster and rotor (a torque source has no point)"},
      {"max_thrust_n", true, true, false, false,
       "thruster and rotor (a torque source: max_torque_nm)"},
      {"reaction_torque_m", false, true, false, false, "rotor"},
      {"spin", false, true, false, false, "rotor"},
      {"max_torque_nm", false, false, true, true, "torque (thrusters and rotors: max_thrust_n)"},
  };
  return keys;
}

Mat6 readHullMatrix(const YamlNode& node, bool added_mass) {
  const double bound = added_mass ? kMaxInertiaEntry : kMaxDampingEntry;
  const bool diagonal_form = node.isSequence() && node.size() == 6 && node.at(0).isScalar();
  if (diagonal_form) {
    const VecX diagonal = node.asVecXBounded(6, bound);
    for (Eigen::Index i = 0; i < 6; ++i) {
      if (diagonal[i] < 0.0) {
        node.at(static_cast<std::size_t>(i))
            .fail("must be >= 0 (give the magnitude: force = -coefficient * velocity), got " +
                  node.at(static_cast<std::size_t>(i)).asString());
      }
    }
    return Mat6(diagonal.asDiagonal());
  }
  if (!node.isSequence() || node.size() != 6) {
    node.fail("expected 6 numbers (the diagonal) or a 6x6 matrix (6 rows of 6), got " +
              node.describe());
  }
  return node.asMat6Bounded(bound);
}

std::vector<SectionInfo> robotSections() {
  return {robotTopLevelSchema().info(), fluidSchema().info(),     hydrodynamicsSchema().info(),
          crossflowSchema().info(),     restoringSchema().info(), linkSchema().info(),
          hullSchema().info(),          jointSchema().info(),     thrusterSchema().info()};
}

Json robotDescriptionJsonSchema() {
  return jsonSchema(robotTopLevelSchema().info());
}

Json robotJsonSchema() {
  Json s = Json::object()
               .set("$schema", "https://json-schema.org/draft/2020-12/schema")
               .set("title", "aiauv-sim robot")
               .set("description",
                    "A robot file of aiauv-sim (docs/robot-format.md), generated by `aiauv-sim "
                    "schema robot` from the loader's declarations");
  return s.merge(robotDescriptionJsonSchema());
}

}  // namespace aiauv::io
