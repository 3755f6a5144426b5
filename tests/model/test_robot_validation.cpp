// The one validation of a robot description (model/robot_validation.hpp): each broken rule is a
// ModelError carrying the field as a robot file spells it, RobotModel runs the same check, the
// tolerances are the stated ones, and the loader reports the violation at that field's line.
#include <string>

#include <gtest/gtest.h>

#include "aiauv/io/robot_loader.hpp"
#include "aiauv/model/link_physics.hpp"
#include "aiauv/model/robot_validation.hpp"
#include "support/input_error_capture.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

/// The violation validateRobotDescription raises for d (and RobotModel raises the same).
RobotRuleViolation violationOf(const RobotDescription& d) {
  try {
    validateRobotDescription(d);
  } catch (const ModelError& e) {
    EXPECT_TRUE(e.violation().has_value()) << e.what();
    try {
      RobotModel{d};
      ADD_FAILURE() << "RobotModel accepted what the validation refuses: " << e.what();
    } catch (const ModelError& m) {
      EXPECT_STREQ(m.what(), e.what());
      EXPECT_EQ(m.keyPath(), e.keyPath());
    }
    if (e.violation()) return *e.violation();
  }
  ADD_FAILURE() << "no ModelError";
  return {};
}

TEST(RobotValidation, ShippedRobotsInCodeAreValid) {
  for (const RobotDescription& d : {eelumeTable1(), eelumeWithOffsets(), branchedTree()})
    EXPECT_NO_THROW(validateRobotDescription(d)) << d.name;
}

TEST(RobotValidation, AViolationNamesItsPartIndexAndField) {
  RobotDescription d = eelumeTable1();
  d.links[3].joint.axis = Vec3::Zero();
  const RobotRuleViolation v = violationOf(d);
  EXPECT_EQ(v.field.part, RobotField::Part::kLink);
  EXPECT_EQ(v.field.index, 3);
  EXPECT_EQ(v.field.key, "joint.axis");
  EXPECT_EQ(v.field.path(), "links[3].joint.axis");
  EXPECT_EQ(v.describe(), "joint 'joint3': must not be the zero vector");

  d = eelumeTable1();
  d.thrusters[2].type = ActuatorType::kRotor;
  d.thrusters[2].spin = 0;
  const RobotRuleViolation spin = violationOf(d);
  EXPECT_EQ(spin.field.path(), "thrusters[2].spin");
  EXPECT_EQ(spin.message, "expected +1 or -1 (the sign of the reaction torque), got 0");

  d = eelumeTable1();
  d.restoring.cb_above_cg_m = 0.2;  // beyond the 9 cm radius, for every link without its own
  const RobotRuleViolation sep = violationOf(d);
  EXPECT_EQ(sep.field.path(), "restoring.cb_above_cg_m");
  EXPECT_NE(sep.message.find("for link 'link1'"), std::string::npos) << sep.message;
}

// Rules the loader alone checked before hold for descriptions built in code too.
TEST(RobotValidation, NamesAreUniqueWithTheFirstUseAsRelatedField) {
  RobotDescription d = eelumeTable1();
  d.links[5].joint.name = "joint2";
  const RobotRuleViolation v = violationOf(d);
  EXPECT_EQ(v.field.path(), "links[5].joint.name");
  ASSERT_TRUE(v.related.has_value());
  EXPECT_EQ(v.related->path(), "links[2].joint.name");  // joint2 by default: the second joint
  EXPECT_EQ(v.describe(), "duplicate joint name 'joint2' (first used at links[2].joint.name)");

  d = eelumeTable1();
  d.thrusters[4].name = d.thrusters[1].name;
  EXPECT_EQ(violationOf(d).related->path(), "thrusters[1].name");

  d = eelumeTable1();
  d.links[4].cg_m = Vec3(0.4, 0.0, 0.0);
  d.links[4].cb_above_cg_m = 0.01;
  const RobotRuleViolation both = violationOf(d);
  EXPECT_EQ(both.field.path(), "links[4].cb_above_cg_m");
  EXPECT_TRUE(both.about_key);
}

// One criterion of symmetry, max|M - M^T| <= 1e-12 max|M| (the loader's), for a file and for a
// description built in code.
TEST(RobotValidation, SymmetryToleranceIsRelativeToTheLargestEntry) {
  RobotDescription d = singleCylinder();
  LinkDescription& l = d.links[0];
  Mat6 m = solidCylinderInertia(l.mass_kg, l.length_m, l.radius_m);
  const double scale = m.cwiseAbs().maxCoeff();
  m(3, 4) += 0.5 * robot_tolerances::kSymmetryRelative * scale;
  l.rigid_body_inertia = m;
  EXPECT_NO_THROW(validateRobotDescription(d));
  m(3, 4) += 1.0 * robot_tolerances::kSymmetryRelative * scale;  // 1.5e-12 in all
  l.rigid_body_inertia = m;
  const RobotRuleViolation v = violationOf(d);
  EXPECT_EQ(v.field.path(), "links[0].rigid_body_inertia");
  EXPECT_EQ(v.message, "rigid-body inertia M_RB must be symmetric");
}

TEST(RobotValidation, TheTreeRulesInFileOrder) {
  RobotDescription d = branchedTree();
  d.links[1].parent = d.links[1].name;
  EXPECT_EQ(violationOf(d).message, "a link cannot be its own parent");

  d = eelumeTable1();
  d.links[2].parent = "link5";  // link3 -> link5 -> link4 -> link3
  const RobotRuleViolation loop = violationOf(d);
  EXPECT_EQ(loop.field.path(), "links[2].parent");
  EXPECT_EQ(loop.message, "the parent references form a loop: link3 -> link5 -> link4 -> link3");

  d = eelumeTable1();
  d.links[6].parent.clear();
  const RobotRuleViolation roots = violationOf(d);
  EXPECT_EQ(roots.field.path(), "links[6]");
  EXPECT_EQ(roots.describe(),
            "more than one root link: 'link1' (links[0]) and 'link7' both have no 'parent'; the "
            "links must form one tree");
}

// The loader reports the model's violation at the line of the field it names, the related
// field as a line.
TEST(RobotValidation, TheLoaderPutsTheRelatedFieldAsALine) {
  expectInputErrorAt(
      [] {
        parseRobotDescription(R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
  - {name: b, parent: a, length_m: 1, radius_m: 0.1, mass_kg: 30, joint: {axis: [0, 0, 1]}}
  - name: c
    parent: a
    length_m: 1
    radius_m: 0.1
    mass_kg: 30
    joint: {name: joint1, axis: [0, 1, 0]}
)",
                              "robot.yaml");
      },
      "robot.yaml", "links[2].joint.name", 10,
      "duplicate joint name 'joint1' (first used at line 4)");
}

// Linear in the number of links: a chain of 20000 links validates (a quadratic pass over the
// chain would be 2e8 steps; this is no timing, the bench measures it).
TEST(RobotValidation, LongChainsValidate) {
  RobotDescription d = singleCylinder();
  const LinkDescription first = d.links[0];
  for (int i = 1; i < 20000; ++i) {
    LinkDescription l = first;
    l.name = "l" + std::to_string(i);
    l.parent = i == 1 ? first.name : "l" + std::to_string(i - 1);
    l.joint.axis = Vec3::UnitZ();
    d.links.push_back(l);
  }
  EXPECT_NO_THROW(validateRobotDescription(d));
  d.links.back().parent = d.links.back().name;
  EXPECT_EQ(violationOf(d).field.index, 19999);
}

}  // namespace
}  // namespace aiauv::test
