// Restoring moments (CB above CG): the default inertia of a link with an offset CG against the
// parallel-axis theorem, the restoring wrench of a rolled robot against m g d sin(phi), what the
// controller assumes about g (restoring_compensation), and the feasibility diagnostics
// (thrusts through the exact T+, sigma_min of T).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <cmath>
#include <random>

#include "aiauv/actuation/allocation.hpp"
#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/control/dynamic_control.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/io/input_error.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/math/rotation.hpp"
#include "aiauv/model/link_physics.hpp"
#include "support/mini_json.hpp"
#include "support/sim_support.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

/// Rotational inertia of a uniform solid cylinder (axis x) about its own centroid.
Mat3 cylinderInertiaAboutCentroid(double m, double l, double r) {
  return m * Vec3(r * r / 2.0, r * r / 4.0 + l * l / 12.0, r * r / 4.0 + l * l / 12.0).asDiagonal();
}

TEST(RestoringInertia, OffsetCgMovesTheWholeCylinderByTheParallelAxisTheorem) {
  const double m = 12.0, l = 0.6, r = 0.09;
  const Vec3 c(0.31, 0.012, -0.04);
  const Mat6 M = solidCylinderInertia(m, l, r, c);
  // Mass and first moment: m I and m S(c).
  EXPECT_TRUE((M.topLeftCorner<3, 3>().isApprox(m * Mat3::Identity(), 1e-15)));
  EXPECT_TRUE((M.bottomLeftCorner<3, 3>().isApprox(m * skew(c), 1e-15)));
  // Rotational block about the origin = about the CG + m (|c|^2 I - c c^T).
  const Mat3 I_origin = M.bottomRightCorner<3, 3>();
  const Mat3 I_cg = I_origin - m * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
  EXPECT_TRUE(I_cg.isApprox(cylinderInertiaAboutCentroid(m, l, r), 1e-13));
  // Roll inertia about the link axis: m r^2/2 about the CG plus m (c_y^2 + c_z^2).
  EXPECT_NEAR(I_origin(0, 0), m * r * r / 2.0 + m * (c.y() * c.y() + c.z() * c.z()), 1e-14);
  // Positive definite (the old default, cylinder block about the origin with only the first
  // moment moved, is not for this offset).
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat6>(M).eigenvalues().minCoeff(), 0.0);
  Mat6 old_default = solidCylinderInertia(m, l, r);
  old_default.topRightCorner<3, 3>() = -m * skew(c);
  old_default.bottomLeftCorner<3, 3>() = m * skew(c);
  EXPECT_LT(Eigen::SelfAdjointEigenSolver<Mat6>(old_default).eigenvalues().minCoeff(), 0.0);
  // The centred cylinder is the closed form about the end, bit for bit.
  EXPECT_EQ(solidCylinderInertia(m, l, r, Vec3(l / 2.0, 0.0, 0.0)), solidCylinderInertia(m, l, r));
}

TEST(RestoringInertia, SeparationLowersTheCgBelowTheCbInEveryLink) {
  RobotDescription d = eelumeTable1();
  d.restoring.cb_above_cg_m = 0.03;
  d.links[4].cb_above_cg_m = 0.05;  // a per-link override
  d.links[2].cb_m = Vec3(d.links[2].length_m / 2.0, 0.0, 0.01);
  const RobotModel model(d);
  for (int i = 0; i < model.numLinks(); ++i) {
    const LinkModel& l = model.link(i);
    SCOPED_TRACE(l.name);
    const double sep = i == 4 ? 0.05 : 0.03;
    EXPECT_DOUBLE_EQ(l.cb_above_cg_m, sep);
    EXPECT_EQ(l.cg_m, l.cb_m - Vec3(0.0, 0.0, sep));
    EXPECT_EQ(l.rigid_body_inertia, solidCylinderInertia(l.mass_kg, l.length_m, l.radius_m, l.cg_m));
  }
  EXPECT_EQ(model.link(2).cb_m.z(), 0.01);
}

TEST(RestoringInertia, LoaderNamesTheKeyOfABadSeparation) {
  const std::string robot = R"(name: r
restoring: {cb_above_cg_m: 0.02}
links:
  - {name: a, length_m: 1.0, radius_m: 0.1, mass_kg: 10}
  - name: b
    parent: a
    length_m: 0.5
    radius_m: 0.1
    mass_kg: 5
    cb_above_cg_m: 0.12
    joint: {axis: [0, 0, 1]}
)";
  try {
    parseRobotDescription(robot, "robot.yaml");
    FAIL() << "a separation beyond the radius was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.keyPath(), "links[1].cb_above_cg_m");
    EXPECT_EQ(e.line(), 10);
    EXPECT_NE(std::string(e.what()).find("radius"), std::string::npos) << e.what();
  }
  std::string both = robot;
  both.replace(both.find("cb_above_cg_m: 0.12"), 19, "cb_above_cg_m: 0.01\n    cg_m: [0.25, 0, 0]");
  try {
    parseRobotDescription(both, "robot.yaml");
    FAIL() << "cg_m and cb_above_cg_m together were accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.keyPath(), "links[1].cb_above_cg_m");
    EXPECT_NE(std::string(e.what()).find("not both"), std::string::npos) << e.what();
  }
  std::string robot_wide = robot;
  robot_wide.replace(robot_wide.find("cb_above_cg_m: 0.02"), 19, "cb_above_cg_m: 0.2");
  robot_wide.replace(robot_wide.find("    cb_above_cg_m: 0.12\n"), 24, "");
  try {
    parseRobotDescription(robot_wide, "robot.yaml");
    FAIL() << "a robot-wide separation beyond the radius was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.keyPath(), "restoring.cb_above_cg_m");
    EXPECT_EQ(e.line(), 2);
  }
  // A programmatic description gets the key path from the model.
  RobotDescription d = eelumeTable1();
  d.links[4].cb_above_cg_m = 0.5;
  try {
    RobotModel model(d);
    FAIL() << "accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.keyPath(), "links[4].cb_above_cg_m");
  }
}

TEST(RestoringInertia, IndefiniteRigidBodyInertiaIsRejectedWithItsKey) {
  RobotDescription d = eelumeTable1();
  // The old default for a 4 cm CG offset on link 5: first moment moved, rotational block not.
  LinkDescription& l = d.links[4];
  const Vec3 c(l.length_m / 2.0, 0.0, -0.04);
  Mat6 M = solidCylinderInertia(l.mass_kg, l.length_m, l.radius_m);
  M.topRightCorner<3, 3>() = -l.mass_kg * skew(c);
  M.bottomLeftCorner<3, 3>() = l.mass_kg * skew(c);
  l.rigid_body_inertia = M;
  try {
    RobotModel model(d);
    FAIL() << "an indefinite M_RB was accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.keyPath(), "links[4].rigid_body_inertia");
    EXPECT_NE(std::string(e.what()).find("M_RB must be positive definite"), std::string::npos);
  }
  // The same offset as cg_m gets the consistent default and is accepted.
  d.links[4].rigid_body_inertia.reset();
  d.links[4].cg_m = c;
  EXPECT_NO_THROW(RobotModel{d});
}

TEST(RestoringForce, RolledStraightRobotFeelsSumOfMgdSinPhi) {
  for (const double sep : {0.0, 0.02, 0.06}) {
    RobotDescription d = eelumeTable1();
    d.restoring.cb_above_cg_m = sep;
    const RobotModel model(d);
    DynamicsWorkspace ws(model);
    PlantState x = PlantState::zero(model);
    const double phi = 0.2;
    x.config.q_world_base = Quat(rotationFromEulerZYX(Vec3(phi, 0.0, 0.0)));
    updateKinematics(model, ws, x.config);
    computeRestoringForce(model, ws);
    double mass = 0.0;
    for (int i = 0; i < model.numLinks(); ++i)
      mass += model.link(i).mass_kg;
    VecX expected = VecX::Zero(model.numVelocities());
    expected[3] = mass * model.fluid().gravity_m_s2 * sep * std::sin(phi);
    SCOPED_TRACE(sep);
    EXPECT_LT((ws.restoring_force - expected).cwiseAbs().maxCoeff(), 1e-12)
        << ws.restoring_force.transpose();
  }
}

// ---- what the controller assumes about g -----------------------------------------------------

std::string controllerScenario(const std::string& law_and_gains, const std::string& compensation,
                               const std::string& allocation) {
  return R"(name: restoring_assumption
robot: {name: r, restoring: {cb_above_cg_m: 0.04}, links: [{name: a, length_m: 1.0, radius_m: 0.1, mass_kg: 31.4}], thrusters: [{link: a, position_m: [0, 0, 0], direction: [1, 0, 0]}, {link: a, position_m: [0.2, 0, 0], direction: [0, 1, 0]}, {link: a, position_m: [0.8, 0, 0], direction: [0, 1, 0]}, {link: a, position_m: [0.2, 0, 0], direction: [0, 0, 1]}, {link: a, position_m: [0.8, 0, 0], direction: [0, 0, 1]}, {link: a, position_m: [0.5, 0.1, 0], direction: [0, 0, 1]}]}
duration_s: 1
initial_state: {position: [0, 0, 0], euler: [0.3, -0.2, 0.1], velocity: [0.1, 0, 0, 0.05, 0, 0]}
kinematic_control:
  tasks:
    - {name: pose, type: link_pose, link: a, gain: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5], priority: 1, setpoints: [{time_s: 0, value: [0, 0, 0, 0, 0, 0]}]}
controller:
  )" + law_and_gains +
         compensation + "\n  allocation: {mode: " + allocation + "}\n";
}

/// The commanded tau of the scenario's controller at t = 0 in its initial state.
VecX commandedTau(const std::string& yaml) {
  TempDir dir;
  const Scenario sc = loadScenario(dir.write("s.yaml", yaml));
  const RobotModel model(sc.controller_robot);
  DynamicControl control(model, *sc.kinematic_control, sc.dynamic_control);
  VecX xc = VecX::Zero(control.numStates()), xc_dot = xc;
  control.initialState(0.0, sc.initial_state, xc);
  ActuatorCommand cmd;
  cmd.u = VecX::Zero(model.numThrusters() + model.numJoints());
  cmd.tau = VecX::Zero(model.numVelocities());
  control.evaluate(0.0, sc.initial_state, xc, cmd, xc_dot);
  return cmd.tau;
}

VecX restoringAtStart(const std::string& yaml) {
  TempDir dir;
  const Scenario sc = loadScenario(dir.write("s.yaml", yaml));
  const RobotModel model(sc.controller_robot);
  DynamicsWorkspace ws(model);
  updateKinematics(model, ws, sc.initial_state.config);
  computeRestoringForce(model, ws);
  return ws.restoring_force;
}

TEST(RestoringAssumption, ModelNoneAndScaledGiveTheDocumentedTorques) {
  const std::string smc = "type: smc\n  gains: {k: 5, k_d: 3, phi: 0.07}\n";
  const std::string gsta =
      "type: gsta\n  gains: {beta: 8, epsilon: 1.0e-5, lambda: 0.1, gamma1: 1, omega1: 1, "
      "alpha_m: 0.005, k1_0: 0.4}\n";
  const std::string pid = "type: pid\n  gains: {k_p: 25, k_i: 1, k_d: 8}\n";
  const std::string fl = "type: feedback_linearisation\n  gains: {k_p: 10}\n";
  const VecX g = restoringAtStart(controllerScenario(smc, "", "ideal"));
  ASSERT_GT(g.norm(), 1.0) << "the test needs a state with restoring moments";
  struct Law {
    std::string text;
    bool g_by_default;  ///< eqs. 20 and 37 contain g_hat; eqs. 27 and 36 do not
  };
  for (const Law& law : {Law{smc, true}, Law{gsta, false}, Law{pid, false}, Law{fl, true}}) {
    SCOPED_TRACE(law.text);
    const auto tau = [&](const std::string& setting) {
      return commandedTau(controllerScenario(
          law.text, setting.empty() ? "" : "  restoring_compensation: " + setting + "\n", "ideal"));
    };
    const VecX none = tau("none"), model = tau("model"), half = tau("0.5"), dflt = tau("");
    EXPECT_LT((model - none - g).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + g.norm()));
    EXPECT_LT((half - none - 0.5 * g).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + g.norm()));
    EXPECT_EQ(dflt, law.g_by_default ? model : none);
  }
}

TEST(RestoringAssumption, BadSettingIsRejectedWithItsKey) {
  const std::string yaml = controllerScenario("type: smc\n  gains: {k: 5, k_d: 3, phi: 0.07}\n",
                                              "  restoring_compensation: sometimes\n", "damped");
  TempDir dir;
  try {
    loadScenario(dir.write("s.yaml", yaml));
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.keyPath(), "controller.restoring_compensation");
    EXPECT_NE(std::string(e.what()).find("'model', 'none'"), std::string::npos) << e.what();
  }
}

// ---- feasibility: thrusts through the exact T+ ---------------------------------------------------

TEST(Feasibility, RequiredThrustsAreTheExactPseudoInverseAndSigmaMinTheSvds) {
  const RobotModel model(eelumeTable1());
  DynamicsWorkspace ws(model);
  std::mt19937 rng(7);
  const int k = model.numThrusters();
  for (int trial = 0; trial < 20; ++trial) {
    const Configuration c = randomConfiguration(model, rng);
    updateKinematics(model, ws, c);
    computeActuationMatrix(model, ws);
    const MatX T = ws.actuation_matrix.topLeftCorner(6, k);
    const Vec6 tau_b = randomVector(rng, 6, 20.0);
    VecX f;
    const double sigma = requiredThrusts(ws, k, tau_b, f);
    // Independent: T+ = T^T (T T^T)^-1 for a full-row-rank T, by a complete orthogonal
    // decomposition, and sigma_min from the eigenvalues of T T^T.
    const MatX pinv = T.completeOrthogonalDecomposition().pseudoInverse();
    EXPECT_LT((f - pinv * tau_b).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + f.norm()));
    const Eigen::SelfAdjointEigenSolver<Mat6> eig(Mat6(T * T.transpose()));
    EXPECT_NEAR(sigma, std::sqrt(eig.eigenvalues()[0]), 1e-10);
    if (sigma > 1e-3) {
      EXPECT_LT((T * f - tau_b).norm(), 1e-9 * tau_b.norm());
    }
  }
  // The straight robot cannot roll: rank T = 5, sigma_min = 0, and the required thrusts are
  // the minimum-norm least-squares solution (no roll moment, the rest met exactly).
  updateKinematics(model, ws, PlantState::zero(model).config);
  computeActuationMatrix(model, ws);
  Vec6 tau_b;
  tau_b << 1.0, 2.0, -3.0, 5.0, 0.5, -0.7;
  VecX f;
  EXPECT_LT(requiredThrusts(ws, k, tau_b, f), 1e-12);
  const MatX T = ws.actuation_matrix.topLeftCorner(6, k);
  const Vec6 produced = T * f;
  EXPECT_NEAR(produced[3], 0.0, 1e-9);
  for (int i : {0, 1, 2, 4, 5})
    EXPECT_NEAR(produced[i], tau_b[i], 1e-9) << i;
}

}  // namespace
}  // namespace aiauv::test

namespace aiauv::test {
namespace {

// `inspect` on a robot with CB above CG: the rolled straight robot's restoring force is the
// closed form, the bent rolled one reaches the joints.
TEST(RestoringInspect, RolledStatesShowTheRestoringForce) {
  TempDir dir;
  const std::string robot =
      dir.write("robot.yaml", readTextFile(sourcePath("configs/robots/eelume_table1.yaml")) +
                                  "\nrestoring: {cb_above_cg_m: 0.06}\n");
  const CliResult straight = runCli(
      {"inspect", robot, "--state", sourcePath("configs/states/straight_rolled.yaml"), "--json"},
      dir.path());
  ASSERT_EQ(straight.exit_code, 0) << straight.output;
  const VecX g = parseJson(straight.output)["restoring"].asVector();
  ASSERT_EQ(g.size(), 14);
  EXPECT_NEAR(g[3], 85.6 * 9.81 * 0.06 * std::sin(0.2), 1e-9);
  EXPECT_LT(g.head<3>().norm() + g.segment<2>(4).norm() + g.tail(8).norm(), 1e-9) << g.transpose();

  const CliResult bent = runCli(
      {"inspect", robot, "--state", sourcePath("configs/states/bent_rolled.yaml")}, dir.path());
  ASSERT_EQ(bent.exit_code, 0) << bent.output;
  EXPECT_NE(bent.output.find("restoring g(q,R)"), std::string::npos) << bent.output;
  const CliResult bent_json = runCli(
      {"inspect", robot, "--state", sourcePath("configs/states/bent_rolled.yaml"), "--json"},
      dir.path());
  const VecX gb = parseJson(bent_json.output)["restoring"].asVector();
  EXPECT_GT(gb.tail(8).cwiseAbs().maxCoeff(), 1.0) << gb.transpose();  // joints feel it too
}

}  // namespace
}  // namespace aiauv::test
