// Key paths, one grammar for --set and for sweep axes: the segments, `[*]` only where the caller
// allows it, the bounds, and the messages each caller puts around a refusal.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/app/scenario_loader.hpp"
#include "app/key_path.hpp"
#include "support/input_error_capture.hpp"

namespace aiauv::test {
namespace {

using app::KeyPathError;
using app::parseKeyPath;
using app::Wildcard;

TEST(KeyPath, SplitsKeysAndIndices) {
  const std::vector<app::KeyPathSegment> s = parseKeyPath("robot.links[2].joint.axis[0]");
  ASSERT_EQ(s.size(), 6u);
  EXPECT_EQ(s[0].key, "robot");
  EXPECT_EQ(s[1].key, "links");
  EXPECT_TRUE(s[2].isIndex());
  EXPECT_EQ(s[2].index, 2);
  EXPECT_EQ(s[4].key, "axis");
  EXPECT_EQ(s[5].index, 0);
  EXPECT_EQ(app::keyPathText(s), "robot.links[2].joint.axis[0]");
  EXPECT_EQ(app::keyPathText(s, 3), "robot.links[2]");
  EXPECT_EQ(app::keyPathText(parseKeyPath("a[1][0]")), "a[1][0]");
}

TEST(KeyPath, EveryElementOnlyWhereAllowed) {
  const auto s = parseKeyPath("links[*].mass_kg", Wildcard::kAllowed);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_TRUE(s[1].isEveryElement());
  EXPECT_EQ(app::keyPathText(s), "links[*].mass_kg");
  try {
    parseKeyPath("links[*].mass_kg");
    ADD_FAILURE() << "[*] accepted where it is refused";
  } catch (const KeyPathError& e) {
    EXPECT_EQ(e.kind(), KeyPathError::Kind::kMalformed);
    EXPECT_STREQ(e.what(), "list index '*' is not a non-negative integer");
  }
}

std::string why(const std::string& path, Wildcard w = Wildcard::kRefused) {
  try {
    parseKeyPath(path, w);
  } catch (const KeyPathError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(KeyPath, MalformedPathsSayWhy) {
  for (const Wildcard w : {Wildcard::kRefused, Wildcard::kAllowed}) {
    EXPECT_EQ(why("", w), "empty");
    EXPECT_EQ(why("a..b", w), "empty key");
    EXPECT_EQ(why("a.", w), "empty key");
    EXPECT_EQ(why(".a", w), "empty key");
    EXPECT_EQ(why("a[1", w), "missing ']'");
    EXPECT_EQ(why("a]1[", w), "']' without '['");
    EXPECT_EQ(why("a[1]b", w), "expected '.' or '[' after ']'");
    EXPECT_EQ(why("a[1].", w), "empty key");
    EXPECT_EQ(why("a[1234567890]", w), "list index '1234567890' is too large");
  }
  EXPECT_EQ(why("a[-1]"), "list index '-1' is not a non-negative integer");
  EXPECT_EQ(why("a[1x]", Wildcard::kAllowed),
            "list index '1x' is neither a non-negative integer nor *");
  EXPECT_EQ(why("a[]", Wildcard::kAllowed),
            "list index '' is neither a non-negative integer nor *");
}

TEST(KeyPath, BoundedInLengthAndDepth) {
  std::string deep = "a";
  for (std::size_t i = 1; i < app::kMaxKeyPathSegments; ++i)
    deep += ".a";
  EXPECT_EQ(parseKeyPath(deep).size(), app::kMaxKeyPathSegments);
  try {
    parseKeyPath(deep + ".a", Wildcard::kAllowed);
    ADD_FAILURE() << "33 segments accepted";
  } catch (const KeyPathError& e) {
    EXPECT_EQ(e.kind(), KeyPathError::Kind::kTooDeep);
    EXPECT_STREQ(e.what(), "key path too deep: 33 segments, at most 32");
  }
  try {
    parseKeyPath(std::string(app::kMaxKeyPathChars + 1, 'a'), Wildcard::kAllowed);
    ADD_FAILURE() << "1025 characters accepted";
  } catch (const KeyPathError& e) {
    EXPECT_EQ(e.kind(), KeyPathError::Kind::kTooLong);
  }
}

// --set keeps its messages: located at --set, "malformed key path: ..." and the bounds' own.
TEST(KeyPath, SetOverridesReportAtTheOption) {
  const InputError e = catchInputError([] { parseOverride("links[*].mass_kg=1"); });
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.keyPath(), "links[*].mass_kg");
  EXPECT_EQ(e.message(), "malformed key path: list index '*' is not a non-negative integer");
  EXPECT_EQ(catchInputError([] { parseOverride("a]b=1"); }).message(),
            "malformed key path: ']' without '['");
  EXPECT_NO_THROW(parseOverride("robot.links[0].mass_kg=3"));
}

TEST(KeyPath, OneListOfFileSections) {
  std::vector<std::string> keys;
  for (const app::FileSection& s : app::fileSections())
    keys.push_back(s.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"robot", "controller_robot", "controller",
                                            "kinematic_control"}));
  ASSERT_NE(app::findFileSection("kinematic_control"), nullptr);
  EXPECT_EQ(app::findFileSection("kinematic_control")->holds, "kinematic-control");
  EXPECT_EQ(app::findFileSection("integrator"), nullptr);
}

}  // namespace
}  // namespace aiauv::test
