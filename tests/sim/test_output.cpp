// The HDF5 output of a run (docs/output.md), read back with Hdf5Reader: every documented
// dataset with its shape and units, the provenance and status attributes, and identical
// datasets for identical inputs.
#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/io/hdf5_reader.hpp"
#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/app/scenario_runner.hpp"
#include "aiauv/version.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

using Shape = std::vector<std::int64_t>;

constexpr std::int64_t kN = 26;  // 0.5 s at 50 Hz, both ends included
constexpr std::int64_t kJoints = 8, kLinks = 9, kThrusters = 7, kNv = 14;

/// The example scenario (Table 1 robot, RK4), shortened to 0.5 s, with a turn at 0.25 s,
/// small chunks (several chunks per dataset) and initial joint angles so that links move.
Scenario shortScenario(std::vector<ScenarioOverride> extra = {}) {
  std::vector<ScenarioOverride> o{
      {"duration_s", "0.5"},
      {"open_loop.thrust_n[1].time_s", "0.25"},
      {"open_loop.thrust_n[2].time_s", "0.4"},
      {"output.chunk_samples", "8"},
      {"initial_state", "{joint_angles: [0.1, -0.2, 0.3, 0, 0, 0.2, 0, -0.1]}"}};
  o.insert(o.end(), extra.begin(), extra.end());
  return loadScenario(exampleScenarioPath(), o);
}

ScenarioRunResult run(const Scenario& sc, const std::string& path) {
  RunOptions options;
  options.output_path = path;
  options.command_line = "test_sim_output";
  return runScenario(sc, options);
}

class SimOutput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    scenario_ = new Scenario(shortScenario());
    result_ = new ScenarioRunResult(run(*scenario_, dir_->file("run.h5")));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete scenario_;
    delete dir_;
  }
  static std::string path() { return dir_->file("run.h5"); }

  static TempDir* dir_;
  static Scenario* scenario_;
  static ScenarioRunResult* result_;
};
TempDir* SimOutput::dir_ = nullptr;
Scenario* SimOutput::scenario_ = nullptr;
ScenarioRunResult* SimOutput::result_ = nullptr;

TEST_F(SimOutput, RunCompletesAtTheRequestedPath) {
  EXPECT_EQ(result_->run.status, RunStatus::kCompleted) << result_->run.message;
  EXPECT_EQ(result_->run.samples, kN);
  EXPECT_EQ(result_->run.end_time_s, 0.5);
  EXPECT_EQ(result_->output_path, path());
  EXPECT_EQ(result_->integrator, "rk4");
  EXPECT_EQ(dir_->entries(), (std::vector<std::string>{"run.h5"}));  // no *.tmp-* left
}

TEST_F(SimOutput, EveryDocumentedDatasetHasItsShape) {
  const Hdf5Reader f(path());
  const std::map<std::string, Shape> expected{
      {"/time", {kN}},
      {"/base/position", {kN, 3}},
      {"/base/quaternion", {kN, 4}},
      {"/base/euler", {kN, 3}},
      {"/joints/angle", {kN, kJoints}},
      {"/joints/rate", {kN, kJoints}},
      {"/velocity", {kN, kNv}},
      {"/links/position", {kN, kLinks, 3}},
      {"/links/euler", {kN, kLinks, 3}},
      {"/links/quaternion", {kN, kLinks, 4}},
      {"/control/tau_command", {kN, kNv}},
      {"/control/tau_applied", {kN, kNv}},
      {"/control/tau_error", {kN, kNv}},
      {"/actuators/thrust_command", {kN, kThrusters}},
      {"/actuators/thrust", {kN, kThrusters}},
      {"/actuators/joint_torque_command", {kN, kJoints}},
      {"/actuators/joint_torque", {kN, kJoints}},
      {"/actuators/saturated", {kN, kThrusters + kJoints}},
      {"/model/link_names", {kLinks}},
      {"/model/joint_names", {kJoints}},
      {"/model/thruster_names", {kThrusters}},
      {"/model/thrust_limits", {kThrusters}},
      {"/provenance/robot_file", {1}},
  };
  for (const auto& [name, shape] : expected) {
    ASSERT_TRUE(f.isDataset(name)) << name;
    EXPECT_EQ(f.shape(name), shape) << name;
  }
  // Nothing undocumented: the file holds exactly these datasets.
  std::vector<std::string> names;
  for (const auto& entry : expected)
    names.push_back(entry.first);
  EXPECT_EQ(f.datasetPaths(), names);
}

TEST_F(SimOutput, UnitsAndDescriptionsOnEveryTimeSeries) {
  const Hdf5Reader f(path());
  const std::map<std::string, std::string> units{
      {"/time", "s"},
      {"/base/position", "m"},
      {"/base/quaternion", "1"},
      {"/base/euler", "rad"},
      {"/joints/angle", "rad"},
      {"/joints/rate", "rad/s"},
      {"/velocity", "m/s, rad/s"},
      {"/links/position", "m"},
      {"/links/euler", "rad"},
      {"/links/quaternion", "1"},
      {"/control/tau_command", "N, N m"},
      {"/control/tau_applied", "N, N m"},
      {"/control/tau_error", "N, N m"},
      {"/actuators/thrust_command", "N"},
      {"/actuators/thrust", "N"},
      {"/actuators/joint_torque_command", "N m"},
      {"/actuators/joint_torque", "N m"},
      {"/actuators/saturated", "1"},
      {"/model/thrust_limits", "N"},
  };
  for (const auto& [name, unit] : units) {
    EXPECT_EQ(f.readStringAttribute(name, "units"), unit) << name;
    if (name.rfind("/model/", 0) != 0) {
      EXPECT_FALSE(f.readStringAttribute(name, "description").empty()) << name;
    }
  }
}

TEST_F(SimOutput, RootAttributesHoldStatusAndProvenance) {
  const Hdf5Reader f(path());
  EXPECT_EQ(f.readStringAttribute("/", "status"), "completed");
  EXPECT_EQ(f.readStringAttribute("/", "status_message"), "");
  EXPECT_EQ(f.readStringAttribute("/", "scenario"), scenario_->resolved_yaml);
  EXPECT_EQ(f.readStringAttribute("/", "version"), versionString());
  EXPECT_EQ(f.readStringAttribute("/", "git_revision"), gitRevision());
  EXPECT_EQ(f.readStringAttribute("/", "build_type"), buildType());
  EXPECT_EQ(f.readStringAttribute("/", "scenario_name"), "open_loop_surge");
  EXPECT_EQ(f.readStringAttribute("/", "scenario_file"), exampleScenarioPath());
  EXPECT_EQ(f.readStringAttribute("/", "command_line"), "test_sim_output");
  EXPECT_EQ(f.readStringAttribute("/", "robot_source"), table1RobotPath());
  EXPECT_EQ(f.readStringAttribute("/", "controller_robot_source"), table1RobotPath());
  EXPECT_EQ(f.readStringAttribute("/", "created_utc").size(), 20u);  // 2024-01-02T03:04:05Z
  const std::string libraries = f.readStringAttribute("/", "libraries");
  for (const char* lib : {"Eigen ", "SUNDIALS ", "HDF5 ", "yaml-cpp "})
    EXPECT_NE(libraries.find(lib), std::string::npos) << libraries;
  EXPECT_EQ(f.readStringAttribute("/", "integrator"), "rk4");
  EXPECT_EQ(f.readDoubleAttribute("/", "integrator_step_s"), 1e-3);
  EXPECT_EQ(f.readStringAttribute("/", "control_timing"), "continuous");
  EXPECT_EQ(f.readDoubleAttribute("/", "output_rate_hz"), 50.0);
  EXPECT_EQ(f.readDoubleAttribute("/", "end_time_s"), 0.5);
  EXPECT_EQ(f.readDoubleAttribute("/", "duration_s"), 0.5);
  EXPECT_EQ(f.readIntAttribute("/", "samples"), kN);
  EXPECT_GE(f.readDoubleAttribute("/", "wall_time_s"), 0.0);
  // The thread's CPU time: positive for 2000 closed-loop evaluations, and not more than the
  // wall time of the same span (one thread; 1 ms for the clocks' granularity).
  const double cpu_s = f.readDoubleAttribute("/", "cpu_time_s");
  EXPECT_GT(cpu_s, 0.0);
  EXPECT_LE(cpu_s, f.readDoubleAttribute("/", "wall_time_s") + 1e-3);
  EXPECT_GE(f.readDoubleAttribute("/", "real_time_factor"), 0.0);
  // 500 RK4 steps of 4 evaluations each (every segment is a whole number of steps).
  EXPECT_EQ(f.readIntAttribute("/", "integrator_steps"), 500);
  EXPECT_EQ(f.readIntAttribute("/", "rhs_evaluations"), 2000);
  for (const char* name : {"error_test_failures", "nonlinear_iterations",
                           "nonlinear_convergence_failures", "jacobian_evaluations"})
    EXPECT_EQ(f.readIntAttribute("/", name), 0) << name;
  EXPECT_GE(f.readIntAttribute("/", "integrator_resets"), 2);  // the two thrust changes
  EXPECT_EQ(f.readStrings("/provenance/robot_file").front(), readTextFile(table1RobotPath()));
}

TEST_F(SimOutput, ModelDescription) {
  const Hdf5Reader f(path());
  const std::vector<std::string> links = f.readStrings("/model/link_names");
  EXPECT_EQ(links.front(), "link1");
  EXPECT_EQ(links.back(), "link9");
  EXPECT_EQ(f.readStrings("/model/joint_names").at(7), "joint8");
  EXPECT_EQ(f.readStrings("/model/thruster_names").at(3), "thruster4");
  EXPECT_EQ(f.readDoubles("/model/thrust_limits").data, std::vector<double>(7, 100.0));
}

TEST_F(SimOutput, ValuesAreConsistent) {
  const Hdf5Reader f(path());
  const Hdf5Array time = f.readDoubles("/time");
  for (std::int64_t k = 0; k < kN; ++k)
    EXPECT_EQ(time.data[static_cast<size_t>(k)], static_cast<double>(k) / 50.0);

  // Unit quaternions, for the base and for every link.
  const Hdf5Array q = f.readDoubles("/base/quaternion");
  for (std::int64_t k = 0; k < kN; ++k) {
    double norm2 = 0.0;
    for (std::int64_t i = 0; i < 4; ++i)
      norm2 += std::pow(q.at({k, i}), 2);
    EXPECT_NEAR(std::sqrt(norm2), 1.0, 1e-12) << "sample " << k;
  }
  const Hdf5Array lq = f.readDoubles("/links/quaternion");
  for (std::int64_t k = 0; k < kN; ++k)
    for (std::int64_t l = 0; l < kLinks; ++l) {
      double norm2 = 0.0;
      for (std::int64_t i = 0; i < 4; ++i)
        norm2 += std::pow(lq.at({k, l, i}), 2);
      EXPECT_NEAR(std::sqrt(norm2), 1.0, 1e-12);
    }

  // The base link is link1 (index 0): its pose is the base pose.
  const Hdf5Array p = f.readDoubles("/base/position"), lp = f.readDoubles("/links/position");
  const Hdf5Array e = f.readDoubles("/base/euler"), le = f.readDoubles("/links/euler");
  for (std::int64_t k = 0; k < kN; ++k)
    for (std::int64_t i = 0; i < 3; ++i) {
      EXPECT_NEAR(lp.at({k, 0, i}), p.at({k, i}), 1e-12);
      EXPECT_NEAR(le.at({k, 0, i}), e.at({k, i}), 1e-12);
    }
  // The initial joint angles; the rates are the tail of zeta.
  const Hdf5Array angle = f.readDoubles("/joints/angle"), rate = f.readDoubles("/joints/rate");
  const Hdf5Array zeta = f.readDoubles("/velocity");
  EXPECT_EQ(angle.at({0, 1}), -0.2);
  for (std::int64_t k = 0; k < kN; ++k)
    for (std::int64_t j = 0; j < kJoints; ++j)
      EXPECT_EQ(rate.at({k, j}), zeta.at({k, 6 + j}));

  // The thrust schedule: surge, then a yaw couple from 0.25 s, then off from 0.4 s.
  const Hdf5Array thrust = f.readDoubles("/actuators/thrust");
  const Hdf5Array command = f.readDoubles("/actuators/thrust_command");
  EXPECT_EQ(thrust.at({0, 3}), 20.0);
  EXPECT_EQ(thrust.at({12, 5}), 0.0);    // t = 0.24
  EXPECT_EQ(thrust.at({13, 5}), -10.0);  // t = 0.26
  EXPECT_EQ(thrust.at({25, 3}), 0.0);
  EXPECT_EQ(thrust.data, command.data);  // within the limits: nothing saturates
  for (double s : f.readDoubles("/actuators/saturated").data)
    EXPECT_EQ(s, 0.0);
  // Open loop without joint torques; tau_error = tau_applied - tau_command.
  for (double t : f.readDoubles("/actuators/joint_torque").data)
    EXPECT_EQ(t, 0.0);
  const Hdf5Array tc = f.readDoubles("/control/tau_command");
  const Hdf5Array ta = f.readDoubles("/control/tau_applied");
  const Hdf5Array te = f.readDoubles("/control/tau_error");
  for (size_t i = 0; i < te.data.size(); ++i)
    EXPECT_EQ(te.data[i], ta.data[i] - tc.data[i]);
  EXPECT_GT(ta.at({0, 0}), 0.0);  // the surge thrusters push the (bent) robot forward
  // The robot moves forward.
  EXPECT_GT(zeta.at({kN - 1, 0}), 0.0);
}

/// Every dataset of two files, compared bit for bit.
void expectIdenticalDatasets(const std::string& a, const std::string& b) {
  const Hdf5Reader fa(a), fb(b);
  ASSERT_EQ(fa.datasetPaths(), fb.datasetPaths());
  for (const std::string& name : fa.datasetPaths()) {
    ASSERT_EQ(fa.shape(name), fb.shape(name)) << name;
    if (fa.valueKind(name) == Hdf5ValueKind::kString) {
      EXPECT_EQ(fa.readStrings(name), fb.readStrings(name)) << name;
      continue;
    }
    const Hdf5Array da = fa.readDoubles(name), db = fb.readDoubles(name);
    ASSERT_EQ(da.data.size(), db.data.size()) << name;
    EXPECT_EQ(std::memcmp(da.data.data(), db.data.data(), da.data.size() * sizeof(double)), 0)
        << name << " differs";
  }
}

TEST_F(SimOutput, SameScenarioTwiceGivesIdenticalDatasets) {
  const ScenarioRunResult again = run(*scenario_, dir_->file("again.h5"));
  ASSERT_EQ(again.run.status, RunStatus::kCompleted);
  expectIdenticalDatasets(path(), dir_->file("again.h5"));
}

TEST(SimOutputVariants, CvodeRunsStoreTheirSettingsAndStatistics) {
  TempDir dir;
  const Scenario sc = shortScenario({{"integrator.method", "cvode_bdf"},
                                     {"integrator.rtol", "1e-7"},
                                     {"integrator.atol", "1e-9"},
                                     {"integrator.max_step_s", "0.05"}});
  const ScenarioRunResult r = run(sc, dir.file("cvode.h5"));
  ASSERT_EQ(r.run.status, RunStatus::kCompleted) << r.run.message;
  EXPECT_EQ(r.integrator, "cvode_bdf");
  const Hdf5Reader f(dir.file("cvode.h5"));
  EXPECT_EQ(f.readStringAttribute("/", "integrator"), "cvode_bdf");
  EXPECT_EQ(f.readDoubleAttribute("/", "integrator_rtol"), 1e-7);
  EXPECT_EQ(f.readDoubleAttribute("/", "integrator_atol"), 1e-9);
  EXPECT_EQ(f.readDoubleAttribute("/", "integrator_max_step_s"), 0.05);
  EXPECT_FALSE(f.hasAttribute("/", "integrator_step_s"));
  EXPECT_EQ(f.readIntAttribute("/", "integrator_steps"), r.stats.steps);
  EXPECT_GT(f.readIntAttribute("/", "integrator_steps"), 0);
  EXPECT_GT(f.readIntAttribute("/", "rhs_evaluations"),
            f.readIntAttribute("/", "integrator_steps"));
  EXPECT_GT(f.readIntAttribute("/", "nonlinear_iterations"), 0);
  EXPECT_GT(f.readIntAttribute("/", "jacobian_evaluations"), 0);
  EXPECT_GE(f.readIntAttribute("/", "error_test_failures"), 0);
  EXPECT_EQ(f.shape("/velocity"), (Shape{kN, kNv}));
  // The same run twice: identical datasets for CVODE as well.
  ASSERT_EQ(run(sc, dir.file("cvode2.h5")).run.status, RunStatus::kCompleted);
  expectIdenticalDatasets(dir.file("cvode.h5"), dir.file("cvode2.h5"));
}

TEST(SimOutputVariants, LinksCanBeLeftOutAndSampledModeIsRecorded) {
  TempDir dir;
  const Scenario sc = shortScenario({{"output.links", "false"},
                                     {"output.rate_hz", "10"},
                                     {"control_timing", "{mode: sampled, rate_hz: 100}"}});
  const ScenarioRunResult r = run(sc, dir.file("nolinks.h5"));
  ASSERT_EQ(r.run.status, RunStatus::kCompleted) << r.run.message;
  const Hdf5Reader f(dir.file("nolinks.h5"));
  EXPECT_FALSE(f.exists("/links"));
  EXPECT_FALSE(f.exists("/links/position"));
  EXPECT_EQ(f.shape("/time"), (Shape{6}));
  EXPECT_EQ(f.readStringAttribute("/", "control_timing"), "sampled");
  EXPECT_EQ(f.readDoubleAttribute("/", "control_rate_hz"), 100.0);
}

}  // namespace
}  // namespace aiauv::test
