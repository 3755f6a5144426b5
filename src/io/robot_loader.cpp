#include "aiauv/io/robot_loader.hpp"

#include <string>
#include <optional>
#include <unordered_map>
#include <utility>

#include "aiauv/model/robot_validation.hpp"
#include "io/link_reference.hpp"
#include "io/robot_yaml.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv {
namespace io {
namespace {

struct HydroField {
  const char* key;
  double HydroCoefficients::*member;
};

// The keys of a hydrodynamics map (robot-wide or per link), paper Table 2.
const HydroField kHydroFields[] = {
    {"added_mass_coefficient", &HydroCoefficients::added_mass_coefficient},
    {"added_mass_ratio_surge", &HydroCoefficients::added_mass_ratio_surge},
    {"drag_surge", &HydroCoefficients::drag_surge},
    {"drag_roll", &HydroCoefficients::drag_roll},
    {"drag_crossflow", &HydroCoefficients::drag_crossflow},
    {"drag_linear_crossflow", &HydroCoefficients::drag_linear_crossflow},
    {"linear_drag_surge", &HydroCoefficients::linear_drag_surge},
    {"linear_drag_roll", &HydroCoefficients::linear_drag_roll},
};

const std::vector<std::string> kRobotKeys = {"name",      "fluid", "hydrodynamics", "crossflow",
                                             "restoring", "base_link", "links", "thrusters"};
const std::vector<std::string> kRestoringKeys = {"cb_above_cg_m"};
const std::vector<std::string> kFluidKeys = {"density_kg_m3", "gravity_m_s2", "current_m_s"};
const std::vector<std::string> kCrossflowKeys = {"points", "lever_arm"};
const std::vector<std::string> kLinkKeys = {"name",
                                            "parent",
                                            "length_m",
                                            "radius_m",
                                            "mass_kg",
                                            "cg_m",
                                            "cb_m",
                                            "cb_above_cg_m",
                                            "displaced_volume_m3",
                                            "rigid_body_inertia",
                                            "added_mass",
                                            "hydrodynamics",
                                            "hydrodynamic_model",
                                            "hull",
                                            "joint"};
const std::vector<std::string> kHullKeys = {"origin_m", "added_mass", "linear_damping",
                                            "quadratic_damping"};
// Order matches HydrodynamicModel.
const std::vector<std::string> kHydrodynamicModels = {"cylinder", "hull", "none"};
// Order matches ActuatorType.
const std::vector<std::string> kActuatorTypes = {"thruster", "rotor", "torque"};
const std::vector<std::string> kJointKeys = {"name", "axis", "origin_m", "rpy_rad",
                                             "torque_limit_nm"};
const std::vector<std::string> kThrusterKeys = {
    "name",         "type",          "link",      "position_m", "direction",
    "max_thrust_n", "max_torque_nm", "reaction_torque_m", "spin"};
// Plausibility ranges (docs/robot-format.md, "Plausibility ranges"): generous bounds for any
// vehicle, so that a typo such as 1e308 is an error at its key rather than a non-finite run.
constexpr double kMaxGravity_m_s2 = 100.0;
constexpr double kMaxDensity_kg_m3 = 2e4;
constexpr double kMaxCurrent_m_s = 100.0;
constexpr double kMaxHydroCoefficient = 1e3;
constexpr double kMinLength_m = 1e-4, kMaxLength_m = 1e3;
constexpr double kMinMass_kg = 1e-6, kMaxMass_kg = 1e7;
constexpr double kMaxVolume_m3 = 1e5;
constexpr double kMaxOffset_m = 1e3;  // centres, joint origins, thruster positions
constexpr double kMaxDirection = 1e6;  // axes and directions are normalised on load
constexpr double kMaxInertiaEntry = 1e15;  // also hull added mass
constexpr double kMaxDampingEntry = 1e12;  // hull D_l, D_q entries
constexpr double kMaxReactionTorque_m = 10.0;  // rotor torque per thrust, typically 0.01-0.05 m
constexpr double kMaxForce_n = 1e9;  // thrust and torque limits
constexpr int kMaxCrossflowPoints = 10000;

// Order matches CrossflowLeverArm.
const std::vector<std::string> kLeverArms = {"physical", "normalised"};

HydroCoefficients readHydrodynamics(const YamlNode& node, HydroCoefficients coefficients) {
  std::vector<std::string> keys;
  for (const HydroField& field : kHydroFields)
    keys.emplace_back(field.key);
  node.checkKeys(keys);
  for (const HydroField& field : kHydroFields) {
    if (auto value = node.find(field.key))
      coefficients.*field.member = value->asNonNegativeDoubleAtMost(kMaxHydroCoefficient);
  }
  return coefficients;
}

RestoringDescription readRestoring(const YamlNode& node) {
  node.checkKeys(kRestoringKeys);
  RestoringDescription r;
  if (auto v = node.find("cb_above_cg_m")) r.cb_above_cg_m = v->asDouble();
  return r;
}

FluidDescription readFluid(const YamlNode& node) {
  node.checkKeys(kFluidKeys);
  FluidDescription fluid;
  if (auto v = node.find("density_kg_m3"))
    fluid.density_kg_m3 = v->asNonNegativeDoubleAtMost(kMaxDensity_kg_m3);  // 0: no fluid
  if (auto v = node.find("gravity_m_s2"))
    fluid.gravity_m_s2 = v->asNonNegativeDoubleAtMost(kMaxGravity_m_s2);
  if (auto v = node.find("current_m_s"))
    fluid.current_world_m_s = v->asVec3Bounded(kMaxCurrent_m_s);
  return fluid;
}

/// A hull coefficient matrix: 6 numbers (the diagonal, Fossen's magnitudes, each >= 0) or a
/// 6x6 matrix. What the matrix must be (symmetric PSD added mass, dissipative damping) is a
/// rule of the model (validateRobotDescription).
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

HullDescription readHull(const YamlNode& node) {
  node.expectMap("a map of hull coefficients");
  node.checkKeys(kHullKeys);
  HullDescription hull;
  if (auto v = node.find("origin_m")) hull.origin_m = v->asVec3Bounded(kMaxOffset_m);
  hull.added_mass = readHullMatrix(node.required("added_mass"), true);
  if (auto v = node.find("linear_damping")) hull.linear_damping = readHullMatrix(*v, false);
  if (auto v = node.find("quadratic_damping")) hull.quadratic_damping = readHullMatrix(*v, false);
  return hull;
}

/// The keys of a thrusters entry that only some types take: each names the types it is for.
void checkActuatorKeys(const YamlNode& node, ActuatorType type) {
  struct TypedKey {
    const char* key;
    bool thruster, rotor, torque;
    const char* types;
  };
  static const TypedKey kTyped[] = {
      {"position_m", true, true, false, "thruster and rotor (a torque source has no point)"},
      {"max_thrust_n", true, true, false, "thruster and rotor (a torque source: max_torque_nm)"},
      {"reaction_torque_m", false, true, false, "rotor"},
      {"spin", false, true, false, "rotor"},
      {"max_torque_nm", false, false, true, "torque (thrusters and rotors: max_thrust_n)"},
  };
  for (const TypedKey& k : kTyped) {
    const bool allowed = type == ActuatorType::kThruster ? k.thruster
                         : type == ActuatorType::kRotor  ? k.rotor
                                                         : k.torque;
    if (!allowed && node.has(k.key)) {
      throw InputError(node.file(), node.childPath(k.key), node.keyLine(k.key),
                       "key '" + std::string(k.key) + "' is for type " + k.types + ", not " +
                           actuatorTypeName(type));
    }
  }
}

/// An axis or a thrust direction, bounded (a zero one is a rule of the model).
Vec3 readDirection(const YamlNode& node) { return node.asVec3Bounded(kMaxDirection); }

JointDescription readJoint(const YamlNode& node, int joint_number) {
  node.checkKeys(kJointKeys);
  JointDescription joint;
  if (auto v = node.find("name")) joint.name = v->asNonEmptyString();
  joint.name = jointName(joint, joint_number);  // the model's default, written out
  joint.axis = readDirection(node.required("axis"));
  if (auto v = node.find("origin_m")) joint.origin_m = v->asVec3Bounded(kMaxOffset_m);
  if (auto v = node.find("rpy_rad")) joint.rpy_rad = v->asAngleList({"roll", "pitch", "yaw"});
  if (auto v = node.find("torque_limit_nm"))
    joint.torque_limit_nm = v->asPositiveDoubleAtMost(kMaxForce_n);
  return joint;
}

/// Where in the file each part of the description came from: a broken rule of the model is
/// reported at the key it names.
struct RobotSources {
  YamlNode root;
  std::vector<YamlNode> links, thrusters;

  struct Place {
    std::string path;
    int line = 0;
  };

  Place locate(const RobotField& field, bool about_key, bool missing) const {
    const YamlNode& base = field.part == RobotField::Part::kRobot ? root
                           : field.part == RobotField::Part::kLink
                               ? links.at(static_cast<std::size_t>(field.index))
                               : thrusters.at(static_cast<std::size_t>(field.index));
    return field.key.empty() ? Place{base.path(), base.line()}
                             : below(base, field.key, about_key, missing);
  }

  // By recursion on copies: assigning one YamlNode to another would rebind yaml-cpp's shared
  // node, changing the tree.
  static Place below(const YamlNode& node, const std::string& key_path, bool about_key,
                     bool missing) {
    const std::size_t dot = key_path.find('.');
    const std::string key = key_path.substr(0, dot);
    const std::optional<YamlNode> child = node.isMap() ? node.find(key) : std::nullopt;
    // A key the file does not hold: the missing key itself when a rule requires it, else the
    // nearest enclosing entry (a value the loader defaulted, such as a joint's name).
    if (!child) {
      return missing ? Place{node.childPath(key), node.line()} : Place{node.path(), node.line()};
    }
    if (dot != std::string::npos) {
      return below(*child, key_path.substr(dot + 1), about_key, missing);
    }
    return {child->path(), about_key ? node.keyLine(key) : child->line()};
  }

  [[noreturn]] void fail(const RobotRuleViolation& v) const {
    const Place at = locate(v.field, v.about_key, v.missing);
    const std::string message = v.text([&](const RobotField& related) {
      return "line " + std::to_string(locate(related, false, false).line);
    });
    throw InputError(root.file(), at.path, at.line, message);
  }
};

}  // namespace

RobotDescription readRobotDescription(const YamlNode& root) {
  root.checkKeys(kRobotKeys);
  RobotDescription d;
  d.name = root.required("name").asNonEmptyString();
  if (auto node = root.find("fluid")) d.fluid = readFluid(*node);
  if (auto node = root.find("hydrodynamics")) d.hydrodynamics = readHydrodynamics(*node, {});
  if (auto node = root.find("restoring")) d.restoring = readRestoring(*node);
  if (auto node = root.find("crossflow")) {
    node->checkKeys(kCrossflowKeys);
    if (auto v = node->find("points")) d.crossflow_points = v->asIntWithin(2, kMaxCrossflowPoints);
    if (auto v = node->find("lever_arm")) {
      d.crossflow_lever_arm = static_cast<CrossflowLeverArm>(v->asChoice(kLeverArms));
    }
  }

  const YamlNode links = root.required("links");
  links.expectSequence("a list of links");
  const std::vector<YamlNode> link_nodes = links.elements();
  if (link_nodes.empty()) links.fail("must list at least one link");

  // First, each link on its own. Whether a link is the root is known from its keys alone.
  std::vector<std::string> names;
  std::unordered_map<std::string, int> link_index;
  std::vector<std::optional<YamlNode>> parents;
  int joint_count = 0;
  for (const YamlNode& node : link_nodes) {
    node.checkKeys(kLinkKeys);
    LinkDescription link;
    link.name = node.required("name").asNonEmptyString();
    link_index.emplace(link.name, static_cast<int>(names.size()));  // the first of a name
    names.push_back(link.name);

    link.length_m = node.required("length_m").asPositiveDoubleWithin(kMinLength_m, kMaxLength_m);
    link.radius_m = node.required("radius_m").asPositiveDoubleWithin(kMinLength_m, kMaxLength_m);
    link.mass_kg = node.required("mass_kg").asPositiveDoubleWithin(kMinMass_kg, kMaxMass_kg);
    if (auto v = node.find("cg_m")) link.cg_m = v->asVec3Bounded(kMaxOffset_m);
    if (auto v = node.find("cb_m")) link.cb_m = v->asVec3Bounded(kMaxOffset_m);
    if (auto v = node.find("cb_above_cg_m")) link.cb_above_cg_m = v->asDouble();
    if (auto v = node.find("displaced_volume_m3")) {
      link.displaced_volume_m3 = v->asNonNegativeDoubleAtMost(kMaxVolume_m3);
    }
    if (auto v = node.find("rigid_body_inertia"))
      link.rigid_body_inertia = v->asMat6Bounded(kMaxInertiaEntry);
    if (auto v = node.find("added_mass")) link.added_mass = v->asMat6Bounded(kMaxInertiaEntry);
    if (auto v = node.find("hydrodynamic_model")) {
      link.hydrodynamic_model = static_cast<HydrodynamicModel>(v->asChoice(kHydrodynamicModels));
    }
    // A partial per-link map overrides the robot-wide coefficients key by key.
    if (auto v = node.find("hydrodynamics"))
      link.hydrodynamics = readHydrodynamics(*v, d.hydrodynamics);
    if (auto v = node.find("hull")) link.hull = readHull(*v);

    const std::optional<YamlNode> parent = node.find("parent");
    const std::optional<YamlNode> joint = node.find("joint");
    if (!parent) {
      if (joint) {
        joint->fail("the root link (no 'parent') has no joint; remove 'joint' or give a parent");
      }
    } else {
      if (!parent->isScalar()) {
        parent->fail("expected a link name or a 1-based link number, got " +
                     parent->describe());
      }
      if (!joint) {
        throw InputError(node.file(), node.childPath("joint"), node.line(),
                         "missing required key 'joint' (every link with a parent is attached "
                         "to it by a joint)");
      }
      link.joint = readJoint(*joint, ++joint_count);
    }
    d.links.push_back(std::move(link));
    parents.push_back(parent);
  }

  // Then parents by name or number.
  for (std::size_t i = 0; i < parents.size(); ++i)
    if (parents[i])
      d.links[i].parent = names[resolveLinkReference(*parents[i], names, &link_index)];

  if (auto node = root.find("base_link"))
    d.base_link = names[resolveLinkReference(*node, names, &link_index)];

  std::vector<YamlNode> thruster_nodes;
  if (auto thrusters = root.find("thrusters")) {
    thrusters->expectSequence("a list of thrusters");
    thruster_nodes = thrusters->elements();  // into an empty vector: no node is assigned
    int number = 0;
    for (const YamlNode& node : thruster_nodes) {
      ++number;
      node.checkKeys(kThrusterKeys);
      ThrusterDescription thruster;
      const std::optional<YamlNode> name = node.find("name");
      thruster.name = name ? name->asNonEmptyString() : "thruster" + std::to_string(number);
      if (auto v = node.find("type")) {
        thruster.type = static_cast<ActuatorType>(v->asChoice(kActuatorTypes));
      }
      checkActuatorKeys(node, thruster.type);
      thruster.link = names[resolveLinkReference(node.required("link"), names, &link_index)];
      if (thruster.type != ActuatorType::kTorque)
        thruster.position_m = node.required("position_m").asVec3Bounded(kMaxOffset_m);
      thruster.direction = readDirection(node.required("direction"));
      if (auto v = node.find("max_thrust_n"))
        thruster.max_thrust_n = v->asPositiveDoubleAtMost(kMaxForce_n);
      if (auto v = node.find("reaction_torque_m"))
        thruster.reaction_torque_m = v->asNonNegativeDoubleAtMost(kMaxReactionTorque_m);
      if (auto v = node.find("spin")) thruster.spin = v->asInt();
      if (thruster.type == ActuatorType::kTorque)
        thruster.max_torque_nm = node.required("max_torque_nm").asPositiveDoubleAtMost(kMaxForce_n);
      d.thrusters.push_back(std::move(thruster));
    }
  }

  // Last, the rules of the model, reported at the keys they name.
  try {
    validateRobotDescription(d);
  } catch (const ModelError& e) {
    if (!e.violation()) throw InputError(root.file(), e.keyPath(), root.line(), e.what());
    const RobotSources sources{root, link_nodes, thruster_nodes};
    sources.fail(*e.violation());
  }
  return d;
}

void applyRobotVariant(const YamlNode& node, RobotDescription& description) {
  node.checkKeys({"file", "name", "restoring"});
  if (auto v = node.find("name")) description.name = v->asNonEmptyString();
  if (auto v = node.find("restoring")) description.restoring = readRestoring(*v);
}

}  // namespace io

namespace {

RobotModel buildModel(RobotDescription description, const std::string& file) {
  try {
    return RobotModel(std::move(description));
  } catch (const ModelError& e) {
    throw InputError(file, e.keyPath(), 0, std::string("invalid robot: ") + e.what());
  }
}

}  // namespace

RobotDescription parseRobotDescription(const std::string& yaml_text,
                                       const std::string& source_name) {
  return io::rethrowYamlErrors(source_name, [&] {
    return io::readRobotDescription(io::parseString(yaml_text, source_name));
  });
}

RobotDescription loadRobotDescription(const std::string& path) {
  return io::rethrowYamlErrors(path, [&] { return io::readRobotDescription(io::loadFile(path)); });
}

RobotModel loadRobotModel(const std::string& path) {
  return buildModel(loadRobotDescription(path), path);
}

const std::vector<std::string>& robotFileKeys() { return io::kRobotKeys; }

RobotModel parseRobotModel(const std::string& yaml_text, const std::string& source_name) {
  return buildModel(parseRobotDescription(yaml_text, source_name), source_name);
}

}  // namespace aiauv
