#include "aiauv/model/robot_validation.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>
#include <vector>

#include "aiauv/model/hull_physics.hpp"
#include "aiauv/model/link_physics.hpp"

namespace aiauv {

std::string RobotField::path() const {
  std::string head;
  switch (part) {
    case Part::kRobot:
      return key;
    case Part::kLink:
      head = "links[" + std::to_string(index) + "]";
      break;
    case Part::kThruster:
      head = "thrusters[" + std::to_string(index) + "]";
      break;
  }
  return key.empty() ? head : head + "." + key;
}

std::string RobotRuleViolation::text(
    const std::function<std::string(const RobotField&)>& where) const {
  return related ? message + where(*related) + tail : message;
}

std::string RobotRuleViolation::describe() const {
  const std::string body = text([](const RobotField& f) { return f.path(); });
  return subject.empty() ? body : subject + ": " + body;
}

ModelError::ModelError(RobotRuleViolation violation)
    : std::invalid_argument(violation.describe()),
      key_path_(violation.field.path()),
      violation_(std::move(violation)) {}

std::string jointName(const JointDescription& joint, int number) {
  return joint.name.empty() ? "joint" + std::to_string(number) : joint.name;
}

namespace {

namespace tol = robot_tolerances;

/// Builds and throws one violation; the rules below read as a list.
class Rule {
 public:
  Rule(RobotField field, std::string subject)
      : v_{std::move(field), false, false, std::move(subject), "", std::nullopt, ""} {}
  Rule& aboutKey() {
    v_.about_key = true;
    return *this;
  }
  Rule& missing() {
    v_.about_key = true;
    v_.missing = true;
    return *this;
  }
  Rule& related(RobotField field, std::string tail) {
    v_.related = std::move(field);
    v_.tail = std::move(tail);
    return *this;
  }
  [[noreturn]] void fail(std::string message) {
    v_.message = std::move(message);
    throw ModelError(std::move(v_));
  }

 private:
  RobotRuleViolation v_;
};

std::string number(double x) { return std::to_string(x); }

double scaleOf(const Mat6& m) {
  return m.cwiseAbs().maxCoeff();
}

bool symmetric(const Mat6& m) {
  return (m - m.transpose()).cwiseAbs().maxCoeff() <= tol::kSymmetryRelative * scaleOf(m);
}

/// Smallest eigenvalue of the symmetric part of m.
double smallestEigenvalue(const Mat6& m) {
  const Mat6 s = 0.5 * (m + m.transpose());
  return Eigen::SelfAdjointEigenSolver<Mat6>(s, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
}

bool semiDefinite(const Mat6& m) {
  return smallestEigenvalue(m) >= -tol::kSemiDefiniteRelative * scaleOf(m);
}

bool positiveDefinite(const Mat6& m) {
  return Eigen::LLT<Mat6>(m).info() == Eigen::Success;
}

bool isDirection(const Vec3& v) {
  return v.allFinite() && v.norm() > tol::kMinDirectionNorm;
}

const char* modelName(HydrodynamicModel m) {
  switch (m) {
    case HydrodynamicModel::kCylinder:
      return "cylinder";
    case HydrodynamicModel::kHull:
      return "hull";
    case HydrodynamicModel::kNone:
      return "none";
  }
  return "cylinder";
}

void checkRobotWide(const RobotDescription& d) {
  const FluidDescription& f = d.fluid;
  if (!(std::isfinite(f.density_kg_m3) && f.density_kg_m3 >= 0.0))
    Rule(RobotField::robot("fluid.density_kg_m3"), "")
        .fail("the fluid density must not be negative, got " + number(f.density_kg_m3));
  if (!(std::isfinite(f.gravity_m_s2) && f.gravity_m_s2 >= 0.0))
    Rule(RobotField::robot("fluid.gravity_m_s2"), "")
        .fail("gravity must not be negative, got " + number(f.gravity_m_s2));
  if (!f.current_world_m_s.allFinite())
    Rule(RobotField::robot("fluid.current_m_s"), "").fail("the current must be finite");
  if (d.crossflow_points < 2)
    Rule(RobotField::robot("crossflow.points"), "")
        .fail("must be at least 2, got " + std::to_string(d.crossflow_points));
  if (d.links.empty()) Rule(RobotField::robot("links"), "").fail("must list at least one link");
}

/// The hull's coefficients: finite, M_A symmetric PSD, damping dissipative.
void checkHull(const HullDescription& hull, int i, const std::string& subject) {
  const auto at = [&](const char* key) { return Rule(RobotField::link(i, key), subject); };
  if (!hull.origin_m.allFinite()) at("hull.origin_m").fail("must be finite");
  const Mat6& m = hull.added_mass;
  if (!m.allFinite()) at("hull.added_mass").fail("must be finite");
  if (!symmetric(m)) at("hull.added_mass").fail("must be symmetric");
  if (!semiDefinite(m)) at("hull.added_mass").fail("must be positive semi-definite");
  const std::pair<const char*, const Mat6*> damping[] = {
      {"hull.linear_damping", &hull.linear_damping},
      {"hull.quadratic_damping", &hull.quadratic_damping}};
  for (const auto& [key, matrix] : damping) {
    if (!matrix->allFinite()) at(key).fail("must be finite");
    if (!semiDefinite(*matrix))
      at(key).fail(
          "must be dissipative: its symmetric part must be positive semi-definite (smallest "
          "eigenvalue " +
          std::to_string(smallestEigenvalue(*matrix)) + ")");
  }
}

/// The rules of one link on its own (everything but its place in the tree).
void checkLink(const RobotDescription& d, int i) {
  const LinkDescription& l = d.links[static_cast<std::size_t>(i)];
  const std::string subject = "link '" + l.name + "'";
  const auto at = [&](const char* key) { return Rule(RobotField::link(i, key), subject); };
  const std::pair<const char*, double> positive[] = {
      {"length_m", l.length_m}, {"radius_m", l.radius_m}, {"mass_kg", l.mass_kg}};
  for (const auto& [key, value] : positive)
    if (!(std::isfinite(value) && value > 0.0))
      at(key).fail("must be positive, got " + number(value));
  if (l.cb_m && !l.cb_m->allFinite()) at("cb_m").fail("must be finite");
  if (l.cg_m && !l.cg_m->allFinite()) at("cg_m").fail("must be finite");
  if (l.cg_m && l.cb_above_cg_m)
    at("cb_above_cg_m").aboutKey().fail("give cg_m or cb_above_cg_m, not both");
  // The CG must stay inside the cylinder's cross-section (its inertia is the cylinder's, moved
  // with the CG: docs/robot-format.md).
  if (!l.cg_m) {
    const double separation_m = l.cb_above_cg_m.value_or(d.restoring.cb_above_cg_m);
    if (!(std::abs(separation_m) < l.radius_m)) {
      const RobotField where = l.cb_above_cg_m ? RobotField::link(i, "cb_above_cg_m")
                                               : RobotField::robot("restoring.cb_above_cg_m");
      Rule(where, "").fail("the CB-CG separation " + number(separation_m) +
                           " m must be smaller than the link's radius (" + number(l.radius_m) +
                           " m) for link '" + l.name + "'");
    }
  }
  if (l.displaced_volume_m3 && !(*l.displaced_volume_m3 >= 0.0))
    at("displaced_volume_m3").fail("must not be negative, got " + number(*l.displaced_volume_m3));
  if (l.rigid_body_inertia) {
    if (!symmetric(*l.rigid_body_inertia))
      at("rigid_body_inertia").fail("rigid-body inertia M_RB must be symmetric");
    if (!positiveDefinite(*l.rigid_body_inertia))
      at("rigid_body_inertia").fail("rigid-body inertia M_RB must be positive definite");
  }
  if (l.added_mass) {
    // Added mass may be singular (no roll added mass for a cylinder), but not indefinite.
    if (!symmetric(*l.added_mass)) at("added_mass").fail("added mass M_A must be symmetric");
    if (!semiDefinite(*l.added_mass))
      at("added_mass").fail("added mass M_A must be positive semi-definite");
  }
  const HydrodynamicModel model = l.hydrodynamic_model;
  const bool cylinder = model == HydrodynamicModel::kCylinder;
  if (l.hydrodynamics && !cylinder)
    at("hydrodynamics")
        .aboutKey()
        .fail(std::string("strip-theory coefficients are for hydrodynamic_model cylinder, not ") +
              modelName(model));
  if (l.added_mass && !cylinder)
    at("added_mass")
        .aboutKey()
        .fail(model == HydrodynamicModel::kHull
                  ? "a hull link gives its added mass as hull.added_mass"
                  : "a link with hydrodynamic_model none has no added mass");
  if (l.displaced_volume_m3 && model == HydrodynamicModel::kNone)
    at("displaced_volume_m3")
        .aboutKey()
        .fail("a link with hydrodynamic_model none displaces no fluid (no buoyancy)");
  if (l.hull && model != HydrodynamicModel::kHull)
    at("hull").aboutKey().fail(
        std::string("a hull map needs hydrodynamic_model: hull (this link's model is ") +
        modelName(model) + ")");
  if (!l.hull && model == HydrodynamicModel::kHull)
    at("hull").missing().fail(
        "missing required key 'hull' (hydrodynamic_model hull takes its coefficients from it)");
  if (l.hull) checkHull(*l.hull, i, subject);

  // The derived inertias: the default M_RB follows the CG, and M_RB + M_A must be invertible.
  const Mat6 rigid_body = linkRigidBodyInertia(l, d.restoring);
  if (!l.rigid_body_inertia && !positiveDefinite(rigid_body))
    at(l.cg_m ? "cg_m" : "").fail("rigid-body inertia M_RB must be positive definite");
  const Mat6 inertia = rigid_body + linkAddedMass(l, d);
  if (!symmetric(inertia) || !positiveDefinite(inertia))
    at("").fail("spatial inertia M_RB + M_A must be symmetric positive definite");
}

/// The rules of a link's joint (the root has none).
void checkJoint(const LinkDescription& l, int i, const std::string& joint_name) {
  const std::string subject = "joint '" + joint_name + "'";
  if (!isDirection(l.joint.axis))
    Rule(RobotField::link(i, "joint.axis"), subject).fail("must not be the zero vector");
  if (!l.joint.rpy_rad.allFinite())
    Rule(RobotField::link(i, "joint.rpy_rad"), subject).fail("must be finite");
  if (l.joint.origin_m && !l.joint.origin_m->allFinite())
    Rule(RobotField::link(i, "joint.origin_m"), subject).fail("must be finite");
  if (l.joint.torque_limit_nm && !(*l.joint.torque_limit_nm > 0.0))
    Rule(RobotField::link(i, "joint.torque_limit_nm"), subject)
        .fail("must be positive, got " + number(*l.joint.torque_limit_nm));
}

/// Each name once: a second use is reported with where the first one was.
class NameClaims {
 public:
  explicit NameClaims(const char* what) : what_(what) {}
  void claim(const std::string& name, const RobotField& field, const std::string& subject) {
    const auto [it, inserted] = first_.emplace(name, field);
    if (!inserted)
      Rule(field, subject)
          .related(it->second, ")")
          .fail("duplicate " + std::string(what_) + " name '" + name + "' (first used at ");
  }

 private:
  const char* what_;
  std::unordered_map<std::string, RobotField> first_;
};

/// Parents: known, not the link itself, one root, no loops. index maps names to links.
void checkTree(const RobotDescription& d, const std::unordered_map<std::string, int>& index,
               std::vector<int>& parent) {
  const int n = static_cast<int>(d.links.size());
  std::vector<int> roots;
  for (int i = 0; i < n; ++i) {
    const LinkDescription& l = d.links[static_cast<std::size_t>(i)];
    if (l.parent.empty()) {
      roots.push_back(i);
      continue;
    }
    const Rule at_parent(RobotField::link(i, "parent"), "link '" + l.name + "'");
    const auto it = index.find(l.parent);
    if (it == index.end()) Rule(at_parent).fail("unknown link '" + l.parent + "'");
    if (it->second == i) Rule(at_parent).fail("a link cannot be its own parent");
    parent[static_cast<std::size_t>(i)] = it->second;
  }
  if (roots.empty())
    Rule(RobotField::robot("links"), "")
        .fail("no root link: every link has a parent, so the parent references form a loop");
  if (roots.size() > 1) {
    const std::string& first = d.links[static_cast<std::size_t>(roots[0])].name;
    const std::string& second = d.links[static_cast<std::size_t>(roots[1])].name;
    Rule(RobotField::link(roots[1], ""), "")
        .related(RobotField::link(roots[0], ""),
                 ") and '" + second + "' both have no 'parent'; the links must form one tree")
        .fail("more than one root link: '" + first + "' (");
  }
  // Following parents from each link: each link is walked once (a walk stops at a link already
  // decided; following every chain to its end was quadratic for a chain robot).
  enum class Mark : char { kUnvisited, kOnPath, kDone };
  std::vector<Mark> mark(static_cast<std::size_t>(n), Mark::kUnvisited);
  std::vector<int> path;
  for (int start = 0; start < n; ++start) {
    path.clear();
    int k = start;
    while (k >= 0 && mark[static_cast<std::size_t>(k)] == Mark::kUnvisited) {
      mark[static_cast<std::size_t>(k)] = Mark::kOnPath;
      path.push_back(k);
      k = parent[static_cast<std::size_t>(k)];
    }
    if (k >= 0 && mark[static_cast<std::size_t>(k)] == Mark::kOnPath) {
      // The loop is the tail of path from k; report it at its first link in file order.
      const auto loop_begin = std::find(path.begin(), path.end(), k);
      const int first = *std::min_element(loop_begin, path.end());
      std::string chain = d.links[static_cast<std::size_t>(first)].name;
      for (int j = parent[static_cast<std::size_t>(first)];;
           j = parent[static_cast<std::size_t>(j)]) {
        chain += " -> " + d.links[static_cast<std::size_t>(j)].name;
        if (j == first) break;
      }
      Rule(RobotField::link(first, "parent"),
           "link '" + d.links[static_cast<std::size_t>(first)].name + "'")
          .fail("the parent references form a loop: " + chain);
    }
    for (int j : path)
      mark[static_cast<std::size_t>(j)] = Mark::kDone;
  }
}

void checkThruster(const RobotDescription& d, int k,
                   const std::unordered_map<std::string, int>& index) {
  const ThrusterDescription& t = d.thrusters[static_cast<std::size_t>(k)];
  const std::string subject = "thruster '" + t.name + "'";
  const auto at = [&](const char* key) { return Rule(RobotField::thruster(k, key), subject); };
  if (index.find(t.link) == index.end()) at("link").fail("unknown link '" + t.link + "'");
  if (t.type != ActuatorType::kTorque && !t.position_m.allFinite())
    at("position_m").fail("must be finite");
  if (!isDirection(t.direction)) at("direction").fail("must not be the zero vector");
  switch (t.type) {
    case ActuatorType::kThruster:
      break;
    case ActuatorType::kRotor:
      if (!(std::isfinite(t.reaction_torque_m) && t.reaction_torque_m >= 0.0))
        at("reaction_torque_m").fail("must not be negative, got " + number(t.reaction_torque_m));
      if (t.spin != 1 && t.spin != -1)
        at("spin").fail("expected +1 or -1 (the sign of the reaction torque), got " +
                        std::to_string(t.spin));
      break;
    case ActuatorType::kTorque:
      if (!t.max_torque_nm)
        at("max_torque_nm").missing().fail("missing required key 'max_torque_nm'");
      if (!(std::isfinite(*t.max_torque_nm) && *t.max_torque_nm > 0.0))
        at("max_torque_nm").fail("must be positive, got " + number(*t.max_torque_nm));
      break;
  }
  if (t.type != ActuatorType::kTorque && !(std::isfinite(t.max_thrust_n) && t.max_thrust_n > 0.0))
    at("max_thrust_n").fail("must be positive, got " + number(t.max_thrust_n));
}

}  // namespace

void validateRobotDescription(const RobotDescription& d) {
  checkRobotWide(d);
  const int n = static_cast<int>(d.links.size());
  std::unordered_map<std::string, int> index;
  index.reserve(d.links.size());
  NameClaims link_names("link"), joint_names("joint");
  int joints = 0;
  for (int i = 0; i < n; ++i) {
    const LinkDescription& l = d.links[static_cast<std::size_t>(i)];
    if (l.name.empty())
      Rule(RobotField::link(i, "name"), "")
          .missing()
          .fail("link " + std::to_string(i + 1) + " has no name");
    link_names.claim(l.name, RobotField::link(i, "name"), "");
    index.emplace(l.name, i);
    checkLink(d, i);
    if (l.parent.empty()) continue;
    const std::string joint_name = jointName(l.joint, ++joints);
    checkJoint(l, i, joint_name);
    joint_names.claim(joint_name, RobotField::link(i, "joint.name"), "");
  }
  std::vector<int> parent(d.links.size(), -1);
  checkTree(d, index, parent);
  if (!d.base_link.empty() && index.find(d.base_link) == index.end())
    Rule(RobotField::robot("base_link"), "").fail("unknown link '" + d.base_link + "'");
  NameClaims thruster_names("thruster");
  for (int k = 0; k < static_cast<int>(d.thrusters.size()); ++k) {
    const std::string& name = d.thrusters[static_cast<std::size_t>(k)].name;
    if (!name.empty()) thruster_names.claim(name, RobotField::thruster(k, "name"), "");
    checkThruster(d, k, index);
  }
}

}  // namespace aiauv
