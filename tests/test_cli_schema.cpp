// `aiauv-sim schema KIND` (docs/cli.md): `output` prints the run file's layout, the JSON of
// outputLayoutJson, on stdout with exit code 0; an unknown or missing kind is a usage error.
#include <string>

#include <gtest/gtest.h>

#include "aiauv/system/output_layout.hpp"
#include "support/mini_json.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

TEST(CliSchema, OutputPrintsTheLayoutAsJson) {
  TempDir dir;
  const CliResult r = runCli({"schema", "output"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, outputLayoutJson());
  const JsonValue json = parseJson(r.output);
  EXPECT_EQ(json["kind"].string, "output");
  EXPECT_EQ(json["datasets"][0]["path"].string, "/time");
}

TEST(CliSchema, UnknownOrMissingKindIsAUsageError) {
  TempDir dir;
  const CliResult unknown = runCli({"schema", "outptu"}, dir.path());
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("output"), std::string::npos) << unknown.output;
  const CliResult missing = runCli({"schema"}, dir.path());
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
}

}  // namespace
}  // namespace aiauv::test
