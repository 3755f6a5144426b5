// Running studies under hostile conditions (docs/sweeps.md): resume keeps only outputs that are
// valid runs, corrupt outputs that make libhdf5 loop or crash neither hang nor kill resume and
// --collect, one sweep per study directory, no worker outlives its sweep (a SIGKILL of the
// sweep included), a write error in the run loop, signal names in failure records, stale
// temporary outputs, guarded manifests, the journal, and the Slurm script's task selection.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

/// n cases of the open-loop example, duration_s each (RK4 at 1 ms, 10 Hz output).
std::string studyOf(int n, double duration_s) {
  return "name: t\nscenario: " + exampleScenarioPath() +
         "\nset: {duration_s: " + std::to_string(duration_s) +
         ", output.rate_hz: 10}\naxes:\n  - {key: integrator.step_s, linspace: [1.0e-3, 1.5e-3, " +
         std::to_string(n) + "]}\n";
}

std::vector<std::string> lines(const std::string& path) {
  std::vector<std::string> out;
  std::istringstream in(readTextFile(path));
  for (std::string l; std::getline(in, l);)
    out.push_back(l);
  return out;
}

/// Pids of the processes whose command line holds text (the workers of a study directory).
std::vector<pid_t> processesWith(const std::string& text) {
  std::vector<pid_t> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = readTextFile(e.path().string() + "/cmdline");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    if (cmdline.find(text) != std::string::npos && cmdline.find(" run ") != std::string::npos)
      out.push_back(static_cast<pid_t>(std::stol(name)));
  }
  return out;
}

/// Waits until no process holds text in its command line (bounded); true if none is left.
bool noProcessWith(const std::string& text, std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (processesWith(text).empty()) return true;
    std::this_thread::sleep_for(20ms);
  }
  return processesWith(text).empty();
}

std::vector<pid_t> waitForWorkers(const std::string& text, std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    const std::vector<pid_t> p = processesWith(text);
    if (!p.empty()) return p;
    std::this_thread::sleep_for(10ms);
  }
  return {};
}

/// An HDF5 file whose only content is the root attribute status = "completed".
void writeStatusOnlyFile(const std::string& path) {
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(f, "status", type, space, H5P_DEFAULT, H5P_DEFAULT);
  const char* value = "completed";
  H5Awrite(a, type, &value);
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
  H5Fclose(f);
}

/// Reverses /time of a run file in place.
void reverseTime(const std::string& path) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, "/time", H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  const std::size_t n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
  std::vector<double> t(n);
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, t.data());
  std::reverse(t.begin(), t.end());
  H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, t.data());
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
}

std::string manifestRow(const std::string& dir, const std::string& c) {
  for (const std::string& l : lines(dir + "/manifest.csv"))
    if (l.rfind(c + ",", 0) == 0) return l;
  return "<no row>";
}

TEST(SweepResume, KeepsOnlyOutputsThatAreValidRuns) {
  TempDir dir;
  dir.write("s.yaml", studyOf(4, 0.5));
  ASSERT_EQ(runCli({"sweep", "s.yaml", "-o", "out", "--jobs", "2"}, dir.path()).exit_code, 0);
  fs::copy_file(dir.file("out/runs/case_0002.h5"), dir.file("good2.h5"));
  fs::copy_file(dir.file("out/runs/case_0003.h5"), dir.file("good3.h5"));
  fs::copy_file(dir.file("out/runs/case_0004.h5"), dir.file("good4.h5"));
  // 2: a file that holds nothing but status = completed; 3: a run whose /time is reversed;
  // 4: a completed run of the case cut short (0.2 s of its 0.5 s).
  writeStatusOnlyFile(dir.file("out/runs/case_0002.h5"));
  reverseTime(dir.file("out/runs/case_0003.h5"));
  const CliResult cut = runCli({"run", "out/cases/case_0004.yaml", "--set", "duration_s=0.2", "-o",
                                "out/runs/case_0004.h5", "-q"},
                               dir.path());
  ASSERT_EQ(cut.exit_code, 0) << cut.output;
  const CliResult r = runCli({"sweep", "s.yaml", "-o", "out", "--jobs", "2"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resuming: 1 of 4 cases already done"), std::string::npos) << r.output;
  for (const char* c : {"2", "3", "4"}) {
    const CliResult same =
        runCli({"compare", std::string("out/runs/case_000") + c + ".h5",
                std::string("good") + c + ".h5", "--rtol", "0", "--atol", "0", "-q"},
               dir.path());
    EXPECT_EQ(same.exit_code, 0) << c << ": " << same.output;
  }
  for (const std::string& l : lines(dir.file("out/summary.csv"))) {
    if (l.rfind("case_", 0) == 0) {
      EXPECT_NE(l.find(",completed,"), std::string::npos) << l;
    }
  }
}

TEST(SweepResume, ACorruptOutputThatHangsOrCrashesLibhdf5IsRunAgain) {
  TempDir dir;
  dir.write("s.yaml", studyOf(3, 0.3));
  ASSERT_EQ(runCli({"sweep", "s.yaml", "-o", "out", "--jobs", "2"}, dir.path()).exit_code, 0);
  // libhdf5 loops reading the status attribute of the first, and crashes on the second
  // (tests/fuzz/known/README.md).
  fs::copy_file(sourcePath("tests/fuzz/known/libhdf5_global_heap_hang.h5"),
                dir.file("out/runs/case_0001.h5"), fs::copy_options::overwrite_existing);
  fs::copy_file(sourcePath("tests/fuzz/known/libhdf5_vlen_memcpy_overlap.h5"),
                dir.file("out/runs/case_0002.h5"), fs::copy_options::overwrite_existing);
  const CliResult collect =
      runCli({"sweep", "--collect", "out", "--read-timeout-s", "1"}, dir.path());
  ASSERT_EQ(collect.exit_code, 0) << collect.output;
  const std::vector<std::string> table = lines(dir.file("out/summary.csv"));
  ASSERT_EQ(table.size(), 4u);
  EXPECT_NE(table[1].find(",unreadable,"), std::string::npos) << table[1];
  EXPECT_NE(table[2].find(",unreadable,"), std::string::npos) << table[2];
  EXPECT_NE(table[3].find(",completed,"), std::string::npos) << table[3];
  const CliResult r =
      runCli({"sweep", "s.yaml", "-o", "out", "--jobs", "2", "--read-timeout-s", "1"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("3 completed, 0 failed, 0 not run (1 from an earlier run)"),
            std::string::npos)
      << r.output;
}

TEST(SweepLock, ASecondSweepIntoTheSameDirectoryIsRefused) {
  TempDir dir;
  dir.write("s.yaml", studyOf(6, 1.5));
  const pid_t first = spawnAiauvSim(dir.path(), {"sweep", "s.yaml", "-o", "out", "--jobs", "1"});
  ASSERT_FALSE(waitForWorkers(dir.file("out/cases"), 60s).empty());
  const CliResult second = runCli({"sweep", "s.yaml", "-o", "out", "--jobs", "1"}, dir.path());
  EXPECT_EQ(second.exit_code, 4) << second.output;
  EXPECT_NE(second.output.find("another sweep is working in this study directory (pid " +
                               std::to_string(first) + ")"),
            std::string::npos)
      << second.output;
  const CliResult plan = runCli({"sweep", "s.yaml", "--plan", "out"}, dir.path());
  EXPECT_EQ(plan.exit_code, 4) << plan.output;
  ::kill(first, SIGTERM);
  EXPECT_EQ(WEXITSTATUS(waitForExit(first, 60s)), 143);
  // The lock ends with the sweep.
  const CliResult again = runCli({"sweep", "s.yaml", "-o", "out", "--jobs", "2"}, dir.path());
  EXPECT_EQ(again.exit_code, 0) << again.output;
}

TEST(SweepWorkers, NoWorkerOutlivesASweepKilledBySigkill) {
  TempDir dir;
  dir.write("s.yaml", studyOf(4, 1.5));
  const pid_t sweep = spawnAiauvSim(dir.path(), {"sweep", "s.yaml", "-o", "out", "--jobs", "2"});
  ASSERT_FALSE(waitForWorkers(dir.file("out/cases"), 60s).empty());
  ::kill(sweep, SIGKILL);
  waitForExit(sweep, 60s);
  EXPECT_TRUE(noProcessWith(dir.file("out/cases"), 10s));
  dir.write("out/runs/case_0004.h5.tmp-99999", "a run killed before its rename");
  // Resumed, every case ends completed, and the temporary outputs of the killed runs are gone.
  const CliResult r = runCli({"sweep", "s.yaml", "-o", "out", "--jobs", "2"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const std::string& f : dir.entries("out/runs"))
    EXPECT_EQ(f.find(".tmp-"), std::string::npos) << f;
  EXPECT_EQ(dir.entries("out/runs").size(), 4u);
}

TEST(SweepWorkers, AWorkerKilledByASignalIsRecordedWithTheSignal) {
  TempDir dir;
  dir.write("s.yaml", studyOf(1, 3.0));
  const pid_t sweep = spawnAiauvSim(dir.path(), {"sweep", "s.yaml", "-o", "out", "--jobs", "1"});
  const std::vector<pid_t> workers = waitForWorkers(dir.file("out/cases"), 60s);
  ASSERT_EQ(workers.size(), 1u);
  ::kill(workers[0], SIGKILL);
  EXPECT_EQ(WEXITSTATUS(waitForExit(sweep, 60s)), 1);
  EXPECT_NE(manifestRow(dir.file("out"), "case_0001").find(",failed,"), std::string::npos);
  EXPECT_NE(manifestRow(dir.file("out"), "case_0001").find("killed by SIGKILL (signal 9)"),
            std::string::npos)
      << manifestRow(dir.file("out"), "case_0001");
}

TEST(SweepWorkers, AWriteErrorInTheRunLoopStopsAndReapsEveryWorker) {
  TempDir dir;
  dir.write("s.yaml", studyOf(3, 1.5));
  ASSERT_EQ(runCli({"sweep", "s.yaml", "--plan", "out"}, dir.path()).exit_code, 0);
  fs::create_directories(dir.file("out/logs/case_0002.log"));  // its log cannot be created
  const pid_t sweep = spawnAiauvSim(dir.path(), {"sweep", "s.yaml", "-o", "out", "--jobs", "2"});
  const int status = waitForExit(sweep, 120s);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 4) << readTextFile(dir.file("child.log"));
  EXPECT_NE(readTextFile(dir.file("child.log")).find("case_0002.log: cannot create the log file"),
            std::string::npos)
      << readTextFile(dir.file("child.log"));
  EXPECT_TRUE(processesWith(dir.file("out/cases")).empty());
  // The case that was running is interrupted (its file says so), not "planned" or "running".
  EXPECT_NE(manifestRow(dir.file("out"), "case_0001").find(",interrupted,"), std::string::npos)
      << manifestRow(dir.file("out"), "case_0001");
  EXPECT_NE(manifestRow(dir.file("out"), "case_0003").find(",planned,"), std::string::npos);
}

TEST(SweepJournal, EachCaseStartAndEndIsOneAppendedLine) {
  TempDir dir;
  dir.write("s.yaml", studyOf(3, 0.3));
  ASSERT_EQ(runCli({"sweep", "s.yaml", "-o", "out", "--jobs", "2"}, dir.path()).exit_code, 0);
  const std::vector<std::string> journal = lines(dir.file("out/journal.csv"));
  ASSERT_EQ(journal.size(), 7u);
  EXPECT_EQ(journal[0], "utc,case,status,wall_time_s,message");
  EXPECT_EQ(
      std::count_if(journal.begin(), journal.end(),
                    [](const std::string& l) { return l.find(",running,") != std::string::npos; }),
      3);
  EXPECT_EQ(std::count_if(
                journal.begin(), journal.end(),
                [](const std::string& l) { return l.find(",completed,") != std::string::npos; }),
            3);
}

TEST(SweepCollect, AManifestThatIsADeviceOrAFifoIsRefused) {
  TempDir dir;
  fs::create_directories(dir.file("z"));
  fs::create_symlink("/dev/zero", dir.file("z/manifest.csv"));
  CliResult r = runCli({"sweep", "--collect", "z"}, dir.path());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("manifest.csv: not a regular file (a character device)"),
            std::string::npos)
      << r.output;
  fs::create_directories(dir.file("f"));
  ASSERT_EQ(::mkfifo(dir.file("f/manifest.csv").c_str(), 0644), 0);
  r = runCli({"sweep", "--collect", "f"}, dir.path());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("not a regular file (a FIFO)"), std::string::npos) << r.output;
}

TEST(SweepCollect, ACompletedOutputOfAnotherLengthIsInvalidNotTabulated) {
  TempDir dir;
  dir.write("s.yaml", studyOf(2, 0.5));
  ASSERT_EQ(runCli({"sweep", "s.yaml", "-o", "out"}, dir.path()).exit_code, 0);
  EXPECT_NE(lines(dir.file("out/manifest.csv"))[0].find(",message,expected_samples"),
            std::string::npos);
  // Case 2's output replaced by a completed run of the same case cut to 0.2 s of its 0.5 s.
  const CliResult cut = runCli({"run", "out/cases/case_0002.yaml", "--set", "duration_s=0.2", "-o",
                                "out/runs/case_0002.h5", "-q"},
                               dir.path());
  ASSERT_EQ(cut.exit_code, 0) << cut.output;
  const CliResult r = runCli({"sweep", "--collect", "out"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<std::string> table = lines(dir.file("out/summary.csv"));
  ASSERT_EQ(table.size(), 3u);
  EXPECT_NE(table[1].find(",completed,"), std::string::npos) << table[1];
  EXPECT_NE(table[2].find(",invalid,"), std::string::npos) << table[2];
  // No metrics for it: every field after the status is empty.
  const std::string after = table[2].substr(table[2].find(",invalid,") + 9);
  EXPECT_EQ(after.find_first_not_of(','), std::string::npos) << table[2];
  // A manifest whose count is not a count is refused at its line.
  std::string manifest = readTextFile(dir.file("out/manifest.csv"));
  const std::size_t last = manifest.rfind(',', manifest.size() - 2);
  manifest = manifest.substr(0, last + 1) + "5x\n";
  dir.write("out/manifest.csv", manifest);
  const CliResult bad = runCli({"sweep", "--collect", "out"}, dir.path());
  EXPECT_EQ(bad.exit_code, 3) << bad.output;
  EXPECT_NE(bad.output.find("manifest.csv:3: expected_samples '5x' is not a sample count"),
            std::string::npos)
      << bad.output;
}

TEST(SweepOptions, NumbersAreFiniteAndErrorsShort) {
  TempDir dir;
  for (const char* option :
       {"--ss-window", "--settle-band", "--settle-floor-m", "--read-timeout-s"}) {
    const CliResult r = runCli({"summary", "x.h5", option, "nan"}, dir.path());
    EXPECT_EQ(r.exit_code, 2) << option << ": " << r.output;
    EXPECT_NE(r.output.find("must be a finite number, got nan"), std::string::npos) << r.output;
  }
  CliResult r = runCli({"summary", "x.h5", "--read-timeout-s", "3.3e7"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("up to 3.2e+07, got 3.3e7"), std::string::npos) << r.output;
  r = runCli({"summary", "x.h5", "--ss-window", "-1e308"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--ss-window: must be > 0, got -1e308"), std::string::npos) << r.output;
  EXPECT_LT(r.output.size(), 200u) << r.output;
  r = runCli({"sweep", "--collect", "x", "--read-timeout-s", "nan"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = runCli({"run", "x.yaml", "--progress-interval", "nan"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("must be a finite number, got nan"), std::string::npos) << r.output;
  for (const std::vector<std::string>& view :
       {std::vector<std::string>{"--max-rate", "nan"}, {"--fps", "nan"}, {"--speed", "inf"},
        {"--tmin", "nan"}, {"--tmax", "nan"}, {"--read-timeout-s", "nan"}}) {
    std::vector<std::string> args = {"view", "x.h5"};
    args.insert(args.end(), view.begin(), view.end());
    r = runCli(args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << view[0] << ": " << r.output;
    EXPECT_NE(r.output.find("must be a finite number"), std::string::npos) << r.output;
  }
}

TEST(SweepOptions, CompareRefusesAnExcludeOfEverything) {
  TempDir dir;
  dir.write("p.yaml", openLoopProbeScenario("p"));
  ASSERT_EQ(runCli({"run", "p.yaml", "-o", "a.h5", "-q"}, dir.path()).exit_code, 0);
  const CliResult r = runCli({"compare", "a.h5", "a.h5", "--exclude", "/"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--exclude '/': leaves out every dataset"), std::string::npos)
      << r.output;
}

TEST(SlurmScript, TaskSelectionIsCheckedAsText) {
  const std::string script = sourcePath("scripts/slurm_sweep.sbatch");
  TempDir dir;
  dir.write("s.yaml", studyOf(3, 0.2));
  ASSERT_EQ(runCli({"sweep", "s.yaml", "--plan", "p"}, dir.path()).exit_code, 0);
  const auto task = [&](const std::string& env) {
    const int rc = std::system(("cd " + shellQuote(dir.path()) + " && env " + env + " bash " +
                                shellQuote(script) + " p > slurm.log 2>&1")
                                   .c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  };
  EXPECT_EQ(task("SLURM_ARRAY_TASK_ID=4"), 2);  // beyond the last case: not "nothing to do"
  EXPECT_NE(readTextFile(dir.file("slurm.log")).find("has 3 cases (submit --array=1-3)"),
            std::string::npos)
      << readTextFile(dir.file("slurm.log"));
  EXPECT_EQ(task("SLURM_ARRAY_TASK_ID=2 CASES_PER_TASK=0"), 2);  // not case 1 for every task
  EXPECT_NE(readTextFile(dir.file("slurm.log")).find("CASES_PER_TASK must be a positive integer"),
            std::string::npos);
  // Values bash would evaluate as arithmetic: an array subscript runs a command.
  EXPECT_EQ(task("'SLURM_ARRAY_TASK_ID=a[$(touch pwned)]'"), 2);
  EXPECT_EQ(task("SLURM_ARRAY_TASK_ID=1 'CASES_PER_TASK=x[$(touch pwned)]'"), 2);
  EXPECT_EQ(task("SLURM_ARRAY_TASK_ID=1+1"), 2);
  EXPECT_FALSE(fileExists(dir.file("pwned")));
  EXPECT_TRUE(dir.entries("p/runs").empty());
  EXPECT_EQ(task("SLURM_ARRAY_TASK_ID=2 CASES_PER_TASK=2"), 0);  // case 3 only
  EXPECT_EQ(dir.entries("p/runs"), std::vector<std::string>{"case_0003.h5"});
}

}  // namespace
}  // namespace aiauv::test
