// `aiauv-sim inspect`: the --json contract scripts rely on (keys, shapes, values equal to the
// library's), the text form, and the exit code and message for bad robot and state files.
#include <gtest/gtest.h>

#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/app/exit_codes.hpp"
#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"
#include "aiauv/io/input_error.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/io/state_loader.hpp"
#include "aiauv/kinematic_control/task.hpp"
#include "aiauv/math/rotation.hpp"
#include "support/mini_json.hpp"
#include "support/sim_support.hpp"
#include "support/text_support.hpp"

#include <map>
#include <sstream>

namespace aiauv::test {
namespace {

const std::string kRobot = sourcePath("configs/robots/eelume_table1.yaml");
const std::string kBent = sourcePath("configs/states/bent_moving.yaml");
const std::string kStraight = sourcePath("configs/states/straight_rest.yaml");

bool contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

double relErr(const MatX& a, const MatX& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

TEST(CliInspect, JsonMatchesTheLibraryForABentMovingState) {
  TempDir dir;
  const CliResult r = runCli({"inspect", kRobot, "--state", kBent, "--json"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const JsonValue j = parseJson(r.output);

  const RobotModel model = loadRobotModel(kRobot);
  const PlantState state = loadPlantState(kBent, model);
  DynamicsWorkspace ws(model);
  updateKinematics(model, ws, state.config);
  updateVelocities(model, ws, state.zeta);
  computeMassMatrix(model, ws);
  computeBiasForce(model, ws);
  computeDragForce(model, ws);
  computeRestoringForce(model, ws);
  computeActuationMatrix(model, ws);

  const MatX M = j["M"].asMatrix();
  ASSERT_EQ(M.rows(), 14);
  ASSERT_EQ(M.cols(), 14);
  EXPECT_LT(relErr(M, ws.mass_matrix), 1e-15);
  EXPECT_LT(relErr(j["bias"].asVector(), ws.bias_force), 1e-15);
  EXPECT_LT(relErr(j["drag"].asVector(), ws.drag_force), 1e-15);
  EXPECT_LT(relErr(j["restoring"].asVector(), ws.restoring_force), 1e-15);
  const MatX B = j["B"].asMatrix();
  ASSERT_EQ(B.rows(), 14);
  ASSERT_EQ(B.cols(), 15);
  EXPECT_LT(relErr(B, ws.actuation_matrix), 1e-15);
  EXPECT_EQ(static_cast<int>(j["rank_T"].number), 6);  // bent: roll is actuated
  ASSERT_EQ(j["links"].array.size(), 9u);
  for (int i = 0; i < 9; ++i) {
    const JsonValue& link = j["links"][static_cast<size_t>(i)];
    EXPECT_LT(relErr(link["position"].asVector(), ws.T_world_link[i].p), 1e-15) << i;
    const MatX R = link["rotation"].asMatrix();
    ASSERT_EQ(R.rows(), 3);
    EXPECT_LT(relErr(R, ws.T_world_link[i].R), 1e-15) << i;
  }
}

TEST(CliInspect, StraightRobotHasRankFiveAndNoRestoringForce) {
  TempDir dir;
  const CliResult r = runCli({"inspect", kRobot, "--state", kStraight, "--json"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const JsonValue j = parseJson(r.output);
  EXPECT_EQ(static_cast<int>(j["rank_T"].number), 5);
  EXPECT_EQ(j["restoring"].asVector().norm(), 0.0);
  // At rest there is no bias or drag either.
  EXPECT_EQ(j["bias"].asVector().norm(), 0.0);
  EXPECT_EQ(j["drag"].asVector().norm(), 0.0);
  // The links lie along +x, end to end (Table 1 lengths).
  const double lengths[9] = {0.62, 0.10, 0.59, 0.10, 0.80, 0.10, 0.59, 0.10, 0.37};
  double x = 0.0;
  for (size_t i = 0; i < 9; ++i) {
    EXPECT_NEAR(j["links"][i]["position"].asVector()[0], x, 1e-12) << i;
    x += lengths[i];
  }
}

/// The rows of the text form's link-pose table: name, x y z [m], roll pitch yaw [deg], [rad].
std::map<std::string, std::vector<double>> printedPoses(const std::string& text) {
  std::map<std::string, std::vector<double>> poses;
  bool in_table = false;
  for (const std::string& line : splitLines(text)) {
    if (line.rfind("link poses", 0) == 0) {
      in_table = true;
      continue;
    }
    if (!in_table || line.find("x [m]") != std::string::npos) continue;
    if (line.empty()) break;
    std::istringstream in(line);
    std::string name;
    in >> name;
    std::vector<double> v(9);
    for (double& x : v)
      in >> x;
    if (in) poses[name] = v;
  }
  return poses;
}

/// Checks the printed poses against the forward kinematics at `state`, to the printed digits.
void expectPosesOfForwardKinematics(const std::string& text, const RobotModel& model,
                                    const PlantState& state) {
  DynamicsWorkspace ws(model);
  updateKinematics(model, ws, state.config);
  const auto poses = printedPoses(text);
  ASSERT_EQ(poses.size(), static_cast<size_t>(model.numLinks())) << text;
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  for (int i = 0; i < model.numLinks(); ++i) {
    const std::string& name = model.link(i).name;
    ASSERT_EQ(poses.count(name), 1u) << name;
    const std::vector<double>& p = poses.at(name);
    const Vec3 e = eulerZYXFromRotation(ws.T_world_link[i].R);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(p[a], ws.T_world_link[i].p[a], 0.6e-4) << name << " position " << a;
      EXPECT_NEAR(p[3 + a], e[a] * kDeg, 0.6e-3) << name << " degrees " << a;
      EXPECT_NEAR(p[6 + a], e[a], 0.6e-5) << name << " radians " << a;
    }
  }
}

// Without --state a robot is inspected at its rest pose (PlantState::zero: straight, at the
// origin, at rest), and the printed poses are the forward kinematics, in degrees and radians.
TEST(CliInspect, DefaultStateIsTheRestPoseAndPosesAreTheForwardKinematics) {
  TempDir dir;
  const RobotModel model = loadRobotModel(kRobot);
  const CliResult json = runCli({"inspect", kRobot, "--json"}, dir.path());
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const JsonValue j = parseJson(json.output);
  EXPECT_EQ(j["state"].string, "the rest pose");
  DynamicsWorkspace ws(model);
  updateKinematics(model, ws, PlantState::zero(model).config);
  for (int i = 0; i < model.numLinks(); ++i) {
    EXPECT_EQ(j["links"][static_cast<size_t>(i)]["position"].asVector(), ws.T_world_link[i].p) << i;
    EXPECT_EQ(j["links"][static_cast<size_t>(i)]["rotation"].asMatrix(), ws.T_world_link[i].R) << i;
  }
  EXPECT_EQ(static_cast<int>(j["rank_T"].number), 5);
  ASSERT_EQ(j["unactuated"].array.size(), 1u);
  EXPECT_EQ(j["unactuated"][0].string, "roll");

  const CliResult rest = runCli({"inspect", kRobot}, dir.path());
  ASSERT_EQ(rest.exit_code, 0) << rest.output;
  EXPECT_TRUE(contains(rest.output, "state: the rest pose")) << rest.output;
  EXPECT_TRUE(contains(rest.output, "rank T = 5 of 6: roll cannot be actuated")) << rest.output;
  expectPosesOfForwardKinematics(rest.output, model, PlantState::zero(model));
  // A bent, rolled state: every angle non-zero somewhere.
  const std::string rolled = sourcePath("configs/states/bent_rolled.yaml");
  const CliResult bent = runCli({"inspect", kRobot, "--state", rolled}, dir.path());
  ASSERT_EQ(bent.exit_code, 0) << bent.output;
  expectPosesOfForwardKinematics(bent.output, model, loadPlantState(rolled, model));
}

// A relative path is found as `run` finds a scenario's references: from a directory outside
// the repository, in the build's configs/ (announced on stderr).
TEST(CliInspect, FindsARobotAsRunFindsReferences) {
  TempDir dir;
  const CliResult r = runCli({"inspect", "robots/eelume_table1.yaml"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output,
                       "note: 'robots/eelume_table1.yaml' found in the configs/ "
                       "directory of the build's source tree: " +
                           kRobot))
      << r.output;
  EXPECT_TRUE(contains(r.output, "robot eelume_table1: 9 links")) << r.output;
  const CliResult s =
      runCli({"inspect", kRobot, "--state", "states/bent_moving.yaml", "--json"}, dir.path());
  ASSERT_EQ(s.exit_code, 0) << s.output;  // a note first, then the JSON
  EXPECT_TRUE(contains(s.output, "\"state\":\"states/bent_moving.yaml\"")) << s.output;
}

// A scenario: the plant at its initial state, and every task's value there as the controller
// computes it (its own robot), with the set-point at t = 0 beside it.
TEST(CliInspect, ScenarioGivesEachTaskValueAtTheInitialState) {
  TempDir dir;
  const std::string path = sourcePath("scenarios/paper/fig7_smc_table3.yaml");
  const CliResult r = runCli({"inspect", path, "--json"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const JsonValue j = parseJson(r.output);
  EXPECT_EQ(j["state"].string, "the scenario's initial state");
  const Scenario sc = loadScenario(path);
  ASSERT_TRUE(sc.kinematic_control.has_value());
  const RobotModel controller(sc.controller_robot);
  DynamicsWorkspace ws(controller);
  updateKinematics(controller, ws, sc.initial_state.config);
  const auto& tasks = sc.kinematic_control->tasks;
  ASSERT_EQ(j["tasks"].array.size(), tasks.size());
  for (size_t i = 0; i < tasks.size(); ++i) {
    const Task task(controller, tasks[i]);
    VecX value = VecX::Zero(task.dimension());
    task.value(ws, sc.initial_state.config, value);
    const JsonValue& t = j["tasks"][i];
    EXPECT_EQ(t["name"].string, task.name());
    EXPECT_EQ(t["value"].asVector(), value) << task.name();
    ASSERT_EQ(t["components"].array.size(), static_cast<size_t>(task.dimension()));
    EXPECT_EQ(t["components"][0].string, task.componentName(0));
    VecX sp = VecX::Zero(task.dimension());
    sc.kinematic_control->setpoints[i].setpoint.evaluate(0.0, sp);
    EXPECT_EQ(t["setpoint"].asVector(), sp) << task.name();
  }
  // The plant is the Table 3 robot, the tasks' values are the Table 1 model's.
  EXPECT_EQ(j["robot"].string, sc.robot.name);
  const CliResult text = runCli({"inspect", path}, dir.path());
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_TRUE(contains(text.output, "tasks at this state")) << text.output;
  EXPECT_TRUE(contains(text.output, "centre_pose (link_pose, link")) << text.output;
}

TEST(CliInspect, TextOutputNamesEveryTerm) {
  TempDir dir;
  const CliResult r = runCli({"inspect", kRobot, "--state", kBent}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* part : {"mass matrix M", "bias C(q,zeta) zeta", "drag D(q,zeta) zeta",
                           "restoring g(q,R)", "actuation matrix B", "rank T = 6", "link9"})
    EXPECT_NE(r.output.find(part), std::string::npos) << part << "\n" << r.output;
}

struct BadRobot {
  const char* name;
  const char* yaml;
  const char* expected;  ///< "robot.yaml:<line>: <key>" prefix of the message
};

// A two-link robot with one thruster, broken in one way each.
const BadRobot kBadRobots[] = {
    {"MissingKey", R"(name: r
links:
  - name: a
    length_m: 1
    radius_m: 0.1
)",
     "robot.yaml:3: links[0].mass_kg"},
    {"UnknownKey", R"(name: r
links:
  - name: a
    length_m: 1
    radius_m: 0.1
    mas_kg: 3
)",
     "robot.yaml:6: links[0].mas_kg"},
    {"WrongVectorLength", R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 3, cg_m: [0.5, 0]}
)",
     "robot.yaml:3: links[0].cg_m"},
    {"NonPositiveMass", R"(name: r
links:
  - name: a
    length_m: 1
    radius_m: 0.1
    mass_kg: -3
)",
     "robot.yaml:6: links[0].mass_kg"},
    {"ParentLoop", R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 3}
  - {name: b, parent: c, length_m: 1, radius_m: 0.1, mass_kg: 3, joint: {axis: [0, 0, 1]}}
  - {name: c, parent: b, length_m: 1, radius_m: 0.1, mass_kg: 3, joint: {axis: [0, 0, 1]}}
)",
     "robot.yaml:4: links[1].parent"},
    {"ThrusterOnUnknownLink", R"(name: r
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 3}
thrusters:
  - {name: t, link: nope, position_m: [0, 0, 0], direction: [1, 0, 0]}
)",
     "robot.yaml:5: thrusters[0].link"},
};

class CliInspectBadRobot : public ::testing::TestWithParam<BadRobot> {};

TEST_P(CliInspectBadRobot, ExitsWithInvalidInputAndLocatesTheProblem) {
  TempDir dir;
  dir.write("robot.yaml", GetParam().yaml);
  dir.write("state.yaml", "position: [0, 0, 0]\n");
  const CliResult r = runCli({"inspect", "robot.yaml", "--state", "state.yaml"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
  EXPECT_NE(r.output.find(std::string("error: ") + GetParam().expected), std::string::npos)
      << r.output;
}

INSTANTIATE_TEST_SUITE_P(Cases, CliInspectBadRobot, ::testing::ValuesIn(kBadRobots),
                         [](const ::testing::TestParamInfo<BadRobot>& p) { return p.param.name; });

TEST(CliInspect, BadStateAndUsageErrors) {
  TempDir dir;
  dir.write("state.yaml", "joint_angles: [0, 0, 0]\n");
  CliResult r = runCli({"inspect", kRobot, "--state", "state.yaml"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
  EXPECT_NE(r.output.find("state.yaml:1: joint_angles"), std::string::npos) << r.output;

  r = runCli({"inspect", kRobot, "--state", "missing.yaml"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
  EXPECT_NE(r.output.find("missing.yaml"), std::string::npos) << r.output;

  r = runCli({"inspect", kStraight}, dir.path());  // a state file is not inspected alone
  EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
  EXPECT_NE(r.output.find("give the state with --state"), std::string::npos) << r.output;
  r = runCli({"inspect", kRobot, "--set", "duration_s=1"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
  r = runCli({"inspect", "robots/no_such_robot.yaml"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
  EXPECT_NE(
      r.output.find("robots/no_such_robot.yaml: robot or scenario file not found (searched: "),
      std::string::npos)
      << r.output;
  r = runCli({"no-such-command"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kUsage) << r.output;
}

// The plausibility ranges (docs/robot-format.md) exist so that a typo is an error at its key
// rather than a non-finite result; inspect's own non-finite check is the last line of defence.
// With every parameter and state component at its limit the terms must still be finite: if a
// range were widened past what double arithmetic carries, this test fails (inspect then exits 3
// naming the non-finite term).
TEST(CliInspect, EveryValueAtItsPlausibilityLimitStillGivesFiniteTerms) {
  TempDir dir;
  dir.write("robot.yaml", R"(name: extreme
fluid: {density_kg_m3: 2e4, gravity_m_s2: 100, current_m_s: [100, -100, 100]}
hydrodynamics:
  added_mass_coefficient: 1e3
  added_mass_ratio_surge: 1e3
  drag_surge: 1e3
  drag_roll: 1e3
  drag_crossflow: 1e3
  drag_linear_crossflow: 1e3
  linear_drag_surge: 1e3
  linear_drag_roll: 1e3
crossflow: {points: 10000}
links:
  - {name: a, length_m: 1e3, radius_m: 100, mass_kg: 1e7, cg_m: [1e3, 1e3, 1e3]}
  - {name: b, parent: a, length_m: 1e3, radius_m: 100, mass_kg: 1e7, joint: {axis: [0, 0, 1e6]}}
thrusters:
  - {name: t, link: a, position_m: [1e3, 1e3, 1e3], direction: [1e6, 0, 0], max_thrust_n: 1e9}
)");
  dir.write("state.yaml", R"(position: [1e6, -1e6, 1e6]
euler: [6.28, -6.28, 6.28]
joint_angles: [6.28]
velocity: [1e3, -1e3, 1e3, -1e3, 1e3, -1e3, 1e3]
)");
  const CliResult r = runCli({"inspect", "robot.yaml", "--state", "state.yaml", "--json"},
                             dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const JsonValue j = parseJson(r.output);
  for (const char* key : {"M", "bias", "drag", "restoring", "B"}) EXPECT_TRUE(j.has(key)) << key;
  EXPECT_EQ(r.output.find("nan"), std::string::npos) << r.output.substr(0, 400);
  EXPECT_EQ(r.output.find("inf"), std::string::npos) << r.output.substr(0, 400);
  EXPECT_EQ(r.output.find("null"), std::string::npos) << r.output.substr(0, 400);

  // ... and these are the limits: one step beyond is refused at its key.
  dir.write("fast.yaml", "velocity: [1001, 0, 0, 0, 0, 0, 0]\n");
  const CliResult fast = runCli({"inspect", "robot.yaml", "--state", "fast.yaml"}, dir.path());
  EXPECT_EQ(fast.exit_code, exit_code::kInvalidInput) << fast.output;
  EXPECT_NE(fast.output.find("fast.yaml:1: velocity"), std::string::npos) << fast.output;
  std::string heavy = readTextFile(dir.file("robot.yaml"));
  heavy.replace(heavy.find("gravity_m_s2: 100"), 17, "gravity_m_s2: 101");
  dir.write("heavy.yaml", heavy);
  const CliResult g = runCli({"inspect", "heavy.yaml", "--state", "state.yaml"}, dir.path());
  EXPECT_EQ(g.exit_code, exit_code::kInvalidInput) << g.output;
  EXPECT_NE(g.output.find("heavy.yaml:2: fluid.gravity_m_s2"), std::string::npos) << g.output;
}

}  // namespace
}  // namespace aiauv::test
