// summary's override columns (from /provenance/overrides), --columns, the aligned text table,
// and run's labelled progress lines (docs/cli.md, "Swept values").
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <regex>
#include <sstream>

#include "aiauv/analysis/summary_table.hpp"
#include "support/sim_support.hpp"
#include "support/text_support.hpp"

namespace aiauv::test {
namespace {

/// Two short open-loop runs that differ in one override, and one without any.
class SummaryColumns : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* rate : {"10", "20"}) {
      const CliResult r = runCli({"run", exampleScenarioPath(), "--set", "duration_s=0.5",
                                  "--set", std::string("output.rate_hz=") + rate, "-q", "-o",
                                  std::string("r") + rate + ".h5"},
                                 dir.path());
      ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    const CliResult r = runCli({"run", exampleScenarioPath(), "-q", "-o", "plain.h5",
                                "--set", "duration_s=0.2"},
                               dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  TempDir dir;
};

TEST_F(SummaryColumns, CsvHasOneColumnPerOverriddenKeyLast) {
  const CliResult r =
      runCli({"summary", "r10.h5", "r20.h5", "plain.h5", "--format", "csv"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = splitLines(r.output);
  ASSERT_EQ(rows.size(), 4u);
  const std::string& header = rows[0];
  EXPECT_NE(header.find(",set:duration_s,set:output.rate_hz"), std::string::npos) << header;
  EXPECT_EQ(header.substr(header.size() - std::string("set:output.rate_hz").size()),
            "set:output.rate_hz");
  EXPECT_EQ(rows[1].substr(rows[1].size() - 7), ",0.5,10");
  EXPECT_EQ(rows[2].substr(rows[2].size() - 7), ",0.5,20");
  EXPECT_EQ(rows[3].substr(rows[3].size() - 5), ",0.2,");  // no rate override: empty
  // Every row has as many cells as the header (the CSV a data frame reads as is).
  const auto cells = [](const std::string& l) { return std::count(l.begin(), l.end(), ','); };
  for (const std::string& l : rows)
    EXPECT_EQ(cells(l), cells(header));
}

TEST_F(SummaryColumns, ColumnsSelectsInOrderForEveryFormat) {
  const CliResult csv = runCli({"summary", "r10.h5", "r20.h5", "--format", "csv", "--columns",
                                "set:output.rate_hz,run,status"},
                               dir.path());
  ASSERT_EQ(csv.exit_code, 0) << csv.output;
  EXPECT_EQ(csv.output, "set:output.rate_hz,run,status\n10,r10,completed\n20,r20,completed\n");
  const CliResult md = runCli({"summary", "r10.h5", "--format", "markdown", "--columns",
                               "run,samples"},
                              dir.path());
  ASSERT_EQ(md.exit_code, 0) << md.output;
  EXPECT_EQ(md.output, "| run | samples |\n| --- | --- |\n| r10 | 6 |\n");
  const CliResult text = runCli({"summary", "r10.h5", "r20.h5", "--format", "table",
                                 "--columns", "run,samples"},
                                dir.path());
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_EQ(text.output, "run  samples\nr10        6\nr20       11\n");
}

TEST_F(SummaryColumns, UnknownColumnIsAnErrorListingTheNames) {
  const CliResult r = runCli({"summary", "r10.h5", "--columns", "run,peak_trust"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown column 'peak_trust'; the columns are: run, file,"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("set:output.rate_hz"), std::string::npos);
  EXPECT_NE(r.output.find("summary --list-columns"), std::string::npos) << r.output;
}

TEST_F(SummaryColumns, DefaultTableFitsInAWideTerminal) {
  const CliResult r =
      runCli({"summary", "r10.h5", "r20.h5", "plain.h5", "--format", "table"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = splitLines(r.output);
  ASSERT_EQ(rows.size(), 4u);
  std::istringstream header(rows[0]);
  std::vector<std::string> names;
  for (std::string n; header >> n;)
    names.push_back(n);
  ASSERT_GE(names.size(), 5u) << rows[0];
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 5),
            (std::vector<std::string>{"run", "set:duration_s", "set:output.rate_hz", "controller",
                                      "status"}));
  for (const std::string& l : rows) {
    const auto columns =
        std::count_if(l.begin(), l.end(), [](char c) { return (c & 0xC0) != 0x80; });
    EXPECT_LE(columns, 120) << l;
  }
}

TEST(SummaryTableUnit, DefaultColumnsDropWhatDoesNotFit) {
  SummaryTable t;
  t.names = {"run", "controller", "status", "peak_thrust_n"};
  t.rows = {{std::string(50, 'r'), std::string("smc"), std::string("completed"), 1.0}};
  // Markdown widths ("| " + cell + " " each, "|" at the end): 1 + 53 (run) + 12 (status) = 66,
  // + 16 (peak_thrust_n) = 82, + 13 (controller) = 95; taken by priority while they fit (a
  // narrower column after one that did not fit still may), shown in CSV order.
  EXPECT_EQ(defaultColumns(t, 95), (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(defaultColumns(t, 90), (std::vector<std::size_t>{0, 2, 3}));
  EXPECT_EQ(defaultColumns(t, 70), (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(defaultColumns(t, 60), (std::vector<std::size_t>{0}));
  // The aligned text table (cells two spaces apart) is narrower: 52 + 11 + 15 + 12 = 90.
  EXPECT_EQ(defaultColumns(t, 90, false), (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(defaultColumns(t, 89, false), (std::vector<std::size_t>{0, 2, 3}));
  // A thrust column without a value in any run is left out (kinematic-only, ideal actuation).
  t.rows[0][3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(defaultColumns(t, 95), (std::vector<std::size_t>{0, 1, 2}));
}

// A study of the paper's runs (names of 25 characters, every metric filled): the cost, the
// peak thrust, is among the columns that fit, ahead of the IAEs and the settling time.
TEST(SummaryTableUnit, DefaultColumnsOfLongRunNamesKeepThePeakThrust) {
  SummaryTable t;
  t.names = {"run",     "status",    "final_error_m", "final_error_rad", "iae_m_s",
             "iae_rad_s", "max_settling_s", "peak_thrust_n"};
  for (int i = 0; i < 10; ++i)
    t.rows.push_back({std::string("fig9_fl_table3_kp200_fast"), std::string("completed"),
                      0.0123456, 0.0234567, 1.23456, 12.3456, 123.456, 3.12345});
  const std::vector<std::size_t> c = defaultColumns(t);
  EXPECT_NE(std::find(c.begin(), c.end(), 7u), c.end()) << "peak_thrust_n left out";
  EXPECT_NE(std::find(c.begin(), c.end(), 2u), c.end());
  EXPECT_NE(std::find(c.begin(), c.end(), 3u), c.end());
}

// run_name joins the default columns (after run) where it says more than the scenario's name.
TEST(SummaryTableUnit, DefaultColumnsShowTheRunNameWhereItDiffers) {
  SummaryTable t;
  t.names = {"run", "scenario", "run_name", "status"};
  t.rows = {{std::string("a"), std::string("fig2_smc"), std::string("fig2_smc"),
             std::string("completed")}};
  EXPECT_EQ(defaultColumns(t), (std::vector<std::size_t>{0, 3}));
  t.rows.push_back({std::string("b"), std::string("fig2_smc"),
                    std::string("fig2_smc [controller=gsta]"), std::string("completed")});
  EXPECT_EQ(defaultColumns(t), (std::vector<std::size_t>{0, 2, 3}));
}

/// Display columns of a line (UTF-8 continuation bytes take none).
std::size_t displayColumns(const std::string& l) {
  return static_cast<std::size_t>(
      std::count_if(l.begin(), l.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

// One paper run (SMC with allocation, four task groups): the default table and markdown fit
// 120 columns and show how well it tracked and at what cost.
TEST(SummaryDefault, OnePaperRunFitsATerminalWithTrackingAndCost) {
  TempDir dir;
  const CliResult run =
      runCli({"run", sourcePath("scenarios/paper/fig2_smc_fast.yaml"), "--set", "duration_s=1",
              "--set", "output.links=false", "-q", "-o", "fig2_smc_fast.h5"},
             dir.path());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* format : {"table", "markdown"}) {
    const CliResult r = runCli({"summary", "fig2_smc_fast.h5", "--format", format}, dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto rows = splitLines(r.output);
    ASSERT_GE(rows.size(), 2u) << r.output;
    for (const std::string& l : rows)
      EXPECT_LE(displayColumns(l), 120u) << format << ": " << l;
    for (const char* c : {"run", "status", "iae_m_s", "iae_rad_s", "max_settling_s",
                          "final_error_m", "final_error_rad", "peak_thrust_n"})
      EXPECT_NE(rows[0].find(c), std::string::npos) << format << ": " << c << "\n" << rows[0];
    // Allocation mode: no required-thrust column, whatever T+ says.
    EXPECT_EQ(r.output.find("required"), std::string::npos) << r.output;
  }
}

TEST(SummaryDefault, ListColumnsNamesEveryColumnWithUnitAndMeaning) {
  TempDir dir;
  // Run files beside it are refused, not ignored.
  const CliResult with_file = runCli({"summary", "--list-columns", "x.h5"}, dir.path());
  EXPECT_EQ(with_file.exit_code, 2) << with_file.output;
  EXPECT_NE(with_file.output.find("--list-columns takes no run files"), std::string::npos);
  const CliResult r = runCli({"summary", "--list-columns"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto lines = splitLines(r.output);
  const auto lineOf = [&](const std::string& name) -> std::string {
    for (const std::string& l : lines)
      if (l.rfind(name + " ", 0) == 0) return l;
    return "";
  };
  const auto check = [&](const std::string& name, const std::string& unit,
                         const std::string& meaning) {
    const std::string l = lineOf(name);
    ASSERT_FALSE(l.empty()) << name << " is not listed:\n" << r.output;
    std::istringstream in(l.substr(name.size()));
    std::string listed_unit;
    in >> listed_unit;
    EXPECT_EQ(listed_unit, unit.empty() ? "-" : unit.substr(0, unit.find(' '))) << l;
    EXPECT_NE(l.find(meaning), std::string::npos) << l;
    EXPECT_FALSE(meaning.empty()) << name;
  };
  std::size_t count = 0;
  for (const RunColumn& c : runColumns()) {
    check(c.name, c.unit, c.meaning);
    ++count;
  }
  for (const GroupColumn& c : groupColumns()) {
    check("<group>." + c.name,
          c.unit == "group"     ? "m|rad"
          : c.unit == "group s" ? "m"
                                : c.unit,
          c.meaning);
    ++count;
  }
  for (const SegmentColumn& c : segmentColumns()) {
    check("<group>.seg<j>." + c.name,
          c.unit == "group"     ? "m|rad"
          : c.unit == "group s" ? "m"
                                : c.unit,
          c.meaning);
    ++count;
  }
  EXPECT_FALSE(lineOf("set:<key>").empty()) << r.output;
  EXPECT_EQ(lines.size(), count + 2) << "one line of explanation, one per column, set:<key>";
  // The required thrust's line states the threshold of sigma_min(T).
  EXPECT_NE(lineOf("peak_thrust_required_n").find("sigma_min(T) > 0.01"), std::string::npos)
      << lineOf("peak_thrust_required_n");
}

TEST(RunProgress, PlainLinesStartWithTheLabelAndAnIsoTime) {
  TempDir dir;
  const CliResult r = runCli({"run", exampleScenarioPath(), "--set", "duration_s=0.5", "-o",
                              "a.h5", "--label", "case_0007", "--progress-interval", "0.001"},
                             dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::regex line(R"(^case_0007 \d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ progress: t = )");
  int progress = 0;
  for (const std::string& l : splitLines(r.output))
    if (l.find("progress:") != std::string::npos) {
      EXPECT_TRUE(std::regex_search(l, line)) << l;
      ++progress;
    }
  EXPECT_GE(progress, 1) << r.output;
}

}  // namespace
}  // namespace aiauv::test
