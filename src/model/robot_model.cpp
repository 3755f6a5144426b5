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
  // Every rule of a description is checked there (robot_validation.hpp); below, only building.
  validateRobotDescription(d);
  const double rho = d.fluid.density_kg_m3;

  std::unordered_map<std::string, int> index;
  for (int i = 0; i < static_cast<int>(d.links.size()); ++i)
    index.emplace(d.links[i].name, i);

  links_.resize(d.links.size());
  int root = -1;
  for (int i = 0; i < static_cast<int>(d.links.size()); ++i) {
    const LinkDescription& ld = d.links[i];
    LinkModel& lm = links_[i];
    lm.name = ld.name;
    lm.length_m = ld.length_m;
    lm.radius_m = ld.radius_m;
    lm.mass_kg = ld.mass_kg;
    lm.cb_m = linkCentreOfBuoyancy(ld);
    lm.cg_m = linkCentreOfGravity(ld, d.restoring);
    lm.cb_above_cg_m = lm.cb_m.z() - lm.cg_m.z();
    const HydrodynamicModel hydro_model = ld.hydrodynamic_model;
    lm.hydrodynamic_model = hydro_model;
    // Neutral buoyancy by default; in a fluid of density 0 (or out of it) nothing is displaced.
    const double default_volume_m3 =
        (hydro_model == HydrodynamicModel::kNone || rho == 0.0) ? 0.0 : ld.mass_kg / rho;
    lm.displaced_volume_m3 = ld.displaced_volume_m3.value_or(default_volume_m3);
    lm.hydrodynamics = ld.hydrodynamics.value_or(d.hydrodynamics);
    lm.rigid_body_inertia = linkRigidBodyInertia(ld, d.restoring);
    lm.added_mass = linkAddedMass(ld, d);
    if (hydro_model == HydrodynamicModel::kHull) lm.hull_damping = makeHullDamping(*ld.hull);
    lm.inertia = lm.rigid_body_inertia + lm.added_mass;
    if (hydro_model == HydrodynamicModel::kCylinder)
      lm.drag = makeDragConstants(ld.length_m, ld.radius_m, rho, lm.hydrodynamics,
                                  d.crossflow_points, d.crossflow_lever_arm);

    if (ld.parent.empty()) {
      root = i;
      continue;
    }
    lm.parent = index.at(ld.parent);

    JointModel jm;
    jm.name = jointName(ld.joint, static_cast<int>(joints_.size()) + 1);
    jm.parent_link = lm.parent;
    jm.child_link = i;
    jm.axis = ld.joint.axis.normalized();
    jm.placement.R = rotationFromEulerZYX(ld.joint.rpy_rad);
    jm.placement.p = ld.joint.origin_m.value_or(Vec3(d.links[lm.parent].length_m, 0.0, 0.0));
    jm.torque_limit_nm = ld.joint.torque_limit_nm.value_or(0.0);
    joints_.push_back(jm);
  }

  for (const ThrusterDescription& td : d.thrusters) {
    ThrusterModel tm;
    tm.name = td.name;
    tm.link = index.at(td.link);
    tm.type = td.type;
    tm.position_m = td.position_m;
    tm.direction = td.direction.normalized();
    switch (td.type) {
      case ActuatorType::kThruster:
        break;
      case ActuatorType::kRotor:
        tm.moment_per_input = -static_cast<double>(td.spin) * td.reaction_torque_m * tm.direction;
        break;
      case ActuatorType::kTorque:
        tm.position_m.setZero();
        tm.max_torque_nm = *td.max_torque_nm;
        tm.moment_per_input = tm.direction;
        break;
    }
    if (tm.appliesForce()) tm.max_thrust_n = td.max_thrust_n;
    thrusters_.push_back(tm);
  }

  base_link_ = d.base_link.empty() ? root : index.at(d.base_link);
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
