#include "aiauv/io/robot_loader.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>
#include <unordered_map>
#include <utility>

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

/// A user-supplied 6x6 inertia. The model needs M_RB + M_A symmetric positive definite;
/// checking each part here gives the error a line.
Mat6 readSpatialInertia(const YamlNode& node, bool rigid_body) {
  const Mat6 m = node.asMat6Bounded(kMaxInertiaEntry);
  const double scale = m.cwiseAbs().maxCoeff();
  if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) node.fail("must be symmetric");
  if (rigid_body) {
    if (Eigen::LLT<Mat6>(m).info() != Eigen::Success) node.fail("must be positive definite");
  } else {
    // Added mass may be singular (no roll added mass for a cylinder), but not indefinite.
    const Eigen::SelfAdjointEigenSolver<Mat6> eigen(m, Eigen::EigenvaluesOnly);
    if (eigen.eigenvalues().minCoeff() < -1e-9 * scale) {
      node.fail("must be positive semi-definite");
    }
  }
  return m;
}

/// A hull coefficient matrix: 6 numbers (the diagonal, Fossen's magnitudes, each >= 0) or a
/// 6x6 matrix. Added mass must be symmetric PSD; a damping matrix must be dissipative in its
/// symmetric part (PSD), which for a diagonal one means non-negative entries.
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
  const Mat6 m = node.asMat6Bounded(bound);
  const double scale = m.cwiseAbs().maxCoeff();
  if (added_mass) {
    if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) node.fail("must be symmetric");
  }
  const Mat6 symmetric = 0.5 * (m + m.transpose());
  const Eigen::SelfAdjointEigenSolver<Mat6> eigen(symmetric, Eigen::EigenvaluesOnly);
  if (eigen.eigenvalues().minCoeff() < -1e-9 * scale) {
    node.fail(added_mass ? "must be positive semi-definite"
                         : "must be dissipative: its symmetric part must be positive "
                           "semi-definite (smallest eigenvalue " +
                               std::to_string(eigen.eigenvalues().minCoeff()) + ")");
  }
  return m;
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

/// An axis or a thrust direction: bounded, then non-zero (it is normalised on load).
Vec3 readDirection(const YamlNode& node) {
  node.asVec3Bounded(kMaxDirection);
  return node.asNonZeroVec3();
}

JointDescription readJoint(const YamlNode& node, int joint_number) {
  node.checkKeys(kJointKeys);
  JointDescription joint;
  if (auto v = node.find("name")) {
    joint.name = v->asNonEmptyString();
  } else {
    joint.name = "joint" + std::to_string(joint_number);  // same default as RobotModel
  }
  joint.axis = readDirection(node.required("axis"));
  if (auto v = node.find("origin_m")) joint.origin_m = v->asVec3Bounded(kMaxOffset_m);
  if (auto v = node.find("rpy_rad")) joint.rpy_rad = v->asAngleList({"roll", "pitch", "yaw"});
  if (auto v = node.find("torque_limit_nm"))
    joint.torque_limit_nm = v->asPositiveDoubleAtMost(kMaxForce_n);
  return joint;
}

/// Index of the link a reference names: a link name, or a plain integer giving the link's
/// 1-based position in the links list (quote a name that looks like a number).
int resolveLink(const YamlNode& ref, const std::vector<std::string>& names,
                const std::unordered_map<std::string, int>& index) {
  if (!ref.isScalar()) {
    ref.fail("expected a link name or a 1-based link number, got " + ref.describe());
  }
  int number = 0;
  if (ref.isPlainScalar() && YAML::convert<int>::decode(ref.raw(), number)) {
    const int count = static_cast<int>(names.size());
    if (number < 1 || number > count) {
      ref.fail("link number " + std::to_string(number) + " is out of range: there are " +
               std::to_string(count) + " links, numbered from 1");
    }
    return number - 1;
  }
  const std::string name = ref.asString();
  const auto it = index.find(name);
  if (it == index.end()) {
    std::string message = "unknown link '" + name + "'";
    if (const auto suggestion = closestMatch(name, names)) {
      message += "; did you mean '" + *suggestion + "'?";
    }
    ref.fail(message);
  }
  return it->second;
}

/// Records a name and reports a second use of it.
void claimName(std::unordered_map<std::string, int>& first_line, const std::string& name,
               const YamlNode& where, const std::string& what) {
  const auto [it, inserted] = first_line.emplace(name, where.line());
  if (!inserted) {
    where.fail("duplicate " + what + " name '" + name + "' (first used at line " +
               std::to_string(it->second) + ")");
  }
}

/// Where in the file each link came from, for the checks that need the whole list.
struct LinkSource {
  YamlNode node;
  std::optional<YamlNode> parent;
  int parent_index = -1;
};

void checkForLoops(const std::vector<LinkSource>& sources, const RobotDescription& d) {
  const int n = static_cast<int>(sources.size());
  enum class Mark { kUnvisited, kOnPath, kDone };
  std::vector<Mark> mark(static_cast<std::size_t>(n), Mark::kUnvisited);
  for (int start = 0; start < n; ++start) {
    std::vector<int> path;
    int k = start;
    while (k >= 0 && mark[k] == Mark::kUnvisited) {
      mark[k] = Mark::kOnPath;
      path.push_back(k);
      k = sources[k].parent_index;
    }
    if (k >= 0 && mark[k] == Mark::kOnPath) {
      // The loop is the tail of path from k; report it at its first link in file order.
      const auto loop_begin = std::find(path.begin(), path.end(), k);
      const int first = *std::min_element(loop_begin, path.end());
      std::string chain = d.links[first].name;
      for (int j = sources[first].parent_index;; j = sources[j].parent_index) {
        chain += " -> " + d.links[j].name;
        if (j == first) break;
      }
      sources[first].parent->fail("the parent references form a loop: " + chain);
    }
    for (int j : path)
      mark[j] = Mark::kDone;
  }
}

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
  std::vector<LinkSource> sources;
  std::vector<std::string> names;
  std::unordered_map<std::string, int> link_index, link_name_line, joint_name_line;
  int joint_count = 0;
  for (const YamlNode& node : link_nodes) {
    node.checkKeys(kLinkKeys);
    LinkDescription link;
    const YamlNode name = node.required("name");
    link.name = name.asNonEmptyString();
    claimName(link_name_line, link.name, name, "link");
    link_index.emplace(link.name, static_cast<int>(names.size()));
    names.push_back(link.name);

    link.length_m = node.required("length_m").asPositiveDoubleWithin(kMinLength_m, kMaxLength_m);
    link.radius_m = node.required("radius_m").asPositiveDoubleWithin(kMinLength_m, kMaxLength_m);
    link.mass_kg = node.required("mass_kg").asPositiveDoubleWithin(kMinMass_kg, kMaxMass_kg);
    if (auto v = node.find("cg_m")) link.cg_m = v->asVec3Bounded(kMaxOffset_m);
    if (auto v = node.find("cb_m")) link.cb_m = v->asVec3Bounded(kMaxOffset_m);
    if (auto v = node.find("cb_above_cg_m")) {
      if (link.cg_m) v->fail("give cg_m or cb_above_cg_m, not both");
      link.cb_above_cg_m = v->asDouble();
    }
    // The CG must stay inside the cylinder's cross-section (its inertia is the cylinder's,
    // moved with the CG: docs/robot-format.md).
    const double separation_m = link.cb_above_cg_m.value_or(d.restoring.cb_above_cg_m);
    if (!link.cg_m && !(std::abs(separation_m) < link.radius_m)) {
      const std::optional<YamlNode> own = node.find("cb_above_cg_m");
      const YamlNode where = own ? *own : root.required("restoring").required("cb_above_cg_m");
      where.fail("the CB-CG separation " + std::to_string(separation_m) +
                 " m must be smaller than the link's radius (" + std::to_string(link.radius_m) +
                 " m) for link '" + link.name + "'");
    }
    if (auto v = node.find("displaced_volume_m3")) {
      link.displaced_volume_m3 = v->asNonNegativeDoubleAtMost(kMaxVolume_m3);
    }
    if (auto v = node.find("rigid_body_inertia"))
      link.rigid_body_inertia = readSpatialInertia(*v, true);
    if (auto v = node.find("added_mass")) link.added_mass = readSpatialInertia(*v, false);
    // A partial per-link map overrides the robot-wide coefficients key by key.
    if (auto v = node.find("hydrodynamic_model")) {
      link.hydrodynamic_model = static_cast<HydrodynamicModel>(v->asChoice(kHydrodynamicModels));
    }
    const bool cylinder = link.hydrodynamic_model == HydrodynamicModel::kCylinder;
    const std::string model_name =
        kHydrodynamicModels[static_cast<std::size_t>(link.hydrodynamic_model)];
    if (auto v = node.find("hydrodynamics")) {
      if (!cylinder) {
        v->fail("strip-theory coefficients are for hydrodynamic_model cylinder, not " +
                model_name);
      }
      link.hydrodynamics = readHydrodynamics(*v, d.hydrodynamics);
    }
    if (link.added_mass && !cylinder) {
      node.required("added_mass")
          .fail(link.hydrodynamic_model == HydrodynamicModel::kHull
                    ? "a hull link gives its added mass as hull.added_mass"
                    : "a link with hydrodynamic_model none has no added mass");
    }
    if (link.displaced_volume_m3 && link.hydrodynamic_model == HydrodynamicModel::kNone) {
      node.required("displaced_volume_m3")
          .fail("a link with hydrodynamic_model none displaces no fluid (no buoyancy)");
    }
    if (auto v = node.find("hull")) {
      if (link.hydrodynamic_model != HydrodynamicModel::kHull) {
        throw InputError(node.file(), node.childPath("hull"), node.keyLine("hull"),
                         "a hull map needs hydrodynamic_model: hull (this link's model is " +
                             model_name + ")");
      }
      link.hull = readHull(*v);
    } else if (link.hydrodynamic_model == HydrodynamicModel::kHull) {
      throw InputError(node.file(), node.childPath("hull"), node.line(),
                       "missing required key 'hull' (hydrodynamic_model hull takes its "
                       "coefficients from it)");
    }

    LinkSource source{node, node.find("parent")};
    const std::optional<YamlNode> joint = node.find("joint");
    if (!source.parent) {
      if (joint) {
        joint->fail("the root link (no 'parent') has no joint; remove 'joint' or give a parent");
      }
    } else {
      if (!source.parent->isScalar()) {
        source.parent->fail("expected a link name or a 1-based link number, got " +
                            source.parent->describe());
      }
      if (!joint) {
        throw InputError(node.file(), node.childPath("joint"), node.line(),
                         "missing required key 'joint' (every link with a parent is attached "
                         "to it by a joint)");
      }
      link.joint = readJoint(*joint, ++joint_count);
      const std::optional<YamlNode> joint_name = joint->find("name");
      claimName(joint_name_line, link.joint.name, joint_name ? *joint_name : *joint, "joint");
    }
    d.links.push_back(std::move(link));
    sources.push_back(std::move(source));
  }

  // Then parents by name or number.
  const int n = static_cast<int>(sources.size());
  for (int i = 0; i < n; ++i) {
    if (!sources[i].parent) continue;
    const int p = resolveLink(*sources[i].parent, names, link_index);
    if (p == i) sources[i].parent->fail("a link cannot be its own parent");
    sources[i].parent_index = p;
    d.links[i].parent = names[p];
  }

  // Last, exactly one root, and no loops.
  std::vector<int> roots;
  for (int i = 0; i < n; ++i)
    if (!sources[i].parent) roots.push_back(i);
  if (roots.empty()) {
    links.fail("no root link: every link has a parent, so the parent references form a loop");
  }
  if (roots.size() > 1) {
    sources[roots[1]].node.fail("more than one root link: '" + names[roots[0]] + "' (line " +
                                std::to_string(sources[roots[0]].node.line()) + ") and '" +
                                names[roots[1]] +
                                "' both have no 'parent'; the links must form one tree");
  }
  checkForLoops(sources, d);

  if (auto node = root.find("base_link"))
    d.base_link = names[resolveLink(*node, names, link_index)];

  if (auto thrusters = root.find("thrusters")) {
    thrusters->expectSequence("a list of thrusters");
    std::unordered_map<std::string, int> thruster_name_line;
    int number = 0;
    for (const YamlNode& node : thrusters->elements()) {
      ++number;
      node.checkKeys(kThrusterKeys);
      ThrusterDescription thruster;
      const std::optional<YamlNode> name = node.find("name");
      thruster.name = name ? name->asNonEmptyString() : "thruster" + std::to_string(number);
      claimName(thruster_name_line, thruster.name, name ? *name : node, "thruster");
      if (auto v = node.find("type")) {
        thruster.type = static_cast<ActuatorType>(v->asChoice(kActuatorTypes));
      }
      checkActuatorKeys(node, thruster.type);
      thruster.link = names[resolveLink(node.required("link"), names, link_index)];
      if (thruster.type != ActuatorType::kTorque)
        thruster.position_m = node.required("position_m").asVec3Bounded(kMaxOffset_m);
      thruster.direction = readDirection(node.required("direction"));
      if (auto v = node.find("max_thrust_n"))
        thruster.max_thrust_n = v->asPositiveDoubleAtMost(kMaxForce_n);
      if (auto v = node.find("reaction_torque_m"))
        thruster.reaction_torque_m = v->asNonNegativeDoubleAtMost(kMaxReactionTorque_m);
      if (auto v = node.find("spin")) {
        thruster.spin = v->asInt();
        if (thruster.spin != 1 && thruster.spin != -1) {
          v->fail("expected +1 or -1 (the sign of the reaction torque), got " +
                  std::to_string(thruster.spin));
        }
      }
      if (thruster.type == ActuatorType::kTorque)
        thruster.max_torque_nm = node.required("max_torque_nm").asPositiveDoubleAtMost(kMaxForce_n);
      d.thrusters.push_back(std::move(thruster));
    }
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
