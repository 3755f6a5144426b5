// The aiauv-sim binary end to end: exit codes (include/aiauv/io/input_error.hpp), the output
// file at its final path with no temporary left behind, and runs that fail or are interrupted
// by SIGINT still leaving a readable file with the right status.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/io/hdf5_reader.hpp"
#include "aiauv/app/exit_codes.hpp"
#include "aiauv/io/input_error.hpp"
#include "support/sim_support.hpp"
#include "support/text_support.hpp"

namespace aiauv::test {
namespace {

const std::string kScenario = openLoopProbeScenario("cli_probe");

/// Entries of dir (or of its subdirectory sub) that are not the given scenario files.
std::vector<std::string> outputsIn(const TempDir& dir, const std::string& sub = "") {
  std::vector<std::string> out;
  for (const std::string& e : dir.entries(sub))
    if (e.size() < 5 || e.compare(e.size() - 5, 5, ".yaml") != 0) out.push_back(e);
  return out;
}

TEST(SimCli, CompletedRunWritesTheFileAtTheRequestedPath) {
  TempDir dir;
  dir.write("s.yaml", kScenario);
  const CliResult r = runCli({"run", "s.yaml", "-o", "out/run.h5", "--quiet"}, dir.path());
  ASSERT_EQ(r.exit_code, exit_code::kOk) << r.output;
  EXPECT_EQ(r.output, "");  // --quiet and completed: nothing on stderr
  // Only the final file, at the -o path (which overrides output.path), no temporary.
  EXPECT_EQ(outputsIn(dir), (std::vector<std::string>{"out"}));
  EXPECT_EQ(outputsIn(dir, "out"), (std::vector<std::string>{"run.h5"}));
  const Hdf5Reader file(dir.file("out/run.h5"));
  EXPECT_EQ(file.readStringAttribute("/", "status"), "completed");
  EXPECT_EQ(file.readStringAttribute("/", "status_message"), "");
  EXPECT_EQ(file.shape("/time"), (std::vector<std::int64_t>{11}));
  const std::string command = file.readStringAttribute("/", "command_line");
  EXPECT_NE(command.find("run s.yaml -o out/run.h5 --quiet"), std::string::npos) << command;
}

TEST(SimCli, OutputPathFromTheScenarioAndProgressLines) {
  TempDir dir;
  dir.write("s.yaml", kScenario);
  const CliResult r = runCli({"run", "s.yaml"}, dir.path());
  ASSERT_EQ(r.exit_code, exit_code::kOk) << r.output;
  EXPECT_EQ(outputsIn(dir), (std::vector<std::string>{"cli_probe.h5"}));  // name + ".h5"
  // stderr is not a terminal here: plain progress lines and a summary.
  EXPECT_NE(r.output.find("progress: t = 0.500 / 0.500 s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cli_probe: completed at t = 0.5000 s, 11 samples"), std::string::npos)
      << r.output;
}

TEST(SimCli, InvalidInputExitsWith3AndWritesNothing) {
  TempDir dir;
  dir.write("s.yaml", kScenario);
  dir.write("bad.yaml", kScenario + "duraton_s: 3\n");
  struct Case {
    std::vector<std::string> args;
    std::string fragment;
  };
  const std::vector<Case> cases{
      {{"run", "bad.yaml", "-o", "x.h5"}, "did you mean 'duration_s'?"},
      {{"run", "missing.yaml", "-o", "x.h5"}, "missing.yaml"},
      {{"run", "s.yaml", "-o", "x.h5", "--set", "integrator.rtoll=1e-8"},
       "(value from --set integrator.rtoll=1e-8)"},
      {{"run", "s.yaml", "-o", "x.h5", "--set", "duration_s=-1"}, "must be positive"},
      {{"run", "s.yaml", "-o", "x.h5", "--set", "duration_s"}, "expected key.path=value"},
      {{"run", "s.yaml", "-o", "x.h5", "--set", "open_loop.thrust_n[3].time_s=1"}, "out of range"},
      {{"run", "s.yaml", "--set", "output.compression=12"}, "must be in [0, 9]"},
      {{"validate", "bad.yaml"}, "bad.yaml:9: duraton_s: unknown key"},
      {{"validate", "s.yaml", "--set", "nosuch=1"}, "unknown key 'nosuch'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args[1] + (c.args.size() > 4 ? " " + c.args.back() : ""));
    const CliResult r = runCli(c.args, dir.path());
    EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
    EXPECT_NE(r.output.find("error: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.fragment), std::string::npos) << r.output;
    EXPECT_TRUE(outputsIn(dir).empty()) << "a rejected run created " << outputsIn(dir).front();
  }
}

TEST(SimCli, BadUsageExitsWith2) {
  TempDir dir;
  dir.write("s.yaml", kScenario);
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{},
                                             {"frobnicate"},
                                             {"run"},
                                             {"run", "s.yaml", "--bogus"},
                                             {"run", "s.yaml", "--progress-interval", "-1"},
                                             {"validate"}}) {
    std::string joined;
    for (const std::string& a : args)
      joined += a + " ";
    SCOPED_TRACE(joined);
    const CliResult r = runCli(args, dir.path());
    EXPECT_EQ(r.exit_code, exit_code::kUsage) << r.output;
    EXPECT_TRUE(outputsIn(dir).empty());
  }
  EXPECT_EQ(runCli({"--help"}, dir.path()).exit_code, exit_code::kOk);
  EXPECT_EQ(runCli({"run", "--help"}, dir.path()).exit_code, exit_code::kOk);
}

TEST(SimCli, ValidateAcceptsAGoodScenarioWithoutRunningIt) {
  TempDir dir;
  dir.write("s.yaml", kScenario);
  const CliResult r = runCli({"validate", "s.yaml"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kOk) << r.output;
  EXPECT_NE(r.output.find("valid scenario (robot eelume_table1: 9 links, 8 joints, 7 thrusters"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(outputsIn(dir).empty());
  EXPECT_EQ(r.output.find("duration_s"), std::string::npos) << "resolved YAML without --print";
  const CliResult example = runCli({"validate", exampleScenarioPath()}, dir.path());
  EXPECT_EQ(example.exit_code, exit_code::kOk) << example.output;
  // --print shows the resolved scenario, overrides included.
  const CliResult printed =
      runCli({"validate", "s.yaml", "--set", "integrator.step_s=5.0e-4", "--print"}, dir.path());
  EXPECT_EQ(printed.exit_code, exit_code::kOk) << printed.output;
  EXPECT_NE(printed.output.find("step_s: 5.0e-4"), std::string::npos) << printed.output;
}

TEST(SimCli, UnwritableOutputExitsWith4) {
  TempDir dir;
  dir.write("s.yaml", kScenario);
  // The output's parent "directory" is a regular file.
  const CliResult r = runCli({"run", "s.yaml", "-q", "-o", "s.yaml/out.h5"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kOutputError) << r.output;
  EXPECT_TRUE(outputsIn(dir).empty());
}

TEST(SimCli, FailingRunExitsWith1AndKeepsTheSamplesUpToTheFailure) {
  // An absurd generalized force from t = 0.5 s: RK4 at h = 0.05 s blows up (quadratic drag
  // makes the system violently stiff) and the state becomes non-finite within a few steps.
  // The divergence guard, which would stop it one step earlier, is off to reach that check.
  TempDir dir;
  dir.write("fail.yaml",
            "name: blowup\n"
            "robot: robots/eelume_table1.yaml\n"
            "duration_s: 5\n"
            "integrator: {method: rk4, step_s: 0.05}\n"
            "open_loop:\n"
            "  generalized_force:\n"
            "    - {time_s: 0, value: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]}\n"
            "    - {time_s: 0.5, value: [1.0e+12, 1.0e+12, 0, 0, 0, 1.0e+12, 0, 0, 0, 0, 0, 0, 0, "
            "0]}\n"
            "output: {rate_hz: 20}\n"
            "divergence_guard: {enabled: false}\n");
  const CliResult r = runCli({"run", "fail.yaml", "-q", "-o", "fail.h5"}, dir.path());
  ASSERT_EQ(r.exit_code, exit_code::kRunFailed) << r.output;
  EXPECT_NE(r.output.find("blowup: failed at t = "), std::string::npos) << r.output;
  EXPECT_EQ(outputsIn(dir), (std::vector<std::string>{"fail.h5"}));
  const Hdf5Reader file(dir.file("fail.h5"));
  EXPECT_EQ(file.readStringAttribute("/", "status"), "failed");
  const std::string message = file.readStringAttribute("/", "status_message");
  EXPECT_NE(message.find("non-finite"), std::string::npos) << message;
  const double end = file.readDoubleAttribute("/", "end_time_s");
  EXPECT_GT(end, 0.5);
  EXPECT_LT(end, 5.0);
  // Every sample before the failure is there, all finite, on the output grid.
  const Hdf5Array time = file.readDoubles("/time");
  ASSERT_GE(time.size(), 11);
  EXPECT_EQ(file.readIntAttribute("/", "samples"), time.size());
  EXPECT_LE(time.data.back(), end);
  for (std::int64_t k = 0; k < time.size(); ++k)
    EXPECT_EQ(time.data[static_cast<size_t>(k)], static_cast<double>(k) / 20.0);
  const Hdf5Array velocity = file.readDoubles("/velocity");
  EXPECT_EQ(velocity.shape, (std::vector<std::int64_t>{time.size(), 14}));
  for (double v : velocity.data)
    EXPECT_TRUE(std::isfinite(v));
}

TEST(SimCli, SigintEndsTheRunWith130AndAnInterruptedFile) {
  TempDir dir;
  dir.write("long.yaml", longOpenLoopScenario());  // far longer than the test
  const pid_t pid = spawnAiauvSim(dir.path(), {"run", "long.yaml", "-o", "long.h5"});
  ASSERT_GT(pid, 0);
  // The temporary file appears once the run has started (the SIGINT handler is installed
  // before it is created); then let it run for about half a second.
  const std::string tmp = dir.file("long.h5.tmp-" + std::to_string(pid));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!fileExists(tmp) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(fileExists(tmp)) << readTextFile(dir.file("child.log"));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  const int status = waitForExit(pid, std::chrono::seconds(30));
  ASSERT_NE(status, -1) << "the run did not stop after SIGINT";
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), exit_code::kInterrupted) << readTextFile(dir.file("child.log"));

  EXPECT_FALSE(fileExists(tmp));
  ASSERT_TRUE(fileExists(dir.file("long.h5")));
  const Hdf5Reader file(dir.file("long.h5"));
  EXPECT_EQ(file.readStringAttribute("/", "status"), "interrupted");
  EXPECT_EQ(file.readStringAttribute("/", "status_message"), "interrupted by signal");
  const Hdf5Array time = file.readDoubles("/time");
  EXPECT_GT(time.size(), 1);
  EXPECT_EQ(file.readIntAttribute("/", "samples"), time.size());
  const double end = file.readDoubleAttribute("/", "end_time_s");
  EXPECT_GT(end, 0.0);
  EXPECT_LT(end, 10000.0);
  EXPECT_EQ(time.data.back(), end);  // interrupted right after a recorded sample
  // Every series has all the samples (buffered chunks were written at the end).
  for (const char* path : {"/base/position", "/velocity", "/links/position", "/actuators/thrust"})
    EXPECT_EQ(file.shape(path).front(), time.size()) << path;
}

}  // namespace
}  // namespace aiauv::test
