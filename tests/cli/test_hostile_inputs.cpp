// Hostile and malformed inputs (docs/reliability.md, "Hostile and malformed inputs"): YAML
// alias bombs and deep nesting, inputs that are not regular files or not UTF-8, one strict path
// for files inlined by --set, the config search order, plausibility ranges, corrupt HDF5 run
// files, outputs that are inputs, and summary segments. One test per row of the table.
#include <fcntl.h>
#include <hdf5.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#define AIAUV_TEST_HAS_LSAN 1
#else
#define AIAUV_TEST_HAS_LSAN 0
#endif

#include "aiauv/io/hdf5_reader.hpp"
#include "aiauv/io/hdf5_writer.hpp"
#include "aiauv/app/exit_codes.hpp"
#include "aiauv/io/input_error.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/analysis/run_metrics.hpp"
#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/app/study.hpp"
#include "aiauv/io/state_loader.hpp"
#include "io/yaml_reader.hpp"
#include "support/input_error_capture.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

namespace fs = std::filesystem;

const char* const kScenario =
    "name: hostile_probe\n"
    "robot: robots/eelume_table1.yaml\n"
    "duration_s: 0.2\n"
    "integrator: {method: rk4, step_s: 1.0e-3}\n"
    "output: {rate_hz: 20}\n";

/// Nine levels of ten aliases each: a few hundred bytes that expand to 10^9 nodes.
std::string aliasBomb(const std::string& key) {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 9; ++i) {
    const std::string p = "*a" + std::to_string(i - 1);
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [" + p;
    for (int j = 1; j < 10; ++j)
      text += ", " + p;
    text += "]\n";
  }
  return text + key + ": *a9\n";
}


bool contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

/// Seconds f takes.
template <typename F>
double secondsFor(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Generous against a loaded machine; without the limit the same inputs take minutes.
constexpr double kQuick_s = 5.0;

// ---- YAML limits -----------------------------------------------------------------------------

TEST(HostileInputs, AliasBombInAScenarioIsRefusedQuickly) {
  TempDir dir;
  const std::string path =
      dir.write("bomb.yaml", std::string(kScenario) + aliasBomb("description"));
  InputError e("", "", 0, "");
  EXPECT_LT(secondsFor([&] { e = catchInputError([&] { loadScenario(path); }); }), kQuick_s);
  EXPECT_EQ(e.file(), path);
  EXPECT_TRUE(contains(e.message(), "alias expansion")) << e.what();
}

TEST(HostileInputs, AliasBombInAReferencedRobotFileNamesThatFile) {
  TempDir dir;
  const std::string robot = dir.write("robots/bomb.yaml", "name: bomb\n" + aliasBomb("links"));
  const std::string path = dir.write("s.yaml", "robot: robots/bomb.yaml\nduration_s: 1\n");
  InputError e("", "", 0, "");
  EXPECT_LT(secondsFor([&] { e = catchInputError([&] { loadScenario(path); }); }), kQuick_s);
  EXPECT_EQ(e.file(), robot) << e.what();
  EXPECT_TRUE(contains(e.message(), "alias expansion")) << e.what();
}

TEST(HostileInputs, AliasBombInASetValueIsRefusedQuickly) {
  TempDir dir;
  const std::string path = dir.write("s.yaml", kScenario);
  std::string value = "{a0: &a0 [x, x, x, x, x, x, x, x, x, x]";
  for (int i = 1; i <= 9; ++i) {
    const std::string p = "*a" + std::to_string(i - 1);
    value += ", a" + std::to_string(i) + ": &a" + std::to_string(i) + " [" + p + ", " + p + ", " +
             p + ", " + p + ", " + p + ", " + p + ", " + p + ", " + p + ", " + p + ", " + p + "]";
  }
  value += "}";
  InputError e("", "", 0, "");
  EXPECT_LT(secondsFor([&] {
              e = catchInputError([&] { loadScenario(path, {parseOverride("description=" + value)}); });
            }),
            kQuick_s);
  EXPECT_TRUE(contains(e.what(), "alias expansion")) << e.what();
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.keyPath(), "description");
}

TEST(HostileInputs, DeepNestingAndSelfReferencingAliasesAreRefused) {
  const std::string deep = "a: " + std::string(500, '[') + std::string(500, ']') + "\n";
  EXPECT_TRUE(
      contains(catchInputError([&] { io::parseString(deep, "deep.yaml"); }).message(), "nested deeper"));
  // Each must be refused; which check catches the cycle is yaml-cpp's business.
  catchInputError([&] { io::parseString("a: &a [1, *a]\n", "cycle.yaml"); });
}

// ---- files that are not regular, too large or not UTF-8 ---------------------------------------

TEST(HostileInputs, FifoScenarioIsRefusedWithoutBlocking) {
  TempDir dir;
  const std::string fifo = dir.file("s.yaml");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto load =
      std::async(std::launch::async, [&] { return catchInputError([&] { loadScenario(fifo); }); });
  if (load.wait_for(std::chrono::seconds(60)) != std::future_status::ready) {
    // Unblock the reader so that the test ends, then fail.
    const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    if (fd >= 0) ::close(fd);
    load.wait();
    FAIL() << "loading a FIFO blocked";
  }
  const InputError e = load.get();
  EXPECT_EQ(e.file(), fifo);
  EXPECT_TRUE(contains(e.message(), "FIFO")) << e.what();
}

TEST(HostileInputs, FifoRunFileIsRefusedWithoutBlocking) {
  TempDir dir;
  const std::string fifo = dir.file("run.h5");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto open = std::async(std::launch::async, [&]() -> std::string {
    try {
      const Hdf5Reader file(fifo);
    } catch (const Hdf5Error& e) {
      return e.what();
    }
    return "no error";
  });
  if (open.wait_for(std::chrono::seconds(60)) != std::future_status::ready) {
    const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    if (fd >= 0) ::close(fd);
    open.wait();
    FAIL() << "opening a FIFO as a run file blocked";
  }
  const std::string message = open.get();
  EXPECT_TRUE(contains(message, "is a FIFO (named pipe), not an HDF5 file")) << message;
}

TEST(HostileInputs, RobotThatIsADirectoryFifoOrLinkLoopSaysWhatItIs) {
  TempDir dir;
  fs::create_directories(dir.file("robots/dir.yaml"));
  ASSERT_EQ(::mkfifo(dir.file("robots/fifo.yaml").c_str(), 0600), 0);
  fs::create_symlink("loop_b.yaml", dir.file("robots/loop_a.yaml"));
  fs::create_symlink("loop_a.yaml", dir.file("robots/loop_b.yaml"));
  for (const auto& [name, what] : std::vector<std::pair<std::string, std::string>>{
           {"dir", "is a directory"}, {"fifo", "FIFO"}, {"loop_a", "symbolic link loop"}}) {
    const std::string path =
        dir.write("s.yaml", "robot: robots/" + name + ".yaml\nduration_s: 1\n");
    const InputError e = catchInputError([&] { loadScenario(path); });
    EXPECT_EQ(e.file(), dir.file("robots/" + name + ".yaml")) << e.what();
    EXPECT_TRUE(contains(e.message(), what)) << e.what();
  }
}

TEST(HostileInputs, DeviceAsRobotIsRefused) {
  const InputError e = catchInputError([] { loadRobotModel("/dev/zero"); });
  EXPECT_TRUE(contains(e.message(), "character device")) << e.what();
}

TEST(HostileInputs, FileAboveTheSizeLimitIsRefused) {
  TempDir dir;
  const std::string path = dir.file("big.yaml");
  {
    std::ofstream out(path);
    const std::string line = "# " + std::string(1022, 'x') + "\n";
    for (int i = 0; i < 17 * 1024; ++i)
      out << line;
  }
  const InputError e = catchInputError([&] { loadRobotModel(path); });
  EXPECT_TRUE(contains(e.message(), "too large")) << e.what();
}

TEST(HostileInputs, Utf16NulAndInvalidUtf8AreEncodingErrors) {
  TempDir dir;
  const std::string utf16 = dir.write("u16.yaml", std::string("\xFF\xFEn\0a\0", 6));
  EXPECT_TRUE(contains(catchInputError([&] { loadRobotModel(utf16); }).message(), "UTF-16"));
  const std::string nul = dir.write("nul.yaml", std::string("name: a\n\0b: 1\n", 14));
  const InputError e = catchInputError([&] { loadRobotModel(nul); });
  EXPECT_TRUE(contains(e.message(), "NUL byte")) << e.what();
  EXPECT_EQ(e.line(), 2);
  const std::string latin1 = dir.write("l1.yaml", "name: caf\xE9\n");
  EXPECT_TRUE(contains(catchInputError([&] { loadRobotModel(latin1); }).message(), "invalid UTF-8"));
}

// ---- one strict path for --set -----------------------------------------------------------------

const char* const kControlledScenario =
    "robot: robots/eelume_table1.yaml\n"
    "duration_s: 1\n"
    "kinematic_control: tasks/paper_three_tasks.yaml\n"
    "controller: smc_local.yaml\n";

TEST(HostileInputs, DuplicateKeyInAFileInlinedBySetNamesThatFileAndLine) {
  TempDir dir;
  std::string smc = readTextFile(sourcePath("configs/controllers/smc.yaml"));
  smc += "type: smc\n";  // a second 'type' key at the end
  const std::string controller = dir.write("smc_local.yaml", smc);
  const int last_line = static_cast<int>(std::count(smc.begin(), smc.end(), '\n'));
  const std::string path = dir.write("s.yaml", kControlledScenario);
  const InputError e =
      catchInputError([&] { loadScenario(path, {parseOverride("controller.gains.phi=0.02")}); });
  EXPECT_EQ(e.file(), controller) << e.what();
  EXPECT_EQ(e.line(), last_line) << e.what();
  EXPECT_TRUE(contains(e.message(), "duplicate key 'type'")) << e.what();
}

TEST(HostileInputs, ErrorInAFileInlinedBySetNamesThatFileAndLine) {
  TempDir dir;
  const std::string controller =
      dir.write("smc_local.yaml", "type: smc\ngains:\n  k: 1.0\n  k_d: -3\n  phi: 0.1\n");
  const std::string path = dir.write("s.yaml", kControlledScenario);
  const InputError e =
      catchInputError([&] { loadScenario(path, {parseOverride("controller.gains.phi=0.02")}); });
  EXPECT_EQ(e.file(), controller) << e.what();
  EXPECT_EQ(e.line(), 4) << e.what();
  EXPECT_EQ(e.keyPath(), "gains.k_d") << e.what();
  // The overridden value itself is still reported as the override's.
  dir.write("smc_local.yaml", "type: smc\ngains:\n  k: 1.0\n  k_d: 3\n  phi: 0.1\n");
  const InputError o =
      catchInputError([&] { loadScenario(path, {parseOverride("controller.gains.phi=-1")}); });
  EXPECT_EQ(o.file(), path) << o.what();
  EXPECT_EQ(o.keyPath(), "controller.gains.phi") << o.what();
  EXPECT_TRUE(contains(o.what(), "value from --set controller.gains.phi=-1")) << o.what();
}

TEST(HostileInputs, SetKeyPathOfTenThousandSegmentsIsRefused) {
  std::string key = "a";
  for (int i = 0; i < 9999; ++i)
    key += ".a";
  const InputError e = catchInputError([&] { parseOverride(key + "=1"); });
  EXPECT_TRUE(contains(e.message(), "key path too")) << e.what();
  std::string deep = "a";
  for (int i = 0; i < 40; ++i)
    deep += ".a";
  EXPECT_TRUE(contains(catchInputError([&] { parseOverride(deep + "=1"); }).message(), "too deep"));
}

// ---- config search order
// -------------------------------------------------------------------------

TEST(HostileInputs, NotFoundListsTheSearchedPaths) {
  TempDir dir;
  const std::string path = dir.write("s.yaml", "robot: robots/none.yaml\nduration_s: 1\n");
  const InputError e = catchInputError([&] { loadScenario(path); });
  EXPECT_EQ(e.keyPath(), "robot");
  EXPECT_TRUE(contains(e.message(), dir.file("robots/none.yaml"))) << e.what();
  EXPECT_TRUE(contains(e.message(), sourcePath("configs/robots/none.yaml"))) << e.what();
}

TEST(HostileInputs, ACopiedRepositoryUsesItsOwnConfigs) {
  TempDir copy;
  std::string robot = readTextFile(table1RobotPath());
  robot.replace(robot.find("name: eelume_table1"), 19, "name: in_the_copy");
  copy.write("configs/robots/eelume_table1.yaml", robot);
  const std::string path = copy.write("scenarios/paper/s.yaml", kScenario);
  const Scenario sc = loadScenario(path);
  EXPECT_EQ(sc.robot.name, "in_the_copy");
  ASSERT_EQ(sc.resolved_files.size(), 1u);
  EXPECT_EQ(sc.resolved_files[0].path, copy.file("configs/robots/eelume_table1.yaml"));
  EXPECT_FALSE(sc.resolved_files[0].fallback);
}

TEST(HostileInputs, BuildTreeFallbackIsAnnouncedAndValidatePrintsResolvedPaths) {
  TempDir dir;
  dir.write("s.yaml", kScenario);
  const std::string robot = sourcePath("configs/robots/eelume_table1.yaml");
  const CliResult run = runCli({"run", "s.yaml", "-o", "x.h5"}, dir.path());
  ASSERT_EQ(run.exit_code, exit_code::kOk) << run.output;
  EXPECT_TRUE(contains(run.output,
                       "note: robot: 'robots/eelume_table1.yaml' found in the "
                       "build's configs/: " +
                           robot))
      << run.output;
  const CliResult quiet = runCli({"run", "s.yaml", "-q", "-o", "y.h5"}, dir.path());
  EXPECT_EQ(quiet.output, "");
  const CliResult validate = runCli({"validate", "s.yaml"}, dir.path());
  ASSERT_EQ(validate.exit_code, exit_code::kOk) << validate.output;
  EXPECT_TRUE(contains(validate.output, "robot: robots/eelume_table1.yaml -> " + robot))
      << validate.output;
}

// ---- plausibility ranges
// ---------------------------------------------------------------------------

TEST(HostileInputs, ImplausibleRobotValuesAreRefusedAtTheirKey) {
  std::string robot = readTextFile(table1RobotPath());
  const std::string gravity = "gravity_m_s2: 9.81";
  ASSERT_NE(robot.find(gravity), std::string::npos);
  robot.replace(robot.find(gravity), gravity.size(), "gravity_m_s2: 1e308");
  const InputError e = catchInputError([&] { parseRobotDescription(robot, "r.yaml"); });
  EXPECT_EQ(e.keyPath(), "fluid.gravity_m_s2") << e.what();
  EXPECT_GT(e.line(), 0);
  EXPECT_TRUE(contains(e.message(), "outside the plausible range [0, 100]")) << e.what();
  const InputError m = catchInputError([] {
    parseRobotDescription(
        "name: r\nlinks:\n  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 1e9}\n", "r.yaml");
  });
  EXPECT_EQ(m.keyPath(), "links[0].mass_kg") << m.what();
  EXPECT_EQ(m.line(), 3);
}

TEST(HostileInputs, ImplausibleStateAndScenarioValuesAreRefusedAtTheirKey) {
  const RobotModel model = loadRobotModel(table1RobotPath());
  const InputError s =
      catchInputError([&] { parsePlantState("position: [0, 1e308, 0]\n", "st.yaml", model); });
  EXPECT_EQ(s.keyPath(), "position[1]") << s.what();
  TempDir dir;
  const std::string path = dir.write("s.yaml", kScenario);
  const InputError d = catchInputError([&] { loadScenario(path, {parseOverride("duration_s=1e308")}); });
  EXPECT_EQ(d.keyPath(), "duration_s") << d.what();
  const InputError v = catchInputError([&] {
    loadScenario(
        path,
        {parseOverride("initial_state.velocity=[1e308, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]")});
  });
  EXPECT_EQ(v.keyPath(), "initial_state.velocity[0]") << v.what();
}

TEST(HostileInputs, EveryConfigAndScenarioOfTheRepositoryIsWithinTheRanges) {
  int scenarios = 0;
  for (const auto& entry : fs::recursive_directory_iterator(sourcePath("scenarios"))) {
    if (entry.path().extension() != ".yaml") continue;
    // scenarios/studies/ holds studies (docs/sweeps.md), not scenarios.
    if (entry.path().parent_path().filename() == "studies") {
      EXPECT_NO_THROW(loadStudy(entry.path().string())) << entry.path();
      continue;
    }
    EXPECT_NO_THROW(loadScenario(entry.path().string())) << entry.path();
    ++scenarios;
  }
  EXPECT_GT(scenarios, 10);
  for (const auto& entry : fs::directory_iterator(sourcePath("configs/robots")))
    EXPECT_NO_THROW(loadRobotModel(entry.path().string())) << entry.path();
  const RobotModel model = loadRobotModel(table1RobotPath());
  for (const auto& entry : fs::directory_iterator(sourcePath("configs/states")))
    EXPECT_NO_THROW(loadPlantState(entry.path().string(), model)) << entry.path();
}

// ---- corrupt HDF5 run files
// --------------------------------------------------------------------------

/// A file whose /time is chunked and extended to `rows` rows of which none is written.
void writeUnwrittenTime(const std::string& path, hsize_t rows) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hsize_t dims[1] = {rows}, maxdims[1] = {H5S_UNLIMITED}, chunk[1] = {1024};
  const hid_t space = H5Screate_simple(1, dims, maxdims);
  const hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(plist, 1, chunk);
  const hid_t set =
      H5Dcreate2(file, "/time", H5T_IEEE_F64LE, space, H5P_DEFAULT, plist, H5P_DEFAULT);
  H5Dclose(set);
  H5Pclose(plist);
  H5Sclose(space);
  H5Fclose(file);
}

TEST(HostileInputs, DatasetDeclaringUnwrittenRowsIsRefusedBeforeAllocating) {
  TempDir dir;
  const std::string path = dir.file("corrupt.h5");
  writeUnwrittenTime(path, 100000000);  // 800 MB if it were read
  const Hdf5Reader file(path);
  EXPECT_EQ(file.shape("/time"), (std::vector<std::int64_t>{100000000}));  // shape is cheap
  try {
    file.readDoubles("/time");
    FAIL() << "no error";
  } catch (const Hdf5Error& e) {
    EXPECT_TRUE(contains(e.what(), "a corrupt or truncated dataset")) << e.what();
  }
  const CliResult summary = runCli({"summary", "corrupt.h5"}, dir.path());
  EXPECT_EQ(summary.exit_code, exit_code::kUsage) << summary.output;
  EXPECT_TRUE(contains(summary.output, "corrupt")) << summary.output;
  const CliResult compare = runCli({"compare", "corrupt.h5", "corrupt.h5"}, dir.path());
  EXPECT_EQ(compare.exit_code, exit_code::kUsage) << compare.output;
}

/// While alive (and asked to), allocations of this thread are not reported as leaks by
/// LeakSanitizer; nothing at all without AddressSanitizer.
class LeakCheckPause {
 public:
  explicit LeakCheckPause(bool pause) : paused_(pause && AIAUV_TEST_HAS_LSAN) {
#if AIAUV_TEST_HAS_LSAN
    if (paused_) __lsan_disable();
#endif
  }
  ~LeakCheckPause() {
#if AIAUV_TEST_HAS_LSAN
    if (paused_) __lsan_enable();
#endif
  }
  LeakCheckPause(const LeakCheckPause&) = delete;
  LeakCheckPause& operator=(const LeakCheckPause&) = delete;

 private:
  bool paused_;
};

/// Open HDF5 identifiers of this process (files, datasets, attributes, types, spaces, groups).
long openHdf5Objects() {
  return static_cast<long>(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL));
}

TEST(HostileInputs, ReaderErrorPathsCloseEveryHdf5Handle) {
  // A fuzzer-found file (tests/fuzz, fuzz_hdf5) on which listing the datasets fails, and the
  // corrupt /time above: every failure must leave no identifier open.
  TempDir dir;
  writeUnwrittenTime(dir.file("corrupt.h5"), 100000000);
  const std::string lvisit_error = sourcePath("tests/data/fuzz/hdf5_lvisit_error.h5");
  const long before = openHdf5Objects();
  for (const std::string& path : {lvisit_error, dir.file("corrupt.h5")}) {
    // libhdf5 1.10.8 itself leaks 128 bytes when H5Lvisit fails on that file
    // (tests/fuzz/known/README.md); LeakSanitizer is told to ignore that file's reads only, so
    // any other leak of this test still fails it under scripts/sanitize.sh.
    const LeakCheckPause library_leak(path == lvisit_error);
    try {
      const Hdf5Reader file(path);
      for (const std::string& d : file.datasetPaths())
        file.readDoubles(d);
      computeRunMetrics(file, MetricsOptions{});
      ADD_FAILURE() << path << ": no error";
    } catch (const Hdf5Error& e) {
      EXPECT_TRUE(contains(e.what(), "cannot list the datasets") || contains(e.what(), "corrupt"))
          << e.what();
    }
    EXPECT_EQ(openHdf5Objects(), before) << path;
  }
}

/// A small run file: /time as given and one task, with optional kinematic-control provenance.
void writeSmallRun(const std::string& path, const std::vector<double>& t,
                   const std::string& task_yaml = "", const std::vector<double>& setpoint = {}) {
  Hdf5Writer w(path, 64, 1);
  const int time = w.addSeries("/time", {}, "s", "");
  const int sp = w.addSeries("/tasks/reach/setpoint", {1}, "m", "");
  const int value = w.addSeries("/tasks/reach/value", {1}, "m", "");
  const int error = w.addSeries("/tasks/reach/error", {1}, "m", "");
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double s = setpoint.empty() ? 1.0 : setpoint[k];
    const double v = 1.0 - std::exp(-t[k]);  // approaches 1
    const double e = s - v;
    w.append(time, &t[k]);
    w.append(sp, &s);
    w.append(value, &v);
    w.append(error, &e);
  }
  if (!task_yaml.empty()) w.writeStrings("/provenance/kinematic_control_file", {task_yaml});
  w.setAttribute("/", "status", std::string("completed"));
  w.close();
}

std::vector<double> uniformTimes(int n, double dt) {
  std::vector<double> t;
  for (int k = 0; k < n; ++k)
    t.push_back(k * dt);
  return t;
}

TEST(HostileInputs, SummaryRefusesABombInStoredProvenanceQuickly) {
  TempDir dir;
  const std::string path = dir.file("bomb.h5");
  writeSmallRun(path, uniformTimes(11, 0.1), aliasBomb("tasks"));
  const CliResult r = runCli({"summary", "bomb.h5"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kUsage) << r.output;
  EXPECT_TRUE(contains(r.output, "bomb.h5")) << r.output;
  EXPECT_TRUE(contains(r.output, "alias expansion")) << r.output;
  EXPECT_LT(secondsFor([&] {
              EXPECT_THROW(computeRunMetrics(Hdf5Reader(path), MetricsOptions{}), Hdf5Error);
            }),
            kQuick_s);
}

TEST(HostileInputs, SummaryRefusesNonIncreasingTimeAndMarksASingleSample) {
  TempDir dir;
  writeSmallRun(dir.file("reversed.h5"), {0.2, 0.1, 0.0});
  writeSmallRun(dir.file("constant.h5"), {1.0, 1.0, 1.0});
  for (const char* name : {"reversed.h5", "constant.h5"}) {
    const CliResult r = runCli({"summary", name}, dir.path());
    EXPECT_EQ(r.exit_code, exit_code::kUsage) << r.output;
    EXPECT_TRUE(contains(r.output, "/time is not strictly increasing")) << r.output;
  }
  writeSmallRun(dir.file("one.h5"), {0.0});
  const CliResult one = runCli({"summary", "one.h5"}, dir.path());
  EXPECT_EQ(one.exit_code, exit_code::kOk) << one.output;
  EXPECT_TRUE(contains(one.output, "warning: one.h5: one sample only: no metrics")) << one.output;
  const RunMetrics m = computeRunMetrics(Hdf5Reader(dir.file("one.h5")), MetricsOptions{});
  EXPECT_TRUE(m.groups.empty());
}

TEST(HostileInputs, SummaryOutputThatIsAnInputIsRefused) {
  TempDir dir;
  writeSmallRun(dir.file("x.h5"), uniformTimes(11, 0.1));
  fs::create_symlink("x.h5", dir.file("alias.csv"));
  for (const char* csv : {"x.h5", "./x.h5", "alias.csv"}) {
    const CliResult r = runCli({"summary", "x.h5", "--csv", csv}, dir.path());
    EXPECT_EQ(r.exit_code, exit_code::kUsage) << r.output;
    EXPECT_TRUE(contains(r.output, "refusing to overwrite")) << r.output;
  }
  EXPECT_EQ(Hdf5Reader(dir.file("x.h5")).shape("/time"), (std::vector<std::int64_t>{11}));
  EXPECT_EQ(runCli({"summary", "x.h5", "--csv", "x.csv"}, dir.path()).exit_code, exit_code::kOk);
}

// `compare A B >> A` and `summary A --format csv >> A`: stdout is the input (a shell's `>`
// truncates before the program starts; `>>` and a descriptor opened elsewhere do not).
TEST(HostileInputs, StdoutThatIsAnInputIsRefusedAndTheInputKept) {
  TempDir dir;
  writeSmallRun(dir.file("x.h5"), uniformTimes(11, 0.1));
  writeSmallRun(dir.file("y.h5"), uniformTimes(11, 0.1));
  const auto size = fs::file_size(dir.file("x.h5"));
  const std::string cli = "cd " + shellQuote(dir.path()) + " && " + shellQuote(AIAUV_CLI_PATH);
  for (const std::string args : {" compare x.h5 y.h5", " summary x.h5 --format csv"}) {
    SCOPED_TRACE(args);
    const int status = std::system((cli + args + " >> x.h5 2> err.txt").c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), exit_code::kUsage);
    EXPECT_TRUE(contains(readTextFile(dir.file("err.txt")), "standard output is the input file"))
        << readTextFile(dir.file("err.txt"));
    EXPECT_EQ(fs::file_size(dir.file("x.h5")), size);
  }
  EXPECT_EQ(Hdf5Reader(dir.file("x.h5")).shape("/time"), (std::vector<std::int64_t>{11}));
}

// libhdf5 1.10.8 loops forever reading an attribute of this mutated file (found by fuzz_hdf5,
// tests/fuzz/known/README.md); no check of ours can run inside that loop, so summary and compare
// read under a deadline and give up with exit 2 naming the file.
TEST(HostileInputs, AFileThatHangsLibhdf5IsGivenUpAfterTheReadTimeout) {
  TempDir dir;
  const std::string hang = sourcePath("tests/fuzz/known/libhdf5_global_heap_hang.h5");
  writeSmallRun(dir.file("y.h5"), uniformTimes(11, 0.1));
  CliResult r;
  double seconds =
      secondsFor([&] { r = runCli({"summary", hang, "--read-timeout-s", "0.5"}, dir.path()); });
  EXPECT_EQ(r.exit_code, exit_code::kUsage) << r.output;
  EXPECT_TRUE(contains(r.output, "error: " + hang + ": reading did not finish within 0.5 s"))
      << r.output;
  EXPECT_LT(seconds, 10.0);
  // compare reads no variable-length attribute of this file: it finishes on its own (the files
  // differ); the deadline is armed all the same.
  seconds = secondsFor(
      [&] { r = runCli({"compare", hang, "y.h5", "--read-timeout-s", "0.5"}, dir.path()); });
  EXPECT_TRUE(r.exit_code == 1 || r.exit_code == exit_code::kUsage) << r.output;
  EXPECT_LT(seconds, 10.0);
}

// libhdf5 1.10.8 segfaults reading a string dataset of this mutated file (fuzz_hdf5,
// tests/fuzz/known/README.md); `compare` reads it. The crash is reported with the file's name and
// exit 2, like any unreadable input, instead of a core dump (139).
TEST(HostileInputs, AFileThatCrashesLibhdf5IsReportedAsUnreadable) {
  TempDir dir;
  const std::string segv = sourcePath("tests/fuzz/known/libhdf5_global_heap_segv.h5");
  fs::copy_file(segv, dir.file("copy.h5"));  // equal shapes, so compare reaches the strings
  const CliResult r = runCli({"compare", segv, "copy.h5"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kUsage) << r.output;
  EXPECT_TRUE(contains(r.output, "the HDF5 library crashed while reading")) << r.output;
  EXPECT_TRUE(contains(r.output, segv)) << r.output;
}

// fuzz_set found (tests/data/fuzz/set_yaml_cpp_loop.txt): yaml-cpp 0.7 emits events without end
// for `,.81`; the loop used to run into the alias-bomb budget (1e6 nodes, seconds under ASan,
// "an alias bomb?"). Now the parser's lack of progress is seen within a few events.
TEST(HostileInputs, TextOnWhichYamlCppLoopsIsASyntaxErrorAtOnce) {
  for (const char* value : {",.81", ",", ", , ,"}) {
    SCOPED_TRACE(value);
    InputError e("", "", 0, "");
    EXPECT_LT(secondsFor([&] { e = catchInputError([&] { io::parseString(value, "--set"); }); }),
              0.05);
    EXPECT_TRUE(contains(e.what(), "the parser does not advance")) << e.what();
  }
  // The fuzzer's input itself, through the scenario loader's --set path.
  const std::string input = readTextFile(sourcePath("tests/data/fuzz/set_yaml_cpp_loop.txt"));
  const std::string first_line = input.substr(0, input.find('\n'));
  const InputError e = catchInputError(
      [&] { loadScenario(exampleScenarioPath(), {parseOverride(first_line)}); });
  EXPECT_TRUE(contains(e.what(), "the parser does not advance")) << e.what();
  // Valid YAML dense in events stays accepted: nested empty flows, implicit nulls.
  EXPECT_NO_THROW(io::parseString("[[[[[[[[]]]]]]]]", "t"));
  EXPECT_NO_THROW(io::parseString("{a: , b: , c: , d: }", "t"));
  EXPECT_NO_THROW(io::parseString("- - - - - - - -", "t"));
  EXPECT_NO_THROW(io::parseString("? a\n? b\n? c\n", "t"));
}

// fuzz_hdf5: a legacy file (no task attributes) whose /tasks/<name>/components holds 1e308 made
// summary convert it to int (undefined behaviour: UBSan aborts, so under scripts/sanitize.sh this
// test fails without the range check). Out-of-range components are ignored.
TEST(HostileInputs, AbsurdTaskComponentsInALegacyFileAreIgnored) {
  TempDir dir;
  {
    Hdf5Writer w(dir.file("components.h5"), 64, 1);  // a one-task run, absurd components
    const std::vector<double> t = uniformTimes(11, 0.1);
    const int time = w.addSeries("/time", {}, "s", "");
    const int sp = w.addSeries("/tasks/reach/setpoint", {1}, "m", "");
    const int value = w.addSeries("/tasks/reach/value", {1}, "m", "");
    const int error = w.addSeries("/tasks/reach/error", {1}, "m", "");
    for (double tk : t) {
      const double s = 1.0, v = 1.0 - std::exp(-tk), e = s - v;
      w.append(time, &tk);
      w.append(sp, &s);
      w.append(value, &v);
      w.append(error, &e);
    }
    w.writeArray("/tasks/reach/components", {8.98847e307}, {1}, "");
    w.writeStrings("/provenance/kinematic_control_file",
                   {"tasks:\n  - {name: reach, type: link_pose}\n"});
    w.setAttribute("/", "status", std::string("completed"));
    w.close();
  }
  const RunMetrics m = computeRunMetrics(Hdf5Reader(dir.file("components.h5")), MetricsOptions{});
  ASSERT_EQ(m.groups.size(), 1u);
  EXPECT_EQ(m.groups[0].unit, "m");  // component 0 of a pose: a position, as for no components
}

// ---- summary segments
// --------------------------------------------------------------------------------

TEST(HostileInputs, RunEndingOnASetPointTimeGivesSaneSteadyStateErrors) {
  TempDir dir;
  // 20 s at 10 Hz; the set-point steps from 1 to 3 at the very last sample.
  const std::vector<double> t = uniformTimes(201, 0.1);
  std::vector<double> sp(t.size(), 1.0);
  sp.back() = 3.0;
  const std::string yaml = "tasks:\n  - {name: reach, type: link_position}\n";
  writeSmallRun(dir.file("step.h5"), t, yaml, sp);
  const RunMetrics m = computeRunMetrics(Hdf5Reader(dir.file("step.h5")), MetricsOptions{});
  ASSERT_EQ(m.groups.size(), 1u);
  const TaskGroupMetrics& g = m.groups[0];
  ASSERT_EQ(g.segments.size(), 2u);
  EXPECT_FALSE(g.segments[0].short_segment);
  EXPECT_TRUE(g.segments[1].short_segment);
  EXPECT_NEAR(g.segments[1].steady_error, 2.0, 1e-6);  // listed as it is
  EXPECT_DOUBLE_EQ(g.max_steady_error, g.segments[0].steady_error);
  EXPECT_LT(g.max_steady_error, 1e-6);  // e^-20: the first segment has settled
  EXPECT_FALSE(std::isnan(g.max_settling_s));
  const CliResult r = runCli({"summary", "step.h5", "--segments"}, dir.path());
  EXPECT_TRUE(contains(r.output, "(short)")) << r.output;
}

TEST(HostileInputs, FastSmcRunEndingOnItsSetPointTimeGivesSaneSummary) {
  // The front and back set-points step at t = 110 s: the last sample opens a new segment.
  TempDir dir;
  const CliResult run = runCli({"run", sourcePath("scenarios/paper/fig2_smc_fast.yaml"), "--set",
                                "duration_s=110", "-q", "-o", "x.h5"},
                               dir.path());
  ASSERT_EQ(run.exit_code, exit_code::kOk) << run.output;
  const RunMetrics m = computeRunMetrics(Hdf5Reader(dir.file("x.h5")), MetricsOptions{});
  for (const char* name : {"front_orientation", "back_orientation"}) {
    const auto g = std::find_if(m.groups.begin(), m.groups.end(),
                                [&](const TaskGroupMetrics& x) { return x.name == name; });
    ASSERT_NE(g, m.groups.end()) << name;
    ASSERT_EQ(g->segments.size(), 2u) << name;
    EXPECT_TRUE(g->segments.back().short_segment) << name;
    EXPECT_GT(g->segments.back().steady_error, 0.4) << name;  // the step itself, listed
    EXPECT_LT(g->max_steady_error, 0.01) << name;             // 0.61 / 0.5 rad before
  }
}

}  // namespace
}  // namespace aiauv::test
