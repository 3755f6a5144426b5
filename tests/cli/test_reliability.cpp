// Runs that can be trusted unattended (docs/reliability.md): every failure the run command
// handles, end to end through the aiauv-sim binary where the user sees it (exit code, message,
// what is on disk), and in process where a failure has to be injected.
#include <linux/capability.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/io/hdf5_reader.hpp"
#include "aiauv/app/exit_codes.hpp"
#include "aiauv/io/input_error.hpp"
#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/sim/open_loop_control.hpp"
#include "aiauv/sim/run_loop.hpp"
#include "support/allocation_counter.hpp"
#include "support/sim_support.hpp"
#include "support/text_support.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

const std::string kShort = openLoopProbeScenario("short");

const std::string kLong = longOpenLoopScenario();

bool contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

std::vector<std::string> nonYamlEntries(const TempDir& dir) {
  std::vector<std::string> out;
  for (const std::string& e : dir.entries())
    if (!contains(e, ".yaml") && e != "child.log") out.push_back(e);
  return out;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// ---- 1. divergence guard -------------------------------------------------------------------

TEST(Reliability, DivergingFeedbackLinearisationFailsNamingTheQuantity) {
  // The reproducer: RK4 at 0.05 s cannot integrate FL at k_p = 100; without the guard
  // the run "completed" with |s| ~ 1e24.
  TempDir dir;
  const CliResult r = runCli({"run", sourcePath("scenarios/paper/fig6_fl_ideal_fast.yaml"), "--set",
                              "integrator.method=rk4", "--set", "integrator.step_s=0.05", "--set",
                              "controller.gains.k_p=100", "-q", "-o", "div.h5"},
                             dir.path());
  ASSERT_EQ(r.exit_code, exit_code::kRunFailed) << r.output;
  const Hdf5Reader file(dir.file("div.h5"));
  EXPECT_EQ(file.readStringAttribute("/", "status"), "failed");
  const std::string message = file.readStringAttribute("/", "status_message");
  EXPECT_TRUE(contains(message, "divergence guard: ")) << message;
  EXPECT_TRUE(contains(message, " exceeds max_")) << message;
  EXPECT_TRUE(contains(r.output, message)) << r.output;
  // Every sample up to the failure, all of them within bounds that a diverged run exceeds.
  const Hdf5Array s = file.readDoubles("/control/s");
  ASSERT_GT(s.size(), 0);
  for (double v : s.data)
    EXPECT_LT(std::abs(v), 1e6);
  EXPECT_LT(file.readDoubleAttribute("/", "end_time_s"), 160.0);
}

const char* const kCoast =
    "name: coast\n"
    "robot: robots/eelume_table1.yaml\n"
    "duration_s: 20\n"
    "integrator: {method: rk4, step_s: 1.0e-3}\n"
    "open_loop:\n"
    "  thrust_n:\n"
    "    - {time_s: 0, value: [0, 0, 0, 100, 100, 0, 0]}\n"
    "output: {rate_hz: 20, links: false}\n";

TEST(Reliability, OpenLoopRunawayStopsAtTheConfiguredLimits) {
  TempDir dir;
  dir.write("coast.yaml", kCoast);
  struct Case {
    std::string guard, fragment;
  };
  for (const Case& c : std::vector<Case>{
           {"{max_linear_speed_m_s: 0.05}", "exceeds max_linear_speed_m_s = 0.05"},
           {"{max_linear_speed_m_s: none, max_distance_m: 0.02}", "distance from the start = "}}) {
    SCOPED_TRACE(c.guard);
    const CliResult r =
        runCli({"run", "coast.yaml", "-q", "-o", "c.h5", "--set", "divergence_guard=" + c.guard},
               dir.path());
    ASSERT_EQ(r.exit_code, exit_code::kRunFailed) << r.output;
    const Hdf5Reader file(dir.file("c.h5"));
    const std::string message = file.readStringAttribute("/", "status_message");
    EXPECT_TRUE(contains(message, c.fragment)) << message;
    const double end = file.readDoubleAttribute("/", "end_time_s");
    EXPECT_GT(end, 0.0);
    EXPECT_LT(end, 20.0);
    EXPECT_GE(file.readDoubles("/time").size(), 1);
  }
  // The same run with the guard disabled completes.
  const CliResult off = runCli({"run", "coast.yaml", "-q", "-o", "c.h5", "--set",
                                "divergence_guard={enabled: false, max_linear_speed_m_s: 0.05}"},
                               dir.path());
  EXPECT_EQ(off.exit_code, exit_code::kOk) << off.output;
}

TEST(Reliability, DivergenceGuardSectionIsParsedStrictly) {
  TempDir dir;
  dir.write("g.yaml", kShort + "divergence_guard:\n  max_linear_sped_m_s: 3\n");
  const CliResult typo = runCli({"validate", "g.yaml"}, dir.path());
  EXPECT_EQ(typo.exit_code, exit_code::kInvalidInput);
  EXPECT_TRUE(contains(typo.output, "g.yaml:10: divergence_guard.max_linear_sped_m_s: unknown key"))
      << typo.output;
  EXPECT_TRUE(contains(typo.output, "did you mean 'max_linear_speed_m_s'")) << typo.output;
  dir.write("n.yaml", kShort + "divergence_guard: {max_distance_m: -1}\n");
  const CliResult negative = runCli({"validate", "n.yaml"}, dir.path());
  EXPECT_EQ(negative.exit_code, exit_code::kInvalidInput);
  EXPECT_TRUE(contains(negative.output, "divergence_guard.max_distance_m: must be positive"))
      << negative.output;
  const Scenario sc = loadScenario(
      dir.write("ok.yaml",
                kShort +
                    "divergence_guard: {max_sliding_variable: none, max_joint_rate_rad_s: 2}\n"),
      {});
  EXPECT_TRUE(std::isinf(sc.divergence.max_sliding_variable));
  EXPECT_EQ(sc.divergence.max_joint_rate_rad_s, 2.0);
  EXPECT_EQ(sc.divergence.max_linear_speed_m_s, DivergenceLimits{}.max_linear_speed_m_s);
}

TEST(Reliability, DivergenceGuardChecksCommandsAndTheSlidingVariable) {
  const RobotModel plant(eelumeTable1());
  const int nv = plant.numVelocities(), nu = plant.numThrusters() + plant.numJoints();
  ClosedLoop::Signals sig;
  sig.plant = PlantState::zero(plant);
  sig.command.resize(nv, nu);
  sig.applied.resize(nv, nu);
  VecX s = VecX::Zero(nv);
  DivergenceLimits limits;
  const DivergenceGuard guard(plant, limits);
  EXPECT_FALSE(guard.checkSignals(sig, &s));

  const auto message = [&](const DivergenceGuard& g) {
    const auto v = g.checkSignals(sig, &s);
    return v ? *v : std::string("none");
  };
  sig.applied.tau_command[4] = -2e8;
  EXPECT_EQ(message(guard),
            "divergence guard: |tau_command[4]| = 2e+08 N m exceeds max_generalized_force = 1e+08");
  limits.check_commands = false;  // an open-loop schedule: the user's input
  EXPECT_EQ(message(DivergenceGuard(plant, limits)), "none");
  limits.check_commands = true;
  sig.applied.tau_command[4] = 0.0;
  sig.command.u[2] = 3e8;
  EXPECT_EQ(message(guard),
            "divergence guard: |thrust command[2]| = 3e+08 N exceeds max_thrust_command_n = 1e+08");
  sig.command.u[2] = 0.0;
  s[7] = std::nan("");
  EXPECT_EQ(message(guard),
            "divergence guard: |s[7]| = nan rad/s exceeds max_sliding_variable = 1000");
  s[7] = 0.0;
  sig.plant.zeta[8] = 51.0;
  EXPECT_EQ(message(guard), "divergence guard: joint rate |q_dot| of " + plant.joints()[2].name +
                                " = 51 rad/s exceeds max_joint_rate_rad_s = 50");
  limits.enabled = false;
  EXPECT_EQ(message(DivergenceGuard(plant, limits)), "none");
}

// ---- 2. signals ----------------------------------------------------------------------------

/// Starts the long run, lets it run a while, sends signo; returns the wait status.
int interruptLongRun(const TempDir& dir, int signo, pid_t* pid_out = nullptr) {
  dir.write("long.yaml", kLong);
  const pid_t pid = spawnAiauvSim(dir.path(), {"run", "long.yaml", "-o", "long.h5"});
  if (pid_out) *pid_out = pid;
  // The temporary file appears once the handlers are installed and the run has started.
  if (!waitForFile(dir.file("long.h5.tmp-" + std::to_string(pid)), std::chrono::seconds(60))) {
    waitForExit(pid, std::chrono::seconds(0));
    return -2;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(pid, signo);
  return waitForExit(pid, std::chrono::seconds(60));
}

void expectInterruptedFile(const TempDir& dir, const std::string& signal_name) {
  ASSERT_TRUE(fileExists(dir.file("long.h5")));
  EXPECT_EQ(nonYamlEntries(dir), (std::vector<std::string>{"long.h5"}));  // no temporary
  const Hdf5Reader file(dir.file("long.h5"));
  EXPECT_EQ(file.readStringAttribute("/", "status"), "interrupted");
  EXPECT_EQ(file.readStringAttribute("/", "interrupt_signal"), signal_name);
  const Hdf5Array time = file.readDoubles("/time");
  // At least the initial sample; on a loaded machine the signal can arrive before the second
  // (300 ms after the temporary appears is not a guaranteed amount of simulated time).
  EXPECT_GE(time.size(), 1);
  EXPECT_EQ(file.readIntAttribute("/", "samples"), time.size());
  EXPECT_EQ(file.shape("/velocity").front(), time.size());
}

TEST(Reliability, SigtermEndsTheRunWith143AndAnInterruptedFile) {
  TempDir dir;
  const int status = interruptLongRun(dir, SIGTERM);
  ASSERT_GE(status, 0) << "the run did not start or did not stop; "
                       << readTextFile(dir.file("child.log"));
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), exit_code::kTerminated) << readTextFile(dir.file("child.log"));
  expectInterruptedFile(dir, "SIGTERM");
}

TEST(Reliability, SighupEndsTheRunWith129AndAnInterruptedFile) {
  TempDir dir;
  const int status = interruptLongRun(dir, SIGHUP);
  ASSERT_GE(status, 0) << "the run did not start or did not stop; "
                       << readTextFile(dir.file("child.log"));
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), exit_code::kHangup) << readTextFile(dir.file("child.log"));
  expectInterruptedFile(dir, "SIGHUP");
}

TEST(Reliability, SigintInsideOneLongIntegratorSegmentStopsPromptly) {
  // One output sample every 10^4 s: the first segment alone is 10^7 RK4 steps (minutes); the
  // integrator polls the flag, so the run still stops within the timeout.
  TempDir dir;
  dir.write("slow.yaml", kLong + "divergence_guard: {enabled: false}\n");
  const pid_t pid = spawnAiauvSim(
      dir.path(), {"run", "slow.yaml", "-o", "slow.h5", "--set", "output.rate_hz=1.0e-4"});
  ASSERT_TRUE(
      waitForFile(dir.file("slow.h5.tmp-" + std::to_string(pid)), std::chrono::seconds(60)));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(pid, SIGINT);
  const int status = waitForExit(pid, std::chrono::seconds(30));
  ASSERT_NE(status, -1) << "SIGINT was not noticed inside the segment";
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), exit_code::kInterrupted);
  const Hdf5Reader file(dir.file("slow.h5"));
  EXPECT_EQ(file.readStringAttribute("/", "status"), "interrupted");
  EXPECT_EQ(file.readDoubles("/time").size(), 1);  // only t = 0 was reached
}

TEST(Reliability, ASecondSignalEndsTheProcessAtOnce) {
  TempDir dir;
  dir.write("long.yaml", kLong);
  const pid_t pid = spawnAiauvSim(dir.path(), {"run", "long.yaml", "-o", "long.h5"});
  const std::string tmp = "long.h5.tmp-" + std::to_string(pid);
  ASSERT_TRUE(waitForFile(dir.file(tmp), std::chrono::seconds(60)));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(pid, SIGTERM);
  ::kill(pid, SIGTERM);  // normally before the first one's clean stop has finished
  const int status = waitForExit(pid, std::chrono::seconds(60));
  ASSERT_NE(status, -1);
  if (WIFSIGNALED(status)) {
    EXPECT_EQ(WTERMSIG(status), SIGTERM);
    EXPECT_EQ(nonYamlEntries(dir), (std::vector<std::string>{tmp}));  // never the final name
  } else {
    // The first signal's stop won the race: a normal interrupted run.
    EXPECT_EQ(WEXITSTATUS(status), exit_code::kTerminated);
    expectInterruptedFile(dir, "SIGTERM");
  }
}

TEST(Reliability, SigkillLeavesOnlyTheTemporaryFile) {
  TempDir dir;
  pid_t pid = 0;
  const int status = interruptLongRun(dir, SIGKILL, &pid);
  ASSERT_GE(status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const std::string tmp = "long.h5.tmp-" + std::to_string(pid);
  EXPECT_EQ(nonYamlEntries(dir), (std::vector<std::string>{tmp}));
  // It was flushed after the datasets were declared, so it normally opens and says "running";
  // writes after that flush can leave it unreadable (docs/reliability.md), which is no error.
  try {
    const Hdf5Reader file(dir.file(tmp));
    EXPECT_EQ(file.readStringAttribute("/", "status"), "running");
  } catch (const std::exception& e) {
    std::printf("note: the killed run's temporary file does not open: %s\n", e.what());
  }
}

// ---- 3. output paths -----------------------------------------------------------------------

TEST(Reliability, OutputAtTheScenarioFileIsRefusedAndTheScenarioKept) {
  TempDir dir;
  dir.write("s.yaml", kShort);
  const CliResult r = runCli({"run", "s.yaml", "-q", "-o", "s.yaml"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kOutputError) << r.output;
  EXPECT_TRUE(contains(r.output, "is the scenario")) << r.output;
  EXPECT_EQ(readTextFile(dir.file("s.yaml")), kShort);
  EXPECT_TRUE(nonYamlEntries(dir).empty());
}

TEST(Reliability, OutputAtAnyInputFileIsRefusedByInodeNotByName) {
  // The robot file is referenced as "robot.yaml"; the output names it through a hard link and
  // a "./" path: different strings, the same file.
  TempDir dir;
  const std::string robot = readTextFile(table1RobotPath());
  dir.write("robot.yaml", robot);
  std::string scenario = kShort;
  scenario.replace(scenario.find("robots/eelume_table1.yaml"), 25, "robot.yaml");
  dir.write("s.yaml", scenario);
  ASSERT_EQ(::link(dir.file("robot.yaml").c_str(), dir.file("alias.h5").c_str()), 0);
  for (const std::string& out : std::vector<std::string>{"./robot.yaml", "alias.h5"}) {
    SCOPED_TRACE(out);
    const CliResult r = runCli({"run", "s.yaml", "-q", "-o", out}, dir.path());
    EXPECT_EQ(r.exit_code, exit_code::kOutputError) << r.output;
    EXPECT_TRUE(contains(r.output, "is the robot file")) << r.output;
    EXPECT_EQ(readTextFile(dir.file("robot.yaml")), robot);
  }
}

TEST(Reliability, OutputAtADirectoryFailsAtOnce) {
  TempDir dir;
  dir.write("long.yaml", kLong);  // ~100 s of work if it were run
  ASSERT_EQ(::mkdir(dir.file("out").c_str(), 0755), 0);
  const auto start = std::chrono::steady_clock::now();
  const CliResult r = runCli({"run", "long.yaml", "-q", "-o", "out"}, dir.path());
  const double elapsed = secondsSince(start);
  EXPECT_EQ(r.exit_code, exit_code::kOutputError) << r.output;
  EXPECT_TRUE(contains(r.output, "error: the output out is a directory")) << r.output;
  EXPECT_FALSE(contains(r.output, "Success")) << r.output;
  // Generous under the sanitizers, whose start-up alone takes a while.
  EXPECT_LT(elapsed, underAddressSanitizer() ? 5.0 : 1.0);
  EXPECT_TRUE(dir.entries("out").empty());
}

TEST(Reliability, OutputAtAFifoOrDeviceIsRefused) {
  TempDir dir;
  dir.write("s.yaml", kShort);
  ASSERT_EQ(::mkfifo(dir.file("pipe").c_str(), 0644), 0);
  for (const std::string& out : std::vector<std::string>{dir.file("pipe"), "/dev/null"}) {
    SCOPED_TRACE(out);
    const CliResult r = runCli({"run", "s.yaml", "-q", "-o", out}, dir.path());
    EXPECT_EQ(r.exit_code, exit_code::kOutputError) << r.output;
    EXPECT_TRUE(contains(r.output, "is not a regular file")) << r.output;
  }
  struct stat st {};
  ASSERT_EQ(::stat(dir.file("pipe").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

/// Gives up CAP_DAC_OVERRIDE, the capability that lets root write into any directory, for
/// this process and what it executes (no_new_privs keeps execve from granting it back to uid
/// 0). Root stays root, so the binary and the robot files stay reachable wherever the clone
/// lives (root's home, a mktemp -d folder of mode 700), which a switch to an unprivileged user
/// would lose. False if the kernel refuses.
bool dropDirectoryWriteOverride() {
  if (::prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0) return false;
  __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
  __user_cap_data_struct data[_LINUX_CAPABILITY_U32S_3] = {};
  if (::syscall(SYS_capget, &header, data) != 0) return false;
  const unsigned word = CAP_DAC_OVERRIDE / 32, bit = 1u << (CAP_DAC_OVERRIDE % 32);
  data[word].effective &= ~bit;
  data[word].permitted &= ~bit;
  data[word].inheritable &= ~bit;
  return ::syscall(SYS_capset, &header, data) == 0;
}

TEST(Reliability, OutputInAnUnwritableDirectoryIsRefused) {
  // Root may write anywhere: as root, the child first gives up that override and stays root.
  const bool root = ::geteuid() == 0;
  TempDir dir;
  dir.write("s.yaml", kShort);
  ASSERT_EQ(::mkdir(dir.file("ro").c_str(), 0555), 0);
  const pid_t pid = spawnAiauvSim(dir.path(), {"run", "s.yaml", "-q", "-o", "ro/x.h5"}, [root] {
    if (root && !dropDirectoryWriteOverride()) ::_exit(125);
    // A binary whose only execute bits are another user's is out of reach without the override.
    if (root && ::access(AIAUV_CLI_PATH, X_OK) != 0) ::_exit(124);
  });
  const int status = waitForExit(pid, std::chrono::seconds(60));
  const std::string log = readTextFile(dir.file("child.log"));
  ::chmod(dir.file("ro").c_str(), 0755);
  ASSERT_TRUE(WIFEXITED(status)) << log;
  if (WEXITSTATUS(status) == 125) GTEST_SKIP() << "cannot give up root's write override";
  if (WEXITSTATUS(status) == 124)
    GTEST_SKIP() << "the binary is executable by root only through its override";
  EXPECT_EQ(WEXITSTATUS(status), exit_code::kOutputError) << log;
  EXPECT_TRUE(contains(log, "cannot write to the output directory ro: Permission denied")) << log;
  EXPECT_TRUE(dir.entries("ro").empty());
}

TEST(Reliability, TwoRunsToTheSameOutputDoNotCorruptEachOther) {
  TempDir dir;
  dir.write("s.yaml", kShort);
  const pid_t a = spawnAiauvSim(dir.path(), {"run", "s.yaml", "-q", "-o", "same.h5"});
  const pid_t b = spawnAiauvSim(dir.path(), {"run", "s.yaml", "-q", "-o", "same.h5"});
  const int status_a = waitForExit(a, std::chrono::seconds(120));
  const int status_b = waitForExit(b, std::chrono::seconds(120));
  ASSERT_TRUE(WIFEXITED(status_a) && WIFEXITED(status_b));
  EXPECT_EQ(WEXITSTATUS(status_a), exit_code::kOk);
  EXPECT_EQ(WEXITSTATUS(status_b), exit_code::kOk);
  EXPECT_EQ(nonYamlEntries(dir), (std::vector<std::string>{"same.h5"}));
  const Hdf5Reader file(dir.file("same.h5"));
  EXPECT_EQ(file.readStringAttribute("/", "status"), "completed");
  EXPECT_EQ(file.readDoubles("/time").size(), 11);
}

TEST(Reliability, FailedRenameReportsItsReasonAndLeavesNoTemporary) {
  // The path was fine when the run started; a directory appears there before the end.
  TempDir dir;
  dir.write("long.yaml", kLong);
  const pid_t pid = spawnAiauvSim(dir.path(), {"run", "long.yaml", "-q", "-o", "long.h5"});
  ASSERT_TRUE(
      waitForFile(dir.file("long.h5.tmp-" + std::to_string(pid)), std::chrono::seconds(60)));
  ASSERT_EQ(::mkdir(dir.file("long.h5").c_str(), 0755), 0);
  ::kill(pid, SIGINT);
  const int status = waitForExit(pid, std::chrono::seconds(60));
  const std::string log = readTextFile(dir.file("child.log"));
  ASSERT_TRUE(WIFEXITED(status)) << log;
  EXPECT_EQ(WEXITSTATUS(status), exit_code::kOutputError) << log;
  EXPECT_TRUE(contains(log, "error: cannot move the output to long.h5: Is a directory")) << log;
  EXPECT_EQ(nonYamlEntries(dir), (std::vector<std::string>{"long.h5"}));  // the directory only
  EXPECT_TRUE(dir.entries("long.h5").empty());
}

// ---- 4. write failures ---------------------------------------------------------------------

TEST(Reliability, WriteFailureLeavesNothingAndExitsWith4) {
  // A file-size limit makes write(2) fail with EFBIG once the output grows past 256 kB, as
  // a full disk does with ENOSPC (SIGXFSZ ignored so that the write fails instead). The run
  // writes several MB; HDF5 caches chunks, so the failure may show at a flush or at the close.
  TempDir dir;
  dir.write("long.yaml", kLong);
  const pid_t pid = spawnAiauvSim(dir.path(),
                                  {"run", "long.yaml", "-q", "-o", "full.h5", "--set",
                                   "duration_s=60", "--set", "output.rate_hz=200"},
                                  [] {
                                    ::signal(SIGXFSZ, SIG_IGN);
                                    struct rlimit limit {};
                                    limit.rlim_cur = limit.rlim_max = 256 * 1024;
                                    ::setrlimit(RLIMIT_FSIZE, &limit);
                                  });
  const int status = waitForExit(pid, std::chrono::seconds(300));
  const std::string log = readTextFile(dir.file("child.log"));
  ASSERT_NE(status, -1) << "the run did not stop at the write failure";
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status) << "\n" << log;
  EXPECT_EQ(WEXITSTATUS(status), exit_code::kOutputError) << log;
  EXPECT_TRUE(contains(log, "error: HDF5: cannot")) << log;
  EXPECT_TRUE(contains(log, "(output full.h5)")) << log;
  EXPECT_TRUE(nonYamlEntries(dir).empty()) << nonYamlEntries(dir).front();
}

// ---- 5. CVODE failures ---------------------------------------------------------------------

namespace {
/// How a one-state CVODE integration from x(0) = x0 to t_end ended.
struct CvodeEnding {
  std::string message;  ///< the IntegrationError's text, empty if it reached t_end
  double time_s = -1.0;
  long rhs_evaluations = 0;
};

CvodeEnding integrateScalar(const OdeRhs& rhs, const CvodeSettings& settings, double x0,
                            double t_end) {
  auto cvode = makeCvodeIntegrator(rhs, 1, settings);
  VecX x = VecX::Constant(1, x0);
  cvode->reset(0.0, x);
  CvodeEnding ending;
  try {
    cvode->advanceTo(t_end, x);
  } catch (const IntegrationError& e) {
    ending.message = e.what();
    ending.time_s = e.time();
  }
  ending.rhs_evaluations = cvode->stats().rhs_evaluations;
  return ending;
}

// A state that reaches a discontinuity of its vector field and slides on it: x' = -sgn(x) from
// x = 1 reaches 0 at t = 1 and stays there (Filippov). CVODE cannot step across the switch, so
// its step collapses for good at t = 1.
void slideOnASwitch(double, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> xd) {
  xd[0] = x[0] >= 0.0 ? -1.0 : 1.0;
}
}  // namespace

TEST(Reliability, CvodeFailureMessageIsShortWithTheCauseFirst) {
  // x' = x^2, x(0) = 1 blows up at t = 1: CVODE shrinks its step until it gives up, after many
  // identical warnings.
  OdeRhs rhs = [](double, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> xd) {
    xd[0] = x[0] * x[0];
  };
  CvodeSettings settings;
  settings.max_num_steps = 5000;
  settings.min_mean_step_s = 0.0;  // CVODE's own failure, not the stall guard's (below)
  const std::string message = integrateScalar(rhs, settings, 1.0, 2.0).message;
  ASSERT_FALSE(message.empty()) << "CVODE integrated through the singularity";
  EXPECT_EQ(message.rfind("CVODE failed (CV_", 0), 0u) << message;
  EXPECT_LT(message.size(), 600u) << message;
  // Every distinct text once: no sentence of 30 characters appears twice.
  for (size_t i = 0; i + 30 < message.size(); i += 10)
    EXPECT_EQ(message.find(message.substr(i, 30), i + 1), std::string::npos) << message;
}

TEST(Reliability, CvodeStallGuardEndsASlidingMotionAtOnce) {
  CvodeSettings settings;  // the defaults: 1000 steps must cover at least 1e-3 s
  const CvodeEnding guarded = integrateScalar(slideOnASwitch, settings, 1.0, 3.0);
  const std::string& message = guarded.message;
  ASSERT_FALSE(message.empty()) << "CVODE integrated through the sliding motion";
  EXPECT_EQ(message.rfind("CVODE stalled: its last 1000 steps covered ", 0), 0u) << message;
  EXPECT_NE(message.find("integrator.min_mean_step_s = 1e-06 s"), std::string::npos) << message;
  EXPECT_NEAR(guarded.time_s, 1.0, 1e-3) << message;
  // Without the guard the same run grinds on until max_num_steps: the guard is what ends it.
  settings.min_mean_step_s = 0.0;
  settings.max_num_steps = 20000;
  const CvodeEnding unguarded = integrateScalar(slideOnASwitch, settings, 1.0, 3.0);
  EXPECT_EQ(unguarded.message.rfind("CVODE failed (CV_TOO_MUCH_WORK)", 0), 0u)
      << unguarded.message;
  EXPECT_GT(unguarded.rhs_evaluations, 5 * guarded.rhs_evaluations)
      << "guarded " << guarded.rhs_evaluations << ", unguarded " << unguarded.rhs_evaluations;
}

TEST(Reliability, CvodeStallGuardLetsASingleDiscontinuityPass) {
  // x' jumps from 1 to 3 where x crosses 0.5 (at t = 0.5) and from 3 to -2 at t = 1.2 (a
  // switch in time): CVODE shrinks its step to pass each switch and grows it again.
  OdeRhs rhs = [](double t, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> xd) {
    xd[0] = t >= 1.2 ? -2.0 : (x[0] >= 0.5 ? 3.0 : 1.0);
  };
  auto cvode = makeCvodeIntegrator(rhs, 1, CvodeSettings{});
  VecX x = VecX::Zero(1);
  cvode->reset(0.0, x);
  ASSERT_NO_THROW(cvode->advanceTo(2.0, x));
  EXPECT_NEAR(x[0], 0.5 + 3.0 * 0.7 - 2.0 * 0.8, 1e-5);
}

TEST(Reliability, CvodeStallGuardStartsAfreshAtAReset) {
  // A window of 50 steps that must cover 0.5 s: the first 49 steps of a segment never fail it,
  // and a reset forgets the steps before it.
  CvodeSettings settings;
  settings.min_mean_step_s = 1e-2;
  settings.mean_step_window = 50;
  settings.max_step_s = 1e-3;  // every step is at most 1e-3 s, so 50 steps cover <= 0.05 s
  OdeRhs rhs = [](double, const Eigen::Ref<const VecX>&, Eigen::Ref<VecX> xd) { xd[0] = 1.0; };
  auto cvode = makeCvodeIntegrator(rhs, 1, settings);
  VecX x = VecX::Zero(1);
  for (int segment = 0; segment < 5; ++segment) {
    const double t0 = 0.02 * segment;
    cvode->reset(t0, x);
    ASSERT_NO_THROW(cvode->advanceTo(t0 + 0.02, x)) << "segment " << segment;  // 20 steps
  }
  // The same five stops without the resets in between: the window spans the stops and fails.
  auto unreset = makeCvodeIntegrator(rhs, 1, settings);
  unreset->reset(0.0, x);
  EXPECT_THROW(
      {
        for (int stop = 1; stop <= 5; ++stop) unreset->advanceTo(0.02 * stop, x);
      },
      IntegrationError);
}

// ---- 6. internal errors --------------------------------------------------------------------

/// An open-loop drive whose evaluate throws `E` from t = 0.1 s.
template <typename E>
class ThrowingControl final : public ControlSystem {
 public:
  void evaluate(double t, const PlantState&, const Eigen::Ref<const VecX>&, ActuatorCommand& cmd,
                Eigen::Ref<VecX>) override {
    cmd.has_tau = false;
    if (t > 0.1) throw E("boom at the control law");
  }
};

template <typename E>
RunResult runThrowing(bool cvode) {
  const RobotModel plant(eelumeTable1());
  ThrowingControl<E> control;
  ClosedLoop loop(plant, control);
  OdeRhs rhs = [&loop](double t, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> xd) {
    loop.rhs(t, x, xd);
  };
  auto integrator = cvode ? makeCvodeIntegrator(rhs, loop.stateSize(), CvodeSettings{})
                          : makeRk4Integrator(rhs, loop.stateSize(), 1e-3);
  MemorySink sink;
  Recorder recorder(plant, control, sink, RecorderOptions{false, 0.0, {}});
  recorder.declare();
  RunSettings rs;
  rs.duration_s = 0.5;
  rs.output_rate_hz = 20.0;
  return runClosedLoop(loop, *integrator, recorder, PlantState::zero(plant), rs);
}

TEST(Reliability, AProgrammingErrorIsAnInternalErrorNotAFailedSimulation) {
  for (bool cvode : {false, true}) {
    SCOPED_TRACE(cvode ? "cvode" : "rk4");
    const RunResult bug = runThrowing<std::logic_error>(cvode);
    EXPECT_EQ(bug.status, RunStatus::kFailed);
    EXPECT_TRUE(bug.internal_error);
    EXPECT_EQ(bug.message.rfind("internal error, please report: boom at the control law", 0), 0u)
        << bug.message;
    EXPECT_TRUE(contains(bug.message, "(in the run loop, integrating at t = 0.1 s)"))
        << bug.message;
    const RunResult numerical = runThrowing<NumericalError>(cvode);
    EXPECT_EQ(numerical.status, RunStatus::kFailed);
    EXPECT_FALSE(numerical.internal_error) << numerical.message;
    EXPECT_TRUE(contains(numerical.message, "boom at the control law")) << numerical.message;
  }
}

// ---- 7. unbounded work ---------------------------------------------------------------------

TEST(Reliability, AbsurdRatesAreRejectedWithTheirKey) {
  TempDir dir;
  dir.write("s.yaml", kShort);
  dir.write("c.yaml", kShort + "control_timing:\n  mode: sampled\n  rate_hz: 1e300\n");
  struct Case {
    std::vector<std::string> args;
    std::string fragment;
  };
  for (const Case& c : std::vector<Case>{
           {{"run", "s.yaml", "-q", "--set", "output.rate_hz=1e300"},
            "output.rate_hz: the sample period 1/rate_hz = 1e-300 s is below the limit of 1e-09 s "
            "(value from --set output.rate_hz=1e300)"},
           {{"run", "c.yaml", "-q"}, "c.yaml:11: control_timing.rate_hz: the sample period"},
           {{"run", "s.yaml", "-q", "--set", "output.rate_hz=1e9", "--set", "duration_s=1"},
            "output.rate_hz: 1e+09 Hz over duration_s = 1 s gives 1e+09 output samples, more "
            "than the limit of 1e+08"},
           {{"run", "s.yaml", "-q", "--set", "integrator.step_s=1e-12"},
            "integrator.step_s: the step is below the limit of 1e-09 s"}}) {
    SCOPED_TRACE(c.args.back());
    const auto start = std::chrono::steady_clock::now();
    const CliResult r = runCli(c.args, dir.path());
    EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
    EXPECT_TRUE(contains(r.output, c.fragment)) << r.output;
    EXPECT_LT(secondsSince(start), 30.0);
    EXPECT_TRUE(nonYamlEntries(dir).empty());
  }
}

// ---- 8. value_plant by model content -------------------------------------------------------

/// The robot file's text as an inline YAML map under `key`.
std::string inlineRobot(const std::string& key, const std::string& file) {
  std::string out = key + ":\n";
  std::string line;
  std::istringstream in(readTextFile(sourcePath("configs/robots/" + file)));
  while (std::getline(in, line))
    out += "  " + line + "\n";
  return out;
}

bool recordsValuePlant(const TempDir& dir, const std::string& robots) {
  dir.write("k.yaml", "name: kin\n" + robots +
                          "controller: {type: kinematic_only}\n"
                          "kinematic_control: tasks/paper_three_tasks.yaml\n"
                          "duration_s: 0.1\n"
                          "integrator: {method: rk4, step_s: 1.0e-3}\n"
                          "output: {rate_hz: 20, links: false}\n");
  const CliResult r = runCli({"run", "k.yaml", "-q", "-o", "k.h5"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kOk) << r.output;
  return Hdf5Reader(dir.file("k.h5")).exists("/tasks/centre_pose/value_plant");
}

TEST(Reliability, PlantTaskValuesAreRecordedWhenTheModelsDifferInContent) {
  TempDir dir;
  EXPECT_TRUE(recordsValuePlant(dir, inlineRobot("robot", "eelume_table3.yaml") +
                                         inlineRobot("controller_robot", "eelume_table1.yaml")));
  EXPECT_FALSE(recordsValuePlant(dir, inlineRobot("robot", "eelume_table1.yaml") +
                                          inlineRobot("controller_robot", "eelume_table1.yaml")));
  // A file and an inline copy of it: different sources, the same model.
  EXPECT_FALSE(recordsValuePlant(dir, "robot: robots/eelume_table1.yaml\n" +
                                          inlineRobot("controller_robot", "eelume_table1.yaml")));
  EXPECT_TRUE(recordsValuePlant(dir,
                                "robot: robots/eelume_table3.yaml\n"
                                "controller_robot: robots/eelume_table1.yaml\n"));
}

}  // namespace
}  // namespace aiauv::test
