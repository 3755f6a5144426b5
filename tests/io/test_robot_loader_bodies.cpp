// The robot-file keys of the body models beyond the cylinder (hydrodynamic_model, hull) and of
// the actuators beyond thrusters (type rotor / torque): what they load into, and every error
// with its file, key path and line (docs/robot-format.md).
#include <string>

#include <gtest/gtest.h>

#include "aiauv/io/robot_loader.hpp"
#include "support/input_error_capture.hpp"

namespace aiauv {
namespace {

void expectRobotError(const std::string& text, const std::string& key_path, int line,
                      const std::string& message_part) {
  SCOPED_TRACE(text);
  test::expectInputErrorAt([&] { parseRobotModel(text, "robot.yaml"); }, "robot.yaml", key_path,
                           line, message_part);
}

#define EXPECT_ROBOT_ERROR(text, key_path, line, message_part) \
  do {                                                         \
    SCOPED_TRACE("robot error check");                         \
    expectRobotError(text, key_path, line, message_part);      \
  } while (0)

// A hull link (lines 3-11) and a cylinder arm link; `extra` goes into the hull link's map at
// line 12, `hull_extra` into the hull map at line 8.
std::string hullRobot(const std::string& extra = "", const std::string& hull_extra = "") {
  return "name: uvms\n"                                                      // 1
         "links:\n"                                                          // 2
         "  - name: vehicle\n"                                               // 3
         "    length_m: 1.0\n"                                               // 4
         "    radius_m: 0.3\n"                                               // 5
         "    mass_kg: 150\n"                                                // 6
         "    hull:\n"                                                       // 7
         + (hull_extra.empty() ? std::string("      origin_m: [0.5, 0, 0]\n") : hull_extra) +
         "      added_mass: [40, 120, 150, 6, 18, 16]\n"                     // 9
         "      linear_damping: [30, 60, 80, 5, 12, 10]\n"                   // 10
         "      quadratic_damping: [60, 180, 200, 4, 25, 20]\n"              // 11
         + (extra.empty() ? std::string("    hydrodynamic_model: hull\n") : extra) +
         "  - {name: arm, parent: vehicle, length_m: 0.4, radius_m: 0.05, mass_kg: 3,"
         " joint: {axis: [0, 0, 1]}}\n";                                     // 13
}

TEST(RobotLoaderBodies, HullLoadsIntoTheModel) {
  const RobotModel model = parseRobotModel(hullRobot(), "robot.yaml");
  const LinkModel& v = model.link(0);
  EXPECT_EQ(v.hydrodynamic_model, HydrodynamicModel::kHull);
  EXPECT_EQ(v.hull_damping.origin_m, Vec3(0.5, 0, 0));
  EXPECT_EQ(v.hull_damping.linear.diagonal(), (Vec6() << 30, 60, 80, 5, 12, 10).finished());
  EXPECT_TRUE(v.hull_damping.quadratic_diagonal);
  // M_A moved 0.5 m back along x: the sway/yaw and heave/pitch couplings appear.
  EXPECT_DOUBLE_EQ(v.added_mass(1, 1), 120.0);
  EXPECT_DOUBLE_EQ(v.added_mass(1, 5), 120.0 * 0.5);
  EXPECT_DOUBLE_EQ(v.added_mass(2, 4), -150.0 * 0.5);
  EXPECT_DOUBLE_EQ(v.added_mass(5, 5), 16.0 + 120.0 * 0.25);
  EXPECT_EQ(model.link(1).hydrodynamic_model, HydrodynamicModel::kCylinder);
  // Default volume: neutral, as for a cylinder.
  EXPECT_DOUBLE_EQ(v.displaced_volume_m3, 150.0 / 1000.0);
}

TEST(RobotLoaderBodies, FullMatricesAreAccepted) {
  const std::string hull = "      origin_m: [0, 0, 0]\n";
  std::string text = hullRobot("", hull);
  const std::string full =
      "      linear_damping: [[30, 0, 0, 0, 0, 0], [0, 60, 0, 0, 0, 4], [0, 0, 80, 0, 0, 0],"
      " [0, 0, 0, 5, 0, 0], [0, 0, 0, 0, 12, 0], [0, -4, 0, 0, 0, 10]]\n";
  text.replace(text.find("      linear_damping"), std::string("      linear_damping: [30, 60, 80, 5, 12, 10]\n").size(), full);
  const RobotModel model = parseRobotModel(text, "robot.yaml");
  EXPECT_EQ(model.link(0).hull_damping.linear(1, 5), 4.0);
  EXPECT_EQ(model.link(0).hull_damping.linear(5, 1), -4.0);
}

TEST(RobotLoaderBodies, HydrodynamicModelErrors) {
  EXPECT_ROBOT_ERROR(hullRobot("    hydrodynamic_model: hul\n"), "links[0].hydrodynamic_model", 12,
                     "did you mean 'hull'?");
  EXPECT_ROBOT_ERROR(hullRobot("    hydrodynamic_modle: hull\n"), "links[0].hydrodynamic_modle", 12,
                     "did you mean 'hydrodynamic_model'?");
  // A hull map without the model, and the model without a hull map.
  EXPECT_ROBOT_ERROR(hullRobot("    hydrodynamic_model: cylinder\n"), "links[0].hull", 7,
                     "needs hydrodynamic_model: hull");
  EXPECT_ROBOT_ERROR(R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30, hydrodynamic_model: hull}
)",
                     "links[0].hull", 3, "missing required key 'hull'");
  // Keys of the cylinder model on other models.
  EXPECT_ROBOT_ERROR(hullRobot("    hydrodynamic_model: hull\n    hydrodynamics: {drag_surge: 1}\n"),
                     "links[0].hydrodynamics", 13, "for hydrodynamic_model cylinder, not hull");
  EXPECT_ROBOT_ERROR(R"(name: r
links:
  - name: a
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    hydrodynamic_model: none
    added_mass: [[1, 0, 0, 0, 0, 0], [0, 1, 0, 0, 0, 0], [0, 0, 1, 0, 0, 0], [0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 1, 0], [0, 0, 0, 0, 0, 1]]
)",
                     "links[0].added_mass", 8, "has no added mass");
  EXPECT_ROBOT_ERROR(R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30, hydrodynamic_model: none, displaced_volume_m3: 0.03}
)",
                     "links[0].displaced_volume_m3", 3, "displaces no fluid");
  EXPECT_ROBOT_ERROR(R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30, hydrodynamic_model: none, hydrodynamics: {}}
)",
                     "links[0].hydrodynamics", 3, "not none");
}

TEST(RobotLoaderBodies, HullKeyErrors) {
  EXPECT_ROBOT_ERROR(hullRobot("", "      orign_m: [0.5, 0, 0]\n"), "links[0].hull.orign_m", 8,
                     "did you mean 'origin_m'?");
  EXPECT_ROBOT_ERROR(hullRobot("", "      origin_m: [0.5, 0]\n"), "links[0].hull.origin_m", 8,
                     "expected 3 values, got 2");
  EXPECT_ROBOT_ERROR(hullRobot("", "      origin_m: [5e3, 0, 0]\n"), "links[0].hull.origin_m[0]", 8,
                     "outside the plausible range");
  // A missing added mass (replace line 9 by a comment).
  std::string text = hullRobot();
  text.replace(text.find("      added_mass"), std::string("      added_mass: [40, 120, 150, 6, 18, 16]").size(),
               "      # no added mass");
  // Reported at the line of the map that should hold it (its first key).
  EXPECT_ROBOT_ERROR(text, "links[0].hull.added_mass", 8, "missing required key 'added_mass'");
}

// Replaces the hull line starting with `key` (indented 6) by `line`.
std::string withHullLine(const std::string& key, const std::string& line) {
  std::string text = hullRobot();
  const std::size_t at = text.find("      " + key + ":");
  const std::size_t end = text.find('\n', at);
  return text.replace(at, end - at, line);
}

TEST(RobotLoaderBodies, HullMatrixErrors) {
  EXPECT_ROBOT_ERROR(withHullLine("added_mass", "      added_mass: [40, 120, -150, 6, 18, 16]"),
                     "links[0].hull.added_mass[2]", 9, "must be >= 0");
  EXPECT_ROBOT_ERROR(withHullLine("added_mass", "      added_mass: [40, 120, 150, 6, 18]"),
                     "links[0].hull.added_mass", 9, "expected 6 numbers (the diagonal) or a 6x6");
  EXPECT_ROBOT_ERROR(withHullLine("added_mass", "      added_mass: 40"), "links[0].hull.added_mass", 9,
                     "expected 6 numbers (the diagonal) or a 6x6");
  EXPECT_ROBOT_ERROR(
      withHullLine("added_mass",
                   "      added_mass: [[1, 2, 0, 0, 0, 0], [0, 1, 0, 0, 0, 0], [0, 0, 1, 0, 0, 0],"
                   " [0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 1, 0], [0, 0, 0, 0, 0, 1]]"),
      "links[0].hull.added_mass", 9, "must be symmetric");
  EXPECT_ROBOT_ERROR(
      withHullLine("added_mass",
                   "      added_mass: [[1, 2, 0, 0, 0, 0], [2, 1, 0, 0, 0, 0], [0, 0, 1, 0, 0, 0],"
                   " [0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 1, 0], [0, 0, 0, 0, 0, 1]]"),
      "links[0].hull.added_mass", 9, "must be positive semi-definite");
  EXPECT_ROBOT_ERROR(
      withHullLine("added_mass",
                   "      added_mass: [[1, 0, 0, 0, 0, 0], [0, 1, 0, 0, 0, 0], [0, 0, 1, 0, 0, 0],"
                   " [0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 1, 0], [0, 0, 0, 0, 1]]"),
      "links[0].hull.added_mass[5]", 9, "expected 6 values, got 5");
  EXPECT_ROBOT_ERROR(withHullLine("linear_damping", "      linear_damping: [30, -60, 80, 5, 12, 10]"),
                     "links[0].hull.linear_damping[1]", 10, "must be >= 0");
  EXPECT_ROBOT_ERROR(withHullLine("linear_damping", "      linear_damping: [30, 60, 80, 5, 12, 1e13]"),
                     "links[0].hull.linear_damping[5]", 10, "outside the plausible range");
  EXPECT_ROBOT_ERROR(withHullLine("linear_damping", "      linear_damping: [30, 60, 80, 5, 12, .nan]"),
                     "links[0].hull.linear_damping[5]", 10, "");
  // A skew coupling larger than the diagonal makes the symmetric part indefinite? No: the
  // symmetric part of a skew matrix is 0. A symmetric coupling larger than the diagonal does.
  EXPECT_ROBOT_ERROR(
      withHullLine("quadratic_damping",
                   "      quadratic_damping: [[1, 0, 0, 0, 0, 0], [0, 1, 0, 0, 0, 3], [0, 0, 1, 0, 0, 0],"
                   " [0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 1, 0], [0, 3, 0, 0, 0, 1]]"),
      "links[0].hull.quadratic_damping", 11, "must be dissipative");
  // The skew-symmetric coupling alone is accepted (it does no work).
  EXPECT_NO_THROW(parseRobotModel(
      withHullLine("linear_damping",
                   "      linear_damping: [[1, 0, 0, 0, 0, 0], [0, 1, 0, 0, 0, 3], [0, 0, 1, 0, 0, 0],"
                   " [0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 1, 0], [0, -3, 0, 0, 0, 1]]"),
      "robot.yaml"));
}

TEST(RobotLoaderBodies, DensityZeroIsAFluidFreeRobot) {
  const RobotModel model = parseRobotModel(R"(name: space
fluid: {density_kg_m3: 0, gravity_m_s2: 0}
links:
  - {name: base, length_m: 1, radius_m: 0.5, mass_kg: 300, hydrodynamic_model: none}
  - {name: arm, parent: base, length_m: 0.8, radius_m: 0.05, mass_kg: 10, joint: {axis: [0, 0, 1]}}
)",
                                           "robot.yaml");
  EXPECT_EQ(model.fluid().density_kg_m3, 0.0);
  EXPECT_EQ(model.link(0).displaced_volume_m3, 0.0);
  EXPECT_TRUE(model.link(0).added_mass.isZero(0.0));
  // A cylinder link in a fluid of density 0 has no added mass and no volume either.
  EXPECT_EQ(model.link(1).displaced_volume_m3, 0.0);
  EXPECT_TRUE(model.link(1).added_mass.isZero(0.0));
  EXPECT_ROBOT_ERROR(R"(name: r
fluid: {density_kg_m3: -1}
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
)",
                     "fluid.density_kg_m3", 2, "must not be negative");
}

std::string actuatorRobot(const std::string& entry) {
  return "name: r\n"
         "links:\n"
         "  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}\n"
         "thrusters:\n"
         "  - " + entry + "\n";  // line 5
}

TEST(RobotLoaderBodies, ActuatorTypesLoadIntoTheModel) {
  const RobotModel model = parseRobotModel(R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
thrusters:
  - {name: t, link: a, position_m: [0.5, 0, 0], direction: [1, 0, 0]}
  - {name: r1, type: rotor, link: a, position_m: [0.2, 0, 0], direction: [0, 0, 2], max_thrust_n: 15, reaction_torque_m: 0.016}
  - {name: r2, type: rotor, link: a, position_m: [0.8, 0, 0], direction: [0, 0, 1], reaction_torque_m: 0.02, spin: -1}
  - {name: w, type: torque, link: a, direction: [0, 3, 0], max_torque_nm: 0.2}
)",
                                           "robot.yaml");
  ASSERT_EQ(model.numThrusters(), 4);
  EXPECT_EQ(model.thruster(0).type, ActuatorType::kThruster);
  EXPECT_TRUE(model.thruster(0).moment_per_input.isZero(0.0));
  EXPECT_EQ(model.thruster(0).inputLimit(), 100.0);
  EXPECT_STREQ(model.thruster(0).inputUnit(), "N");
  EXPECT_EQ(model.thruster(1).type, ActuatorType::kRotor);
  EXPECT_EQ(model.thruster(1).moment_per_input, Vec3(0, 0, -0.016));  // spin +1 (default)
  EXPECT_EQ(model.thruster(1).inputLimit(), 15.0);
  EXPECT_EQ(model.thruster(2).moment_per_input, Vec3(0, 0, 0.02));  // spin -1
  EXPECT_EQ(model.thruster(3).type, ActuatorType::kTorque);
  EXPECT_EQ(model.thruster(3).moment_per_input, Vec3(0, 1, 0));
  EXPECT_EQ(model.thruster(3).inputLimit(), 0.2);
  EXPECT_EQ(model.thruster(3).max_thrust_n, 0.0);
  EXPECT_STREQ(model.thruster(3).inputUnit(), "N m");
  EXPECT_STREQ(actuatorTypeName(model.thruster(3).type), "torque");
}

TEST(RobotLoaderBodies, ActuatorErrors) {
  EXPECT_ROBOT_ERROR(actuatorRobot("{type: rotr, link: a, position_m: [0, 0, 0], direction: [0, 0, 1]}"),
                     "thrusters[0].type", 5, "did you mean 'rotor'?");
  EXPECT_ROBOT_ERROR(actuatorRobot("{type: rotor, link: a, position_m: [0, 0, 0], direction: [0, 0, 1], reaction_torque: 0.01}"),
                     "thrusters[0].reaction_torque", 5, "did you mean 'reaction_torque_m'?");
  EXPECT_ROBOT_ERROR(actuatorRobot("{type: rotor, link: a, position_m: [0, 0, 0], direction: [0, 0, 1], reaction_torque_m: -0.01}"),
                     "thrusters[0].reaction_torque_m", 5, "must not be negative");
  EXPECT_ROBOT_ERROR(actuatorRobot("{type: rotor, link: a, position_m: [0, 0, 0], direction: [0, 0, 1], reaction_torque_m: 20}"),
                     "thrusters[0].reaction_torque_m", 5, "outside the plausible range");
  EXPECT_ROBOT_ERROR(actuatorRobot("{type: rotor, link: a, position_m: [0, 0, 0], direction: [0, 0, 1], spin: 0}"),
                     "thrusters[0].spin", 5, "expected +1 or -1");
  EXPECT_ROBOT_ERROR(actuatorRobot("{type: rotor, link: a, position_m: [0, 0, 0], direction: [0, 0, 1], spin: cw}"),
                     "thrusters[0].spin", 5, "expected an integer");
  EXPECT_ROBOT_ERROR(actuatorRobot("{type: rotor, link: a, direction: [0, 0, 1]}"),
                     "thrusters[0].position_m", 5, "missing required key 'position_m'");
  // Keys of other types.
  EXPECT_ROBOT_ERROR(actuatorRobot("{link: a, position_m: [0, 0, 0], direction: [0, 0, 1], spin: 1}"),
                     "thrusters[0].spin", 5, "is for type rotor, not thruster");
  EXPECT_ROBOT_ERROR(actuatorRobot("{link: a, position_m: [0, 0, 0], direction: [0, 0, 1], reaction_torque_m: 0.01}"),
                     "thrusters[0].reaction_torque_m", 5, "is for type rotor, not thruster");
  EXPECT_ROBOT_ERROR(actuatorRobot("{link: a, position_m: [0, 0, 0], direction: [0, 0, 1], max_torque_nm: 1}"),
                     "thrusters[0].max_torque_nm", 5, "is for type torque");
  EXPECT_ROBOT_ERROR(actuatorRobot("{type: torque, link: a, position_m: [0, 0, 0], direction: [0, 0, 1], max_torque_nm: 1}"),
                     "thrusters[0].position_m", 5, "not torque");
  EXPECT_ROBOT_ERROR(actuatorRobot("{type: torque, link: a, direction: [0, 0, 1], max_thrust_n: 1, max_torque_nm: 1}"),
                     "thrusters[0].max_thrust_n", 5, "a torque source: max_torque_nm");
  EXPECT_ROBOT_ERROR(actuatorRobot("{type: torque, link: a, direction: [0, 0, 1]}"),
                     "thrusters[0].max_torque_nm", 5, "missing required key 'max_torque_nm'");
  EXPECT_ROBOT_ERROR(actuatorRobot("{type: torque, link: a, direction: [0, 0, 1], max_torque_nm: 0}"),
                     "thrusters[0].max_torque_nm", 5, "must be positive");
  EXPECT_ROBOT_ERROR(actuatorRobot("{type: torque, link: a, direction: [0, 0, 1], max_torque_nm: 1e10}"),
                     "thrusters[0].max_torque_nm", 5, "outside the plausible range");
  EXPECT_ROBOT_ERROR(actuatorRobot("{type: torque, link: a, direction: [0, 0, 0], max_torque_nm: 1}"),
                     "thrusters[0].direction", 5, "must not be the zero vector");
  EXPECT_ROBOT_ERROR(actuatorRobot("{type: torque, link: b, direction: [0, 0, 1], max_torque_nm: 1}"),
                     "thrusters[0].link", 5, "unknown link 'b'");
}

// The description-level checks of RobotModel, for descriptions built in code.
TEST(RobotModelBodies, DescriptionErrorsNameTheKey) {
  RobotDescription d;
  d.name = "r";
  LinkDescription l;
  l.name = "a";
  l.length_m = 1.0;
  l.radius_m = 0.1;
  l.mass_kg = 30.0;
  l.hydrodynamic_model = HydrodynamicModel::kHull;
  d.links.push_back(l);
  try {
    RobotModel{d};
    ADD_FAILURE() << "no ModelError";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.keyPath(), "links[0].hull");
  }
  d.links[0].hydrodynamic_model = HydrodynamicModel::kNone;
  d.links[0].displaced_volume_m3 = 0.01;
  EXPECT_THROW(RobotModel{d}, ModelError);
  d.links[0].displaced_volume_m3.reset();
  ThrusterDescription t;
  t.link = "a";
  t.name = "w";
  t.type = ActuatorType::kTorque;
  d.thrusters.push_back(t);
  EXPECT_THROW(RobotModel{d}, ModelError);  // no max_torque_nm
  d.thrusters[0].max_torque_nm = 1.0;
  EXPECT_NO_THROW(RobotModel{d});
  d.thrusters[0].type = ActuatorType::kRotor;
  d.thrusters[0].spin = 2;
  EXPECT_THROW(RobotModel{d}, ModelError);
}

}  // namespace
}  // namespace aiauv
