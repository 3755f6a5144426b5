// Study planning under hostile studies (docs/sweeps.md): a case count that overflows, a section
// axis (controller, robot) beside axes inside that section, relative nominals of a swept robot,
// strict axis-key indices, duplicate axis keys, output.path axes, study names, a signal during
// planning and a dangling -o symbolic link.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <filesystem>

#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/app/scenario_runner.hpp"
#include "aiauv/app/study.hpp"
#include "aiauv/io/input_error.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

namespace fs = std::filesystem;

/// A study on the paper's SMC scenario (a controller and a robot to sweep), 0.05 s.
std::string smcStudy(const std::string& axes, const std::string& extra = "") {
  return "name: t\nscenario: " + sourcePath("scenarios/paper/fig2_smc_fast.yaml") +
         "\nset: {duration_s: 0.05, output.rate_hz: 20}\n" + extra + "axes:\n" + axes;
}

std::string loadError(const TempDir& dir, const std::string& text) {
  try {
    planStudy(loadStudy(dir.write("bad.yaml", text)), dir.file("bad_plan"), "x");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

/// The case file's resolved scenario (its header comment is YAML comments).
YAML::Node caseTree(const PlannedCase& c) {
  return YAML::LoadFile(c.scenario_file);
}

std::string shown(const PlannedCase& c, const std::string& key) {
  for (const StudyValue& v : c.spec.values)
    if (v.key == key) return v.shown;
  return "<none>";
}

TEST(StudyPlanning, ACaseCountThatOverflowsIsRefusedNotWrapped) {
  TempDir dir;
  // 65536^4 = 2^64 cases: a product in 64 bits wraps to 0 (a study of nothing, exit 0).
  std::string axes;
  for (const char* key : {"a", "b", "c", "d"})
    axes += "  - {key: " + std::string(key) + ", linspace: [1, 2, 65536]}\n";
  const Study s = loadStudy(dir.write("s.yaml", smcStudy(axes)));
  EXPECT_EQ(studyCaseCount(s), std::numeric_limits<std::size_t>::max());
  try {
    planStudy(s, dir.file("p"), "x");
    ADD_FAILURE() << "planned";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expands to 1.845e+19 cases, more than 1000000"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir.file("p")));
}

TEST(StudyPlanning, ASectionAxisDoesNotWipeOutTheAxesInsideIt) {
  TempDir dir;
  // phi is listed before the axis that replaces the whole controller: applied in axis order,
  // the controller file wiped phi out (both cases ran 0.07 while the manifest said otherwise).
  const Study s = loadStudy(
      dir.write("s.yaml", smcStudy("  - {key: controller.gains.phi, values: [0.01, 0.5]}\n"
                                   "  - {key: controller, values: [controllers/smc.yaml]}\n")));
  const StudyPlan p = planStudy(s, dir.file("p"), "x");
  ASSERT_EQ(p.cases.size(), 2u);
  EXPECT_EQ(caseTree(p.cases[0])["controller"]["gains"]["phi"].as<double>(), 0.01);
  EXPECT_EQ(caseTree(p.cases[1])["controller"]["gains"]["phi"].as<double>(), 0.5);
  EXPECT_EQ(shown(p.cases[1], "controller.gains.phi"), "0.5");
  // A swept link length survives a robot axis after it.
  const Study r = loadStudy(
      dir.write("r.yaml", smcStudy("  - {key: 'links[0].length_m', target: plant, values: [0.5]}\n"
                                   "  - {key: robot, values: [" +
                                   sourcePath("configs/robots/eelume_table3.yaml") + "]}\n")));
  const StudyPlan q = planStudy(r, dir.file("q"), "x");
  EXPECT_EQ(loadScenario(q.cases[0].scenario_file).robot.links[0].length_m, 0.5);
}

TEST(StudyPlanning, ARelativeAxisTakesItsNominalFromTheSweptRobot) {
  TempDir dir;
  const std::string table1 = sourcePath("configs/robots/eelume_table1.yaml");
  const std::string table3 = sourcePath("configs/robots/eelume_table3.yaml");
  const Study s = loadStudy(
      dir.write("s.yaml", smcStudy("  - {key: robot, values: [" + table1 + ", " + table3 +
                                   "]}\n"
                                   "  - {key: 'links[*].length_m', target: plant, relative: true, "
                                   "values: [0.1]}\n")));
  const StudyPlan p = planStudy(s, dir.file("p"), "x");
  ASSERT_EQ(p.cases.size(), 2u);
  const Scenario swept = loadScenario(p.cases[1].scenario_file);
  const RobotDescription& plant = swept.robot;
  const RobotDescription& model = swept.controller_robot;
  ASSERT_EQ(plant.links.size(), model.links.size());
  // The controller keeps the swept robot's nominal model (a plant-only error), and the plant's
  // lengths are 1.1 times those of the robot the case uses, not of the base scenario's.
  EXPECT_EQ(model.links[0].length_m, 0.50);  // Table 3
  for (std::size_t i = 0; i < plant.links.size(); ++i)
    EXPECT_DOUBLE_EQ(plant.links[i].length_m, 1.1 * model.links[i].length_m) << i;
  EXPECT_EQ(loadScenario(p.cases[0].scenario_file).controller_robot.links[0].length_m, 0.62);
  EXPECT_EQ(shown(p.cases[1], "robot.links[0].length_m"), "0.55");
}

TEST(StudyPlanning, ABlockStyleValueIsShownOnOneLine) {
  TempDir dir;
  // An integrator map written over several lines: its text in the case file's header comment
  // broke the file (the lines after the first were read as top-level scenario keys).
  const Study s = loadStudy(dir.write("s.yaml", smcStudy("  - key: integrator\n"
                                                         "    values:\n"
                                                         "      - method: rk4\n"
                                                         "        step_s: 1.0e-3\n"
                                                         "      - method: cvode_bdf\n"
                                                         "        rtol: 1.0e-7\n"
                                                         "        atol: 1.0e-9\n")));
  const StudyPlan p = planStudy(s, dir.file("p"), "x");
  ASSERT_EQ(p.cases.size(), 2u);
  EXPECT_EQ(shown(p.cases[0], "integrator"), "{method: rk4, step_s: 1.0e-3}");
  EXPECT_EQ(shown(p.cases[1], "integrator"), "{method: cvode_bdf, rtol: 1.0e-7, atol: 1.0e-9}");
  const Scenario first = loadScenario(p.cases[0].scenario_file);
  EXPECT_EQ(first.integrator.method, "rk4");
  EXPECT_EQ(first.integrator.step_s, 1e-3);
  EXPECT_EQ(loadScenario(p.cases[1].scenario_file).integrator.cvode.rtol, 1e-7);
}

TEST(StudyPlanning, AxisKeyIndicesAreDigitsOrAStar) {
  TempDir dir;
  for (const char* key : {"links[-1].length_m", "links[x].length_m", "links[1x].length_m",
                          "links[].length_m", "links[1.length_m", "links]1[.length_m"}) {
    const std::string e = loadError(
        dir, smcStudy("  - {key: '" + std::string(key) + "', target: plant, values: [0.5]}\n"));
    EXPECT_NE(e.find("bad.yaml:5: axes[0].key: malformed key path"), std::string::npos)
        << key << ": " << e;
  }
}

TEST(StudyPlanning, TwoAxesOnOneValueAreRefused) {
  TempDir dir;
  std::string e = loadError(dir, smcStudy("  - {key: integrator.rtol, values: [1.0e-6, 1.0e-7]}\n"
                                          "  - {key: integrator.rtol, values: [1.0e-8]}\n"));
  EXPECT_NE(e.find("bad.yaml:6: axes: integrator.rtol: sets integrator.rtol, which the axis on "
                   "'integrator.rtol' (line 5) sets already"),
            std::string::npos)
      << e;
  // [*] and one of its elements.
  e = loadError(dir, smcStudy("  - {key: 'links[*].length_m', target: plant, values: [0.5]}\n"
                              "  - {key: 'links[2].length_m', target: plant, values: [0.4]}\n"));
  EXPECT_NE(e.find("sets robot.links[2].length_m, which the axis on 'links[2].length_m' (line 6)"),
            std::string::npos)
      << e;
  EXPECT_FALSE(fs::exists(dir.file("bad_plan")));
}

TEST(StudyPlanning, OutputPathCannotBeSwept) {
  TempDir dir;
  std::string e = loadError(dir, smcStudy("  - {key: output.path, values: [a.h5, b.h5]}\n"));
  EXPECT_NE(e.find("bad.yaml:5: axes[0].key: output.path cannot be swept"), std::string::npos) << e;
  e = loadError(dir, smcStudy("  - {key: output, values: [{path: a.h5}]}\n"));
  EXPECT_NE(e.find("output.path cannot be swept"), std::string::npos) << e;
  e = loadError(dir, "name: t\nscenario: " + sourcePath("scenarios/paper/fig2_smc_fast.yaml") +
                         "\nset: {output.path: x.h5}\naxes:\n  - {key: duration_s, values: [1]}\n");
  EXPECT_NE(e.find("bad.yaml:3: set.output.path: output.path cannot be set for a study"),
            std::string::npos)
      << e;
}

TEST(StudyPlanning, AStudyNameIsAPlainFileName) {
  TempDir dir;
  const std::string scenario = "scenario: " + sourcePath("scenarios/paper/fig2_smc_fast.yaml") +
                               "\naxes:\n  - {key: duration_s, values: [1]}\n";
  for (const std::string& name :
       {std::string("'../../..'"), std::string("''"), std::string("\"a\\nb\""), std::string("a/b"),
        std::string("..")}) {
    const std::string e = loadError(dir, "name: " + name + "\n" + scenario);
    EXPECT_NE(e.find("bad.yaml:1: name: a study name"), std::string::npos) << name << ": " << e;
  }
  EXPECT_EQ(loadError(dir, "name: smc_grid-2.b\n" + scenario), "no error");
}

TEST(StudyPlanning, ASignalDuringPlanningLeavesNoHalfPlannedDirectory) {
  TempDir dir;
  const Study s = loadStudy(
      dir.write("s.yaml", smcStudy("  - {key: controller.gains.phi, values: [0.01, 0.5]}\n")));
  std::atomic<int> stop{SIGTERM};
  try {
    planStudy(s, dir.file("p"), "x", &stop);
    ADD_FAILURE() << "planned";
  } catch (const StudyInterrupted& e) {
    EXPECT_EQ(e.signal, SIGTERM);
  }
  EXPECT_FALSE(fs::exists(dir.file("p")));
}

TEST(StudyPlanning, AFailedPlanKeepsTheUsersDanglingSymlink) {
  TempDir dir;
  fs::create_symlink(dir.file("nowhere"), dir.file("out"));
  const Study s =
      loadStudy(dir.write("s.yaml", smcStudy("  - {key: controller.gains.phi, values: [0.01]}\n")));
  EXPECT_THROW(planStudy(s, dir.file("out"), "x"), OutputError);
  EXPECT_TRUE(fs::is_symlink(dir.file("out")));
}

}  // namespace
}  // namespace aiauv::test
