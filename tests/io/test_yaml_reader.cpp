// The strict YAML reader shared by the loaders (src/io/yaml_reader.hpp): typed getters, error
// locations, key checks with suggestions, and document-level errors.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "io/yaml_reader.hpp"
#include "support/input_error_capture.hpp"

namespace aiauv::io {
namespace {

using aiauv::test::catchInputError;

TEST(YamlLoader, NodesKnowTheirPathAndOneBasedLine) {
  const YamlNode root = parseString(R"(a: 1
list:
  - x: 1
  - x: 2
    inner:
      v: [1, 2, 3]
)",
                                    "doc.yaml");
  EXPECT_EQ(root.path(), "");
  EXPECT_EQ(root.file(), "doc.yaml");
  EXPECT_EQ(root.required("a").line(), 1);
  const std::vector<YamlNode> items = root.required("list").elements();
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[1].path(), "list[1]");
  EXPECT_EQ(items[1].line(), 4);
  const YamlNode v = items[1].required("inner").required("v");
  EXPECT_EQ(v.path(), "list[1].inner.v");
  EXPECT_EQ(v.line(), 6);
  EXPECT_EQ(v.at(2).path(), "list[1].inner.v[2]");
  EXPECT_EQ(v.asVec3(), Vec3(1, 2, 3));

  const std::vector<YamlEntry> entries = root.entries();
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[1].key, "list");
  EXPECT_EQ(entries[1].key_line, 2);
  EXPECT_EQ(entries[1].value.path(), "list");
  EXPECT_EQ(root.keyLine("list"), 2);
}

TEST(YamlLoader, NullValueIsLocatedAtItsKey) {
  const YamlNode root = parseString("a:\nb: 2\n", "doc.yaml");
  const YamlNode a = root.required("a");
  EXPECT_TRUE(a.isNull());
  EXPECT_EQ(a.line(), 1);
  const InputError e = catchInputError([&] { a.asDouble(); });
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.keyPath(), "a");
  EXPECT_EQ(e.message(), "expected a number, got null");
}

TEST(YamlLoader, ScalarGettersCheckTypes) {
  const YamlNode root = parseString(R"(d: 2.5
i: 3
b: yes
s: hello
q: "7"
big: 99999999999
inf: .inf
)",
                                    "doc.yaml");
  EXPECT_EQ(root.get<double>("d"), 2.5);
  EXPECT_EQ(root.get<int>("i"), 3);
  EXPECT_EQ(root.get<double>("i"), 3.0);
  EXPECT_TRUE(root.get<bool>("b"));
  EXPECT_EQ(root.get<std::string>("s"), "hello");
  EXPECT_EQ(root.get<std::string>("q"), "7");
  EXPECT_EQ(root.getOr<double>("absent", 4.0), 4.0);
  EXPECT_FALSE(root.getOptional<int>("absent").has_value());
  EXPECT_EQ(*root.getOptional<int>("i"), 3);

  EXPECT_EQ(catchInputError([&] { root.get<int>("d"); }).message(),
            "expected an integer, got '2.5'");
  EXPECT_EQ(catchInputError([&] { root.get<double>("s"); }).message(),
            "expected a number, got 'hello'");
  EXPECT_EQ(catchInputError([&] { root.get<double>("q"); }).message(),
            "expected a number, got the quoted string \"7\"");
  EXPECT_EQ(catchInputError([&] { root.get<bool>("s"); }).message(),
            "expected true or false, got 'hello'");
  EXPECT_EQ(catchInputError([&] { root.get<int>("big"); }).message(),
            "expected an integer, got '99999999999'");
  EXPECT_EQ(catchInputError([&] { root.get<double>("inf"); }).message(),
            "expected a finite number, got '.inf'");
  const InputError missing = catchInputError([&] { root.get<double>("nope"); });
  EXPECT_EQ(missing.keyPath(), "nope");
  EXPECT_EQ(missing.line(), 1);
  EXPECT_EQ(missing.message(), "missing required key 'nope'");
}

TEST(YamlLoader, RangeChecks) {
  const YamlNode root = parseString("neg: -1\nzero: 0\nint: 5\n", "doc.yaml");
  EXPECT_EQ(root.required("zero").asNonNegativeDouble(), 0.0);
  EXPECT_EQ(catchInputError([&] { root.required("zero").asPositiveDouble(); }).message(),
            "must be positive, got 0");
  EXPECT_EQ(catchInputError([&] { root.required("neg").asNonNegativeDouble(); }).message(),
            "must not be negative, got -1");
  EXPECT_EQ(root.required("int").asDoubleInRange(0.0, 5.0), 5.0);
  EXPECT_EQ(catchInputError([&] { root.required("neg").asDoubleInRange(0.0, 1.0); }).message(),
            "must be in [0, 1], got -1");
  EXPECT_EQ(root.required("int").asIntInRange(1, 5), 5);
  EXPECT_EQ(catchInputError([&] { root.required("int").asIntInRange(1, 4); }).message(),
            "must be in [1, 4], got 5");
  EXPECT_EQ(catchInputError([&] { root.required("int").asIntAtLeast(6); }).message(),
            "must be at least 6, got 5");
}

TEST(YamlLoader, FixedLengthListsAndMatrices) {
  const YamlNode root = parseString(R"(v4: [1, 2, 3, 4]
short: [1, 2]
scalar: 3
m:
  - [1, 0, 0, 0, 0, 0]
  - [0, 1, 0, 0, 0, 0]
  - [0, 0, 1, 0, 0, 0]
  - [0, 0, 0, 1, 0, 0]
  - [0, 0, 0, 0, 1, 0]
  - [0, 0, 0, 0, 0, 1]
)",
                                    "doc.yaml");
  EXPECT_EQ(root.get<Vec4>("v4"), Vec4(1, 2, 3, 4));
  EXPECT_EQ(root.required("v4").asVecX(4), Vec4(1, 2, 3, 4));
  EXPECT_TRUE(root.get<Mat6>("m").isIdentity());
  const InputError e = catchInputError([&] { root.get<Vec3>("short"); });
  EXPECT_EQ(e.keyPath(), "short");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.message(), "expected 3 values, got 2");
  EXPECT_EQ(catchInputError([&] { root.required("scalar").asVecX(5); }).message(),
            "expected a list of 5 numbers, got '3'");
  EXPECT_EQ(catchInputError([&] { root.get<Mat6>("v4"); }).message(), "expected 6 rows, got 4");
  const InputError row = catchInputError([&] { root.get<Mat6>("short"); });
  EXPECT_EQ(row.message(), "expected 6 rows, got 2");
}

TEST(YamlLoader, CheckKeysSuggestsCloseKeys) {
  const YamlNode root = parseString("mass: 1\nlenght_m: 2\nfoo: 3\n", "doc.yaml");
  const InputError e = catchInputError([&] { root.checkKeys({"mass_kg", "length_m", "foo"}); });
  EXPECT_EQ(e.keyPath(), "mass");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.message(), "unknown key 'mass'; did you mean 'mass_kg'?");
  const InputError t = catchInputError([&] { root.checkKeys({"mass", "length_m", "foo"}); });
  EXPECT_EQ(t.line(), 2);
  EXPECT_EQ(t.message(), "unknown key 'lenght_m'; did you mean 'length_m'?");
  const InputError none = catchInputError([&] { root.checkKeys({"mass", "lenght_m"}); });
  EXPECT_EQ(none.message(), "unknown key 'foo'; allowed keys are 'mass', 'lenght_m'");
  EXPECT_NO_THROW(root.checkKeys({"foo", "mass", "lenght_m"}));
}

TEST(YamlLoader, ClosestMatch) {
  const std::vector<std::string> keys = {"mass_kg", "length_m", "radius_m", "joint", "name"};
  EXPECT_EQ(closestMatch("mass", keys), "mass_kg");
  EXPECT_EQ(closestMatch("Mass_KG", keys), "mass_kg");
  EXPECT_EQ(closestMatch("radius_mm", keys), "radius_m");
  EXPECT_EQ(closestMatch("jiont", keys), "joint");
  EXPECT_EQ(closestMatch("nmae", keys), "name");
  EXPECT_FALSE(closestMatch("thrusters", keys).has_value());
  EXPECT_FALSE(closestMatch("x", keys).has_value());
}

TEST(YamlLoader, ChoiceReportsTheAlternatives) {
  const YamlNode root = parseString("mode: rk5\n", "doc.yaml");
  EXPECT_EQ(catchInputError([&] {
              root.required("mode").asChoice({"rk4", "cvode"});
            }).message(),
            "expected one of 'rk4', 'cvode', got 'rk5'; did you mean 'rk4'?");
  const YamlNode ok = parseString("mode: cvode\n", "doc.yaml");
  EXPECT_EQ(ok.required("mode").asChoice({"rk4", "cvode"}), 1u);
}

TEST(YamlLoader, StructureMismatchesAreReported) {
  const YamlNode root = parseString("m: {a: 1}\ns: [1]\n", "doc.yaml");
  EXPECT_EQ(catchInputError([&] { root.required("m").elements(); }).message(),
            "expected a list, got a map");
  EXPECT_EQ(catchInputError([&] { root.required("s").checkKeys({}); }).message(),
            "expected a map, got a list of 1 value");
  EXPECT_EQ(catchInputError([&] { root.required("s").asString(); }).message(),
            "expected a string, got a list of 1 value");
  EXPECT_EQ(catchInputError([&] { root.required("s").at(1); }).message(),
            "no element 1 in a list of 1");
}

TEST(YamlLoader, DocumentLevelErrors) {
  const InputError syntax =
      catchInputError([] { parseString("a: 1\nb: [1, 2\nc: 3\n", "x.yaml"); });
  EXPECT_EQ(syntax.file(), "x.yaml");
  EXPECT_GE(syntax.line(), 2);
  EXPECT_NE(syntax.message().find("YAML syntax error"), std::string::npos);

  const InputError dup = catchInputError([] { parseString("a:\n  b: 1\n  b: 2\n", "x.yaml"); });
  EXPECT_EQ(dup.keyPath(), "a.b");
  EXPECT_EQ(dup.line(), 3);
  EXPECT_EQ(dup.message(), "duplicate key 'b' (first given at line 2)");

  const InputError two = catchInputError([] { parseString("a: 1\n---\nb: 2\n", "x.yaml"); });
  EXPECT_EQ(two.line(), 3);
  EXPECT_NE(two.message().find("single YAML document"), std::string::npos);

  EXPECT_NE(catchInputError([] { parseString("# nothing\n", "x.yaml"); })
                .message()
                .find("no YAML document"),
            std::string::npos);

  const InputError key = catchInputError([] { parseString("[1, 2]: x\n", "x.yaml"); });
  EXPECT_EQ(key.message(), "expected a plain key, got a list of 2 values");
}

TEST(YamlLoader, LoadFileReportsMissingFilesAndDirectories) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "aiauv_yaml";
  std::filesystem::create_directories(dir);
  const std::string missing = (dir / "missing.yaml").string();
  const InputError e = catchInputError([&] { loadFile(missing); });
  EXPECT_EQ(e.file(), missing);
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.message(), "file not found");
  EXPECT_EQ(catchInputError([&] { loadFile(dir.string()); }).message(),
            "is a directory, not a YAML file");

  const std::string good = (dir / "good.yaml").string();
  std::ofstream(good) << "a: [1, 2, 3]\nb: {c: 4}\n";
  const YamlNode root = loadFile(good);
  EXPECT_EQ(root.file(), good);
  EXPECT_EQ(root.required("b").required("c").asInt(), 4);
  EXPECT_EQ(root.required("b").required("c").line(), 2);

  const std::string bad = (dir / "bad.yaml").string();
  std::ofstream(bad) << "a: 1\nb: : 2\n";
  const InputError syntax = catchInputError([&] { loadFile(bad); });
  EXPECT_EQ(syntax.file(), bad);
  EXPECT_EQ(syntax.line(), 2);
}

}  // namespace
}  // namespace aiauv::io
