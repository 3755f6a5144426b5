#include "support/test_robots.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "aiauv/math/rotation.hpp"

namespace aiauv::test {
namespace {

constexpr double kRho = 1000.0;

ThrusterDescription thruster(const std::string& name, const std::string& link, const Vec3& pos,
                             const Vec3& dir) {
  ThrusterDescription t;
  t.name = name;
  t.link = link;
  t.position_m = pos;
  t.direction = dir;
  t.max_thrust_n = 100.0;
  return t;
}

LinkDescription cylinderLink(const std::string& name, const std::string& parent, double length,
                             double radius, double mass) {
  LinkDescription l;
  l.name = name;
  l.parent = parent;
  l.length_m = length;
  l.radius_m = radius;
  l.mass_kg = mass;
  return l;
}

double neutralMass(double length, double radius) {
  return kRho * M_PI * radius * radius * length;
}

}  // namespace

RobotDescription eelumeTable1() {
  RobotDescription d;
  d.name = "eelume_table1";
  const double lengths[9] = {0.62, 0.10, 0.59, 0.10, 0.80, 0.10, 0.59, 0.10, 0.37};
  const double masses[9] = {15.8, 2.5, 15.0, 2.5, 20.4, 2.5, 15.0, 2.5, 9.4};
  for (int i = 0; i < 9; ++i) {
    const std::string name = "link" + std::to_string(i + 1);
    const std::string parent = i == 0 ? std::string() : "link" + std::to_string(i);
    LinkDescription l = cylinderLink(name, parent, lengths[i], 0.09, masses[i]);
    if (i > 0) {
      // Joint j = i connects link j (parent) to link j+1; odd joints yaw (z), even pitch (y).
      l.joint.name = "joint" + std::to_string(i);
      l.joint.axis = (i % 2 == 1) ? Vec3::UnitZ() : Vec3::UnitY();
    }
    d.links.push_back(l);
  }
  d.thrusters.push_back(thruster("thruster1", "link3", {0.24, 0.0, 0.0}, Vec3::UnitZ()));
  d.thrusters.push_back(thruster("thruster2", "link3", {0.35, 0.0, 0.0}, Vec3::UnitY()));
  d.thrusters.push_back(thruster("thruster3", "link5", {0.24, 0.0, 0.0}, Vec3::UnitZ()));
  d.thrusters.push_back(thruster("thruster4", "link5", {0.53, 0.15, 0.0}, Vec3::UnitX()));
  d.thrusters.push_back(thruster("thruster5", "link5", {0.53, -0.15, 0.0}, Vec3::UnitX()));
  d.thrusters.push_back(thruster("thruster6", "link7", {0.24, 0.0, 0.0}, Vec3::UnitY()));
  d.thrusters.push_back(thruster("thruster7", "link7", {0.35, 0.0, 0.0}, Vec3::UnitZ()));
  return d;
}

RobotDescription singleCylinder(double length_m, double radius_m) {
  RobotDescription d;
  d.name = "single_cylinder";
  d.links.push_back(cylinderLink("body", "", length_m, radius_m, neutralMass(length_m, radius_m)));
  return d;
}

RobotDescription eelumeWithOffsets() {
  RobotDescription d = eelumeTable1();
  d.name = "eelume_offsets";
  for (std::size_t i = 0; i < d.links.size(); ++i) {
    LinkDescription& l = d.links[i];
    const double s = static_cast<double>(i) + 1.0;
    l.cg_m = Vec3(0.5 * l.length_m + 0.01 * std::sin(s), 0.004 * std::cos(2.0 * s),
                  -0.012 + 0.002 * std::sin(3.0 * s));
    l.cb_m = Vec3(0.5 * l.length_m - 0.008 * std::cos(s), -0.003 * std::sin(s),
                  0.010 + 0.001 * std::cos(s));
    // Alternate heavy and light links: +-3 % of the weight, plus a net 1 % heavy bias.
    const double factor = (i % 2 == 0 ? 0.97 : 1.03) - 0.01;
    l.displaced_volume_m3 = factor * l.mass_kg / kRho;
    if (i > 0) {
      l.joint.origin_m = Vec3(d.links[i - 1].length_m, 0.01 * std::sin(s), -0.005 * s / 9.0);
      l.joint.rpy_rad = Vec3(0.05 * std::sin(s), -0.04, 0.03 * std::cos(s));
    }
  }
  HydroCoefficients h;
  h.added_mass_coefficient = 0.9;
  h.added_mass_ratio_surge = 0.15;
  h.drag_surge = 0.3;
  h.drag_roll = 0.2;
  h.drag_crossflow = 0.8;
  h.drag_linear_crossflow = 0.2;
  h.linear_drag_surge = 0.15;
  h.linear_drag_roll = 0.05;
  d.links[4].hydrodynamics = h;
  return d;
}

RobotDescription branchedTree() {
  RobotDescription d;
  d.name = "branched_tree";
  LinkDescription body = cylinderLink("body", "", 1.2, 0.15, neutralMass(1.2, 0.15));
  d.links.push_back(body);

  LinkDescription a1 = cylinderLink("a1", "body", 0.4, 0.04, neutralMass(0.4, 0.04));
  a1.joint.name = "a_shoulder";
  a1.joint.origin_m = Vec3(1.0, 0.12, -0.15);
  a1.joint.rpy_rad = Vec3(0.3, 0.9, -0.4);
  a1.joint.axis = Vec3(0.0, 0.0, 2.0);
  d.links.push_back(a1);

  LinkDescription a2 = cylinderLink("a2", "a1", 0.3, 0.035, neutralMass(0.3, 0.035));
  a2.joint.name = "a_elbow";
  a2.joint.axis = Vec3(0.0, 1.0, 1.0);  // oblique, normalised by the model
  d.links.push_back(a2);

  LinkDescription b1 = cylinderLink("b1", "body", 0.35, 0.04, neutralMass(0.35, 0.04));
  b1.joint.name = "b_shoulder";
  b1.joint.origin_m = Vec3(0.3, -0.13, -0.12);
  b1.joint.rpy_rad = Vec3(-0.2, 1.1, 0.5);
  b1.joint.axis = Vec3(1.0, 0.0, 0.0);
  d.links.push_back(b1);

  LinkDescription b2 = cylinderLink("b2", "b1", 0.25, 0.03, neutralMass(0.25, 0.03));
  b2.joint.name = "b_elbow";
  b2.joint.axis = Vec3(0.3, -1.0, 0.2);
  b2.joint.rpy_rad = Vec3(0.0, 0.0, 0.6);
  // A full symmetric positive definite added-mass matrix (general 6x6 link inertia).
  Mat6 A;
  A << 0.30, 0.02, -0.01, 0.005, 0.01, 0.00,   //
      0.02, 1.40, 0.03, -0.01, 0.00, 0.15,     //
      -0.01, 0.03, 1.30, 0.02, -0.14, 0.01,    //
      0.005, -0.01, 0.02, 0.02, 0.001, 0.002,  //
      0.01, 0.00, -0.14, 0.001, 0.05, 0.003,   //
      0.00, 0.15, 0.01, 0.002, 0.003, 0.06;
  b2.added_mass = A;
  d.links.push_back(b2);

  d.thrusters.push_back(thruster("body_surge", "body", {0.1, 0.0, 0.1}, Vec3::UnitX()));
  d.thrusters.push_back(thruster("body_oblique", "body", {0.9, 0.05, -0.1}, Vec3(0.2, 1.0, -0.5)));
  d.thrusters.push_back(thruster("arm_heave", "a1", {0.2, 0.0, 0.0}, Vec3::UnitZ()));
  return d;
}

namespace {

ThrusterDescription rotor(const std::string& name, const std::string& link, const Vec3& pos,
                          const Vec3& dir, double reaction_torque_m, int spin) {
  ThrusterDescription t = thruster(name, link, pos, dir);
  t.type = ActuatorType::kRotor;
  t.max_thrust_n = 20.0;
  t.reaction_torque_m = reaction_torque_m;
  t.spin = spin;
  return t;
}

ThrusterDescription torqueSource(const std::string& name, const std::string& link,
                                 const Vec3& dir, double max_torque_nm) {
  ThrusterDescription t;
  t.name = name;
  t.link = link;
  t.type = ActuatorType::kTorque;
  t.direction = dir;
  t.max_torque_nm = max_torque_nm;
  return t;
}

LinkDescription bodyOutOfFluid(const std::string& name, const std::string& parent, double length,
                               double radius, double mass) {
  LinkDescription l = cylinderLink(name, parent, length, radius, mass);
  l.hydrodynamic_model = HydrodynamicModel::kNone;
  return l;
}

}  // namespace

RobotDescription uvmsWithHull() {
  RobotDescription d;
  d.name = "uvms_hull";
  LinkDescription vehicle = cylinderLink("vehicle", "", 1.1, 0.3, 0.0);
  vehicle.mass_kg = 180.0;
  vehicle.hydrodynamic_model = HydrodynamicModel::kHull;
  vehicle.cb_m = Vec3(0.55, 0.0, 0.02);
  vehicle.cg_m = Vec3(0.56, 0.005, -0.03);
  vehicle.displaced_volume_m3 = 0.99 * vehicle.mass_kg / kRho;  // slightly heavy
  HullDescription hull;
  hull.origin_m = Vec3(0.55, 0.01, -0.02);
  hull.added_mass << 40.0, 1.0, -2.0, 0.2, 1.5, -0.5,  //
      1.0, 120.0, 3.0, -4.0, 0.3, 8.0,                 //
      -2.0, 3.0, 150.0, 0.5, -9.0, 0.4,                //
      0.2, -4.0, 0.5, 6.0, 0.1, 0.2,                   //
      1.5, 0.3, -9.0, 0.1, 18.0, 0.3,                  //
      -0.5, 8.0, 0.4, 0.2, 0.3, 16.0;
  // Dissipative but not symmetric: a positive diagonal plus a small skew-symmetric coupling.
  hull.linear_damping = Vec6(30.0, 60.0, 80.0, 5.0, 12.0, 10.0).asDiagonal();
  hull.linear_damping(1, 5) = 4.0;
  hull.linear_damping(5, 1) = -4.0;
  hull.linear_damping(2, 4) = -3.0;
  hull.linear_damping(4, 2) = 1.0;
  hull.quadratic_damping = Vec6(60.0, 180.0, 200.0, 4.0, 25.0, 20.0).asDiagonal();
  vehicle.hull = hull;
  d.links.push_back(vehicle);

  LinkDescription a1 = cylinderLink("arm1", "vehicle", 0.35, 0.05, neutralMass(0.35, 0.05));
  a1.joint.origin_m = Vec3(1.0, 0.1, -0.25);
  a1.joint.rpy_rad = Vec3(0.1, 0.7, -0.2);
  a1.joint.axis = Vec3(0.0, 0.0, 1.0);
  d.links.push_back(a1);
  LinkDescription a2 = cylinderLink("arm2", "arm1", 0.3, 0.04, 1.1 * neutralMass(0.3, 0.04));
  a2.joint.axis = Vec3(0.0, 1.0, 0.0);
  d.links.push_back(a2);
  LinkDescription grip = bodyOutOfFluid("gripper", "arm2", 0.12, 0.03, 0.4);
  grip.joint.axis = Vec3(1.0, 0.2, 0.0);
  d.links.push_back(grip);

  d.thrusters.push_back(thruster("surge", "vehicle", {0.1, 0.2, 0.0}, Vec3::UnitX()));
  d.thrusters.push_back(rotor("heave", "vehicle", {0.6, 0.0, 0.25}, Vec3(0.1, 0.0, 1.0), 0.02, -1));
  d.thrusters.push_back(torqueSource("roll_wheel", "vehicle", Vec3(1.0, 0.0, 0.1), 2.0));
  d.thrusters.push_back(rotor("arm_rotor", "arm2", {0.2, 0.0, 0.04}, Vec3::UnitY(), 0.03, 1));
  d.thrusters.push_back(torqueSource("arm_wheel", "arm1", Vec3(0.0, 1.0, 1.0), 0.5));
  return d;
}

RobotDescription spaceRobot() {
  RobotDescription d;
  d.name = "space_robot";
  d.fluid.density_kg_m3 = 0.0;
  d.fluid.gravity_m_s2 = 0.0;
  LinkDescription base = bodyOutOfFluid("base", "", 1.0, 0.5, 400.0);
  base.cg_m = Vec3(0.5, 0.02, -0.01);
  d.links.push_back(base);
  LinkDescription l1 = bodyOutOfFluid("left1", "base", 0.8, 0.05, 12.0);
  l1.joint.origin_m = Vec3(0.9, 0.5, 0.0);
  l1.joint.rpy_rad = Vec3(0.0, 0.0, 0.8);
  l1.joint.axis = Vec3::UnitZ();
  d.links.push_back(l1);
  LinkDescription l2 = bodyOutOfFluid("left2", "left1", 0.7, 0.04, 8.0);
  l2.joint.axis = Vec3::UnitY();
  d.links.push_back(l2);
  LinkDescription r1 = bodyOutOfFluid("right1", "base", 0.8, 0.05, 12.0);
  r1.joint.origin_m = Vec3(0.9, -0.5, 0.0);
  r1.joint.rpy_rad = Vec3(0.2, 0.0, -0.8);
  r1.joint.axis = Vec3::UnitZ();
  d.links.push_back(r1);
  LinkDescription r2 = bodyOutOfFluid("right2", "right1", 0.7, 0.04, 8.0);
  r2.joint.axis = Vec3(0.0, 1.0, 0.3);
  d.links.push_back(r2);
  d.thrusters.push_back(torqueSource("wheel_x", "base", Vec3::UnitX(), 0.2));
  d.thrusters.push_back(torqueSource("wheel_y", "base", Vec3::UnitY(), 0.2));
  d.thrusters.push_back(torqueSource("wheel_z", "base", Vec3::UnitZ(), 0.2));
  d.thrusters.push_back(torqueSource("wrist_wheel", "left2", Vec3(1.0, 1.0, 0.0), 0.05));
  return d;
}

RobotDescription aerialManipulator() {
  RobotDescription d;
  d.name = "aerial_manipulator";
  d.fluid.density_kg_m3 = 0.0;
  d.fluid.gravity_m_s2 = 9.81;
  LinkDescription body = bodyOutOfFluid("body", "", 0.5, 0.25, 2.0);
  body.cg_m = Vec3(0.25, 0.0, -0.02);
  d.links.push_back(body);
  LinkDescription a1 = bodyOutOfFluid("arm1", "body", 0.25, 0.015, 0.15);
  a1.joint.origin_m = Vec3(0.25, 0.0, -0.08);
  a1.joint.rpy_rad = Vec3(0.0, 1.2, 0.0);
  a1.joint.axis = Vec3::UnitY();
  d.links.push_back(a1);
  LinkDescription a2 = bodyOutOfFluid("arm2", "arm1", 0.2, 0.012, 0.1);
  a2.joint.axis = Vec3::UnitY();
  d.links.push_back(a2);
  const double arm = 0.22;
  const Vec3 centre(0.25, 0.0, 0.05);
  d.thrusters.push_back(rotor("rotor1", "body", centre + Vec3(arm, 0, 0), Vec3::UnitZ(), 0.016, 1));
  d.thrusters.push_back(rotor("rotor2", "body", centre + Vec3(0, arm, 0), Vec3::UnitZ(), 0.016, -1));
  d.thrusters.push_back(rotor("rotor3", "body", centre + Vec3(-arm, 0, 0), Vec3::UnitZ(), 0.016, 1));
  d.thrusters.push_back(rotor("rotor4", "body", centre + Vec3(0, -arm, 0), Vec3::UnitZ(), 0.016, -1));
  return d;
}

RobotDescription withBaseLink(RobotDescription d, const std::string& base_link) {
  d.base_link = base_link;
  d.name += "_base_" + base_link;
  return d;
}

RobotDescription withCurrent(RobotDescription d, const Vec3& current_world_m_s) {
  d.fluid.current_world_m_s = current_world_m_s;
  d.name += "_current";
  return d;
}

RobotDescription withLeverArm(RobotDescription d, CrossflowLeverArm lever_arm) {
  d.crossflow_lever_arm = lever_arm;
  return d;
}

namespace {
void zeroDrag(HydroCoefficients& h) {
  h.drag_surge = 0.0;
  h.drag_roll = 0.0;
  h.drag_crossflow = 0.0;
  h.drag_linear_crossflow = 0.0;
  h.linear_drag_surge = 0.0;
  h.linear_drag_roll = 0.0;
}
}  // namespace

RobotDescription withoutDrag(RobotDescription d) {
  zeroDrag(d.hydrodynamics);
  for (LinkDescription& l : d.links) {
    if (l.hydrodynamics) zeroDrag(*l.hydrodynamics);
    if (l.hull) {
      l.hull->linear_damping.setZero();
      l.hull->quadratic_damping.setZero();
    }
  }
  return d;
}

RobotDescription withoutAddedMass(RobotDescription d) {
  d.hydrodynamics.added_mass_coefficient = 0.0;
  for (LinkDescription& l : d.links) {
    if (l.hydrodynamics) l.hydrodynamics->added_mass_coefficient = 0.0;
    l.added_mass.reset();
    if (l.hull) l.hull->added_mass.setZero();
  }
  return d;
}

std::vector<RobotCase> allRobotCases() {
  const Vec3 current(0.3, -0.1, 0.05);
  return {
      {"Eelume", [] { return eelumeTable1(); }},
      {"EelumeCentreBase", [] { return withBaseLink(eelumeTable1(), "link5"); }},
      {"EelumeHeadBase", [] { return withBaseLink(eelumeTable1(), "link9"); }},
      {"EelumeCurrent", [current] { return withCurrent(eelumeTable1(), current); }},
      {"EelumeOffsets", [] { return withBaseLink(eelumeWithOffsets(), "link4"); }},
      {"EelumeNormalisedLever",
       [] { return withLeverArm(eelumeWithOffsets(), CrossflowLeverArm::kNormalised); }},
      {"Cylinder", [] { return singleCylinder(); }},
      {"CylinderCurrent", [current] { return withCurrent(singleCylinder(), current); }},
      {"Tree", [] { return branchedTree(); }},
      {"TreeArmBaseCurrent",
       [current] { return withCurrent(withBaseLink(branchedTree(), "a2"), current); }},
      {"Uvms", [] { return uvmsWithHull(); }},
      {"UvmsArmBaseCurrent",
       [current] { return withCurrent(withBaseLink(uvmsWithHull(), "arm2"), current); }},
      {"SpaceRobot", [] { return spaceRobot(); }},
      {"SpaceRobotArmBase", [] { return withBaseLink(spaceRobot(), "right2"); }},
      {"AerialManipulator", [] { return aerialManipulator(); }},
  };
}

std::vector<RobotCase> neutralRobotCases() {
  return {
      {"Eelume", [] { return eelumeTable1(); }},
      {"EelumeCentreBase", [] { return withBaseLink(eelumeTable1(), "link5"); }},
      {"Cylinder", [] { return singleCylinder(); }},
      {"Tree", [] { return branchedTree(); }},
      {"TreeArmBase", [] { return withBaseLink(branchedTree(), "b2"); }},
  };
}

VecX randomVector(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VecX v(n);
  for (int i = 0; i < n; ++i)
    v[i] = scale * u(rng);
  return v;
}

Configuration moderateConfiguration(const RobotModel& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Configuration c = Configuration::zero(model);
  c.p_world_base_m = randomVector(rng, 3, 2.0);
  c.q_world_base = Quat(rotationFromEulerZYX(Vec3(0.4 * u(rng), 0.35 * u(rng), 2.5 * u(rng))));
  c.joint_angles_rad = randomVector(rng, model.numJoints(), 0.5);
  return c;
}

Configuration randomConfiguration(const RobotModel& model, std::mt19937& rng,
                                  double joint_range_rad) {
  Configuration c = Configuration::zero(model);
  c.p_world_base_m = randomVector(rng, 3, 2.0);
  std::normal_distribution<double> n(0.0, 1.0);
  Vec4 q;
  do {
    for (int i = 0; i < 4; ++i)
      q[i] = n(rng);
  } while (q.norm() < 1e-3);
  q.normalize();
  c.q_world_base = Quat(q[0], q[1], q[2], q[3]);
  c.joint_angles_rad = randomVector(rng, model.numJoints(), joint_range_rad);
  return c;
}

VecX randomZeta(const RobotModel& model, std::mt19937& rng, double scale) {
  VecX z = randomVector(rng, model.numVelocities(), scale);
  z.segment<3>(3) *= 0.8;
  return z;
}

PlantState randomState(const RobotModel& model, std::mt19937& rng, double scale) {
  PlantState s = PlantState::zero(model);
  s.config = randomConfiguration(model, rng);
  s.zeta = randomZeta(model, rng, scale);
  return s;
}

::testing::AssertionResult matrixNearPredFormat(const char* a_expr, const char* e_expr,
                                                const char* tol_expr, const MatX& actual,
                                                const MatX& expected, double tol) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) {
    return ::testing::AssertionFailure()
           << a_expr << " is " << actual.rows() << "x" << actual.cols() << " but " << e_expr
           << " is " << expected.rows() << "x" << expected.cols();
  }
  const double scale = std::max(1.0, expected.size() ? expected.cwiseAbs().maxCoeff() : 0.0);
  const double err = actual.size() ? (actual - expected).cwiseAbs().maxCoeff() : 0.0;
  if (std::isfinite(err) && err <= tol * scale) return ::testing::AssertionSuccess();
  const Eigen::IOFormat fmt(Eigen::FullPrecision, 0, ", ", "\n", "  [", "]");
  std::ostringstream os;
  os << "max |" << a_expr << " - " << e_expr << "| = " << err << " > " << tol_expr << " (" << tol
     << ") * scale " << scale << " (relative error " << err / scale << ")\n"
     << a_expr << " =\n"
     << actual.format(fmt) << "\n"
     << e_expr << " =\n"
     << expected.format(fmt) << "\ndifference =\n"
     << (actual - expected).format(fmt);
  return ::testing::AssertionFailure() << os.str();
}

}  // namespace aiauv::test
