// `aiauv-sim compare` and compareFiles (include/aiauv/analysis/hdf5_compare.hpp): the pass rule
// |a - b| <= atol + rtol |b| at its edge, each tolerance on its own, NaN and Inf, missing,
// extra and reshaped datasets, --datasets and --exclude, the worst element's index, time and
// values in the report, and exit codes 0 / 1 / 2.
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/analysis/hdf5_compare.hpp"
#include "aiauv/io/hdf5_writer.hpp"
#include "aiauv/app/exit_codes.hpp"
#include "aiauv/io/input_error.hpp"
#include "support/mini_json.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// A small run-like file: 5 samples at 10 Hz, a 5 x 3 and a 5 x 2 series, a fixed vector,
/// names and provenance. Tests change a copy and write it as A or B.
struct SampleFile {
  std::vector<double> time{0.0, 0.1, 0.2, 0.3, 0.4};
  std::vector<double> position{0.0, 1.0, 2.0, 0.5, 1.5, 2.5, 1.0, 2.0,
                               3.0, 1.5, 2.5, 3.5, 2.0, 3.0, 4.0};
  std::vector<double> task{0.0, -1.0, 0.1, -0.9, 0.2, -0.8, 0.3, -0.7, 0.4, -0.6};
  std::vector<double> limits{1000.0, 0.0, 30.0};
  std::vector<std::string> joint_names{"joint1", "joint2"};
  std::string robot_text = "name: probe\n";
  bool with_task = true;
  bool with_extra = false;

  void write(const std::string& path) const {
    Hdf5Writer w(path);
    const int rows = static_cast<int>(time.size());
    w.writeArray("/time", time, {rows}, "s");
    w.writeArray("/base/position", position, {rows, 3}, "m");
    if (with_task) w.writeArray("/tasks/head/value", task, {rows, 2}, "m");
    if (with_extra) w.writeArray("/base/extra", {1.0}, {1}, "");
    w.writeArray("/model/thrust_limits", limits, {3}, "N");
    w.writeStrings("/model/joint_names", joint_names);
    w.writeStrings("/provenance/robot_file", {robot_text});
    w.setAttribute("/", "wall_time_s", static_cast<double>(path.size()));  // differs: ignored
    w.close();
  }
};

/// The datasets compared by default (every one but /provenance), sorted.
const std::vector<std::string> kDefaultDatasets{
    "/base/position", "/model/joint_names", "/model/thrust_limits", "/tasks/head/value", "/time"};

std::vector<std::string> paths(const CompareResult& r) {
  std::vector<std::string> out;
  for (const DatasetComparison& c : r.datasets)
    out.push_back(c.path);
  return out;
}

const DatasetComparison& entry(const CompareResult& r, const std::string& path) {
  for (const DatasetComparison& c : r.datasets)
    if (c.path == path) return c;
  throw std::runtime_error("no comparison entry for " + path);
}

std::string g17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

class CompareFiles : public ::testing::Test {
 protected:
  /// Writes the reference as B and `a` as A, and compares them.
  CompareResult compare(const SampleFile& a, const CompareOptions& options = {}) {
    a.write(pathA());
    reference_.write(pathB());
    return compareFiles(pathA(), pathB(), options);
  }
  std::string pathA() const { return dir_.file("a.h5"); }
  std::string pathB() const { return dir_.file("b.h5"); }

  TempDir dir_;
  SampleFile reference_;
};

TEST_F(CompareFiles, IdenticalFilesPassAndProvenanceIsLeftOut) {
  SampleFile a = reference_;
  a.robot_text = "name: probe  # a comment\n";  // under /provenance: not compared by default
  const CompareResult r = compare(a);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.differing(), 0);
  EXPECT_EQ(paths(r), kDefaultDatasets);
  for (const DatasetComparison& c : r.datasets) {
    EXPECT_EQ(c.status, CompareStatus::kOk) << c.path;
    EXPECT_EQ(c.max_abs_diff, 0.0) << c.path;
    EXPECT_FALSE(c.has_worst) << c.path;
  }
  EXPECT_EQ(entry(r, "/base/position").elements, 15);
  EXPECT_TRUE(entry(r, "/model/joint_names").is_string);
}

TEST_F(CompareFiles, PassesJustInsideAndFailsJustOutsideAtolPlusRtolTimesB) {
  CompareOptions options;
  options.rtol = 1e-6;
  options.atol = 1e-9;
  const size_t element = 2 * 3 + 1;  // row 2 (t = 0.2), column 1
  const double b = reference_.position[element];
  ASSERT_EQ(b, 2.0);
  const double tol = options.atol + options.rtol * b;

  SampleFile inside = reference_;
  inside.position[element] = b + 0.99 * tol;
  const CompareResult r_in = compare(inside, options);
  EXPECT_TRUE(r_in.ok());
  const DatasetComparison& ok = entry(r_in, "/base/position");
  EXPECT_EQ(ok.status, CompareStatus::kOk);
  EXPECT_EQ(ok.failing, 0);
  EXPECT_NEAR(ok.max_abs_diff, 0.99 * tol, 1e-15);
  EXPECT_TRUE(ok.has_worst);  // a difference within tolerance still has a worst element

  SampleFile outside = reference_;
  outside.position[element] = b + 1.01 * tol;
  // A smaller difference elsewhere, well inside its tolerance: not the worst element.
  outside.position[13] += 0.5 * (options.atol + options.rtol * outside.position[13]);
  const CompareResult r_out = compare(outside, options);
  EXPECT_FALSE(r_out.ok());
  EXPECT_EQ(r_out.differing(), 1);
  const DatasetComparison& diff = entry(r_out, "/base/position");
  EXPECT_EQ(diff.status, CompareStatus::kDiff);
  EXPECT_EQ(diff.failing, 1);
  EXPECT_EQ(diff.elements, 15);
  EXPECT_NEAR(diff.max_abs_diff, 1.01 * tol, 1e-15);
  EXPECT_NEAR(diff.max_rel_diff, 1.01 * tol / b, 1e-15);
  ASSERT_TRUE(diff.has_worst);
  EXPECT_EQ(diff.worst_index, (std::vector<std::int64_t>{2, 1}));
  EXPECT_EQ(diff.worst_a, outside.position[element]);
  EXPECT_EQ(diff.worst_b, b);
  ASSERT_TRUE(diff.has_worst_time);
  EXPECT_EQ(diff.worst_time, 0.2);
  for (const char* p : {"/time", "/tasks/head/value", "/model/joint_names"})
    EXPECT_EQ(entry(r_out, p).status, CompareStatus::kOk) << p;
}

TEST_F(CompareFiles, TheRelativeToleranceAloneDecidesForLargeValues) {
  SampleFile a = reference_;
  a.limits[0] = 1000.0 + 5e-5;  // relative difference 5e-8
  CompareOptions options;
  options.atol = 0.0;
  options.rtol = 1e-7;
  EXPECT_TRUE(compare(a, options).ok());
  options.rtol = 1e-8;
  const CompareResult r = compare(a, options);
  EXPECT_FALSE(r.ok());
  const DatasetComparison& c = entry(r, "/model/thrust_limits");
  EXPECT_EQ(c.status, CompareStatus::kDiff);
  EXPECT_EQ(c.worst_index, (std::vector<std::int64_t>{0}));
  EXPECT_FALSE(c.has_worst_time);  // 3 elements, /time has 5: no time for this row
  // A generous absolute tolerance alone also passes it.
  options.rtol = 0.0;
  options.atol = 1e-4;
  EXPECT_TRUE(compare(a, options).ok());
}

TEST_F(CompareFiles, TheAbsoluteToleranceAloneDecidesAtZero) {
  SampleFile a = reference_;
  a.limits[1] = 1e-10;  // the reference is 0: no relative tolerance helps
  CompareOptions options;
  options.rtol = 1e-3;
  options.atol = 1e-9;
  EXPECT_TRUE(compare(a, options).ok());
  options.atol = 1e-11;
  const CompareResult r = compare(a, options);
  EXPECT_FALSE(r.ok());
  const DatasetComparison& c = entry(r, "/model/thrust_limits");
  EXPECT_EQ(c.worst_index, (std::vector<std::int64_t>{1}));
  EXPECT_EQ(c.max_abs_diff, 1e-10);
  EXPECT_EQ(c.max_rel_diff, kInf);  // relative to zero
}

TEST_F(CompareFiles, BIsTheReference) {
  // |a - b| = 1 with rtol 0.3: outside 0.3 |b| for b = 3, inside for b = 4 (the pair swapped).
  CompareOptions options;
  options.rtol = 0.3;
  options.atol = 0.0;
  SampleFile a = reference_;
  a.limits[2] = 4.0;
  reference_.limits[2] = 3.0;
  EXPECT_FALSE(compare(a, options).ok());
  a.limits[2] = 3.0;
  reference_.limits[2] = 4.0;
  EXPECT_TRUE(compare(a, options).ok());
}

TEST_F(CompareFiles, NaNMatchesOnlyNaNAndInfMatchesOnlyTheSameInf) {
  reference_.task[3] = kNaN;
  reference_.task[4] = kInf;
  reference_.task[5] = -kInf;
  SampleFile a = reference_;
  EXPECT_TRUE(compare(a).ok());  // NaN at the same place, the same infinities

  CompareOptions loose;
  loose.rtol = 1.0;
  loose.atol = 1e300;
  struct Case {
    size_t element;
    double value;
  };
  for (const Case& c :
       {Case{3, 0.0}, Case{4, -kInf}, Case{4, 1e308}, Case{6, kNaN}, Case{6, kInf}}) {
    SCOPED_TRACE(std::to_string(c.element) + " = " + g17(c.value));
    SampleFile changed = reference_;
    changed.task[c.element] = c.value;
    const CompareResult r = compare(changed, loose);  // no tolerance covers these
    EXPECT_FALSE(r.ok());
    const DatasetComparison& d = entry(r, "/tasks/head/value");
    EXPECT_EQ(d.status, CompareStatus::kDiff);
    EXPECT_EQ(d.failing, 1);
    EXPECT_EQ(d.max_abs_diff, kInf);
    EXPECT_EQ(d.worst_index, (std::vector<std::int64_t>{static_cast<std::int64_t>(c.element / 2),
                                                        static_cast<std::int64_t>(c.element % 2)}));
  }
}

TEST_F(CompareFiles, MissingExtraAndReshapedDatasetsAreDifferences) {
  SampleFile no_task = reference_;
  no_task.with_task = false;
  CompareResult r = compare(no_task);
  EXPECT_EQ(r.differing(), 1);
  const DatasetComparison& missing = entry(r, "/tasks/head/value");
  EXPECT_EQ(missing.status, CompareStatus::kMissing);
  EXPECT_FALSE(missing.in_a);
  EXPECT_TRUE(missing.in_b);
  EXPECT_EQ(missing.message, "only in " + pathB() + ", not in " + pathA());

  SampleFile extra = reference_;
  extra.with_extra = true;
  r = compare(extra);
  EXPECT_EQ(r.differing(), 1);
  EXPECT_EQ(entry(r, "/base/extra").status, CompareStatus::kMissing);
  EXPECT_TRUE(entry(r, "/base/extra").in_a);

  // A longer run: every time series changes shape.
  SampleFile longer = reference_;
  longer.time.push_back(0.5);
  longer.position.insert(longer.position.end(), {2.5, 3.5, 4.5});
  longer.task.insert(longer.task.end(), {0.5, -0.5});
  r = compare(longer);
  EXPECT_EQ(r.differing(), 3);
  const DatasetComparison& shape = entry(r, "/base/position");
  EXPECT_EQ(shape.status, CompareStatus::kShape);
  EXPECT_EQ(shape.shape_a, (std::vector<std::int64_t>{6, 3}));
  EXPECT_EQ(shape.shape_b, (std::vector<std::int64_t>{5, 3}));
  EXPECT_EQ(shape.message, "A is 6 x 3, B is 5 x 3");
  EXPECT_EQ(entry(r, "/time").status, CompareStatus::kShape);
  EXPECT_EQ(entry(r, "/model/thrust_limits").status, CompareStatus::kOk);
}

TEST_F(CompareFiles, StringsMustBeEqualAndTypesMustAgree) {
  SampleFile a = reference_;
  a.joint_names[1] = "joint_2";
  CompareResult r = compare(a);
  const DatasetComparison& names = entry(r, "/model/joint_names");
  EXPECT_EQ(names.status, CompareStatus::kDiff);
  EXPECT_EQ(names.failing, 1);
  EXPECT_EQ(names.worst_index, (std::vector<std::int64_t>{1}));
  EXPECT_EQ(names.worst_string_a, "joint_2");
  EXPECT_EQ(names.worst_string_b, "joint2");

  // Numbers in A where B has strings.
  {
    Hdf5Writer w(pathA());
    w.writeArray("/model/joint_names", {1.0, 2.0}, {2}, "");
    w.close();
  }
  r = compareFiles(pathA(), pathB(), [] {
    CompareOptions o;
    o.datasets = {"/model/joint_names"};
    return o;
  }());
  ASSERT_EQ(r.datasets.size(), 1u);
  EXPECT_EQ(r.datasets[0].status, CompareStatus::kType);
  EXPECT_EQ(r.datasets[0].message, "A holds numbers, B holds strings");
}

TEST_F(CompareFiles, DatasetsRestrictsTheComparisonToPathsAndGroupPrefixes) {
  SampleFile a = reference_;
  a.task[0] = 42.0;
  a.robot_text = "changed";
  CompareOptions options;
  options.datasets = {"/base", "time/"};  // a group and a dataset, written loosely
  CompareResult r = compare(a, options);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(paths(r), (std::vector<std::string>{"/base/position", "/time"}));

  options.datasets = {"/tasks"};
  r = compare(a, options);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(paths(r), (std::vector<std::string>{"/tasks/head/value"}));

  // Whole components only: "/bas" is not "/base", and names nothing: a difference.
  options.datasets = {"/bas", "/base/position"};
  r = compare(a, options);
  EXPECT_EQ(r.differing(), 1);
  EXPECT_EQ(entry(r, "/bas").status, CompareStatus::kMissing);
  EXPECT_EQ(entry(r, "/bas").message, "requested, but no such dataset or group in either file");
  EXPECT_EQ(entry(r, "/base/position").status, CompareStatus::kOk);

  // A requested dataset in only one file.
  a.with_task = false;
  options.datasets = {"/tasks/head/value"};
  r = compare(a, options);
  EXPECT_EQ(entry(r, "/tasks/head/value").status, CompareStatus::kMissing);

  // Naming something under /provenance compares it despite the default exclusion.
  options.datasets = {"/provenance/robot_file"};
  r = compare(a, options);
  EXPECT_EQ(paths(r), (std::vector<std::string>{"/provenance/robot_file"}));
  EXPECT_EQ(r.datasets[0].status, CompareStatus::kDiff);
}

TEST_F(CompareFiles, ExcludeLeavesOutPrefixesUnlessAMoreSpecificIncludeNamesThem) {
  SampleFile a = reference_;
  a.task[0] = 42.0;
  CompareOptions options;
  options.exclude.push_back("/tasks");
  CompareResult r = compare(a, options);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(entry(r, "/base/position").status, CompareStatus::kOk);
  options.datasets = {"/tasks/head"};
  EXPECT_FALSE(compare(a, options).ok());
}

TEST_F(CompareFiles, UnreadableFilesAndBadTolerancesThrow) {
  reference_.write(pathB());
  try {
    compareFiles(dir_.file("missing.h5"), pathB());
    FAIL() << "no exception";
  } catch (const CompareInputError& e) {
    EXPECT_EQ(e.file(), dir_.file("missing.h5"));
    EXPECT_EQ(e.reason(), "no such file");
  }
  const std::string junk = dir_.write("junk.h5", "not HDF5 at all\n");
  try {
    compareFiles(pathB(), junk);
    FAIL() << "no exception";
  } catch (const CompareInputError& e) {
    EXPECT_EQ(e.file(), junk);
    EXPECT_EQ(e.reason(), "not an HDF5 file");
  }
  for (double bad : {-1e-9, kNaN, kInf}) {
    CompareOptions options;
    options.rtol = bad;
    EXPECT_THROW(compareFiles(pathB(), pathB(), options), std::invalid_argument);
    options = {};
    options.atol = bad;
    EXPECT_THROW(compareFiles(pathB(), pathB(), options), std::invalid_argument);
  }
}

// ---- the command line ----------------------------------------------------------------------

class CliCompare : public ::testing::Test {
 protected:
  CliCompare() { reference_.write(dir_.file("b.h5")); }
  CliResult compare(const SampleFile& a, std::vector<std::string> extra_args = {}) {
    a.write(dir_.file("a.h5"));
    std::vector<std::string> args{"compare", "a.h5", "b.h5"};
    args.insert(args.end(), extra_args.begin(), extra_args.end());
    return runCli(args, dir_.path());
  }

  TempDir dir_;
  SampleFile reference_;
};

bool contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

TEST_F(CliCompare, IdenticalFilesExitWith0) {
  const CliResult r = compare(reference_);
  EXPECT_EQ(r.exit_code, exit_code::kOk) << r.output;
  EXPECT_TRUE(contains(r.output,
                       "compare: a.h5 against the reference b.h5 (rtol 1e-09, atol "
                       "1e-12)\n"))
      << r.output;
  EXPECT_TRUE(contains(r.output, "ok       /base/position        max abs 0")) << r.output;
  EXPECT_TRUE(contains(r.output, "ok       /model/joint_names    2 strings equal")) << r.output;
  EXPECT_TRUE(contains(r.output, "ok       /time                 max abs 0          max rel 0\n"))
      << r.output;  // no trailing blanks
  EXPECT_TRUE(contains(r.output, "compare: 5 datasets, 0 differ\n")) << r.output;
  EXPECT_FALSE(contains(r.output, "/provenance")) << r.output;
}

TEST_F(CliCompare, ReportsTheWorstElementWithItsTimeAndValuesAndExitsWith1) {
  SampleFile a = reference_;
  a.position[7] = 2.0 + 3e-6;  // row 2, column 1; tolerance 1e-9 + 1e-6 * 2
  a.position[8] = 3.0 + 1e-7;  // inside its tolerance
  const std::vector<std::string> tolerances{"--rtol", "1e-6", "--atol", "1e-9"};
  const CliResult r = compare(a, tolerances);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const std::string line =
      "DIFF     /base/position        max abs 3e-06      max rel 1.5e-06    "
      "1 of 15 outside, worst [2, 1] (t = 0.2): A " +
      g17(a.position[7]) + ", B 2\n";
  EXPECT_TRUE(contains(r.output, line)) << r.output << "expected:\n" << line;
  EXPECT_TRUE(contains(r.output, "ok       /time")) << r.output;
  EXPECT_TRUE(contains(r.output, "compare: 5 datasets, 1 differ\n")) << r.output;

  // --quiet: only the failure and the summary.
  const CliResult quiet = compare(a, {"--rtol", "1e-6", "--atol", "1e-9", "-q"});
  EXPECT_EQ(quiet.exit_code, 1);
  EXPECT_EQ(quiet.output, line + "compare: 5 datasets, 1 differ\n");

  // Loose enough: 0.
  EXPECT_EQ(compare(a, {"--rtol", "2e-6"}).exit_code, exit_code::kOk);
}

TEST_F(CliCompare, MissingExtraAndReshapedDatasetsExitWith1) {
  SampleFile no_task = reference_;
  no_task.with_task = false;
  CliResult r = compare(no_task);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "missing  /tasks/head/value     only in b.h5, not in a.h5"))
      << r.output;

  SampleFile extra = reference_;
  extra.with_extra = true;
  r = compare(extra);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "missing  /base/extra")) << r.output;

  SampleFile shorter = reference_;
  shorter.time.pop_back();
  shorter.position.resize(12);
  shorter.task.resize(8);
  r = compare(shorter);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "shape    /time                 A is 4, B is 5")) << r.output;
  EXPECT_TRUE(contains(r.output, "compare: 5 datasets, 3 differ")) << r.output;
}

TEST_F(CliCompare, DatasetsAndExcludeRestrictTheComparison) {
  SampleFile a = reference_;
  a.task[9] = 0.0;
  EXPECT_EQ(compare(a).exit_code, 1);
  CliResult r = compare(a, {"--datasets", "/base", "/time"});
  EXPECT_EQ(r.exit_code, exit_code::kOk) << r.output;
  EXPECT_TRUE(contains(r.output, "compare: 2 datasets, 0 differ")) << r.output;
  EXPECT_EQ(compare(a, {"--datasets=/base,/model"}).exit_code, exit_code::kOk);
  EXPECT_EQ(compare(a, {"--exclude", "/tasks"}).exit_code, exit_code::kOk);
  r = compare(a, {"--datasets", "/tasks"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "worst [4, 1] (t = 0.4): A 0, B -0.59999999999999998"))
      << r.output;

  r = compare(a, {"--datasets", "/base/position", "/nosuch"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(
      contains(r.output, "missing  /nosuch         requested, but no such dataset or group"))
      << r.output;
}

TEST_F(CliCompare, UnreadableInputAndBadUsageExitWith2) {
  dir_.write("junk.h5", "plain text\n");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases{
      {{"compare", "missing.h5", "b.h5"}, "error: missing.h5: no such file\n"},
      {{"compare", "b.h5", "junk.h5"}, "error: junk.h5: not an HDF5 file\n"},
      {{"compare", "b.h5", "b.h5", "--rtol=-1"}, "error: --rtol: must be a finite non-negative"},
      {{"compare", "b.h5", "b.h5", "--atol", "nan"}, "error: --atol: must be a finite"},
      {{"compare", "b.h5"}, ""},
      {{"compare", "b.h5", "b.h5", "--rtol", "x"}, ""},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args.back());
    const CliResult r = runCli(c.args, dir_.path());
    EXPECT_EQ(r.exit_code, exit_code::kUsage) << r.output;
    EXPECT_TRUE(contains(r.output, c.message)) << r.output;
    EXPECT_FALSE(contains(r.output, "compare: ")) << r.output;  // no report
  }
}

TEST_F(CliCompare, JsonReport) {
  SampleFile a = reference_;
  a.position[7] = 2.5;
  a.joint_names[0] = "first";
  const CliResult r = compare(a, {"--json"});
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const JsonValue j = parseJson(r.output);
  EXPECT_EQ(j["file_a"].string, "a.h5");
  EXPECT_EQ(j["rtol"].number, 1e-9);
  EXPECT_EQ(j["compared"].number, 5);
  EXPECT_EQ(j["differing"].number, 2);
  ASSERT_EQ(j["datasets"].array.size(), 5u);
  const JsonValue& position = j["datasets"][0];
  EXPECT_EQ(position["path"].string, "/base/position");
  EXPECT_EQ(position["status"].string, "DIFF");
  EXPECT_EQ(position["shape_b"].asVector(), (VecX(2) << 5, 3).finished());
  EXPECT_EQ(position["failing"].number, 1);
  EXPECT_EQ(position["max_abs_diff"].number, 0.5);
  EXPECT_EQ(position["worst"]["index"].asVector(), (VecX(2) << 2, 1).finished());
  EXPECT_EQ(position["worst"]["a"].number, 2.5);
  EXPECT_EQ(position["worst"]["b"].number, 2.0);
  EXPECT_EQ(position["worst"]["time"].number, 0.2);
  const JsonValue& names = j["datasets"][1];
  EXPECT_EQ(names["worst"]["a"].string, "first");
  EXPECT_FALSE(j["datasets"][2].has("worst"));
}

TEST(CliCompareRun, ARunMatchesItselfAndARepeatButNotARunOfAnotherLength) {
  TempDir dir;
  const std::string scenario = exampleScenarioPath();
  for (const auto& [file, duration] :
       {std::pair<const char*, const char*>{"x.h5", "1"}, {"y.h5", "1"}, {"short.h5", "0.5"}}) {
    const CliResult run =
        runCli({"run", scenario, "--set", std::string("duration_s=") + duration, "-o", file, "-q"},
               dir.path());
    ASSERT_EQ(run.exit_code, exit_code::kOk) << run.output;
  }
  CliResult r = runCli({"compare", "x.h5", "x.h5"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kOk) << r.output;
  EXPECT_TRUE(contains(r.output, "ok       /base/position")) << r.output;
  EXPECT_TRUE(contains(r.output, "ok       /model/link_names")) << r.output;
  // Another run of the same scenario: wall time and creation time differ (attributes, not
  // compared), the datasets are bit for bit the same.
  r = runCli({"compare", "y.h5", "x.h5", "--rtol", "0", "--atol", "0", "-q"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kOk) << r.output;
  r = runCli({"compare", "short.h5", "x.h5", "-q"}, dir.path());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "A is 26, B is 51")) << r.output;
  // Only the fixed datasets have the same shape.
  r = runCli({"compare", "short.h5", "x.h5", "-q", "--datasets", "/model"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kOk) << r.output;
}

}  // namespace
}  // namespace aiauv::test
