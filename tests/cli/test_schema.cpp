// `aiauv-sim schema KIND [--markdown SECTION]` (docs/cli.md): the JSON Schema of scenario,
// robot and study files on stdout, a section's key table, the run file's layout (`output`, the JSON of
// outputLayoutJson), and exit code 2 for an unknown kind or section.
#include <string>

#include <gtest/gtest.h>

#include "aiauv/system/output_layout.hpp"
#include "support/mini_json.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(CliSchema, PrintsTheScenarioJsonSchema) {
  TempDir dir;
  const CliResult r = runCli({"schema", "scenario"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const JsonValue schema = parseJson(r.output);
  EXPECT_EQ(schema["$schema"].string, "https://json-schema.org/draft/2020-12/schema");
  EXPECT_EQ(schema["additionalProperties"].kind, JsonValue::Kind::kBool);
  const JsonValue& rtol = schema["properties"]["integrator"]["properties"]["rtol"];
  EXPECT_EQ(rtol["exclusiveMinimum"].number, 0.0);
  EXPECT_EQ(rtol["maximum"].number, 1.0);
  EXPECT_EQ(rtol["default"].number, 1e-6);
  // The registries' names: every integrator method.
  const JsonValue& methods = schema["properties"]["integrator"]["properties"]["method"]["enum"];
  ASSERT_EQ(methods.array.size(), 4u);
  EXPECT_EQ(methods[0].string, "rk4");
}

TEST(CliSchema, PrintsASectionsTable) {
  TempDir dir;
  const CliResult r = runCli({"schema", "scenario", "--markdown", "output"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("| key | type | unit | default | meaning |\n", 0), 0u) << r.output;
  EXPECT_TRUE(contains(r.output,
                       "| `compression` | integer in [0, 9] |  | 1 | deflate level (why 1: "
                       "docs/output.md, \"Storage and reproducibility\") |"))
      << r.output;
}

TEST(CliSchema, PrintsTheRobotJsonSchemaAndTables) {
  TempDir dir;
  const CliResult r = runCli({"schema", "robot"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const JsonValue schema = parseJson(r.output);
  EXPECT_EQ(schema["title"].string, "aiauv-sim robot");
  EXPECT_EQ(schema["required"][0].string, "name");
  const JsonValue& link = schema["properties"]["links"]["items"];
  EXPECT_EQ(link["properties"]["length_m"]["minimum"].number, 1e-4);
  EXPECT_EQ(link["properties"]["length_m"]["maximum"].number, 1e3);
  EXPECT_EQ(link["properties"]["cg_m"]["minItems"].number, 3.0);
  EXPECT_EQ(link["properties"]["joint"]["properties"]["torque_limit_nm"]["exclusiveMinimum"].number,
            0.0);
  const JsonValue& thruster = schema["properties"]["thrusters"]["items"];
  EXPECT_EQ(thruster["properties"]["max_thrust_n"]["default"].number, 100.0);
  // A torque source refuses position_m and requires max_torque_nm.
  const JsonValue& torque = thruster["allOf"][2];
  EXPECT_EQ(torque["if"]["properties"]["type"]["const"].string, "torque");
  EXPECT_EQ(torque["then"]["properties"]["position_m"]["not"].kind, JsonValue::Kind::kObject);
  EXPECT_EQ(torque["then"]["required"][0].string, "max_torque_nm");
  const CliResult links = runCli({"schema", "robot", "--markdown", "links"}, dir.path());
  ASSERT_EQ(links.exit_code, 0) << links.output;
  EXPECT_TRUE(contains(links.output, "| `length_m` | number in [0.0001, 1000] | m | **required** |"))
      << links.output;
}

TEST(CliSchema, PrintsTheStudyJsonSchemaAndTables) {
  TempDir dir;
  const CliResult r = runCli({"schema", "study"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const JsonValue schema = parseJson(r.output);
  EXPECT_EQ(schema["title"].string, "aiauv-sim study");
  EXPECT_EQ(schema["properties"]["samples"]["maximum"].number, 1e7);
  // An axis: a zip group or a map with exactly one source of values.
  const JsonValue& axis = schema["properties"]["axes"]["items"]["anyOf"][1];
  EXPECT_EQ(axis["properties"]["target"]["enum"][0].string, "plant");
  EXPECT_EQ(axis["oneOf"].array.size(), 6u);
  const CliResult axes = runCli({"schema", "study", "--markdown", "axes"}, dir.path());
  ASSERT_EQ(axes.exit_code, 0) << axes.output;
  EXPECT_TRUE(contains(axes.output, "| `relative` | true or false |  | false |")) << axes.output;
}

TEST(CliSchema, OutputPrintsTheLayoutAsJson) {
  TempDir dir;
  const CliResult r = runCli({"schema", "output"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, outputLayoutJson());
  const JsonValue json = parseJson(r.output);
  EXPECT_EQ(json["kind"].string, "output");
  EXPECT_EQ(json["datasets"][0]["path"].string, "/time");
}

TEST(CliSchema, AnUnknownKindOrSectionIsABadCommandLine) {
  TempDir dir;
  const CliResult kind = runCli({"schema", "robots"}, dir.path());
  EXPECT_EQ(kind.exit_code, 2) << kind.output;
  EXPECT_TRUE(contains(kind.output, "scenario")) << kind.output;
  const CliResult section = runCli({"schema", "scenario", "--markdown", "outptu"}, dir.path());
  EXPECT_EQ(section.exit_code, 2) << section.output;
  EXPECT_TRUE(contains(section.output, "no section 'outptu'; the sections are top, integrator"))
      << section.output;
  EXPECT_EQ(runCli({"schema"}, dir.path()).exit_code, 2);
  const CliResult tables = runCli({"schema", "output", "--markdown", "time"}, dir.path());
  EXPECT_EQ(tables.exit_code, 2) << tables.output;
  EXPECT_TRUE(contains(tables.output, "this kind has no key tables")) << tables.output;
}

}  // namespace
}  // namespace aiauv::test
