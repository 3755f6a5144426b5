// Scenario loading (docs/scenario.md): defaults, robot path resolution, every kind of bad input
// with file, key path and line, and --set overrides.
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/app/scenario_loader.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

// Line numbers matter: the error tests below refer to them.
const char* const kBase =
    "name: probe\n"                                        // 1
    "robot: robots/eelume_table1.yaml\n"                   // 2
    "duration_s: 1.5\n"                                    // 3
    "initial_state:\n"                                     // 4
    "  joint_angles: [0, 0, 0, 0, 0, 0, 0, 0]\n"           // 5
    "integrator:\n"                                        // 6
    "  method: rk4\n"                                      // 7
    "  step_s: 1.0e-3\n"                                   // 8
    "open_loop:\n"                                         // 9
    "  thrust_n:\n"                                        // 10
    "    - {time_s: 0, value: [0, 0, 0, 20, 20, 0, 0]}\n"  // 11
    "    - {time_s: 0.5, value: [0, 0, 0, 0, 0, 0, 0]}\n"  // 12
    "output:\n"                                            // 13
    "  compression: 4\n";                                  // 14

/// kBase with line `line` (1-based) replaced by `text` ("" deletes it).
std::string withLine(int line, const std::string& text) {
  std::string out;
  int n = 1;
  size_t start = 0;
  const std::string base = kBase;
  while (start < base.size()) {
    const size_t end = base.find('\n', start);
    const std::string current = base.substr(start, end - start);
    if (n == line) {
      if (!text.empty()) out += text + "\n";
    } else {
      out += current + "\n";
    }
    start = end + 1;
    ++n;
  }
  return out;
}

class SimScenarioLoader : public ::testing::Test {
 protected:
  std::string write(const std::string& text, const std::string& name = "scenario.yaml") {
    return dir_.write(name, text);
  }

  /// Loads text and expects an InputError at (this file, key, line) whose message contains
  /// `fragment`. Returns the error's full text.
  std::string expectError(const std::string& text, const std::string& key, int line,
                          const std::string& fragment,
                          const std::vector<ScenarioOverride>& overrides = {}) {
    const std::string path = write(text);
    try {
      loadScenario(path, overrides);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path) << e.what();
      EXPECT_EQ(e.keyPath(), key) << e.what();
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
          << "message: " << e.what() << "\nexpected to contain: " << fragment;
      return e.what();
    }
    ADD_FAILURE() << "no InputError for key " << key;
    return "";
  }

  TempDir dir_;
};

// ---- good input and defaults -------------------------------------------------------------

TEST_F(SimScenarioLoader, LoadsTheExampleScenario) {
  const Scenario sc = loadScenario(exampleScenarioPath());
  EXPECT_EQ(sc.name, "open_loop_surge");
  EXPECT_EQ(sc.duration_s, 30.0);
  EXPECT_EQ(sc.integrator.method, "rk4");
  EXPECT_EQ(sc.integrator.step_s, 1e-3);
  ASSERT_EQ(sc.open_loop.thrust_n.size(), 3u);
  EXPECT_EQ(sc.open_loop.thrust_n[1].time_s, 10.0);
  EXPECT_EQ(sc.open_loop.thrust_n[1].value[5], -10.0);
  EXPECT_EQ(sc.output.path, "results/open_loop_surge.h5");
  EXPECT_EQ(sc.output.rate_hz, 50.0);
  EXPECT_EQ(sc.robot.name, "eelume_table1");
  EXPECT_EQ(sc.robot_source, table1RobotPath());
  EXPECT_EQ(sc.source_file, exampleScenarioPath());
}

TEST_F(SimScenarioLoader, MinimalScenarioGetsTheDocumentedDefaults) {
  const std::string path =
      write("robot: robots/eelume_table1.yaml\nduration_s: 2\n", "minimal_case.yaml");
  const Scenario sc = loadScenario(path);
  EXPECT_EQ(sc.name, "minimal_case");  // the file's stem
  EXPECT_EQ(sc.description, "");
  EXPECT_EQ(sc.controller_robot.name, "eelume_table1");
  EXPECT_EQ(sc.controller_robot_source, sc.robot_source);
  EXPECT_EQ(sc.initial_state.config.p_world_base_m, Vec3::Zero());
  EXPECT_EQ(sc.initial_state.config.joint_angles_rad, VecX::Zero(8));
  EXPECT_EQ(sc.initial_state.zeta, VecX::Zero(14));
  EXPECT_EQ(sc.integrator.method, "rk4");
  EXPECT_EQ(sc.integrator.step_s, 1e-4);
  EXPECT_EQ(sc.integrator.cvode.rtol, 1e-6);
  EXPECT_EQ(sc.integrator.cvode.atol, 1e-8);
  EXPECT_EQ(sc.integrator.cvode.max_step_s, 0.0);
  EXPECT_EQ(sc.integrator.cvode.initial_step_s, 0.0);
  EXPECT_EQ(sc.integrator.cvode.max_num_steps, 100000);
  EXPECT_EQ(sc.integrator.cvode.min_mean_step_s, 1e-6);
  EXPECT_EQ(sc.integrator.cvode.mean_step_window, 1000);
  EXPECT_EQ(sc.integrator.cvode.max_order, 0);
  EXPECT_EQ(sc.integrator.quaternion_tolerance, 1e-9);
  EXPECT_FALSE(sc.control_timing.sampled);
  EXPECT_EQ(sc.control_timing.rate_hz, 1000.0);
  EXPECT_EQ(sc.open_loop.interpolation, Interpolation::kStep);
  EXPECT_TRUE(sc.open_loop.thrust_n.empty());
  EXPECT_TRUE(sc.open_loop.joint_torque_nm.empty());
  EXPECT_TRUE(sc.open_loop.generalized_force.empty());
  EXPECT_EQ(sc.output.path, "minimal_case.h5");
  EXPECT_EQ(sc.output.rate_hz, 100.0);
  EXPECT_TRUE(sc.output.links);
  EXPECT_EQ(sc.output.chunk_samples, 512);
  EXPECT_EQ(sc.output.compression, 1);
  EXPECT_EQ(sc.integrator.sliding_mode.reaching_ratio, 3.0);
  EXPECT_EQ(sc.integrator.sliding_mode.reaching_substeps, 10);
}

TEST_F(SimScenarioLoader, ZetaRDotMethodIsReadAndAMisspeltOneIsNamed) {
  const std::string pid = sourcePath("scenarios/paper/fig4_pid_fast.yaml");
  EXPECT_EQ(loadScenario(pid).dynamic_control.zeta_r_dot, ZetaRDotMethod::kExact);  // default
  EXPECT_EQ(loadScenario(pid, {{"controller.zeta_r_dot", "central_difference"}})
                .dynamic_control.zeta_r_dot,
            ZetaRDotMethod::kCentralDifference);
  try {
    loadScenario(pid, {{"controller.zeta_r_dot", "central"}});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.keyPath(), "controller.zeta_r_dot") << e.what();
    EXPECT_NE(std::string(e.what()).find("central_difference"), std::string::npos) << e.what();
  }
}

TEST_F(SimScenarioLoader, CvodeDefaultsAndSettings) {
  const Scenario sc = loadScenario(write(
      "robot: robots/eelume_table1.yaml\nduration_s: 2\n"
      "integrator: {method: cvode_adams, rtol: 1.0e-7, atol: 1.0e-9, max_step_s: 0.01,\n"
      "             initial_step_s: 1.0e-5, max_num_steps: 5000, max_order: 7,\n"
      "             min_mean_step_s: 1.0e-8, mean_step_window: 50}\n"
      "control_timing: {mode: sampled, rate_hz: 200}\n"
      "output: {path: out/x.h5, rate_hz: 25, links: false, chunk_samples: 64, compression: 0}\n"));
  EXPECT_EQ(sc.integrator.method, "cvode_adams");
  EXPECT_EQ(sc.integrator.cvode.method, CvodeMethod::kAdams);
  EXPECT_EQ(sc.integrator.cvode.rtol, 1e-7);
  EXPECT_EQ(sc.integrator.cvode.atol, 1e-9);
  EXPECT_EQ(sc.integrator.cvode.max_step_s, 0.01);
  EXPECT_EQ(sc.integrator.cvode.initial_step_s, 1e-5);
  EXPECT_EQ(sc.integrator.cvode.max_num_steps, 5000);
  EXPECT_EQ(sc.integrator.cvode.max_order, 7);
  EXPECT_EQ(sc.integrator.cvode.min_mean_step_s, 1e-8);
  EXPECT_EQ(sc.integrator.cvode.mean_step_window, 50);
  EXPECT_EQ(sc.integrator.quaternion_tolerance, 1e-6);  // the CVODE default
  EXPECT_TRUE(sc.control_timing.sampled);
  EXPECT_EQ(sc.control_timing.rate_hz, 200.0);
  EXPECT_EQ(sc.output.path, "out/x.h5");
  EXPECT_EQ(sc.output.rate_hz, 25.0);
  EXPECT_FALSE(sc.output.links);
  EXPECT_EQ(sc.output.chunk_samples, 64);
  EXPECT_EQ(sc.output.compression, 0);
}

TEST_F(SimScenarioLoader, RobotPathsResolveAgainstTheScenarioDirectoryFirst) {
  // A robot file next to the scenario shadows the repository's configs/ directory.
  std::string robot = readTextFile(table1RobotPath());
  robot.replace(robot.find("name: eelume_table1"), 19, "name: local_copy");
  dir_.write("robots/eelume_table1.yaml", robot);
  const Scenario local = loadScenario(write(kBase));
  EXPECT_EQ(local.robot.name, "local_copy");
  EXPECT_EQ(local.robot_source, dir_.file("robots/eelume_table1.yaml"));

  // An absolute path is used as is.
  const Scenario absolute =
      loadScenario(write(withLine(2, "robot: " + table1RobotPath()), "absolute.yaml"));
  EXPECT_EQ(absolute.robot.name, "eelume_table1");
  EXPECT_EQ(absolute.robot_source, table1RobotPath());
}

TEST_F(SimScenarioLoader, RobotPathsResolveThroughAiauvConfigPath) {
  TempDir configs;
  std::string robot = readTextFile(table1RobotPath());
  robot.replace(robot.find("name: eelume_table1"), 19, "name: from_env");
  configs.write("custom/robot.yaml", robot);
  const char* old = std::getenv("AIAUV_CONFIG_PATH");
  const std::string saved = old ? old : "";
  ::setenv("AIAUV_CONFIG_PATH", ("/nonexistent:" + configs.path()).c_str(), 1);
  Scenario sc;
  EXPECT_NO_THROW(sc = loadScenario(write(withLine(2, "robot: custom/robot.yaml"))));
  if (old)
    ::setenv("AIAUV_CONFIG_PATH", saved.c_str(), 1);
  else
    ::unsetenv("AIAUV_CONFIG_PATH");
  EXPECT_EQ(sc.robot.name, "from_env");
  EXPECT_EQ(sc.robot_source, configs.file("custom/robot.yaml"));
  EXPECT_EQ(resolveConfigPath("custom/robot.yaml", dir_.path()), "");  // env restored
}

TEST_F(SimScenarioLoader, InlineRobotAndSeparateControllerRobot) {
  const Scenario sc = loadScenario(
      write("robot:\n"
            "  name: tiny\n"
            "  links:\n"
            "    - {name: body, length_m: 1.0, radius_m: 0.1, mass_kg: 31.4}\n"
            "    - {name: arm, parent: body, length_m: 0.5, radius_m: 0.05, mass_kg: 3.9,\n"
            "       joint: {axis: [0, 0, 1]}}\n"
            "  thrusters:\n"
            "    - {link: body, position_m: [0.5, 0, 0], direction: [1, 0, 0]}\n"
            "duration_s: 1\n"
            "initial_state: {joint_angles: [0.3]}\n"));
  EXPECT_EQ(sc.robot.name, "tiny");
  EXPECT_EQ(sc.robot_source, "inline");
  EXPECT_EQ(sc.controller_robot_source, "inline");
  EXPECT_EQ(sc.initial_state.config.joint_angles_rad[0], 0.3);

  const Scenario two = loadScenario(
      write(std::string(kBase) + "controller_robot: robots/eelume_table3.yaml\n", "two.yaml"));
  EXPECT_EQ(two.robot.name, "eelume_table1");
  EXPECT_EQ(two.controller_robot.name, "eelume_table3");
  EXPECT_EQ(two.controller_robot_source, sourcePath("configs/robots/eelume_table3.yaml"));
}

// ---- bad input: file, key path and line ---------------------------------------------------

TEST_F(SimScenarioLoader, UnknownKeysSuggestTheClosestKey) {
  expectError(withLine(3, "duraton_s: 1.5"), "duraton_s", 3,
              "unknown key 'duraton_s'; did you mean 'duration_s'?");
  expectError(withLine(8, "  stepsize: 1.0e-3"), "integrator.stepsize", 8, "unknown key");
  expectError(withLine(8, "  rtoll: 1.0e-3"), "integrator.rtoll", 8, "did you mean 'rtol'?");
  expectError(withLine(14, "  compresion: 4"), "output.compresion", 14,
              "did you mean 'compression'?");
  expectError(withLine(5, "  joint_angle: [0, 0, 0, 0, 0, 0, 0, 0]"), "initial_state.joint_angle",
              5, "did you mean 'joint_angles'?");
  expectError(withLine(11, "    - {time: 0, value: [0, 0, 0, 20, 20, 0, 0]}"),
              "open_loop.thrust_n[0].time", 11, "unknown key 'time'");
  // Nothing close: the allowed keys are listed instead.
  expectError(std::string(kBase) + "zzzzzz: 1\n", "zzzzzz", 15, "allowed keys are");
}

TEST_F(SimScenarioLoader, WrongTypes) {
  expectError(withLine(3, "duration_s: long"), "duration_s", 3, "expected a number, got 'long'");
  expectError(withLine(3, "duration_s: \"1.5\""), "duration_s", 3, "quoted string");
  expectError(withLine(7, "  method: rk5"), "integrator.method", 7, "did you mean 'rk4'?");
  expectError(withLine(14, "  links: maybe"), "output.links", 14, "expected true or false");
  expectError(withLine(14, "  chunk_samples: 1.5"), "output.chunk_samples", 14,
              "expected an integer");
  expectError(std::string(kBase).substr(0, std::string(kBase).find("open_loop:")) +
                  "open_loop: {thrust_n: 5}\n",
              "open_loop.thrust_n", 9, "expected a list");
  expectError(std::string(kBase) + "control_timing: sampled\n", "control_timing", 15,
              "expected a map");
  expectError(withLine(5, "  joint_angles: [0, 0, x, 0, 0, 0, 0, 0]"),
              "initial_state.joint_angles[2]", 5, "expected a number");
}

TEST_F(SimScenarioLoader, WrongVectorLengths) {
  expectError(withLine(5, "  joint_angles: [0, 0, 0, 0, 0, 0, 0]"), "initial_state.joint_angles", 5,
              "expected 8 values (one per joint), got 7");
  expectError(withLine(11, "    - {time_s: 0, value: [0, 0, 0, 20, 20, 0]}"),
              "open_loop.thrust_n[0].value", 11, "expected 7 values (one per thruster)");
  expectError(withLine(11, "    - {time_s: 0, value: 20}"), "open_loop.thrust_n[0].value", 11,
              "expected 7 values (one per thruster), got '20'");
  expectError(withLine(5, "  velocity: [0, 0, 0]"), "initial_state.velocity", 5,
              "expected 14 values (6 + n = 6 + 8: one per component of ζ, the base twist then "
              "the joint rates), got 3");
}

TEST_F(SimScenarioLoader, OutOfRangeValues) {
  expectError(withLine(3, "duration_s: -1"), "duration_s", 3, "must be positive, got -1");
  expectError(withLine(3, "duration_s: 0"), "duration_s", 3, "must be positive");
  expectError(withLine(14, "  compression: 12"), "output.compression", 14,
              "must be in [0, 9], got 12");
  expectError(withLine(14, "  rate_hz: 0"), "output.rate_hz", 14, "must be positive, got 0");
  expectError(withLine(14, "  chunk_samples: 0"), "output.chunk_samples", 14, "must be in");
  expectError(withLine(8, "  step_s: 2"), "integrator.step_s", 8, "must not exceed duration_s");
  expectError(withLine(8, "  step_s: -1.0e-3"), "integrator.step_s", 8, "must be positive");
  expectError(withLine(8, "  max_order: 13"), "integrator.max_order", 8, "must be in [1, 12]");
  expectError(withLine(7, "  method: cvode_bdf\n  max_order: 6"), "integrator.max_order", 8,
              "BDF supports orders 1 to 5");
  expectError(withLine(8, "  min_mean_step_s: -1.0e-6"), "integrator.min_mean_step_s", 8,
              "must not be negative");
  expectError(withLine(8, "  mean_step_window: 0"), "integrator.mean_step_window", 8,
              "must be in [1, 10000000]");
  expectError(std::string(kBase) + "control_timing: {mode: sampled, rate_hz: 0}\n",
              "control_timing.rate_hz", 15, "must be positive");
  expectError(std::string(kBase) + "control_timing: {mode: sometimes}\n", "control_timing.mode", 15,
              "expected one of 'continuous', 'sampled'");
  expectError(withLine(11, "    - {time_s: -1, value: [0, 0, 0, 20, 20, 0, 0]}"),
              "open_loop.thrust_n[0].time_s", 11, "must not be negative");
}

TEST_F(SimScenarioLoader, MissingRequiredKeys) {
  // Reported at the line of the map that should hold the key (the root: line 1).
  expectError(withLine(2, ""), "robot", 1, "missing required key 'robot'");
  expectError(withLine(3, ""), "duration_s", 1, "missing required key 'duration_s'");
  expectError(withLine(11, "    - {value: [0, 0, 0, 20, 20, 0, 0]}"),
              "open_loop.thrust_n[0].time_s", 11, "missing required key 'time_s'");
}

TEST_F(SimScenarioLoader, RobotFileNotFound) {
  expectError(withLine(2, "robot: robots/eelume_table9.yaml"), "robot", 2,
              "robot file 'robots/eelume_table9.yaml' not found");
  expectError(withLine(2, "robot: /nonexistent/robot.yaml"), "robot", 2, "not found");
}

TEST_F(SimScenarioLoader, ScheduleTimesMustIncreaseStrictly) {
  expectError(withLine(12, "    - {time_s: 0, value: [0, 0, 0, 0, 0, 0, 0]}"),
              "open_loop.thrust_n[1].time_s", 12, "times must increase strictly");
}

TEST_F(SimScenarioLoader, OtherStructuralErrors) {
  expectError(std::string(kBase) + "duration_s: 2\n", "duration_s", 15, "duplicate key");
  expectError(withLine(10,
                       "  generalized_force:\n"
                       "    - {time_s: 0, value: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]}\n"
                       "  thrust_n:"),
              "open_loop.generalized_force", 11, "give either generalized_force");
  expectError("- a\n- b\n", "", 1, "a scenario must be a map");
  expectError("name: x\nrobot: [unclosed\n", "", 3, "YAML syntax error");
}

TEST_F(SimScenarioLoader, MissingScenarioFile) {
  const std::string path = dir_.file("nope.yaml");
  try {
    loadScenario(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 0);
  }
}

// ---- --set -----------------------------------------------------------------------------

TEST_F(SimScenarioLoader, SetOverridesNestedKeysAndListElements) {
  const std::string path = write(kBase);
  const Scenario sc =
      loadScenario(path, {parseOverride("integrator.rtol=1e-8"),
                          parseOverride("initial_state.joint_angles[2]=0.5"),
                          parseOverride("open_loop.thrust_n[1].time_s=0.75"),
                          parseOverride("open_loop.thrust_n[0].value=[1, 2, 3, 4, 5, 6, 7]"),
                          parseOverride("duration_s=2")});
  EXPECT_EQ(sc.integrator.cvode.rtol, 1e-8);
  EXPECT_EQ(sc.initial_state.config.joint_angles_rad[2], 0.5);
  EXPECT_EQ(sc.initial_state.config.joint_angles_rad[1], 0.0);
  EXPECT_EQ(sc.open_loop.thrust_n[1].time_s, 0.75);
  EXPECT_EQ(sc.open_loop.thrust_n[0].value[6], 7.0);
  EXPECT_EQ(sc.duration_s, 2.0);
  // The resolved scenario holds the overridden values, and loads to the same scenario.
  EXPECT_NE(sc.resolved_yaml.find("rtol: 1e-8"), std::string::npos) << sc.resolved_yaml;
  EXPECT_NE(sc.resolved_yaml.find("[0, 0, 0.5, 0, 0, 0, 0, 0]"), std::string::npos)
      << sc.resolved_yaml;
  EXPECT_NE(sc.resolved_yaml.find("duration_s: 2"), std::string::npos) << sc.resolved_yaml;
  const Scenario again = loadScenario(write(sc.resolved_yaml, "resolved.yaml"));
  EXPECT_EQ(again.integrator.cvode.rtol, 1e-8);
  EXPECT_EQ(again.initial_state.config.joint_angles_rad, sc.initial_state.config.joint_angles_rad);
  EXPECT_EQ(again.open_loop.thrust_n[1].time_s, 0.75);
  EXPECT_EQ(again.duration_s, 2.0);
  // The file itself is unchanged.
  EXPECT_EQ(readTextFile(path), kBase);
}

TEST_F(SimScenarioLoader, SetCreatesAbsentOptionalKeys) {
  const std::string path = write("robot: robots/eelume_table1.yaml\nduration_s: 1\n");
  const Scenario sc = loadScenario(
      path, {parseOverride("output.rate_hz=7"), parseOverride("integrator.method=cvode_bdf"),
             parseOverride("name=swept")});
  EXPECT_EQ(sc.output.rate_hz, 7.0);
  EXPECT_EQ(sc.integrator.method, "cvode_bdf");
  EXPECT_EQ(sc.name, "swept");
  EXPECT_EQ(sc.output.path, "swept.h5");
  EXPECT_NE(sc.resolved_yaml.find("rate_hz: 7"), std::string::npos) << sc.resolved_yaml;
}

TEST_F(SimScenarioLoader, LaterSetWins) {
  const Scenario sc =
      loadScenario(write(kBase), {parseOverride("duration_s=2"), parseOverride("duration_s=3")});
  EXPECT_EQ(sc.duration_s, 3.0);
}

TEST_F(SimScenarioLoader, SetRejectsUnknownKeysNamingTheOverride) {
  const std::string message = expectError(kBase, "integrator.rtoll", 0, "did you mean 'rtol'?",
                                          {parseOverride("integrator.rtoll=1e-8")});
  EXPECT_NE(message.find("--set integrator.rtoll=1e-8"), std::string::npos) << message;
  const std::string top =
      expectError(kBase, "duraton_s", 0, "unknown key", {parseOverride("duraton_s=2")});
  EXPECT_NE(top.find("--set duraton_s=2"), std::string::npos) << top;
}

TEST_F(SimScenarioLoader, SetValuesGetTheFileChecks) {
  const std::string m1 =
      expectError(kBase, "duration_s", 0, "must be positive", {parseOverride("duration_s=-1")});
  EXPECT_NE(m1.find("--set duration_s=-1"), std::string::npos) << m1;
  expectError(kBase, "output.compression", 0, "must be in [0, 9]",
              {parseOverride("output.compression=12")});
  expectError(kBase, "initial_state.joint_angles", 0, "expected 8 values (one per joint), got 7",
              {parseOverride("initial_state.joint_angles=[0, 0, 0, 0, 0, 0, 0]")});
  expectError(kBase, "duration_s", 0, "expected a number", {parseOverride("duration_s=abc")});
}

/// Expects an InputError from `f` whose file is "--set".
void expectSetError(const std::function<void()>& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no InputError (expected one mentioning '" << fragment << "')";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "--set") << e.what();
    EXPECT_EQ(e.line(), 0) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST_F(SimScenarioLoader, SetRejectsOutOfRangeListIndices) {
  const std::string path = write(kBase);
  expectSetError([&] { loadScenario(path, {parseOverride("initial_state.joint_angles[8]=1")}); },
                 "list index 8 is out of range (the list has 8 elements)");
  expectSetError([&] { loadScenario(path, {parseOverride("open_loop.thrust_n[2].time_s=1")}); },
                 "out of range");
  expectSetError([&] { loadScenario(path, {parseOverride("duration_s[0]=1")}); }, "not a list");
  expectSetError([&] { loadScenario(path, {parseOverride("name.first=1")}); }, "not a map");
  expectSetError([&] { loadScenario(path, {parseOverride("duration_s=[1")}); },
                 "cannot parse value");
}

TEST_F(SimScenarioLoader, SetRejectsMalformedArguments) {
  for (const char* bad : {"duration_s", "=1", "", ".a=1", "a..b=1", "a.=1", "a[=1", "a[x]=1",
                          "a[-1]=1", "a[]=1", "a[1]b=1", "a[1].=1", "a[99999999999999999999]=1"}) {
    SCOPED_TRACE(bad);
    expectSetError([&] { parseOverride(bad); }, "");
  }
  // The value may contain '=' and be empty or a YAML list.
  EXPECT_EQ(parseOverride("description=a=b").value, "a=b");
  EXPECT_EQ(parseOverride("description=").value, "");
  const ScenarioOverride o = parseOverride("initial_state.joint_angles[3]=[1, 2]");
  EXPECT_EQ(o.key_path, "initial_state.joint_angles[3]");
  EXPECT_EQ(o.value, "[1, 2]");
}

}  // namespace
}  // namespace aiauv::test
