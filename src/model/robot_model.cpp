#include "aiauv/model/robot_model.hpp"

#include <algorithm>

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>

#include "aiauv/math/rotation.hpp"
#include "aiauv/model/hull_physics.hpp"
#include "aiauv/model/link_physics.hpp"

namespace aiauv {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw ModelError(message);
}

void require(bool ok, const std::string& key_path, const std::string& message) {
  if (!ok) throw ModelError(key_path, message);
}

bool isFinite(const Vec3& v) {
  return v.allFinite();
}

// The hull's coefficients, checked for what the dynamics needs (the loader checks more, with
// lines: docs/robot-format.md).
void checkHull(const HullDescription& hull, const std::string& key, const std::string& link) {
  require(hull.origin_m.allFinite() && hull.added_mass.allFinite() &&
              hull.linear_damping.allFinite() && hull.quadratic_damping.allFinite(),
          key, "link '" + link + "': hull coefficients must be finite");
  require(hull.added_mass.isApprox(hull.added_mass.transpose(), 1e-12) ||
              hull.added_mass.isZero(0.0),
          key + ".added_mass", "link '" + link + "': hull added mass M_A must be symmetric");
}

}  // namespace

const char* actuatorTypeName(ActuatorType type) {
  switch (type) {
    case ActuatorType::kThruster:
      return "thruster";
    case ActuatorType::kRotor:
      return "rotor";
    case ActuatorType::kTorque:
      return "torque";
  }
  return "thruster";
}

RobotModel::RobotModel(RobotDescription description) : description_(std::move(description)) {
  const RobotDescription& d = description_;
  const double rho = d.fluid.density_kg_m3;
  const RestoringDescription& d_restoring = d.restoring;
  // Density 0 is a robot out of any fluid (space, or air neglected): no buoyancy, no drag.
  require(std::isfinite(rho) && rho >= 0.0, "fluid density must be non-negative");
  require(std::isfinite(d.fluid.gravity_m_s2) && d.fluid.gravity_m_s2 >= 0.0,
          "gravity must be non-negative");
  require(isFinite(d.fluid.current_world_m_s), "current must be finite");
  require(d.crossflow_points >= 2, "crossflow points must be at least 2");
  require(!d.links.empty(), "a robot needs at least one link");

  std::unordered_map<std::string, int> index;
  for (int i = 0; i < static_cast<int>(d.links.size()); ++i) {
    const std::string& name = d.links[i].name;
    require(!name.empty(), "link " + std::to_string(i + 1) + " has no name");
    require(index.emplace(name, i).second, "duplicate link name '" + name + "'");
  }

  links_.resize(d.links.size());
  int root = -1;
  for (int i = 0; i < static_cast<int>(d.links.size()); ++i) {
    const LinkDescription& ld = d.links[i];
    LinkModel& lm = links_[i];
    lm.name = ld.name;
    require(ld.length_m > 0.0 && ld.radius_m > 0.0 && ld.mass_kg > 0.0,
            "link '" + ld.name + "': length, radius and mass must be positive");
    lm.length_m = ld.length_m;
    lm.radius_m = ld.radius_m;
    lm.mass_kg = ld.mass_kg;
    const std::string key = "links[" + std::to_string(i) + "]";
    const Vec3 centre(ld.length_m / 2.0, 0.0, 0.0);
    lm.cb_m = ld.cb_m.value_or(centre);
    require(!(ld.cg_m && ld.cb_above_cg_m), key + ".cb_above_cg_m",
            "link '" + ld.name + "': give cg_m or cb_above_cg_m, not both");
    if (ld.cg_m) {
      lm.cg_m = *ld.cg_m;
    } else {
      // The CG sits below the CB by the link's (or the robot's) separation, along link z.
      const double separation_m = ld.cb_above_cg_m.value_or(d_restoring.cb_above_cg_m);
      require(std::isfinite(separation_m) && std::abs(separation_m) < ld.radius_m,
              ld.cb_above_cg_m ? key + ".cb_above_cg_m" : "restoring.cb_above_cg_m",
              "link '" + ld.name + "': the CB-CG separation " + std::to_string(separation_m) +
                  " m must be smaller than the radius (" + std::to_string(ld.radius_m) + " m)");
      lm.cg_m = lm.cb_m - Vec3(0.0, 0.0, separation_m);
    }
    lm.cb_above_cg_m = lm.cb_m.z() - lm.cg_m.z();
    const HydrodynamicModel hydro_model = ld.hydrodynamic_model;
    lm.hydrodynamic_model = hydro_model;
    const bool cylinder = hydro_model == HydrodynamicModel::kCylinder;
    require(hydro_model != HydrodynamicModel::kNone || !ld.displaced_volume_m3,
            key + ".displaced_volume_m3",
            "link '" + ld.name + "': a link with hydrodynamic_model none displaces no fluid");
    require(cylinder || !ld.added_mass, key + ".added_mass",
            "link '" + ld.name + "': added_mass is the cylinder's override; a hull gives hull."
            "added_mass, a link out of the fluid has none");
    require(cylinder || !ld.hydrodynamics, key + ".hydrodynamics",
            "link '" + ld.name + "': strip-theory coefficients apply to cylinder links only");
    require((hydro_model == HydrodynamicModel::kHull) == ld.hull.has_value(), key + ".hull",
            "link '" + ld.name + "': a hull map is required with hydrodynamic_model hull, "
            "and allowed only with it");
    // Neutral buoyancy by default; in a fluid of density 0 (or out of it) nothing is displaced.
    const double default_volume_m3 =
        (hydro_model == HydrodynamicModel::kNone || rho == 0.0) ? 0.0 : ld.mass_kg / rho;
    lm.displaced_volume_m3 = ld.displaced_volume_m3.value_or(default_volume_m3);
    require(lm.displaced_volume_m3 >= 0.0, "link '" + ld.name + "': negative displaced volume");
    lm.hydrodynamics = ld.hydrodynamics.value_or(d.hydrodynamics);

    if (ld.rigid_body_inertia) {
      lm.rigid_body_inertia = *ld.rigid_body_inertia;
    } else {
      lm.rigid_body_inertia = solidCylinderInertia(ld.mass_kg, ld.length_m, ld.radius_m, lm.cg_m);
    }
    const std::string rb_key = ld.rigid_body_inertia ? key + ".rigid_body_inertia"
                               : ld.cg_m             ? key + ".cg_m"
                                                     : key;
    require(lm.rigid_body_inertia.isApprox(lm.rigid_body_inertia.transpose(), 1e-12), rb_key,
            "link '" + ld.name + "': rigid-body inertia M_RB must be symmetric");
    require(Eigen::LLT<Mat6>(lm.rigid_body_inertia).info() == Eigen::Success, rb_key,
            "link '" + ld.name + "': rigid-body inertia M_RB must be positive definite");
    switch (hydro_model) {
      case HydrodynamicModel::kCylinder:
        lm.added_mass = ld.added_mass.value_or(
            cylinderAddedMass(ld.length_m, ld.radius_m, rho, lm.hydrodynamics));
        break;
      case HydrodynamicModel::kHull:
        checkHull(*ld.hull, key + ".hull", ld.name);
        lm.added_mass = hullAddedMassAtLinkOrigin(ld.hull->added_mass, ld.hull->origin_m);
        lm.hull_damping = makeHullDamping(*ld.hull);
        break;
      case HydrodynamicModel::kNone:
        lm.added_mass.setZero();
        break;
    }
    lm.inertia = lm.rigid_body_inertia + lm.added_mass;
    require(lm.inertia.isApprox(lm.inertia.transpose(), 1e-12),
            "link '" + ld.name + "': spatial inertia must be symmetric");
    require(Eigen::LLT<Mat6>(lm.inertia).info() == Eigen::Success,
            "link '" + ld.name + "': spatial inertia must be positive definite");
    if (cylinder)
      lm.drag = makeDragConstants(ld.length_m, ld.radius_m, rho, lm.hydrodynamics,
                                  d.crossflow_points, d.crossflow_lever_arm);

    if (ld.parent.empty()) {
      require(root < 0, "links '" + d.links[root < 0 ? 0 : root].name + "' and '" + ld.name +
                            "' both have no parent: the robot must be one tree");
      root = i;
      continue;
    }
    const auto it = index.find(ld.parent);
    require(it != index.end(), "link '" + ld.name + "': unknown parent '" + ld.parent + "'");
    require(it->second != i, "link '" + ld.name + "' is its own parent");
    lm.parent = it->second;

    JointModel jm;
    jm.name = ld.joint.name.empty() ? "joint" + std::to_string(joints_.size() + 1) : ld.joint.name;
    jm.parent_link = lm.parent;
    jm.child_link = i;
    require(isFinite(ld.joint.axis) && ld.joint.axis.norm() > 1e-12,
            "joint '" + jm.name + "': axis must be non-zero");
    jm.axis = ld.joint.axis.normalized();
    jm.placement.R = rotationFromEulerZYX(ld.joint.rpy_rad);
    jm.placement.p = ld.joint.origin_m.value_or(Vec3(d.links[lm.parent].length_m, 0.0, 0.0));
    jm.torque_limit_nm = ld.joint.torque_limit_nm.value_or(0.0);
    require(jm.torque_limit_nm >= 0.0, "joint '" + jm.name + "': negative torque limit");
    joints_.push_back(jm);
  }
  require(root >= 0, "no root link: every link has a parent, so the parents form a loop");

  // Loops: following parents from any link must reach the root. Each link is walked once (a
  // walk stops at a link already decided): following every chain to its end was quadratic in
  // the number of links of a chain robot.
  {
    enum : char { kUnknown, kOnPath, kReachesRoot, kLoops };
    std::vector<char> state(links_.size(), kUnknown);
    std::vector<int> path;
    for (int i = 0; i < numLinks(); ++i) {
      path.clear();
      int k = i;
      while (k >= 0 && state[k] == kUnknown) {
        state[k] = kOnPath;
        path.push_back(k);
        k = links_[k].parent;
      }
      // The walk ended at a parentless link (the root or another), a decided link, or a link on
      // this very path (a loop).
      const bool reaches = k >= 0 ? state[k] == kReachesRoot : path.back() == root;
      for (int j : path)
        state[j] = reaches ? kReachesRoot : kLoops;
      require(state[i] == kReachesRoot, "link '" + links_[i].name + "': its parents form a loop");
    }
  }

  for (const ThrusterDescription& td : d.thrusters) {
    ThrusterModel tm;
    tm.name = td.name;
    const auto it = index.find(td.link);
    require(it != index.end(), "thruster '" + td.name + "': unknown link '" + td.link + "'");
    tm.link = it->second;
    tm.type = td.type;
    tm.position_m = td.position_m;
    require(isFinite(td.direction) && td.direction.norm() > 1e-12,
            "thruster '" + td.name + "': direction must be non-zero");
    tm.direction = td.direction.normalized();
    switch (td.type) {
      case ActuatorType::kThruster:
        break;
      case ActuatorType::kRotor:
        require(std::isfinite(td.reaction_torque_m) && td.reaction_torque_m >= 0.0,
                "thruster '" + td.name + "': reaction torque coefficient must be non-negative");
        require(td.spin == 1 || td.spin == -1, "thruster '" + td.name + "': spin must be +1 or -1");
        tm.moment_per_input = -static_cast<double>(td.spin) * td.reaction_torque_m * tm.direction;
        break;
      case ActuatorType::kTorque:
        require(td.max_torque_nm.has_value() && *td.max_torque_nm > 0.0,
                "thruster '" + td.name + "': a torque actuator needs a positive max_torque_nm");
        tm.position_m.setZero();
        tm.max_torque_nm = *td.max_torque_nm;
        tm.moment_per_input = tm.direction;
        break;
    }
    if (tm.appliesForce()) {
      require(td.max_thrust_n > 0.0, "thruster '" + td.name + "': limit must be positive");
      tm.max_thrust_n = td.max_thrust_n;
    }
    thrusters_.push_back(tm);
  }

  if (d.base_link.empty()) {
    base_link_ = root;
  } else {
    const auto it = index.find(d.base_link);
    require(it != index.end(), "unknown base link '" + d.base_link + "'");
    base_link_ = it->second;
  }
  has_current_ = d.fluid.current_world_m_s.squaredNorm() > 0.0;
  for (LinkModel& lm : links_) {
    const double buoyant_mass_kg = d.fluid.density_kg_m3 * lm.displaced_volume_m3;  // rho V
    lm.net_mass_kg = lm.mass_kg - buoyant_mass_kg;
    lm.net_first_moment_kg_m = lm.mass_kg * lm.cg_m - buoyant_mass_kg * lm.cb_m;
  }
  input_limits_.resize(numInputs());
  for (int k = 0; k < numThrusters(); ++k)
    input_limits_[k] = thrusters_[static_cast<size_t>(k)].inputLimit();
  for (int j = 0; j < numJoints(); ++j) {
    const double limit = joints_[static_cast<size_t>(j)].torque_limit_nm;
    input_limits_[numThrusters() + j] =
        limit > 0.0 ? limit : std::numeric_limits<double>::infinity();
  }
  buildTree();
}

void RobotModel::buildTree() {
  // Breadth-first over the undirected tree from the base link. An edge followed from a
  // description parent to its child keeps the joint as described; an edge followed the other
  // way (towards the description's root) uses the inverse joint transform.
  const int n_links = numLinks();
  std::vector<std::vector<int>> joints_of_link(n_links);
  for (int j = 0; j < numJoints(); ++j) {
    joints_of_link[joints_[j].parent_link].push_back(j);
    joints_of_link[joints_[j].child_link].push_back(j);
  }
  tree_.clear();
  tree_index_of_link_.assign(n_links, -1);
  support_depth_.assign(n_links, 0);

  TreeEdge base;
  base.link = base_link_;
  tree_.push_back(base);
  tree_index_of_link_[base_link_] = 0;
  for (size_t head = 0; head < tree_.size(); ++head) {
    const int parent = tree_[head].link;
    for (int j : joints_of_link[parent]) {
      const JointModel& jm = joints_[j];
      const bool forward = jm.parent_link == parent;
      const int child = forward ? jm.child_link : jm.parent_link;
      if (tree_index_of_link_[child] >= 0) continue;
      TreeEdge e;
      e.link = child;
      e.tree_parent = parent;
      e.joint = j;
      if (forward) {
        e.pre = jm.placement;
        e.axis = jm.axis;
        e.has_post = false;
        e.motion_subspace << Vec3::Zero(), jm.axis;
      } else {
        e.axis = -jm.axis;
        e.post = jm.placement.inverse();
        e.has_post = true;
        Vec6 s_joint;
        s_joint << Vec3::Zero(), e.axis;
        e.motion_subspace = twistToChild(e.post, s_joint);
      }
      e.pre_rotation_identity = e.pre.R.isIdentity(0.0);
      for (int c = 0; c < 3; ++c) {
        if (e.axis[(c + 1) % 3] == 0.0 && e.axis[(c + 2) % 3] == 0.0) {
          e.coordinate_axis = c;
          e.axis_sign = e.axis[c] > 0.0 ? 1.0 : -1.0;
        }
      }
      if (e.pre_rotation_identity && !e.has_post && e.coordinate_axis >= 0) {
        e.shape.axis = e.coordinate_axis;
        e.shape.along_x = e.pre.p.y() == 0.0 && e.pre.p.z() == 0.0;
      }
      support_depth_[child] = support_depth_[parent] + 1;
      tree_index_of_link_[child] = static_cast<int>(tree_.size());
      tree_.push_back(e);
    }
  }
  require(static_cast<int>(tree_.size()) == n_links, "the links do not form a connected tree");
}

std::vector<int> RobotModel::supportingJoints(int i) const {
  std::vector<int> joints;
  joints.reserve(static_cast<std::size_t>(supportDepth(i)));
  forEachSupportingJoint(i, [&](int j) { joints.push_back(j); });
  std::reverse(joints.begin(), joints.end());
  return joints;
}

int RobotModel::findLink(const std::string& name) const {
  for (int i = 0; i < numLinks(); ++i)
    if (links_[i].name == name) return i;
  return -1;
}

int RobotModel::findJoint(const std::string& name) const {
  for (int j = 0; j < numJoints(); ++j)
    if (joints_[j].name == name) return j;
  return -1;
}

}  // namespace aiauv
