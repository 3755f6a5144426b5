// The robot and state loaders: every kind of invalid input is reported with the right file,
// key path and line, and the paper's robots load as Tables 1-3 describe them.
#include <cmath>
#include <functional>
#include <utility>
#include <vector>
#include <string>

#include <gtest/gtest.h>

#include "aiauv/io/robot_loader.hpp"
#include "aiauv/io/state_loader.hpp"
#include "aiauv/math/rotation.hpp"
#include "support/input_error_capture.hpp"
#include "support/test_robots.hpp"

namespace aiauv {
namespace {

const std::string kSourceDir = AIAUV_SOURCE_DIR;
const std::string kTable1 = kSourceDir + "/configs/robots/eelume_table1.yaml";
const std::string kTable3 = kSourceDir + "/configs/robots/eelume_table3.yaml";

/// Parses `text` as a robot file "robot.yaml" and checks the InputError it must raise.
void expectRobotError(const std::string& text, const std::string& key_path, int line,
                      const std::string& message_part) {
  SCOPED_TRACE(text);
  test::expectInputErrorAt([&] { parseRobotDescription(text, "robot.yaml"); }, "robot.yaml",
                           key_path, line, message_part);
}

// ---- valid minimal inputs --------------------------------------------------------------

TEST(RobotLoader, MinimalRobotGetsDefaults) {
  const RobotDescription d = parseRobotDescription(R"(name: two
links:
  - name: a
    length_m: 1.0
    radius_m: 0.1
    mass_kg: 31.4
  - name: b
    parent: a
    length_m: 0.5
    radius_m: 0.1
    mass_kg: 15.7
    joint: {axis: [0, 0, 2]}
)",
                                                   "robot.yaml");
  EXPECT_EQ(d.name, "two");
  ASSERT_EQ(d.links.size(), 2u);
  EXPECT_EQ(d.links[0].parent, "");
  EXPECT_EQ(d.links[1].parent, "a");
  EXPECT_EQ(d.links[1].joint.name, "joint1");
  EXPECT_EQ(d.links[1].joint.axis, Vec3(0, 0, 2));  // normalised by RobotModel, not here
  EXPECT_FALSE(d.links[1].joint.origin_m.has_value());
  EXPECT_FALSE(d.links[1].joint.torque_limit_nm.has_value());
  EXPECT_FALSE(d.links[0].cg_m.has_value());
  EXPECT_FALSE(d.links[0].displaced_volume_m3.has_value());
  EXPECT_FALSE(d.links[0].hydrodynamics.has_value());
  EXPECT_EQ(d.base_link, "");
  EXPECT_TRUE(d.thrusters.empty());
  EXPECT_EQ(d.fluid.density_kg_m3, 1000.0);
  EXPECT_EQ(d.fluid.gravity_m_s2, 9.81);
  EXPECT_EQ(d.crossflow_points, 10);
  EXPECT_EQ(d.crossflow_lever_arm, CrossflowLeverArm::kPhysical);
  EXPECT_EQ(d.hydrodynamics.drag_crossflow, 0.5);
}

TEST(RobotLoader, ReadsEveryOptionalKey) {
  const RobotDescription d = parseRobotDescription(R"(name: full
fluid: {density_kg_m3: 1025, gravity_m_s2: 9.8, current_m_s: [0.1, -0.2, 0]}
hydrodynamics: {drag_surge: 0.3, linear_drag_roll: 0.05}
crossflow: {points: 20, lever_arm: normalised}
base_link: 2
links:
  - name: a
    length_m: 1.0
    radius_m: 0.1
    mass_kg: 31.4
    cg_m: [0.5, 0, -0.01]
    cb_m: [0.5, 0, 0.01]
    displaced_volume_m3: 0.03
    hydrodynamics: {drag_roll: 0.4}
  - name: b
    parent: 1
    length_m: 0.5
    radius_m: 0.1
    mass_kg: 15.7
    rigid_body_inertia:
      - [2, 0, 0, 0, 0, 0]
      - [0, 2, 0, 0, 0, 0]
      - [0, 0, 2, 0, 0, 0]
      - [0, 0, 0, 1, 0, 0]
      - [0, 0, 0, 0, 1, 0]
      - [0, 0, 0, 0, 0, 1]
    added_mass:
      - [1, 0, 0, 0, 0, 0]
      - [0, 1, 0, 0, 0, 0]
      - [0, 0, 1, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 1, 0]
      - [0, 0, 0, 0, 0, 1]
    joint:
      name: elbow
      axis: [0, 1, 0]
      origin_m: [0.9, 0, 0]
      rpy_rad: [0, 0, 0.1]
      torque_limit_nm: 50
thrusters:
  - {link: b, position_m: [0.2, 0, 0], direction: [0, 0, 1]}
  - {name: aft, link: 1, position_m: [0, 0, 0], direction: [1, 0, 0], max_thrust_n: 40}
)",
                                                   "robot.yaml");
  EXPECT_EQ(d.fluid.density_kg_m3, 1025.0);
  EXPECT_EQ(d.fluid.current_world_m_s, Vec3(0.1, -0.2, 0));
  EXPECT_EQ(d.hydrodynamics.drag_surge, 0.3);
  EXPECT_EQ(d.hydrodynamics.linear_drag_roll, 0.05);
  EXPECT_EQ(d.hydrodynamics.drag_crossflow, 0.5);  // untouched default
  EXPECT_EQ(d.crossflow_points, 20);
  EXPECT_EQ(d.crossflow_lever_arm, CrossflowLeverArm::kNormalised);
  EXPECT_EQ(d.base_link, "b");
  const LinkDescription& a = d.links[0];
  EXPECT_EQ(*a.cg_m, Vec3(0.5, 0, -0.01));
  EXPECT_EQ(*a.cb_m, Vec3(0.5, 0, 0.01));
  EXPECT_EQ(*a.displaced_volume_m3, 0.03);
  // A partial per-link map: drag_roll from the link, everything else robot-wide.
  ASSERT_TRUE(a.hydrodynamics.has_value());
  EXPECT_EQ(a.hydrodynamics->drag_roll, 0.4);
  EXPECT_EQ(a.hydrodynamics->drag_surge, 0.3);
  EXPECT_EQ(a.hydrodynamics->linear_drag_roll, 0.05);
  EXPECT_EQ(a.hydrodynamics->added_mass_coefficient, 1.0);
  const LinkDescription& b = d.links[1];
  EXPECT_EQ(b.parent, "a");
  EXPECT_EQ((*b.rigid_body_inertia)(0, 0), 2.0);
  EXPECT_EQ((*b.added_mass)(3, 3), 0.0);
  EXPECT_EQ(b.joint.name, "elbow");
  EXPECT_EQ(*b.joint.origin_m, Vec3(0.9, 0, 0));
  EXPECT_EQ(b.joint.rpy_rad, Vec3(0, 0, 0.1));
  EXPECT_EQ(*b.joint.torque_limit_nm, 50.0);
  ASSERT_EQ(d.thrusters.size(), 2u);
  EXPECT_EQ(d.thrusters[0].name, "thruster1");
  EXPECT_EQ(d.thrusters[0].max_thrust_n, 100.0);
  EXPECT_EQ(d.thrusters[1].name, "aft");
  EXPECT_EQ(d.thrusters[1].link, "a");
  EXPECT_EQ(d.thrusters[1].max_thrust_n, 40.0);
  EXPECT_NO_THROW(RobotModel{d});
}

// ---- every kind of bad input, one row each ------------------------------------------------

/// One bad robot file: what is wrong (the case's name), the file, and the key path, line and
/// part of the message of the InputError it must raise.
struct RobotErrorCase {
  const char* name;
  std::string yaml;
  std::string key_path;
  int line;
  std::string message_part;
};

/// A robot of one link with the given length, radius and mass (as written in YAML).
std::string oneLink(const std::string& length, const std::string& radius, const std::string& mass) {
  return "name: r\nlinks:\n  - name: a\n    length_m: " + length + "\n    radius_m: " + radius +
         "\n    mass_kg: " + mass + "\n";
}

const RobotErrorCase kRobotErrorCases[] = {
    {"MissingRequiredKeyIsReportedAtTheParentMap_1",
     R"(name: r
links:
  - name: a
    length_m: 1.0
    radius_m: 0.1
)",
     "links[0].mass_kg", 3, "missing required key 'mass_kg'"},
    {"MissingRequiredKeyIsReportedAtTheParentMap_2",
     R"(links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
)",
     "name", 1, "missing required key 'name'"},
    {"MissingRequiredKeyIsReportedAtTheParentMap_3",
     "name: r\n",
     "links", 1, "missing required key 'links'"},
    {"UnknownKeySuggestsTheClosestKnownKey_1",
     R"(name: r
links:
  - name: a
    length_m: 1.0
    radius_m: 0.1
    mass: 30
)",
     "links[0].mass", 6, "unknown key 'mass'; did you mean 'mass_kg'?"},
    {"UnknownKeySuggestsTheClosestKnownKey_2",
     R"(name: r
links:
  - name: a
    lenght_m: 1.0
)",
     "links[0].lenght_m", 4, "did you mean 'length_m'?"},
    {"UnknownKeySuggestsTheClosestKnownKey_3",
     R"(name: r
fluid: {density: 1000}
links: []
)",
     "fluid.density", 2, "did you mean 'density_kg_m3'?"},
    // Nothing close: the allowed keys are listed instead.
    {"UnknownKeySuggestsTheClosestKnownKey_4",
     R"(name: r
colour: red
)",
     "colour", 2, "allowed keys are 'name', 'fluid'"},
    {"WrongTypeIsReported_1",
     R"(name: r
links:
  - name: a
    length_m: long
    radius_m: 0.1
    mass_kg: 30
)",
     "links[0].length_m", 4, "expected a number, got 'long'"},
    {"WrongTypeIsReported_2",
     R"(name: r
links:
  - name: a
    length_m: "1.0"
    radius_m: 0.1
    mass_kg: 30
)",
     "links[0].length_m", 4, "expected a number, got the quoted string \"1.0\""},
    {"WrongTypeIsReported_3",
     R"(name: r
crossflow: {points: 2.5}
links: []
)",
     "crossflow.points", 2, "expected an integer, got '2.5'"},
    {"WrongTypeIsReported_4",
     R"(name: r
links: {name: a}
)",
     "links", 2, "expected a list of links, got a map"},
    {"WrongTypeIsReported_5",
     R"(name: [r]
links: []
)",
     "name", 1, "expected a string, got a list of 1 value"},
    {"WrongVectorLengthIsReported_1",
     R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
  - name: b
    parent: a
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    joint:
      axis: [0, 1]
)",
     "links[1].joint.axis", 10, "expected 3 values, got 2"},
    {"WrongVectorLengthIsReported_2",
     R"(name: r
links:
  - name: a
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    cg_m: [0.5, 0, 0, 0]
)",
     "links[0].cg_m", 7, "expected 3 values, got 4"},
    {"WrongVectorLengthIsReported_3",
     R"(name: r
links:
  - name: a
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    cg_m: [0.5, x, 0]
)",
     "links[0].cg_m[1]", 7, "expected a number, got 'x'"},
    {"WrongMatrixShapeAndAsymmetricInertiaAreReported_1",
     R"(name: r
links:
  - name: a
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    added_mass:
      - [1, 0, 0, 0, 0, 0]
      - [0, 1, 0, 0, 0, 0]
)",
     "links[0].added_mass", 8, "expected 6 rows, got 2"},
    {"WrongMatrixShapeAndAsymmetricInertiaAreReported_2",
     R"(name: r
links:
  - name: a
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    added_mass:
      - [1, 0, 0, 0, 0, 0]
      - [0, 1, 0, 0, 0, 0]
      - [0, 0, 1, 0, 0, 0]
      - [0, 0, 0, 1, 0]
      - [0, 0, 0, 0, 1, 0]
      - [0, 0, 0, 0, 0, 1]
)",
     "links[0].added_mass[3]", 11, "expected 6 values, got 5"},
    {"WrongMatrixShapeAndAsymmetricInertiaAreReported_3",
     R"(name: r
links:
  - name: a
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    rigid_body_inertia:
      - [30, 0, 0, 0, 0, 1]
      - [0, 30, 0, 0, 0, 0]
      - [0, 0, 30, 0, 0, 0]
      - [0, 0, 0, 1, 0, 0]
      - [0, 0, 0, 0, 1, 0]
      - [0, 0, 0, 0, 0, 1]
)",
     "links[0].rigid_body_inertia", 8, "must be symmetric"},
    {"WrongMatrixShapeAndAsymmetricInertiaAreReported_4",
     R"(name: r
links:
  - name: a
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    rigid_body_inertia:
      - [30, 0, 0, 0, 0, 0]
      - [0, 30, 0, 0, 0, 0]
      - [0, 0, 30, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 1, 0]
      - [0, 0, 0, 0, 0, 1]
)",
     "links[0].rigid_body_inertia", 8, "must be positive definite"},
    {"NonPositiveMassLengthRadiusAreReported_1", oneLink("1", "0.1", "0"), "links[0].mass_kg", 6,
     "must be positive"},
    {"NonPositiveMassLengthRadiusAreReported_2", oneLink("1", "0.1", "-3"), "links[0].mass_kg", 6,
     "must be positive, got -3"},
    {"NonPositiveMassLengthRadiusAreReported_3", oneLink("-1", "0.1", "30"), "links[0].length_m", 4,
     "must be positive"},
    {"NonPositiveMassLengthRadiusAreReported_4", oneLink("1", "0", "30"), "links[0].radius_m", 5,
     "must be positive"},
    {"NegativeVolumeIsReported",
     R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30, displaced_volume_m3: -0.01}
)",
     "links[0].displaced_volume_m3", 3, "must not be negative"},
    {"NegativeHydrodynamicCoefficientIsReported",
     R"(name: r
links:
  - name: a
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    hydrodynamics:
      drag_crossflow: -0.5
)",
     "links[0].hydrodynamics.drag_crossflow", 8, "must not be negative"},
    {"ZeroJointAxisIsReported",
     R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
  - name: b
    parent: a
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    joint: {axis: [0, 0, 0]}
)",
     "links[1].joint.axis", 9, "must not be the zero vector"},
    {"ZeroThrusterDirectionIsReported",
     R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
thrusters:
  - name: t
    link: a
    position_m: [0.5, 0, 0]
    direction: [0, 0.0, 0]
)",
     "thrusters[0].direction", 8, "must not be the zero vector"},
    {"NonPositiveThrustLimitIsReported",
     R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
thrusters:
  - {link: a, position_m: [0.5, 0, 0], direction: [1, 0, 0], max_thrust_n: 0}
)",
     "thrusters[0].max_thrust_n", 5, "must be positive"},
    {"NonPositiveTorqueLimitIsReported",
     R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
  - name: b
    parent: a
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    joint:
      axis: [0, 0, 1]
      torque_limit_nm: -5
)",
     "links[1].joint.torque_limit_nm", 11, "must be positive"},
    {"TooFewCrossflowPointsAreReported",
     R"(name: r
crossflow:
  points: 1
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
)",
     "crossflow.points", 3, "must be at least 2, got 1"},
    {"UnknownLeverArmIsReported",
     R"(name: r
crossflow:
  lever_arm: normalized
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
)",
     "crossflow.lever_arm", 3, "expected one of 'physical', 'normalised', got 'normalized'; did you mean "
                     "'normalised'?"},
    {"DuplicateLinkNameIsReported",
     R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
  - name: a
    parent: 1
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    joint: {axis: [0, 0, 1]}
)",
     "links[1].name", 4, "duplicate link name 'a' (first used at line 3)"},
    {"DuplicateJointNameIsReported_1",
     R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
  - {name: b, parent: a, length_m: 1, radius_m: 0.1, mass_kg: 30, joint: {name: j, axis: [0, 0, 1]}}
  - name: c
    parent: b
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    joint:
      name: j
      axis: [0, 1, 0]
)",
     "links[2].joint.name", 11, "duplicate joint name 'j' (first used at line 4)"},
    // An explicit name that collides with a default one ("joint1" of the first joint).
    {"DuplicateJointNameIsReported_2",
     R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
  - {name: b, parent: a, length_m: 1, radius_m: 0.1, mass_kg: 30, joint: {axis: [0, 0, 1]}}
  - {name: c, parent: b, length_m: 1, radius_m: 0.1, mass_kg: 30, joint: {name: joint1, axis: [0, 1, 0]}}
)",
     "links[2].joint.name", 5, "duplicate joint name 'joint1'"},
    {"DuplicateThrusterNameIsReported",
     R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
thrusters:
  - {name: t, link: a, position_m: [0.1, 0, 0], direction: [1, 0, 0]}
  - {name: t, link: a, position_m: [0.9, 0, 0], direction: [1, 0, 0]}
)",
     "thrusters[1].name", 6, "duplicate thruster name 't' (first used at line 5)"},
    {"UnknownParentIsReportedWithSuggestion_1",
     R"(name: r
links:
  - {name: link1, length_m: 1, radius_m: 0.1, mass_kg: 30}
  - name: link2
    parent: lnk1
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    joint: {axis: [0, 0, 1]}
)",
     "links[1].parent", 5, "unknown link 'lnk1'; did you mean 'link1'?"},
    {"UnknownParentIsReportedWithSuggestion_2",
     R"(name: r
links:
  - {name: link1, length_m: 1, radius_m: 0.1, mass_kg: 30}
  - {name: link2, parent: 3, length_m: 1, radius_m: 0.1, mass_kg: 30, joint: {axis: [0, 0, 1]}}
)",
     "links[1].parent", 4, "link number 3 is out of range: there are 2 links"},
    {"LinkThatIsItsOwnParentIsReported",
     R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
  - name: b
    parent: b
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    joint: {axis: [0, 0, 1]}
)",
     "links[1].parent", 5, "a link cannot be its own parent"},
    // a is the root; b and c are each other's parents.
    {"ParentLoopIsReportedAtAParentKeyOnTheLoop",
     R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
  - name: b
    parent: c
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    joint: {axis: [0, 0, 1]}
  - name: c
    parent: b
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    joint: {axis: [0, 0, 1]}
)",
     "links[1].parent", 5, "the parent references form a loop: b -> c -> b"},
    {"NoRootIsReported",
     R"(name: r
links:
  - {name: a, parent: b, length_m: 1, radius_m: 0.1, mass_kg: 30, joint: {axis: [0, 0, 1]}}
  - {name: b, parent: a, length_m: 1, radius_m: 0.1, mass_kg: 30, joint: {axis: [0, 0, 1]}}
)",
     "links", 3, "no root link"},
    {"MoreThanOneRootIsReported",
     R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
  - {name: b, parent: a, length_m: 1, radius_m: 0.1, mass_kg: 30, joint: {axis: [0, 0, 1]}}
  - name: c
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
)",
     "links[2]", 5, "more than one root link: 'a' (line 3) and 'c'"},
    {"RootWithJointIsReported",
     R"(name: r
links:
  - name: a
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    joint: {axis: [0, 0, 1]}
)",
     "links[0].joint", 7, "the root link (no 'parent') has no joint"},
    {"NonRootWithoutJointIsReported",
     R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
  - name: b
    parent: a
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
)",
     "links[1].joint", 4, "missing required key 'joint'"},
    {"ThrusterOnUnknownLinkIsReported",
     R"(name: r
links:
  - {name: body, length_m: 1, radius_m: 0.1, mass_kg: 30}
thrusters:
  - name: t
    link: bdy
    position_m: [0.5, 0, 0]
    direction: [1, 0, 0]
)",
     "thrusters[0].link", 6, "unknown link 'bdy'; did you mean 'body'?"},
    {"UnknownBaseLinkIsReported",
     R"(name: r
base_link: centre
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
)",
     "base_link", 2, "unknown link 'centre'"},
    {"EmptyLinksListIsReported",
     "name: r\nlinks: []\n",
     "links", 2, "must list at least one link"},
    {"YamlSyntaxErrorCarriesItsLine",
     "name: r\nlinks:\n  - {name: a, length_m: [1, 2}\n",
     "", 3, "YAML syntax error"},
    {"DuplicateYamlKeyIsReported",
     R"(name: r
links:
  - name: a
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    mass_kg: 31
)",
     "links[0].mass_kg", 7, "duplicate key 'mass_kg' (first given at line 6)"},
};

class RobotLoaderError : public ::testing::TestWithParam<RobotErrorCase> {};

TEST_P(RobotLoaderError, IsReportedAtItsKeyAndLine) {
  const RobotErrorCase& c = GetParam();
  expectRobotError(c.yaml, c.key_path, c.line, c.message_part);
}

INSTANTIATE_TEST_SUITE_P(EveryCase, RobotLoaderError, ::testing::ValuesIn(kRobotErrorCases),
                         [](const ::testing::TestParamInfo<RobotErrorCase>& param) {
                           return std::string(param.param.name);
                         });

TEST(RobotLoader, MissingFileIsReportedWithoutLine) {
  const std::string path = kSourceDir + "/configs/robots/does_not_exist.yaml";
  try {
    loadRobotDescription(path);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.keyPath(), "");
    EXPECT_NE(e.message().find("not found"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadRobotModel(path), InputError);
}

// ---- the paper's robots -----------------------------------------------------------------

TEST(RobotLoader, Table1RobotMatchesThePaper) {
  const RobotModel model = loadRobotModel(kTable1);
  EXPECT_EQ(model.name(), "eelume_table1");
  ASSERT_EQ(model.numLinks(), 9);
  ASSERT_EQ(model.numJoints(), 8);
  ASSERT_EQ(model.numThrusters(), 7);
  EXPECT_EQ(model.numVelocities(), 14);
  EXPECT_EQ(model.baseLink(), 0);

  const double lengths[9] = {0.62, 0.10, 0.59, 0.10, 0.80, 0.10, 0.59, 0.10, 0.37};
  const double masses[9] = {15.8, 2.5, 15.0, 2.5, 20.4, 2.5, 15.0, 2.5, 9.4};
  double total_length_m = 0.0, total_mass_kg = 0.0;
  for (int i = 0; i < 9; ++i) {
    const LinkModel& link = model.link(i);
    EXPECT_EQ(link.name, "link" + std::to_string(i + 1));
    EXPECT_EQ(link.parent, i - 1);
    EXPECT_DOUBLE_EQ(link.length_m, lengths[i]);
    EXPECT_DOUBLE_EQ(link.mass_kg, masses[i]);
    EXPECT_DOUBLE_EQ(link.radius_m, 0.09);
    total_length_m += link.length_m;
    total_mass_kg += link.mass_kg;
  }
  EXPECT_NEAR(total_length_m, 3.37, 1e-12);
  EXPECT_NEAR(total_mass_kg, 85.6, 1e-12);

  for (int j = 0; j < 8; ++j) {
    const JointModel& joint = model.joint(j);
    EXPECT_EQ(joint.name, "joint" + std::to_string(j + 1));
    EXPECT_EQ(joint.parent_link, j);
    EXPECT_EQ(joint.child_link, j + 1);
    // Paper joint j+1: odd joints yaw about z, even joints pitch about y.
    EXPECT_EQ(joint.axis, j % 2 == 0 ? Vec3::UnitZ() : Vec3::UnitY());
    EXPECT_TRUE(joint.placement.p.isApprox(Vec3(lengths[j], 0, 0)));
    EXPECT_TRUE(joint.placement.R.isIdentity());
  }

  struct Expected {
    int link;
    Vec3 direction, position_m;
  };
  const Expected thrusters[7] = {
      {2, Vec3::UnitZ(), {0.24, 0, 0}},     {2, Vec3::UnitY(), {0.35, 0, 0}},
      {4, Vec3::UnitZ(), {0.24, 0, 0}},     {4, Vec3::UnitX(), {0.53, 0.15, 0}},
      {4, Vec3::UnitX(), {0.53, -0.15, 0}}, {6, Vec3::UnitY(), {0.24, 0, 0}},
      {6, Vec3::UnitZ(), {0.35, 0, 0}},
  };
  for (int k = 0; k < 7; ++k) {
    const ThrusterModel& t = model.thruster(k);
    EXPECT_EQ(t.name, "thruster" + std::to_string(k + 1));
    EXPECT_EQ(t.link, thrusters[k].link) << t.name;
    EXPECT_EQ(t.direction, thrusters[k].direction) << t.name;
    EXPECT_TRUE(t.position_m.isApprox(thrusters[k].position_m)) << t.name;
    EXPECT_EQ(t.max_thrust_n, 100.0);
  }

  // Table 2, written out in the file, equals the library defaults.
  const HydroCoefficients& h = model.description().hydrodynamics;
  const HydroCoefficients defaults;
  EXPECT_EQ(h.added_mass_coefficient, defaults.added_mass_coefficient);
  EXPECT_EQ(h.added_mass_ratio_surge, defaults.added_mass_ratio_surge);
  EXPECT_EQ(h.drag_surge, defaults.drag_surge);
  EXPECT_EQ(h.drag_roll, defaults.drag_roll);
  EXPECT_EQ(h.drag_crossflow, defaults.drag_crossflow);
  EXPECT_EQ(h.drag_linear_crossflow, defaults.drag_linear_crossflow);
  EXPECT_EQ(h.linear_drag_surge, defaults.linear_drag_surge);
  EXPECT_EQ(h.linear_drag_roll, defaults.linear_drag_roll);
  EXPECT_EQ(model.description().crossflow_points, 10);
}

TEST(RobotLoader, Table1FileEqualsTheRobotBuiltInCode) {
  const RobotModel from_file = loadRobotModel(kTable1);
  const RobotModel in_code(test::eelumeTable1());
  ASSERT_EQ(from_file.numLinks(), in_code.numLinks());
  for (int i = 0; i < in_code.numLinks(); ++i) {
    EXPECT_TRUE(from_file.link(i).inertia.isApprox(in_code.link(i).inertia, 1e-14)) << i;
    EXPECT_DOUBLE_EQ(from_file.link(i).displaced_volume_m3, in_code.link(i).displaced_volume_m3);
    EXPECT_EQ(from_file.link(i).cg_m, in_code.link(i).cg_m);
  }
  ASSERT_EQ(from_file.numThrusters(), in_code.numThrusters());
  for (int k = 0; k < in_code.numThrusters(); ++k) {
    EXPECT_EQ(from_file.thruster(k).position_m, in_code.thruster(k).position_m);
    EXPECT_EQ(from_file.thruster(k).direction, in_code.thruster(k).direction);
  }
}

TEST(RobotLoader, Table3RobotIsTable1ScaledByFourFifths) {
  const RobotModel t1 = loadRobotModel(kTable1);
  const RobotModel t3 = loadRobotModel(kTable3);
  EXPECT_EQ(t3.name(), "eelume_table3");
  ASSERT_EQ(t3.numLinks(), 9);
  ASSERT_EQ(t3.numJoints(), 8);
  ASSERT_EQ(t3.numThrusters(), 7);
  const double masses[9] = {12.6, 2.0, 12.0, 2.0, 16.3, 2.0, 12.0, 2.0, 7.5};
  double total_mass_kg = 0.0;
  for (int i = 0; i < 9; ++i) {
    // Table 3 rounds the lengths to centimetres.
    EXPECT_NEAR(t3.link(i).length_m, 0.8 * t1.link(i).length_m, 0.005) << i;
    EXPECT_DOUBLE_EQ(t3.link(i).mass_kg, masses[i]);
    EXPECT_DOUBLE_EQ(t3.link(i).radius_m, 0.09);
    total_mass_kg += t3.link(i).mass_kg;
  }
  EXPECT_NEAR(total_mass_kg, 68.4, 1e-12);
  for (int j = 0; j < 8; ++j) {
    EXPECT_EQ(t3.joint(j).axis, t1.joint(j).axis);
    EXPECT_TRUE(t3.joint(j).placement.p.isApprox(Vec3(t3.link(j).length_m, 0, 0)));
  }
  for (int k = 0; k < 7; ++k) {
    EXPECT_EQ(t3.thruster(k).link, t1.thruster(k).link);
    EXPECT_EQ(t3.thruster(k).direction, t1.thruster(k).direction);
    // Positions along the link scale with its length; lateral offsets stay (same radius).
    const Vec3& p1 = t1.thruster(k).position_m;
    const Vec3 expected(0.8 * p1.x(), p1.y(), p1.z());
    EXPECT_TRUE(t3.thruster(k).position_m.isApprox(expected, 1e-12)) << t3.thruster(k).name;
    EXPECT_EQ(t3.thruster(k).max_thrust_n, 100.0);
  }
}

// ---- state files --------------------------------------------------------------------------

class StateLoader : public ::testing::Test {
 protected:
  StateLoader() : model_(loadRobotModel(kTable1)) {}

  RobotModel model_;
};

TEST_F(StateLoader, MissingKeysDefaultToRest) {
  const PlantState s = parsePlantState("{}\n", "state.yaml", model_);
  EXPECT_EQ(s.config.p_world_base_m, Vec3::Zero());
  EXPECT_TRUE(s.config.q_world_base.coeffs().isApprox(Quat::Identity().coeffs()));
  EXPECT_EQ(s.config.joint_angles_rad, VecX::Zero(8));
  EXPECT_EQ(s.zeta, VecX::Zero(14));
}

TEST_F(StateLoader, ConfigStatesLoad) {
  const PlantState rest = loadPlantState(kSourceDir + "/configs/states/straight_rest.yaml", model_);
  EXPECT_EQ(rest.config.p_world_base_m, Vec3::Zero());
  EXPECT_TRUE(rest.config.q_world_base.toRotationMatrix().isIdentity(1e-15));
  EXPECT_EQ(rest.config.joint_angles_rad, VecX::Zero(8));
  EXPECT_EQ(rest.zeta, VecX::Zero(14));

  const PlantState bent = loadPlantState(kSourceDir + "/configs/states/bent_moving.yaml", model_);
  ASSERT_EQ(bent.config.joint_angles_rad.size(), 8);
  ASSERT_EQ(bent.zeta.size(), 14);
  EXPECT_GT(bent.config.joint_angles_rad.cwiseAbs().minCoeff(), 0.0);
  EXPECT_LE(bent.config.joint_angles_rad.cwiseAbs().maxCoeff(), 0.5);
  EXPECT_GT(bent.zeta.cwiseAbs().minCoeff(), 0.0);
}

TEST_F(StateLoader, AcceptsEulerAngles) {
  const PlantState s = parsePlantState(R"(position: [1, 2, -3]
euler: [0.1, -0.2, 0.3]
joint_angles: [0.1, 0.2, 0.3, 0.4, -0.1, -0.2, -0.3, -0.4]
velocity: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
)",
                                       "state.yaml", model_);
  EXPECT_EQ(s.config.p_world_base_m, Vec3(1, 2, -3));
  EXPECT_TRUE(s.config.q_world_base.toRotationMatrix().isApprox(
      rotationFromEulerZYX(Vec3(0.1, -0.2, 0.3)), 1e-14));
  EXPECT_NEAR(s.config.q_world_base.norm(), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(s.config.joint_angles_rad[3], 0.4);
  EXPECT_DOUBLE_EQ(s.zeta[13], 14.0);
}

TEST_F(StateLoader, AcceptsAndNormalisesAQuaternion) {
  // w x y z of a rotation by 90 degrees about z, off unit norm by 5e-4.
  const double c = std::sqrt(0.5) * 1.0005;
  const PlantState s =
      parsePlantState("quaternion: [" + std::to_string(c) + ", 0, 0, " + std::to_string(c) + "]\n",
                      "state.yaml", model_);
  EXPECT_NEAR(s.config.q_world_base.norm(), 1.0, 1e-15);
  EXPECT_TRUE(s.config.q_world_base.toRotationMatrix().isApprox(
      rotationFromEulerZYX(Vec3(0, 0, M_PI / 2)), 1e-9));
}

/// One bad state file for the Table 1 robot, as RobotErrorCase.
struct StateErrorCase {
  const char* name;
  std::string yaml;
  std::string key_path;
  int line;
  std::string message_part;
};

const StateErrorCase kStateErrorCases[] = {
    {"RejectsQuaternionAndEulerTogether",
     R"(quaternion: [1, 0, 0, 0]
position: [0, 0, 0]
euler: [0, 0, 0]
)",
     "euler", 3, "either 'quaternion' or 'euler', not both"},
    {"RejectsAnUnnormalisedQuaternion_1",
     "position: [0, 0, 0]\nquaternion: [1, 0, 0, 0.1]\n",
     "quaternion", 2, "unit norm"},
    {"RejectsAnUnnormalisedQuaternion_2",
     "quaternion: [0, 0, 0, 0]\n",
     "quaternion", 1, "unit norm"},
    {"RejectsWrongLengths_1",
     "joint_angles: [0, 0, 0, 0, 0, 0, 0]\n",
     "joint_angles", 1, "expected 8 values (one per joint), got 7"},
    {"RejectsWrongLengths_2",
     "velocity: [0, 0, 0, 0, 0, 0, 0, 0]\n",
     "velocity", 1, "expected 14 values (6 + n = 6 + 8: one per component of ζ, the base "
                     "twist then the joint rates), got 8"},
    {"RejectsWrongLengths_3",
     "position: [0, 0]\n",
     "position", 1, "expected 3 values, got 2"},
    {"RejectsWrongLengths_4",
     "quaternion: [1, 0, 0]\n",
     "quaternion", 1, "expected 4 values, got 3"},
    {"RejectsWrongLengths_5",
     "euler: 0.5\n",
     "euler", 1, "expected a list of 3 numbers, got '0.5'"},
    {"RejectsUnknownKeys_1",
     "position: [0, 0, 0]\njoint_angle: [0, 0, 0, 0, 0, 0, 0, 0]\n",
     "joint_angle", 2, "did you mean 'joint_angles'?"},
    {"RejectsUnknownKeys_2",
     "orientation: [1, 0, 0, 0]\n",
     "orientation", 1, "unknown key 'orientation'"},
};

class StateLoaderError : public ::testing::TestWithParam<StateErrorCase> {};

TEST_P(StateLoaderError, IsReportedAtItsKeyAndLine) {
  static const RobotModel model = loadRobotModel(kTable1);
  const StateErrorCase& c = GetParam();
  SCOPED_TRACE(c.yaml);
  test::expectInputErrorAt([&] { parsePlantState(c.yaml, "state.yaml", model); }, "state.yaml",
                           c.key_path, c.line, c.message_part);
}

INSTANTIATE_TEST_SUITE_P(EveryCase, StateLoaderError, ::testing::ValuesIn(kStateErrorCases),
                         [](const ::testing::TestParamInfo<StateErrorCase>& param) {
                           return std::string(param.param.name);
                         });

TEST_F(StateLoader, MissingFileIsReported) {
  EXPECT_THROW(loadPlantState(kSourceDir + "/configs/states/nope.yaml", model_), InputError);
}

// sameModelContent decides whether the controller may share the plant's workspace and whether
// /model/value_plant is recorded: every physical field must count, the robot's name must not.
TEST(RobotDescriptionContent, EveryPhysicalFieldCountsAndTheNameDoesNot) {
  const RobotDescription base = test::eelumeWithOffsets();
  RobotDescription renamed = base;
  renamed.name = "another name";
  EXPECT_TRUE(sameModelContent(base, renamed));
  const std::vector<std::pair<std::string, std::function<void(RobotDescription&)>>> changes = {
      {"restoring.cb_above_cg_m", [](RobotDescription& d) { d.restoring.cb_above_cg_m += 0.01; }},
      {"links[2].cb_above_cg_m", [](RobotDescription& d) { d.links[2].cb_above_cg_m = 0.03; }},
      {"links[1].mass_kg", [](RobotDescription& d) { d.links[1].mass_kg += 1e-9; }},
      {"fluid.density_kg_m3", [](RobotDescription& d) { d.fluid.density_kg_m3 += 1.0; }},
      {"links[0].hydrodynamic_model",
       [](RobotDescription& d) { d.links[0].hydrodynamic_model = HydrodynamicModel::kNone; }},
      {"thrusters[0].max_thrust_n", [](RobotDescription& d) { d.thrusters[0].max_thrust_n += 1; }},
  };
  for (const auto& [what, change] : changes) {
    RobotDescription d = base;
    change(d);
    EXPECT_FALSE(sameModelContent(base, d)) << what;
  }
}

}  // namespace
}  // namespace aiauv
