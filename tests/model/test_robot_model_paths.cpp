// The model's paths through the tree without a stored path per link (linear in the number of
// links): the supporting joints of every link, base side first, and the parent-loop check
// that visits each link once, with its message.
#include <gtest/gtest.h>

#include "aiauv/io/robot_loader.hpp"
#include "aiauv/model/robot_model.hpp"

namespace aiauv::test {
namespace {

/// A tree: l1 the root, l2 and l3 on l1, l4 on l3, l5 on l4 (joints j1..j4 in that order).
RobotDescription smallTree() {
  const std::string text =
      "name: tree\nlinks:\n"
      "  - {name: l1, length_m: 0.1, radius_m: 0.05, mass_kg: 1.0}\n"
      "  - {name: l2, parent: l1, length_m: 0.1, radius_m: 0.05, mass_kg: 1.0, joint: {name: j1, "
      "axis: [0, 0, 1]}}\n"
      "  - {name: l3, parent: l1, length_m: 0.1, radius_m: 0.05, mass_kg: 1.0, joint: {name: j2, "
      "axis: [0, 1, 0]}}\n"
      "  - {name: l4, parent: l3, length_m: 0.1, radius_m: 0.05, mass_kg: 1.0, joint: {name: j3, "
      "axis: [0, 0, 1]}}\n"
      "  - {name: l5, parent: l4, length_m: 0.1, radius_m: 0.05, mass_kg: 1.0, joint: {name: j4, "
      "axis: [0, 1, 0]}}\n";
  return parseRobotDescription(text, "tree.yaml");
}

TEST(RobotModelPaths, SupportingJointsRunFromTheBaseToTheLink) {
  const RobotModel m(smallTree());
  const auto joint = [&](const char* name) { return m.findJoint(name); };
  EXPECT_EQ(m.supportingJoints(m.findLink("l1")), std::vector<int>{});
  EXPECT_EQ(m.supportingJoints(m.findLink("l2")), std::vector<int>{joint("j1")});
  EXPECT_EQ(m.supportingJoints(m.findLink("l5")),
            (std::vector<int>{joint("j2"), joint("j3"), joint("j4")}));
  EXPECT_EQ(m.supportDepth(m.findLink("l5")), 3);
  std::vector<int> walked;
  m.forEachSupportingJoint(m.findLink("l5"), [&](int j) { walked.push_back(j); });
  EXPECT_EQ(walked, (std::vector<int>{joint("j4"), joint("j3"), joint("j2")}));  // link side first
}

TEST(RobotModelPaths, AParentLoopIsReportedAtItsFirstLink) {
  RobotDescription d = smallTree();
  // l3 -> l5 -> l4 -> l3: a loop beside the root l1; l2 still reaches the root.
  d.links[2].parent = "l5";
  try {
    const RobotModel m(d);
    ADD_FAILURE() << "no error";
  } catch (const ModelError& e) {
    // The loader's message (one message per rule): the loop, from its first link in file order.
    EXPECT_NE(std::string(e.what()).find(
                  "link 'l3': the parent references form a loop: l3 -> l5 -> l4 -> l3"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace aiauv::test
