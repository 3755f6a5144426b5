// Velocity-law plug-ins (include/aiauv/control/velocity_law_plugin.hpp, docs/extending.md)
// through the aiauv-sim binary: the paper's SMC as a plug-in reproduces the built-in SMC to the
// bit, the run file records the library, and every failure of the loader and of the law has its
// message, its exit code and leaves nothing under the output name.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "aiauv/app/exit_codes.hpp"
#include "aiauv/io/hdf5_reader.hpp"
#include "app/velocity_law_plugin.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

bool contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

/// fig2_smc's robot and task stack (absolute paths), 2 s of RK4, and the given controller.
std::string fig2Scenario(const std::string& controller) {
  return "name: plugin_probe\n"
         "robot: " + sourcePath("configs/robots/eelume_table1.yaml") + "\n"
         "kinematic_control: " + sourcePath("configs/tasks/paper_three_tasks.yaml") + "\n"
         "duration_s: 2\n"
         "integrator: {method: rk4, step_s: 1.0e-4}\n"
         "output: {rate_hz: 20}\n"
         "controller:\n" + controller;
}

/// The faulty test plug-in (tests/plugins/faulty_plugin.cpp) with these gains, 0.2 s.
std::string faultyScenario(const std::string& library, const std::string& gains) {
  return "name: faulty_probe\n"
         "robot: " + sourcePath("configs/robots/eelume_table1.yaml") + "\n"
         "kinematic_control: " + sourcePath("configs/tasks/paper_three_tasks.yaml") + "\n"
         "duration_s: 0.2\n"
         "integrator: {method: rk4, step_s: 1.0e-3}\n"
         "output: {rate_hz: 20}\n"
         "controller:\n"
         "  type: plugin\n"
         "  library: " + library + "\n"
         "  gains: " + gains + "\n";
}

const char* const kSmcPluginController =
    "  type: plugin\n"
    "  library: " AIAUV_TEST_SMC_PLUGIN "\n"
    "  gains:\n"
    "    k:   [50, 50, 50, 50, 50, 50, 75, 75, 75, 75, 75, 75, 75, 75]\n"
    "    k_d: [30, 30, 30, 30, 30, 30, 45, 45, 45, 45, 45, 45, 45, 45]\n"
    "    phi: 0.07\n"
    "  allocation: {mode: damped, damping: 0.02}\n";

// The bent and moving initial state of the paper regressions (scripts/paper_short_run.sh): the
// paper's schedule only starts moving at 10 s, so 2 s from rest would compare zeros.
const char* const kMovingStart =
    "initial_state={joint_angles: [0.10, -0.08, 0.05, 0.0, 0.04, -0.06, 0.08, -0.05], velocity: "
    "[0.05, 0.02, -0.01, 0.0, 0.01, -0.02, 0.02, 0, 0, 0, 0, 0, 0, -0.02]}";

TEST(VelocityLawPlugin, SmcPluginReproducesTheBuiltInSmcBitForBit) {
  TempDir dir;
  const CliResult builtin =
      runCli({"run", sourcePath("scenarios/paper/fig2_smc.yaml"), "-q", "--set", "duration_s=2",
              "--set", kMovingStart, "-o", dir.file("builtin.h5")},
             dir.path());
  ASSERT_EQ(builtin.exit_code, 0) << builtin.output;
  dir.write("plugin.yaml", fig2Scenario(kSmcPluginController));
  const CliResult plugin =
      runCli({"run", "plugin.yaml", "-q", "--set", kMovingStart, "-o", "plugin.h5"}, dir.path());
  ASSERT_EQ(plugin.exit_code, 0) << plugin.output;
  const CliResult same = runCli(
      {"compare", "plugin.h5", "builtin.h5", "--rtol", "0", "--atol", "0"}, dir.path());
  EXPECT_EQ(same.exit_code, 0) << same.output;

  // The comparison can fail: another boundary layer gives other bits.
  const CliResult other = runCli({"run", "plugin.yaml", "-q", "-o", "other.h5", "--set",
                                  kMovingStart, "--set", "controller.gains.phi=0.08"},
                                 dir.path());
  ASSERT_EQ(other.exit_code, 0) << other.output;
  EXPECT_EQ(runCli({"compare", "other.h5", "builtin.h5", "--rtol", "0", "--atol", "0", "-q"},
                   dir.path())
                .exit_code,
            1);
}

TEST(VelocityLawPlugin, RunFileRecordsTheLibraryItsHashAndInterfaceVersion) {
  TempDir dir;
  dir.write("plugin.yaml", fig2Scenario(kSmcPluginController));
  const CliResult r = runCli({"run", "plugin.yaml", "-q", "-o", "p.h5", "--set", "duration_s=0.1"},
                             dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Hdf5Reader file(dir.file("p.h5"));
  EXPECT_EQ(file.readStringAttribute("/", "status"), "completed");
  EXPECT_EQ(file.readStringAttribute("/", "controller"), "plugin");
  EXPECT_EQ(file.readStringAttribute("/", "plugin_name"), "smc_plugin");
  EXPECT_EQ(file.readStringAttribute("/", "plugin_library"), AIAUV_TEST_SMC_PLUGIN);
  const std::string hash = file.readStringAttribute("/", "plugin_library_fnv1a64");
  EXPECT_EQ(hash.size(), 16u);
  EXPECT_EQ(hash, app::fnv1a64File(AIAUV_TEST_SMC_PLUGIN));
  EXPECT_EQ(file.readIntAttribute("/", "plugin_interface_version"),
            kVelocityLawPluginInterfaceVersion);
  EXPECT_EQ(kVelocityLawPluginInterfaceVersion, 2);
  EXPECT_FALSE(file.readStringAttribute("/", "plugin_compiler").empty());
}

TEST(VelocityLawPlugin, AVersionOnePluginBuiltAgainstTheOldHeadersStillRuns) {
  // The SMC plug-in built against the headers of interface version 1
  // (tests/plugins/interface_v1/: VelocityLawInputs without model_stages, the v1 entry point)
  // is loaded, reproduces the built-in SMC to the bit and is recorded as version 1.
  TempDir dir;
  const CliResult builtin =
      runCli({"run", sourcePath("scenarios/paper/fig2_smc.yaml"), "-q", "--set", "duration_s=2",
              "--set", kMovingStart, "-o", dir.file("builtin.h5")},
             dir.path());
  ASSERT_EQ(builtin.exit_code, 0) << builtin.output;
  std::string controller = kSmcPluginController;
  const std::string current = AIAUV_TEST_SMC_PLUGIN;
  controller.replace(controller.find(current), current.size(), AIAUV_TEST_SMC_PLUGIN_V1);
  dir.write("v1.yaml", fig2Scenario(controller));
  const CliResult v1 =
      runCli({"run", "v1.yaml", "-q", "--set", kMovingStart, "-o", "v1.h5"}, dir.path());
  ASSERT_EQ(v1.exit_code, 0) << v1.output;
  EXPECT_EQ(
      runCli({"compare", "v1.h5", "builtin.h5", "--rtol", "0", "--atol", "0"}, dir.path())
          .exit_code,
      0);
  const Hdf5Reader file(dir.file("v1.h5"));
  EXPECT_EQ(file.readStringAttribute("/", "plugin_library"), AIAUV_TEST_SMC_PLUGIN_V1);
  EXPECT_EQ(file.readIntAttribute("/", "plugin_interface_version"), 1);
}

TEST(VelocityLawPlugin, Fnv1a64OfAFileMatchesThePublishedTestVectors) {
  TempDir dir;
  // FNV-1a 64 of "" and of "a" (the reference vectors of the FNV authors).
  EXPECT_EQ(app::fnv1a64File(dir.write("empty", "")), "cbf29ce484222325");
  EXPECT_EQ(app::fnv1a64File(dir.write("a", "a")), "af63dc4c8601ec8c");
  EXPECT_EQ(app::fnv1a64File(dir.file("missing")), "");
}

TEST(VelocityLawPlugin, LibraryPathIsRelativeToTheScenarioFile) {
  TempDir dir;
  // The scenario in a subdirectory names the library relative to itself, run from elsewhere.
  const std::string lib = AIAUV_TEST_FAULTY_PLUGIN;
  const std::string copy = dir.file("sub/libfaulty.so");
  ASSERT_EQ(std::system(("mkdir -p " + shellQuote(dir.file("sub")) + " && cp " +
                         shellQuote(lib) + " " + shellQuote(copy))
                            .c_str()),
            0);
  dir.write("sub/s.yaml", faultyScenario("libfaulty.so", "{k: 1}"));
  const CliResult r = runCli({"run", "sub/s.yaml", "-q", "-o", "f.h5"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Hdf5Reader file(dir.file("f.h5"));
  EXPECT_EQ(file.readStringAttribute("/", "plugin_library"), copy);
  // The plug-in law's states and signals are recorded like a built-in law's.
  EXPECT_TRUE(file.isDataset("/control/faulty_integral"));
}

struct ErrorCase {
  std::string name;
  std::string library;
  std::string gains;
  std::vector<std::string> fragments;  ///< in the message
};

TEST(VelocityLawPlugin, LoadErrorsAreInputErrorsAtTheirKeyAndLeaveNoOutput) {
  const std::string faulty = AIAUV_TEST_FAULTY_PLUGIN;
  const std::vector<ErrorCase> cases = {
      {"missing library", "no/such/libx.so", "{k: 1}",
       {"s.yaml:", "controller.library", "plug-in library 'no/such/libx.so' not found"}},
      {"not a library", "s.yaml", "{k: 1}", {"controller.library", "cannot load plug-in library"}},
      {"missing symbol", AIAUV_TEST_NO_ENTRY_POINT, "{k: 1}",
       {"controller.library",
        "does not export aiauv_velocity_law_plugin_v2 or aiauv_velocity_law_plugin_v1"}},
      {"interface version", AIAUV_TEST_FAULTY_PLUGIN_V99, "{k: 1}",
       {"controller.library",
        "interface version 99; this aiauv-sim implements 2 and loads 1 through "
        "aiauv_velocity_law_plugin_v1"}},
      {"another Eigen alignment", AIAUV_TEST_FAULTY_PLUGIN_ALIGN32, "{k: 1}",
       {"controller.library", "aligned to 32 bytes; this aiauv-sim with libstdc++ (cxx11 ABI 1), "
                              "Eigen 3.4.0 aligned to 16 bytes"}},
      {"another version's entry point", AIAUV_TEST_FAULTY_PLUGIN_V3, "{k: 1}",
       {"controller.library", "exports aiauv_velocity_law_plugin_v3: it implements interface "
                              "version 3, this aiauv-sim 2"}},
      {"unknown key", faulty, "{k: 1, k_ii: 2}",
       {"s.yaml:10:", "controller.gains.k_ii", "did you mean 'k_i'"}},
      {"wrong size", faulty, "{k: [1, 2, 3]}",
       {"controller.gains.k", "expected a number or 14 values (6 + n = 6 + 8), got a list of 3"}},
      {"missing required", faulty, "{k_i: 1}",
       {"controller.gains.k", "missing required key 'k'"}},
      {"out of range", faulty, "{k: 1, k_i: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 500]}",
       {"controller.gains.k_i[13]", "must be in [0, 100], got 500"}},
      {"scalar given a list", faulty, "{k: 1, fail_in: [1, 2]}",
       {"controller.gains.fail_in", "expected one number"}},
      {"factory throws", faulty, "{k: 1, fail_in: 1}",
       {"controller.gains", "plug-in 'faulty' refused its parameters: the faulty factory "
                            "refuses to build"}},
      {"signals throw", faulty, "{k: 1, fail_in: 3}",
       {"controller.gains", "plug-in 'faulty' failed to describe its law: the faulty law forgot "
                            "its signals"}},
      {"signal at a built-in dataset", faulty, "{k: 1, fail_in: 4}",
       {"controller.gains", "declares the signal '/time' of size 14"}},
      {"broken parameter list", AIAUV_TEST_FAULTY_PLUGIN_BAD_LIST, "{k: 1}",
       {"controller.library", "declares its parameter 2 'k_i' with a default outside its range"}},
  };
  for (const ErrorCase& c : cases) {
    SCOPED_TRACE(c.name);
    TempDir dir;
    dir.write("s.yaml", faultyScenario(c.library, c.gains));
    const CliResult r = runCli({"run", "s.yaml", "-o", "out.h5"}, dir.path());
    EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
    for (const std::string& f : c.fragments)
      EXPECT_TRUE(contains(r.output, f)) << f << "\n" << r.output;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"s.yaml"});
  }
}

TEST(VelocityLawPlugin, OverridesReachPluginGains) {
  TempDir dir;
  dir.write("s.yaml", faultyScenario(AIAUV_TEST_FAULTY_PLUGIN, "{k: 1}"));
  const CliResult r =
      runCli({"validate", "s.yaml", "--set", "controller.gains.k=200"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
  EXPECT_TRUE(contains(r.output, "controller.gains.k")) << r.output;
  EXPECT_TRUE(contains(r.output, "must be in [0, 100], got 200")) << r.output;
  EXPECT_EQ(runCli({"validate", "s.yaml", "--set", "controller.gains.k=20"}, dir.path()).exit_code,
            0);
}

TEST(VelocityLawPlugin, LibraryKeyBelongsToThePluginTypeOnly) {
  TempDir dir;
  dir.write("s.yaml", fig2Scenario("  type: smc\n  library: x.so\n  gains: {k: 1, phi: 1}\n"));
  const CliResult r = runCli({"validate", "s.yaml"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
  EXPECT_TRUE(contains(r.output, "controller.library")) << r.output;
  EXPECT_TRUE(contains(r.output, "only controller type plugin loads a library")) << r.output;
}

// A signal of another size than declared ends the run as the plug-in's failure, never as a
// silently cut dataset.
TEST(VelocityLawPlugin, ASignalOfTheWrongSizeFailsTheRun) {
  TempDir dir;
  dir.write("s.yaml", faultyScenario(AIAUV_TEST_FAULTY_PLUGIN, "{k: 1, fail_in: 5}"));
  const CliResult r = runCli({"run", "s.yaml", "-o", "out.h5"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kRunFailed) << r.output;
  EXPECT_TRUE(contains(r.output, "gave 15 values for its signal /control/faulty_integral, which it "
                                 "declares with 14"))
      << r.output;
  EXPECT_FALSE(contains(r.output, "internal error")) << r.output;
}

TEST(VelocityLawPlugin, ExceptionInEvaluateFailsTheRunWithThePluginsMessage) {
  TempDir dir;
  dir.write("s.yaml",
            faultyScenario(AIAUV_TEST_FAULTY_PLUGIN, "{k: 1, fail_in: 2, fail_after_calls: 40}"));
  const CliResult r = runCli({"run", "s.yaml", "-o", "out.h5"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kRunFailed) << r.output;
  EXPECT_TRUE(contains(r.output, "velocity-law plug-in 'faulty' failed in evaluate: the faulty "
                                 "law gives up"))
      << r.output;
  EXPECT_FALSE(contains(r.output, "internal error")) << r.output;
  const Hdf5Reader file(dir.file("out.h5"));
  EXPECT_EQ(file.readStringAttribute("/", "status"), "failed");
  EXPECT_TRUE(contains(file.readStringAttribute("/", "status_message"), "the faulty law gives up"));
  EXPECT_LT(file.readDoubleAttribute("/", "end_time_s"), 0.2);
}

}  // namespace
}  // namespace aiauv::test
