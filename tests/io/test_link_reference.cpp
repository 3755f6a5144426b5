// Link references (a link's name or its 1-based number), one reader for robot files and
// scenarios: strict decimal integers ("1x", "0x1" are names; "-1" and overlong numbers are out
// of range, never wrapped or read as a name), the same message from both kinds of file.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "io/link_reference.hpp"
#include "support/input_error_capture.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

std::optional<int> number(const std::string& text, bool& out_of_range) {
  return io::parseDecimalInteger(text, 1, 9, out_of_range);
}

TEST(LinkReference, DecimalIntegersOnly) {
  bool out = true;
  EXPECT_EQ(number("7", out), 7);
  EXPECT_FALSE(out);
  EXPECT_EQ(number("+7", out), 7);
  EXPECT_EQ(number("007", out), 7);
  EXPECT_EQ(number("0000000000000000000009", out), 9);  // leading zeros do not overflow
  for (const char* name : {"1x", "0x1", "1.0", "", " 1", "1 ", "-", "+", "1e2", "one"}) {
    EXPECT_EQ(number(name, out), std::nullopt) << name;
    EXPECT_FALSE(out) << name << " is a name, not a number";
  }
  for (const char* outside :
       {"0", "-1", "-0", "10", "2147483648", "-2147483649", "99999999999999999999999"}) {
    EXPECT_EQ(number(outside, out), std::nullopt) << outside;
    EXPECT_TRUE(out) << outside;
  }
}

/// The link list node of a robot file with links a, b, c and `ref` as the reference at line 2.
int resolve(const std::string& ref) {
  const io::YamlNode root = io::parseString("x: 0\nref: " + ref + "\n", "refs.yaml");
  return io::resolveLinkReference(root.required("ref"), {"a", "b", "c"});
}

void expectRefError(const std::string& ref, const std::string& message) {
  SCOPED_TRACE(ref);
  expectInputErrorAt([&] { resolve(ref); }, "refs.yaml", "ref", 2, message);
}

TEST(LinkReference, NamesNumbersAndTheirErrors) {
  EXPECT_EQ(resolve("a"), 0);
  EXPECT_EQ(resolve("3"), 2);
  EXPECT_EQ(resolve("+2"), 1);
  expectRefError("0", "link number 0 is out of range: there are 3 links, numbered from 1");
  expectRefError("-1", "link number -1 is out of range: there are 3 links, numbered from 1");
  expectRefError("4", "link number 4 is out of range");
  expectRefError("99999999999999999999", "link number 99999999999999999999 is out of range");
  expectRefError("1x", "unknown link '1x'");
  expectRefError("0x1", "unknown link '0x1'");
  expectRefError("bb", "unknown link 'bb'; did you mean 'b'?");
  expectRefError("\"2\"", "unknown link '2'");  // quoted: a name
  expectRefError("[1]", "expected a link name or a 1-based link number, got a list of 1 value");
}

TEST(LinkReference, ALinkNamedLikeANumberIsReachedQuoted) {
  const io::YamlNode root = io::parseString("ref: \"7\"\n", "refs.yaml");
  EXPECT_EQ(io::resolveLinkReference(root.required("ref"), {"a", "7"}), 1);
}

// A robot file and a scenario give the same answer and the same message for one reference.
TEST(LinkReference, RobotFilesAndScenariosAgree) {
  const std::string robot = R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
  - {name: b, parent: REF, length_m: 1, radius_m: 0.1, mass_kg: 30, joint: {axis: [0, 0, 1]}}
)";
  const auto withParent = [&](const std::string& ref) {
    std::string text = robot;
    return text.replace(text.find("REF"), 3, ref);
  };
  EXPECT_EQ(parseRobotDescription(withParent("1"), "robot.yaml").links[1].parent, "a");
  expectInputErrorAt([&] { parseRobotDescription(withParent("0x1"), "robot.yaml"); }, "robot.yaml",
                     "links[1].parent", 4, "unknown link '0x1'");
  expectInputErrorAt([&] { parseRobotDescription(withParent("-1"), "robot.yaml"); }, "robot.yaml",
                     "links[1].parent", 4,
                     "link number -1 is out of range: there are 2 links, numbered from 1");

  TempDir dir;
  const auto scenario = [&](const std::string& ref) {
    return dir.write("s.yaml",
                     "name: k\nrobot: robots/eelume_table1.yaml\nduration_s: 1\n"
                     "controller: {type: kinematic_only}\nkinematic_control:\n"
                     "  coordinate_link: " +
                         ref +
                         "\n  tasks:\n"
                         "    - {name: c, type: link_pose, link: link5, priority: 1,\n"
                         "       gain: [0.5, 0.5, 0.5, 0.1, 0.5, 0.5],\n"
                         "       setpoints: [{time_s: 0, value: [1.41, 0, 0, 0, 0, 0]}]}\n");
  };
  EXPECT_EQ(loadScenario(scenario("5")).kinematic_control->srmtp.coordinate_link, 4);
  EXPECT_EQ(loadScenario(scenario("+5")).kinematic_control->srmtp.coordinate_link, 4);
  const std::string path = scenario("-1");
  expectInputErrorAt([&] { loadScenario(path); }, path, "kinematic_control.coordinate_link", 6,
                     "link number -1 is out of range: there are 9 links, numbered from 1");
  const std::string overlong = scenario("99999999999");
  expectInputErrorAt([&] { loadScenario(overlong); }, overlong, "kinematic_control.coordinate_link",
                     6, "link number 99999999999 is out of range: there are 9 links");
}

}  // namespace
}  // namespace aiauv::test
