// Writing robots and scenarios with the CLI (docs/cli.md): `validate` tells a scenario, robot or
// state file by its keys and checks it; a rank-deficient thruster layout is a warning once per
// validate or run (silenced by -q); a run's displayed name follows --label or an overridden
// controller, in progress lines, the output file and summary.
#include <gtest/gtest.h>

#include <string>

#include "aiauv/app/exit_codes.hpp"
#include "aiauv/io/hdf5_reader.hpp"
#include "support/sim_support.hpp"
#include "support/text_support.hpp"

namespace aiauv::test {
namespace {

bool contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

std::size_t count(const std::string& text, const std::string& fragment) {
  std::size_t n = 0;
  for (std::size_t at = text.find(fragment); at != std::string::npos;
       at = text.find(fragment, at + 1))
    ++n;
  return n;
}

const std::string kRobot = sourcePath("configs/robots/eelume_table1.yaml");
const std::string kRollWarning =
    ": the thruster block T has rank 5 of 6 at the initial state: roll cannot be actuated there";

TEST(Validate, TellsTheKindOfFileAndChecksIt) {
  TempDir dir;
  dir.write("s.yaml", openLoopProbeScenario("probe"));
  CliResult r = runCli({"validate", "s.yaml"}, dir.path());
  ASSERT_EQ(r.exit_code, exit_code::kOk) << r.output;
  EXPECT_TRUE(contains(r.output, "s.yaml: valid scenario (robot eelume_table1: 9 links"))
      << r.output;

  // The straight Eelume at rest cannot roll: information on stderr, still valid.
  r = runCli({"validate", kRobot}, dir.path());
  ASSERT_EQ(r.exit_code, exit_code::kOk) << r.output;
  EXPECT_TRUE(contains(r.output, kRobot + ": valid robot (eelume_table1: 9 links, 8 joints, "
                                          "7 thrusters)"))
      << r.output;
  EXPECT_TRUE(contains(r.output, "warning: " + kRobot +
                                     ": the thruster block T has rank 5 of 6 at the rest pose: "
                                     "roll cannot be actuated there"))
      << r.output;

  // From outside the repository a relative robot path is found as run finds references.
  r = runCli({"validate", "robots/eelume_table1.yaml"}, dir.path());
  ASSERT_EQ(r.exit_code, exit_code::kOk) << r.output;
  EXPECT_TRUE(contains(r.output, "robots/eelume_table1.yaml: valid robot")) << r.output;
  EXPECT_TRUE(contains(r.output, "note: 'robots/eelume_table1.yaml' found in")) << r.output;

  // A robot's own errors, at their key and line (not "unknown key 'fluid'" of a scenario).
  dir.write("robot.yaml",
            "name: r\nfluid: {density_kg_m3: 1000}\nlinks:\n"
            "  - {name: a, length_m: 1, radius_m: 0.1, mas_kg: 3}\n");
  r = runCli({"validate", "robot.yaml"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
  EXPECT_TRUE(contains(r.output, "error: robot.yaml:4: links[0].mas_kg")) << r.output;
  EXPECT_FALSE(contains(r.output, "unknown key 'fluid'")) << r.output;

  // A state file is checked against a robot.
  dir.write("state.yaml", "euler: [0.1, 0, 0]\njoint_angles: [0, 0, 0, 0, 0, 0, 0, 0]\n");
  r = runCli({"validate", "state.yaml", "--robot", "robots/eelume_table1.yaml"}, dir.path());
  ASSERT_EQ(r.exit_code, exit_code::kOk) << r.output;
  EXPECT_TRUE(contains(r.output, "state.yaml: valid state (for robot eelume_table1: 8 joints)"))
      << r.output;
  r = runCli({"validate", "state.yaml"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
  EXPECT_TRUE(contains(r.output,
                       "error: state.yaml: a state file: its sizes depend on the "
                       "robot, give it with --robot ROBOT.yaml"))
      << r.output;
  dir.write("short.yaml", "joint_angles: [0, 0, 0]\n");
  r = runCli({"validate", "short.yaml", "--robot", kRobot}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
  EXPECT_TRUE(contains(r.output, "error: short.yaml:1: joint_angles")) << r.output;
  // Options of another kind are refused rather than ignored.
  r = runCli({"validate", kRobot, "--set", "duration_s=1"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
  EXPECT_TRUE(contains(r.output, "a robot file: --set and --print apply to scenarios")) << r.output;
}

TEST(Validate, AmbiguousAndUnknownFilesAreClearErrors) {
  TempDir dir;
  dir.write("both.yaml", "name: x\nduration_s: 1\nlinks: []\n");
  CliResult r = runCli({"validate", "both.yaml"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
  EXPECT_TRUE(contains(r.output,
                       "error: both.yaml: the top-level keys are those of a scenario "
                       "(duration_s) and of a robot (links)"))
      << r.output;
  dir.write("other.yaml", "name: x\ncolour: red\n");
  r = runCli({"validate", "other.yaml"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
  EXPECT_TRUE(contains(r.output,
                       "error: other.yaml: cannot tell what this file is: none of its "
                       "top-level keys (name, colour) belongs to a scenario, a robot "
                       "or a state file"))
      << r.output;
  dir.write("list.yaml", "- 1\n- 2\n");
  r = runCli({"validate", "list.yaml"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
  EXPECT_TRUE(contains(r.output, "expected a map of a scenario, a robot or a state file"))
      << r.output;
  r = runCli({"validate", "missing.yaml"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
  EXPECT_TRUE(contains(r.output, "missing.yaml")) << r.output;
}

// The probe scenario drives the straight robot's thrusters open loop: one warning per run
// naming the direction, none with -q, none where the initial bend gives T full rank.
TEST(ThrusterRank, RankDeficientLayoutIsAWarningOncePerRun) {
  TempDir dir;
  dir.write("s.yaml", openLoopProbeScenario("probe"));
  const CliResult run =
      runCli({"run", "s.yaml", "-o", "a.h5", "--progress-interval", "0.001"}, dir.path());
  ASSERT_EQ(run.exit_code, exit_code::kOk) << run.output;
  EXPECT_EQ(count(run.output, "warning: " + kRobot + kRollWarning), 1u) << run.output;
  EXPECT_EQ(count(run.output, "warning:"), 1u) << run.output;
  const CliResult quiet = runCli({"run", "s.yaml", "-q", "-o", "b.h5"}, dir.path());
  ASSERT_EQ(quiet.exit_code, exit_code::kOk) << quiet.output;
  EXPECT_EQ(quiet.output, "");
  const CliResult validate = runCli({"validate", "s.yaml"}, dir.path());
  ASSERT_EQ(validate.exit_code, exit_code::kOk) << validate.output;
  EXPECT_EQ(count(validate.output, "warning: " + kRobot + kRollWarning), 1u) << validate.output;

  dir.write("bent.yaml", openLoopProbeScenario("bent") +
                             "initial_state: {joint_angles: [0.3, -0.2, 0.45, 0.1, -0.4, 0.25, "
                             "-0.15, 0.5]}\n");
  const CliResult bent = runCli({"run", "bent.yaml", "-o", "c.h5"}, dir.path());
  ASSERT_EQ(bent.exit_code, exit_code::kOk) << bent.output;
  EXPECT_FALSE(contains(bent.output, "warning:")) << bent.output;
}

TEST(ThrusterRank, NamesEveryDirectionTheThrustersCannotProduce) {
  TempDir dir;
  // Three thrusters through the link's origin: forces only, no moment at all.
  dir.write("forces.yaml", R"(name: forces
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
thrusters:
  - {name: x, link: a, position_m: [0, 0, 0], direction: [1, 0, 0]}
  - {name: y, link: a, position_m: [0, 0, 0], direction: [0, 1, 0]}
  - {name: z, link: a, position_m: [0, 0, 0], direction: [0, 0, 1]}
)");
  CliResult r = runCli({"validate", "forces.yaml"}, dir.path());
  ASSERT_EQ(r.exit_code, exit_code::kOk) << r.output;
  EXPECT_TRUE(contains(r.output,
                       "warning: forces.yaml: the thruster block T has rank 3 of 6 at "
                       "the rest pose: roll, pitch and yaw cannot be actuated there"))
      << r.output;
  // One thruster pushing sideways off the origin couples sway and yaw: the other directions
  // and one combination of sway and yaw are left.
  dir.write("one.yaml", R"(name: one
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 30}
thrusters:
  - {name: y, link: a, position_m: [0.5, 0, 0], direction: [0, 1, 0]}
)");
  r = runCli({"inspect", "one.yaml", "--json"}, dir.path());
  ASSERT_EQ(r.exit_code, exit_code::kOk) << r.output;
  EXPECT_TRUE(contains(r.output, "\"rank_T\":1")) << r.output;
  EXPECT_TRUE(contains(r.output, "\"surge\"")) << r.output;
  EXPECT_TRUE(contains(r.output, "-0.45 sway + 0.89 yaw")) << r.output;
}

// After --set controller=controllers/gsta.yaml the run is no longer fig2_smc: its name says
// so in the progress lines, the final line, the output's run_name and summary.
TEST(RunName, FollowsAnOverriddenControllerOrTheLabel) {
  TempDir dir;
  const std::string scenario = sourcePath("scenarios/paper/fig2_smc.yaml");
  const CliResult gsta =
      runCli({"run", scenario, "--set", "duration_s=0.02", "--set", "output.links=false", "--set",
              "controller=controllers/gsta.yaml", "-o", "gsta.h5", "--progress-interval", "0.001"},
             dir.path());
  ASSERT_EQ(gsta.exit_code, exit_code::kOk) << gsta.output;
  const std::string name = "fig2_smc [controller=gsta]";
  int progress = 0;
  for (const std::string& l : splitLines(gsta.output))
    if (contains(l, "progress:")) {
      EXPECT_EQ(l.rfind(name + " ", 0), 0u) << l;
      ++progress;
    }
  EXPECT_GE(progress, 1) << gsta.output;
  EXPECT_TRUE(contains(gsta.output, name + ": completed at t = ")) << gsta.output;
  EXPECT_EQ(Hdf5Reader(dir.file("gsta.h5")).readStringAttribute("/", "run_name"), name);

  const CliResult plain = runCli({"run", scenario, "--set", "duration_s=0.02", "--set",
                                  "output.links=false", "-q", "-o", "smc.h5"},
                                 dir.path());
  ASSERT_EQ(plain.exit_code, exit_code::kOk) << plain.output;
  EXPECT_EQ(Hdf5Reader(dir.file("smc.h5")).readStringAttribute("/", "run_name"), "fig2_smc");
  const CliResult labelled =
      runCli({"run", scenario, "--set", "duration_s=0.02", "--set", "output.links=false", "--set",
              "controller=controllers/gsta.yaml", "--label", "k50", "-q", "-o", "k50.h5"},
             dir.path());
  ASSERT_EQ(labelled.exit_code, exit_code::kOk) << labelled.output;
  EXPECT_EQ(Hdf5Reader(dir.file("k50.h5")).readStringAttribute("/", "run_name"), "k50");

  const CliResult table = runCli({"summary", "gsta.h5", "smc.h5", "k50.h5", "--format", "csv",
                                  "--columns", "run,run_name,scenario,controller"},
                                 dir.path());
  ASSERT_EQ(table.exit_code, exit_code::kOk) << table.output;
  EXPECT_EQ(table.output,
            "run,run_name,scenario,controller\n"
            "gsta,fig2_smc [controller=gsta],fig2_smc,gsta\n"
            "smc,fig2_smc,fig2_smc,smc\n"
            "k50,k50,fig2_smc,gsta\n");
}

}  // namespace
}  // namespace aiauv::test
