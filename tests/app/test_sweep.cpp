// Studies and sweeps (docs/sweeps.md): expansion (counts, ranges, zip, draws), the controller's
// model pinned under plant draws, model-error axes (a mass error at fixed volume is a weight
// error, volume axes, one common factor, the factors in the manifest), --jobs 1 and 2
// bit-identical, resume after a kill, failing cases, --plan run by GNU parallel and --collect,
// the Slurm array script.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <thread>

#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/app/scenario_runner.hpp"
#include "aiauv/app/study.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/plant_state.hpp"
#include "aiauv/dynamics/workspace.hpp"
#include "aiauv/io/input_error.hpp"
#include "aiauv/math/rotation.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

namespace fs = std::filesystem;

/// A study on the open-loop example, short enough for a test (0.5 s of RK4 at 1 ms).
std::string study(const std::string& axes, const std::string& extra = "") {
  return "name: t\nscenario: " + exampleScenarioPath() +
         "\nset: {duration_s: 0.5, output.rate_hz: 10}\n" + extra + "axes:\n" + axes;
}

std::vector<std::string> csvLines(const std::string& path) {
  std::vector<std::string> out;
  std::istringstream in(readTextFile(path));
  for (std::string l; std::getline(in, l);)
    out.push_back(l);
  return out;
}

std::string valueOf(const StudyCase& c, const std::string& key) {
  for (const StudyValue& v : c.values)
    if (v.key == key) return v.shown;
  return "<none>";
}

TEST(StudyExpansion, GridCountsValuesAndOrder) {
  TempDir dir;
  const Study s = loadStudy(dir.write("s.yaml", study(
      "  - {key: integrator.step_s, values: [1.0e-3, 2.0e-3]}\n"
      "  - {key: output.rate_hz, linspace: [10, 20, 3]}\n")));
  ASSERT_EQ(studyCaseCount(s), 6u);
  const StudyPlan p = planStudy(s, dir.file("plan"), "aiauv-sim");
  ASSERT_EQ(p.cases.size(), 6u);
  EXPECT_EQ(p.cases[0].spec.name, "case_0001");
  EXPECT_EQ(p.cases[5].spec.name, "case_0006");
  // The last axis varies fastest.
  const std::vector<std::string> rates = {"10", "15", "20", "10", "15", "20"};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(valueOf(p.cases[i].spec, "output.rate_hz"), rates[i]);
    EXPECT_EQ(valueOf(p.cases[i].spec, "integrator.step_s"), i < 3 ? "1.0e-3" : "2.0e-3");
  }
  EXPECT_EQ(dir.entries("plan/cases").size(), 6u);
  EXPECT_EQ(csvLines(dir.file("plan/jobs.txt")).size(), 6u);
  EXPECT_NE(readTextFile(p.cases[4].scenario_file).find("rate_hz: 15"), std::string::npos);
}

// A case is labelled with the controller its axis chose, as `run --set controller=...` names a
// run (the label becomes the run file's run_name, the name summary tables show).
TEST(StudyExpansion, ACaseIsLabelledWithTheControllerItsAxisChose) {
  TempDir dir;
  const Study s = loadStudy(dir.write("s.yaml",
      "name: t\nscenario: " + std::string(AIAUV_SOURCE_DIR) +
      "/scenarios/paper/fig2_smc.yaml\nset: {duration_s: 0.01}\naxes:\n"
      "  - key: controller\n"
      "    values: [controllers/smc.yaml, controllers/gsta.yaml, {type: pid, gains: {k_p: 250, "
      "k_i: 10, k_d: 80}}]\n"
      "  - {key: output.rate_hz, values: [10, 20]}\n"));
  const StudyPlan p = planStudy(s, dir.file("plan"), "aiauv-sim");
  ASSERT_EQ(p.cases.size(), 6u);
  const auto label = [&](std::size_t i) {
    const std::vector<std::string> cmd = caseCommand(p.cases[i], "aiauv-sim");
    const auto it = std::find(cmd.begin(), cmd.end(), "--label");
    return it == cmd.end() || it + 1 == cmd.end() ? std::string("<none>") : *(it + 1);
  };
  EXPECT_EQ(label(0), "case_0001 [controller=smc]");
  EXPECT_EQ(label(3), "case_0004 [controller=gsta]");
  EXPECT_EQ(label(5), "case_0006 [controller=pid]");  // an inline map by its type
  // jobs.txt quotes the label for the shell.
  EXPECT_NE(readTextFile(dir.file("plan/jobs.txt")).find("'case_0004 [controller=gsta]'"),
            std::string::npos);
}

// A plug-in's library is relative to the file that names it; a case file written into the study
// directory must still find it (an absolute path in the case), whether the controller comes from
// a controller file an axis names or from an inline map in the study.
TEST(StudyExpansion, APluginLibraryKeepsItsPlaceInTheCases) {
  TempDir dir;
  fs::create_directories(dir.file("lib"));
  fs::create_directories(dir.file("controllers"));
  fs::copy_file(AIAUV_TEST_SMC_PLUGIN, dir.file("lib/libsmc.so"));
  const std::string gains =
      "{k: [50, 50, 50, 50, 50, 50, 75, 75, 75, 75, 75, 75, 75, 75], phi: 0.07, "
      "k_d: [30, 30, 30, 30, 30, 30, 45, 45, 45, 45, 45, 45, 45, 45]}";
  dir.write("controllers/smc_plugin.yaml",
            "type: plugin\nlibrary: ../lib/libsmc.so\ngains: " + gains + "\n");
  const Study s = loadStudy(dir.write("s.yaml",
      "name: t\nscenario: " + std::string(AIAUV_SOURCE_DIR) +
      "/scenarios/paper/fig2_smc.yaml\nset: {duration_s: 0.01}\naxes:\n"
      "  - key: controller\n"
      "    values: [controllers/smc_plugin.yaml, {type: plugin, library: lib/libsmc.so, gains: " +
      gains + "}]\n"));
  const StudyPlan p = planStudy(s, dir.file("plan"), "aiauv-sim");  // validates every case
  ASSERT_EQ(p.cases.size(), 2u);
  const std::string library = fs::path(dir.file("lib/libsmc.so")).lexically_normal().string();
  for (const PlannedCase& c : p.cases)
    EXPECT_NE(readTextFile(c.scenario_file).find(library), std::string::npos) << c.scenario_file;
}

TEST(RunNames, AnOverriddenControllerIsNamedBesideTheScenario) {
  EXPECT_EQ(nameWithControllerOverride("fig2", {{"controller", "controllers/gsta.yaml"}}, "gsta"),
            "fig2 [controller=gsta]");
  EXPECT_EQ(nameWithControllerOverride("fig2", {{"controller", "{type: pid, gains: {}}"}}, "pid"),
            "fig2 [controller=pid]");
  EXPECT_EQ(nameWithControllerOverride("fig2", {{"controller.type", "smc"}}, "smc"),
            "fig2 [controller=smc]");
  EXPECT_EQ(nameWithControllerOverride("fig2", {{"controller.gains.phi", "0.1"}}, "smc"), "fig2");
  EXPECT_EQ(nameWithControllerOverride("fig2", {}, "smc"), "fig2");
}

TEST(StudyExpansion, LogRangeAndZippedAxes) {
  TempDir dir;
  const Study s = loadStudy(dir.write("s.yaml", study(
      "  - {key: integrator.step_s, logspace: [1.0e-4, 1.0e-2, 3]}\n"
      "  - zip:\n"
      "      - {key: duration_s, values: [0.2, 0.4]}\n"
      "      - {key: output.rate_hz, values: [5, 50]}\n")));
  ASSERT_EQ(studyCaseCount(s), 6u);
  ASSERT_EQ(s.axes[0].keys[0].values.size(), 3u);
  EXPECT_EQ(s.axes[0].keys[0].values.front(), "0.0001");
  EXPECT_NEAR(std::stod(s.axes[0].keys[0].values[1]), 1e-3, 1e-18);
  EXPECT_EQ(s.axes[0].keys[0].values.back(), "0.01");
  const StudyPlan p = planStudy(s, dir.file("plan"), "aiauv-sim");
  for (const PlannedCase& c : p.cases) {
    const std::string d = valueOf(c.spec, "duration_s"), r = valueOf(c.spec, "output.rate_hz");
    EXPECT_TRUE((d == "0.2" && r == "5") || (d == "0.4" && r == "50")) << d << " " << r;
  }
}

TEST(StudyExpansion, DrawsDependOnSeedSampleAndKeyOnly) {
  StudyAxisKey a;
  a.distribution = Distribution::kNormal;
  a.p1 = 1.0;
  a.p2 = 0.5;
  const double x = studyDraw(a, 42, 3, "links[2].length_m");
  EXPECT_EQ(studyDraw(a, 42, 3, "links[2].length_m"), x);  // pure: no stream state
  EXPECT_NE(studyDraw(a, 43, 3, "links[2].length_m"), x);
  EXPECT_NE(studyDraw(a, 42, 4, "links[2].length_m"), x);
  EXPECT_NE(studyDraw(a, 42, 3, "links[3].length_m"), x);
  // Moments of 20000 uniform draws.
  double sum = 0.0, sum2 = 0.0;
  for (std::uint64_t k = 0; k < 20000; ++k) {
    const double u = studyUniform(1, k, "x");
    ASSERT_TRUE(u >= 0.0 && u < 1.0);
    sum += u;
    sum2 += u * u;
  }
  EXPECT_NEAR(sum / 20000, 0.5, 0.01);
  EXPECT_NEAR(sum2 / 20000 - 0.25, 1.0 / 12.0, 0.01);  // variance
}

TEST(StudyExpansion, ACaseGetsTheSameDrawInAnyStudySize) {
  TempDir dir;
  const std::string axes =
      "  - {key: integrator.step_s, values: [1.0e-3, 2.0e-3]}\n"
      "  - {key: 'links[*].length_m', target: plant, relative: true, uniform: [-0.2, 0.2]}\n";
  const Study small = loadStudy(dir.write("a.yaml", study(axes, "seed: 5\nsamples: 2\n")));
  const Study large = loadStudy(dir.write("b.yaml", study(axes, "seed: 5\nsamples: 5\n")));
  const StudyPlan a = planStudy(small, dir.file("a"), "x");
  const StudyPlan b = planStudy(large, dir.file("b"), "x");
  ASSERT_EQ(a.cases.size(), 4u);
  ASSERT_EQ(b.cases.size(), 10u);
  // Sample k of grid point g: the same robot whatever the number of samples.
  for (int g = 0; g < 2; ++g)
    for (int k = 0; k < 2; ++k) {
      const StudyCase& ca = a.cases[static_cast<std::size_t>(g * 2 + k)].spec;
      const StudyCase& cb = b.cases[static_cast<std::size_t>(g * 5 + k)].spec;
      EXPECT_EQ(valueOf(ca, "robot.links[4].length_m"), valueOf(cb, "robot.links[4].length_m"));
    }
  // The same sample on both grid points: common random robots.
  EXPECT_EQ(valueOf(a.cases[0].spec, "robot.links[0].length_m"),
            valueOf(a.cases[2].spec, "robot.links[0].length_m"));
  EXPECT_NE(valueOf(a.cases[0].spec, "robot.links[0].length_m"),
            valueOf(a.cases[1].spec, "robot.links[0].length_m"));
  // Within ±20 % of the nominal 0.62 m.
  const double l = std::stod(valueOf(a.cases[1].spec, "robot.links[0].length_m"));
  EXPECT_GE(l, 0.62 * 0.8);
  EXPECT_LE(l, 0.62 * 1.2);
}

TEST(StudyExpansion, APlantDrawKeepsTheControllersModelNominal) {
  TempDir dir;
  const Study s = loadStudy(dir.write("s.yaml", study(
      "  - {key: 'links[0].length_m', target: plant, relative: true, uniform: [0.1, 0.2]}\n")));
  const StudyPlan p = planStudy(s, dir.file("plan"), "x");
  const std::string text = readTextFile(p.cases[0].scenario_file);
  const auto controller = text.find("controller_robot:");
  ASSERT_NE(controller, std::string::npos) << text;
  // The plant's first link is longer; the controller's model keeps 0.62 m.
  EXPECT_EQ(text.find("length_m: 0.62"), text.find("length_m: 0.62", controller));
  EXPECT_NE(text.find("length_m: 0.62", controller), std::string::npos);
}

TEST(StudyExpansion, BadStudiesNameTheFileKeyAndLine) {
  TempDir dir;
  const auto error = [&](const std::string& text) {
    try {
      loadStudy(dir.write("bad.yaml", text));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error(study("  - {key: duration_s, valuez: [1]}\n")).find("bad.yaml:5"),
            std::string::npos);
  EXPECT_NE(error(study("  - {key: duration_s, uniform: [2, 1]}\n")).find("low < high"),
            std::string::npos);
  EXPECT_NE(error(study("  - zip:\n      - {key: a, values: [1, 2]}\n      - {key: b, values: [1]}\n"))
                .find("the same number of values"),
            std::string::npos);
  EXPECT_NE(error("scenario: nothere.yaml\naxes: []\n").find("not found"), std::string::npos);
  // A case that is not a valid scenario is reported with its name and the override.
  const Study s = loadStudy(dir.write("s.yaml", study("  - {key: integrator.step_s, values: [1.0e-3, -1]}\n")));
  try {
    planStudy(s, dir.file("plan"), "x");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("case_0002"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("integrator.step_s"), std::string::npos) << e.what();
  }
  // ... and the study directory it had started is removed again, while one that existed before
  // (a study being resumed) stays.
  EXPECT_FALSE(fs::exists(dir.file("plan")));
  fs::create_directories(dir.file("kept/runs"));
  dir.write("kept/runs/case_0001.h5", "earlier output");
  EXPECT_THROW(planStudy(s, dir.file("kept"), "x"), InputError);
  EXPECT_TRUE(fs::exists(dir.file("kept/runs/case_0001.h5")));
}

TEST(StudyExpansion, TheRepositorysStudiesExpandToValidCases) {
  int studies = 0;
  for (const auto& entry : fs::directory_iterator(sourcePath("scenarios/studies"))) {
    Study s = loadStudy(entry.path().string());
    s.samples = std::min(s.samples, 2);  // every grid point, two draws: enough to validate
    TempDir dir;
    EXPECT_NO_THROW(planStudy(s, dir.file("plan"), "aiauv-sim")) << entry.path();
    ++studies;
  }
  EXPECT_GE(studies, 3);
}

// ---- model-error axes ------------------------------------------------------------------------

/// A configuration with every restoring term at work: the base rolled, pitched and yawed, every
/// joint bent.
Configuration bentConfiguration(const RobotModel& model) {
  Configuration c = Configuration::zero(model);
  c.p_world_base_m = Vec3(0.3, -0.2, -1.5);
  c.q_world_base = Quat(rotationFromEulerZYX(Vec3(0.3, -0.2, 0.7)));
  for (int j = 0; j < model.numJoints(); ++j)
    c.joint_angles_rad[j] = 0.1 * (j + 1) * (j % 2 ? -1.0 : 1.0);
  return c;
}

/// g(q, R) of the model at the configuration, by the dynamics code.
VecX restoring(const RobotModel& model, const Configuration& config) {
  DynamicsWorkspace ws(model);
  updateKinematics(model, ws, config);
  computeRestoringForce(model, ws);
  return ws.restoring_force;
}

/// Closed form of the restoring term of extra weights dm_i g at the links' CGs (a chain: joint j
/// carries links j + 1 ... n - 1): the upward force dm_i g at c_i, as g sits on the left of the
/// equations of motion; base components in the base frame about its origin, joint components
/// a_j . sum (c_i - p_j) x f_i.
VecX weightRestoring(const RobotModel& model, const Configuration& config,
                     const std::vector<double>& dm_kg) {
  DynamicsWorkspace ws(model);
  updateKinematics(model, ws, config);
  const double g = model.fluid().gravity_m_s2;
  std::vector<Vec3> cg(dm_kg.size()), f(dm_kg.size());
  for (std::size_t i = 0; i < dm_kg.size(); ++i) {
    cg[i] = ws.T_world_link[i].apply(model.link(static_cast<int>(i)).cg_m);
    f[i] = Vec3(0.0, 0.0, dm_kg[i] * g);
  }
  VecX out = VecX::Zero(model.numVelocities());
  const Transform& base = ws.T_world_link[0];
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  for (std::size_t i = 0; i < f.size(); ++i) {
    force += f[i];
    moment += (cg[i] - base.p).cross(f[i]);
  }
  out.head<3>() = base.R.transpose() * force;
  out.segment<3>(3) = base.R.transpose() * moment;
  for (int j = 0; j < model.numJoints(); ++j) {
    Vec3 m = Vec3::Zero();
    for (std::size_t i = static_cast<std::size_t>(j) + 1; i < f.size(); ++i)
      m += (cg[i] - ws.joint_point_world[j]).cross(f[i]);
    out[6 + j] = ws.joint_axis_world[j].dot(m);
  }
  return out;
}

/// The plant's and the (nominal) controller's robot of a planned case.
struct CaseModels {
  RobotModel plant, nominal;
};
CaseModels caseModels(const PlannedCase& c) {
  const Scenario sc = loadScenario(c.scenario_file);
  return {RobotModel(sc.robot), RobotModel(sc.controller_robot)};
}

TEST(StudyModelError, AMassErrorAtFixedVolumeIsAWeightErrorOfDeltaMG) {
  TempDir dir;
  const std::string fixed =
      "  - {key: 'links[*].mass_kg', target: plant, relative: true, fixed_volume: true, "
      "values: [-0.2, 0.1, 0.3]}\n";
  const StudyPlan p = planStudy(loadStudy(dir.write("s.yaml", study(fixed))), dir.file("p"), "x");
  ASSERT_EQ(p.cases.size(), 3u);
  const std::vector<double> x = {-0.2, 0.1, 0.3};
  for (std::size_t c = 0; c < p.cases.size(); ++c) {
    SCOPED_TRACE(p.cases[c].spec.name);
    const CaseModels m = caseModels(p.cases[c]);
    ASSERT_EQ(m.plant.numLinks(), 9);
    ASSERT_EQ(m.plant.numJoints(), m.plant.numLinks() - 1);  // a chain, as weightRestoring needs
    std::vector<double> dm(9);
    double total_dm = 0.0;
    for (int i = 0; i < 9; ++i) {
      dm[i] = m.plant.link(i).mass_kg - m.nominal.link(i).mass_kg;
      EXPECT_NEAR(dm[i], x[c] * m.nominal.link(i).mass_kg, 1e-12);
      // The volume stays the nominal one (mass / density), not the drawn mass's.
      EXPECT_EQ(m.plant.link(i).displaced_volume_m3, m.nominal.link(i).displaced_volume_m3);
      total_dm += dm[i];
    }
    const Configuration q = bentConfiguration(m.plant);
    const VecX dg = restoring(m.plant, q) - restoring(m.nominal, q);
    const VecX expected = weightRestoring(m.plant, q, dm);
    EXPECT_LT((dg - expected).cwiseAbs().maxCoeff(), 1e-9) << dg.transpose() << "\n"
                                                           << expected.transpose();
    // |force| = |sum dm| g: 85.6 kg x the factor's excess, in whatever base orientation.
    EXPECT_NEAR(dg.head<3>().norm(), std::abs(total_dm) * m.plant.fluid().gravity_m_s2, 1e-9);
    EXPECT_NEAR(total_dm, x[c] * 85.6, 1e-9);
    // The case file says what was held, and the manifest gives the factors.
    EXPECT_NE(readTextFile(p.cases[c].scenario_file)
                  .find("robot.links[3].displaced_volume_m3 = 0.0025 (held at its nominal value"),
              std::string::npos);
  }
  // Without fixed_volume the volume follows the mass: the robot stays neutrally buoyant, and the
  // same mass error changes no restoring force (the documented default).
  const std::string follows =
      "  - {key: 'links[*].mass_kg', target: plant, relative: true, values: [0.3]}\n";
  const StudyPlan n = planStudy(loadStudy(dir.write("n.yaml", study(follows))), dir.file("n"), "x");
  const CaseModels m = caseModels(n.cases[0]);
  EXPECT_NEAR(m.plant.link(4).mass_kg, 1.3 * 20.4, 1e-12);
  const Configuration q = bentConfiguration(m.plant);
  EXPECT_LT(restoring(m.plant, q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(restoring(m.nominal, q).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(StudyModelError, AVolumeAxisScalesTheDerivedVolumeAsBuoyancyDeltaRhoVG) {
  // The robot gives no displaced_volume_m3: the nominal of a relative axis is the model's
  // mass / density.
  TempDir dir;
  const StudyPlan p =
      planStudy(loadStudy(dir.write(
                    "s.yaml", study("  - {key: 'links[*].displaced_volume_m3', target: plant, "
                                    "relative: true, values: [-0.1]}\n"))),
                dir.file("p"), "x");
  const CaseModels m = caseModels(p.cases[0]);
  std::vector<double> dm(9);
  for (int i = 0; i < 9; ++i) {
    const double rho = m.plant.fluid().density_kg_m3;
    EXPECT_NEAR(m.plant.link(i).displaced_volume_m3, 0.9 * m.nominal.link(i).mass_kg / rho, 1e-15);
    dm[i] = -rho * (m.plant.link(i).displaced_volume_m3 - m.nominal.link(i).displaced_volume_m3);
  }
  const Configuration q = bentConfiguration(m.plant);
  const VecX dg = restoring(m.plant, q) - restoring(m.nominal, q);
  // Less buoyancy at the CB = extra weight at the CG here (CB = CG in Table 1's links).
  EXPECT_LT((dg - weightRestoring(m.plant, q, dm)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(dg.head<3>().norm(), 0.1 * 85.6 * m.plant.fluid().gravity_m_s2, 1e-9);
}

TEST(StudyModelError, ACommonFactorIsTheSameDrawForEveryElement) {
  TempDir dir;
  const auto plan = [&](const std::string& name, const std::string& common) {
    return planStudy(
        loadStudy(dir.write(name + ".yaml",
                            study("  - {key: 'links[*].mass_kg', target: plant, relative: true, " +
                                      common + "fixed_volume: true, uniform: [-0.2, 0.2]}\n",
                                  "seed: 4\nsamples: 3\n"))),
        dir.file(name), "x");
  };
  const StudyPlan common = plan("c", "common: true, ");
  const StudyPlan each = plan("e", "");
  ASSERT_EQ(common.cases.size(), 3u);
  const auto factors = [](const StudyCase& c) {
    std::vector<std::string> out;
    for (const StudyValue& v : c.values)
      out.push_back(v.factor);
    return out;
  };
  std::vector<std::string> first;
  for (const PlannedCase& c : common.cases) {
    SCOPED_TRACE(c.spec.name);
    const std::vector<std::string> f = factors(c.spec);
    ASSERT_EQ(f.size(), 9u);
    for (const std::string& v : f)
      EXPECT_EQ(v, f[0]);
    const double factor = std::stod(f[0]);
    EXPECT_GE(factor, 0.8);
    EXPECT_LE(factor, 1.2);
    // The absolute values are the nominal masses times that factor, and the robot's total
    // weight excess is (factor - 1) M g.
    const CaseModels m = caseModels(c);
    for (int i = 0; i < 9; ++i)
      EXPECT_NEAR(m.plant.link(i).mass_kg, factor * m.nominal.link(i).mass_kg, 1e-12);
    const Configuration q = bentConfiguration(m.plant);
    const VecX dg = restoring(m.plant, q) - restoring(m.nominal, q);
    EXPECT_NEAR(dg.head<3>().norm(), std::abs(factor - 1.0) * 85.6 * m.plant.fluid().gravity_m_s2,
                1e-9);
    first.push_back(f[0]);
  }
  EXPECT_NE(first[0], first[1]);  // a new draw per sample
  // Without common, each link has its own draw.
  const std::vector<std::string> f = factors(each.cases[0].spec);
  EXPECT_NE(f[0], f[1]);
  EXPECT_NE(f[1], f[2]);
}

TEST(StudyModelError, TheManifestHasEachFactorBesideItsValue) {
  TempDir dir;
  dir.write("s.yaml",
            study("  - {key: 'links[*].length_m', target: plant, relative: true, common: true, "
                  "uniform: [-0.1, 0.1]}\n"
                  "  - {key: output.rate_hz, values: [10]}\n",
                  "samples: 2\n"));
  const CliResult r = runCli({"sweep", "s.yaml", "--plan", "p"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto manifest = csvLines(dir.file("p/manifest.csv"));
  ASSERT_EQ(manifest.size(), 3u);
  EXPECT_EQ(manifest[0].rfind("case,set:robot.links[0].length_m,factor:robot.links[0].length_m,"
                              "set:robot.links[1].length_m,factor:robot.links[1].length_m,",
                              0),
            0u)
      << manifest[0];
  EXPECT_NE(manifest[0].find(",factor:robot.links[8].length_m,set:output.rate_hz,output,"),
            std::string::npos)
      << manifest[0];
  const Scenario nominal = loadScenario(exampleScenarioPath());
  for (std::size_t row = 1; row < manifest.size(); ++row) {
    std::vector<std::string> cells;
    std::istringstream in(manifest[row]);
    for (std::string cell; std::getline(in, cell, ',');)
      cells.push_back(cell);
    ASSERT_GE(cells.size(), 19u);
    for (std::size_t i = 0; i < 9; ++i) {
      const double value = std::stod(cells[1 + 2 * i]), factor = std::stod(cells[2 + 2 * i]);
      EXPECT_EQ(cells[2 + 2 * i], cells[2]);  // common: one factor
      EXPECT_NEAR(value, factor * nominal.robot.links[i].length_m, 1e-12);
    }
  }
}

TEST(StudyModelError, MisplacedOptionsAreErrorsWithTheLine) {
  TempDir dir;
  const auto error = [&](const std::string& axes) {
    try {
      loadStudy(dir.write("bad.yaml", study(axes)));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string grid =
      error("  - {key: 'links[*].mass_kg', target: plant, common: true, values: [1]}\n");
  EXPECT_NE(grid.find("bad.yaml:5: axes[0].common: common: true shares one random draw"),
            std::string::npos)
      << grid;
  EXPECT_NE(error("  - {key: 'links[0].mass_kg', target: plant, common: true, uniform: [1, 2]}\n")
                .find("has no [*]"),
            std::string::npos);
  const std::string length =
      error("  - {key: 'links[*].length_m', target: plant, fixed_volume: true, values: [1]}\n");
  EXPECT_NE(length.find("bad.yaml:5: axes[0].fixed_volume: fixed_volume: true holds a link's "
                        "displaced volume"),
            std::string::npos)
      << length;
  // A scenario key that is no link's mass (here the fluid's) is refused when planned.
  const Study s = loadStudy(dir.write(
      "s.yaml", study("  - {key: robot.fluid.mass_kg, fixed_volume: true, values: [1]}\n")));
  try {
    planStudy(s, dir.file("p"), "x");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is not the mass_kg of a link"), std::string::npos)
        << e.what();
  }
}

const char* kSixCases =
    "  - {key: integrator.step_s, values: [1.0e-3, 2.0e-3]}\n"
    "  - {key: 'links[*].length_m', target: plant, relative: true, uniform: [-0.2, 0.2]}\n";

TEST(Sweep, JobsOneAndTwoGiveBitIdenticalCases) {
  TempDir dir;
  dir.write("s.yaml", study(kSixCases, "seed: 3\nsamples: 3\n"));
  const CliResult one = runCli({"sweep", "s.yaml", "-o", "j1", "--jobs", "1"}, dir.path());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const CliResult two = runCli({"sweep", "s.yaml", "-o", "j2", "--jobs", "2"}, dir.path());
  ASSERT_EQ(two.exit_code, 0) << two.output;
  ASSERT_EQ(dir.entries("j1/runs").size(), 6u);
  for (const std::string& f : dir.entries("j1/runs")) {
    const CliResult c = runCli({"compare", "j1/runs/" + f, "j2/runs/" + f, "--rtol", "0", "--atol",
                                "0", "-q"},
                               dir.path());
    EXPECT_EQ(c.exit_code, 0) << f << ": " << c.output;
  }
  EXPECT_EQ(readTextFile(dir.file("j1/summary.csv")), readTextFile(dir.file("j2/summary.csv")));
  const auto manifest = csvLines(dir.file("j2/manifest.csv"));
  ASSERT_EQ(manifest.size(), 7u);
  EXPECT_EQ(manifest[0].rfind("case,set:integrator.step_s,set:robot.links[0].length_m,", 0), 0u);
  EXPECT_NE(manifest[0].find(",output,status,wall_time_s,message"), std::string::npos);
  for (std::size_t i = 1; i < manifest.size(); ++i)
    EXPECT_NE(manifest[i].find(",completed,"), std::string::npos) << manifest[i];
}

TEST(Sweep, AFailingCaseIsMarkedAndTheOthersComplete) {
  TempDir dir;
  // 1e-6 m/s: the divergence guard stops the second case at its first output sample.
  dir.write("s.yaml", study("  - {key: divergence_guard.max_linear_speed_m_s, values: [50, 1.0e-6, 50]}\n"));
  const CliResult r = runCli({"sweep", "s.yaml", "-o", "out", "--jobs", "2"}, dir.path());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("failed: case_0002: divergence guard"), std::string::npos) << r.output;
  const auto manifest = csvLines(dir.file("out/manifest.csv"));
  ASSERT_EQ(manifest.size(), 4u);
  EXPECT_NE(manifest[1].find(",completed,"), std::string::npos);
  EXPECT_NE(manifest[2].find(",failed,"), std::string::npos);
  EXPECT_NE(manifest[3].find(",completed,"), std::string::npos);
}

TEST(Sweep, AKilledSweepResumesWithTheMissingCasesOnly) {
  TempDir dir;
  // 8 cases of ~0.3 s each on one worker; SIGTERM once the first is written.
  dir.write("s.yaml",
            "name: t\nscenario: " + exampleScenarioPath() +
                "\nset: {duration_s: 1.5, output.rate_hz: 10}\naxes:\n"
                "  - {key: integrator.step_s, linspace: [1.0e-3, 1.7e-3, 8]}\n");
  const pid_t pid = spawnAiauvSim(dir.path(), {"sweep", "s.yaml", "-o", "out", "--jobs", "1"});
  ASSERT_TRUE(waitForFile(dir.file("out/runs/case_0001.h5"), std::chrono::seconds(60)));
  ::kill(pid, SIGTERM);
  const int status = waitForExit(pid, std::chrono::seconds(60));
  ASSERT_TRUE(WIFEXITED(status)) << readTextFile(dir.file("child.log"));
  EXPECT_EQ(WEXITSTATUS(status), 143) << readTextFile(dir.file("child.log"));
  // The manifest is consistent: every case that ended is there, the rest is not completed.
  std::size_t done = 0;
  for (const std::string& l : csvLines(dir.file("out/manifest.csv")))
    done += l.find(",completed,") != std::string::npos ? 1 : 0;
  ASSERT_GE(done, 1u);
  ASSERT_LT(done, 8u) << "the sweep ended before the signal; nothing to resume";
  struct stat first {};
  ASSERT_EQ(::stat(dir.file("out/runs/case_0001.h5").c_str(), &first), 0);

  const CliResult r = runCli({"sweep", "s.yaml", "-o", "out", "--jobs", "2"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resuming: " + std::to_string(done) + " of 8 cases already done"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("8 completed, 0 failed, 0 not run (" + std::to_string(done) +
                          " from an earlier run)"),
            std::string::npos)
      << r.output;
  struct stat again {};
  ASSERT_EQ(::stat(dir.file("out/runs/case_0001.h5").c_str(), &again), 0);
  EXPECT_EQ(first.st_ino, again.st_ino);  // not run again
  EXPECT_EQ(first.st_mtime, again.st_mtime);
}

TEST(Sweep, PlanRunByGnuParallelCollectsTheSameTable) {
  if (std::system("command -v parallel >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "GNU parallel is not installed (apt-get install parallel)";
  TempDir dir;
  dir.write("s.yaml", study(kSixCases, "seed: 9\nsamples: 3\n"));
  ASSERT_EQ(runCli({"sweep", "s.yaml", "-o", "local", "--jobs", "2"}, dir.path()).exit_code, 0);
  const CliResult plan = runCli({"sweep", "s.yaml", "--plan", "planned"}, dir.path());
  ASSERT_EQ(plan.exit_code, 0) << plan.output;
  EXPECT_FALSE(fileExists(dir.file("planned/runs/case_0001.h5")));
  const int rc = std::system(("cd " + shellQuote(dir.path()) +
                              " && parallel --will-cite --jobs 2 < planned/jobs.txt")
                                 .c_str());
  ASSERT_EQ(rc, 0);
  const CliResult collect = runCli({"sweep", "--collect", "planned"}, dir.path());
  ASSERT_EQ(collect.exit_code, 0) << collect.output;
  EXPECT_EQ(readTextFile(dir.file("planned/summary.csv")), readTextFile(dir.file("local/summary.csv")));
}

TEST(Sweep, SamplesOptionReplacesTheStudysSamples) {
  TempDir dir;
  dir.write("r.yaml", study(kSixCases, "samples: 3\n"));
  dir.write("g.yaml", study("  - {key: output.rate_hz, values: [5, 10]}\n"));
  ASSERT_EQ(runCli({"sweep", "r.yaml", "--plan", "p", "--samples", "5"}, dir.path()).exit_code, 0);
  EXPECT_EQ(dir.entries("p/cases").size(), 10u);
  const CliResult r = runCli({"sweep", "g.yaml", "--plan", "q", "--samples", "5"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("has no random axis"), std::string::npos) << r.output;
}

TEST(Sweep, SlurmScriptRunsExactlyTheCaseOfItsArrayIndex) {
  const std::string script = sourcePath("scripts/slurm_sweep.sbatch");
  EXPECT_EQ(std::system(("bash -n " + shellQuote(script)).c_str()), 0);
  TempDir dir;
  dir.write("s.yaml", study("  - {key: output.rate_hz, values: [5, 10, 20]}\n"));
  ASSERT_EQ(runCli({"sweep", "s.yaml", "--plan", "p"}, dir.path()).exit_code, 0);
  const int rc = std::system(("cd " + shellQuote(dir.path()) + " && SLURM_ARRAY_TASK_ID=2 bash " +
                              shellQuote(script) + " p > slurm.log 2>&1")
                                 .c_str());
  EXPECT_EQ(rc, 0) << readTextFile(dir.file("slurm.log"));
  EXPECT_EQ(dir.entries("p/runs"), std::vector<std::string>{"case_0002.h5"});
  const CliResult s =
      runCli({"summary", "p/runs/case_0002.h5", "--format", "csv", "--columns", "samples,status"},
             dir.path());
  EXPECT_EQ(s.output, "samples,status\n6,completed\n");  // 10 Hz over 0.5 s
}

}  // namespace
}  // namespace aiauv::test
