// `aiauv-sim inspect`: the --json contract scripts rely on (keys, shapes, values equal to the
// library's), the text form, and the exit code and message for bad robot and state files.
#include <gtest/gtest.h>

#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"
#include "aiauv/app/exit_codes.hpp"
#include "aiauv/io/input_error.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/io/state_loader.hpp"
#include "support/mini_json.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

const std::string kRobot = sourcePath("configs/robots/eelume_table1.yaml");
const std::string kBent = sourcePath("configs/states/bent_moving.yaml");
const std::string kStraight = sourcePath("configs/states/straight_rest.yaml");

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

  r = runCli({"inspect", kRobot}, dir.path());  // --state is required
  EXPECT_EQ(r.exit_code, exit_code::kUsage) << r.output;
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
