// Stage stamps in the closed loop: the plant computes each stage of a state at most once per
// right-hand side, whichever of the controller (on the lent workspace) and the plant asks for it
// first; the same state again computes nothing; any change of the state computes the stages
// that depend on it again. A law that reads a stage no built-in law reads (a plug-in of the test
// tree) gets it without a change outside its own file, and the plant reuses it.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/control/dynamic_control.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"
#include "aiauv/sim/closed_loop.hpp"
#include "app/controller_registry.hpp"
#include "support/closed_loop_support.hpp"
#include "support/sim_support.hpp"

namespace aiauv {
namespace {

using test::makeControl;
using test::paperScenario;
using test::randomStates;

constexpr Stage kAll[] = {Stage::kKinematics,   Stage::kVelocities, Stage::kRestoringWrenches,
                          Stage::kBiasWrenches, Stage::kMassMatrix, Stage::kActuationMatrix};
using Counts = std::array<std::uint64_t, kNumStages>;

Counts counts(const DynamicsWorkspace& ws) {
  Counts c{};
  for (Stage s : kAll)
    c[static_cast<int>(s)] = ws.computations(s);
  return c;
}

/// The stage computations on the plant's workspace of one right-hand side at (t, x).
Counts rhsCounts(ClosedLoop& loop, double t, const VecX& x, VecX& x_dot) {
  const Counts before = counts(loop.workspace());
  loop.rhs(t, x, x_dot);
  const Counts after = counts(loop.workspace());
  Counts d{};
  for (int k = 0; k < kNumStages; ++k)
    d[k] = after[k] - before[k];
  return d;
}

TEST(ClosedLoopStages, EachStageIsComputedAtMostOncePerRightHandSide) {
  for (const char* name : {"fig2_smc", "fig3_gsta", "fig4_pid", "fig5_fl_alloc", "fig6_fl_ideal"}) {
    const Scenario sc = paperScenario(name);
    const RobotModel plant(sc.robot), controller_model(sc.controller_robot);
    auto control = makeControl(sc, plant, controller_model);
    ClosedLoop loop(plant, *control, sc.plant_options);
    ASSERT_TRUE(loop.sharesWorkspace()) << name;
    const bool ideal = sc.dynamic_control.ideal_actuation;
    for (const auto& [t, x] : randomStates(loop, sc, 4, 5)) {
      VecX x_dot(x.size());
      const Counts d = rhsCounts(loop, t, x, x_dot);
      EXPECT_EQ(d[0], 1u) << name;  // kinematics
      EXPECT_EQ(d[1], 1u) << name;  // velocities
      EXPECT_LE(d[2], 1u) << name;  // restoring wrenches: only for g_hat or a rescaled n_hat
      EXPECT_EQ(d[3], 1u) << name;  // bias wrenches
      EXPECT_EQ(d[4], 0u) << name;  // nobody asks for M
      EXPECT_EQ(d[5], ideal ? 0u : 1u) << name;  // B(q): the allocation's, then the plant's
    }
  }
}

TEST(ClosedLoopStages, TheSameStateComputesNothingAgainAndAChangedOneItsStages) {
  const Scenario sc = paperScenario("fig5_fl_alloc");  // kinematics, twists, bias, B
  const RobotModel plant(sc.robot), controller_model(sc.controller_robot);
  auto shared_control = makeControl(sc, plant, controller_model);
  auto own_control = makeControl(sc, plant, controller_model);
  ClosedLoopOptions off = sc.plant_options;
  off.share_controller_workspace = false;
  ClosedLoop shared(plant, *shared_control, sc.plant_options), own(plant, *own_control, off);
  for (const auto& [t, x] : randomStates(shared, sc, 3, 5)) {
    VecX a(x.size()), b(x.size()), expected(x.size());
    own.rhs(t, x, expected);
    rhsCounts(shared, t, x, a);
    EXPECT_EQ(rhsCounts(shared, t, x, b), Counts{}) << "nothing changed";
    EXPECT_EQ(a, expected);
    EXPECT_EQ(b, expected);
    // A velocity moved by one ulp: the twists and bias wrenches again, not the poses nor B.
    VecX xv = x;
    xv[shared.plantStateSize() - 1] = std::nextafter(xv[shared.plantStateSize() - 1], 1e9);
    EXPECT_EQ(rhsCounts(shared, t, xv, a), (Counts{0, 1, 0, 1, 0, 0}));
    own.rhs(t, xv, expected);
    EXPECT_EQ(a, expected);
    // A joint angle moved by one ulp: every stage again.
    VecX xq = x;
    xq[7] = std::nextafter(xq[7], -1e9);
    EXPECT_EQ(rhsCounts(shared, t, xq, a), (Counts{1, 1, 0, 1, 0, 1}));
    own.rhs(t, xq, expected);
    EXPECT_EQ(a, expected);
  }
}

/// fig2_smc with the stage law plug-in (tests/plugins/stage_law_plugin.cpp).
Scenario stageLawScenario(const test::TempDir& dir) {
  const std::string text =
      "name: stage_law_probe\n"
      "robot: " +
      test::sourcePath("configs/robots/eelume_table1.yaml") +
      "\n"
      "kinematic_control: " +
      test::sourcePath("configs/tasks/paper_three_tasks.yaml") +
      "\n"
      "duration_s: 1\n"
      "integrator: {method: rk4, step_s: 1.0e-3}\n"
      "controller:\n"
      "  type: plugin\n"
      "  library: " AIAUV_TEST_STAGE_LAW_PLUGIN
      "\n"
      "  gains: {k: 2.0, k_d: 1.5, phi: 0.07, d: 3.0}\n"
      "  allocation: {mode: damped, damping: 0.02}\n";
  return loadScenario(dir.write("stage_law.yaml", text));
}

double saturate(double x) {
  return x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x);
}

TEST(ClosedLoopStages, ALawReadingMoreStagesGetsThemAndThePlantReusesTheTwists) {
  const test::TempDir dir;
  const Scenario sc = stageLawScenario(dir);
  const RobotModel plant(sc.robot), controller_model(sc.controller_robot);
  auto shared_control = makeControl(sc, plant, controller_model);
  auto own_control = makeControl(sc, plant, controller_model);
  ClosedLoopOptions off = sc.plant_options;
  off.share_controller_workspace = false;
  ClosedLoop shared(plant, *shared_control, sc.plant_options), own(plant, *own_control, off);
  ASSERT_TRUE(shared.sharesWorkspace());
  for (const auto& [t, x] : randomStates(shared, sc, 6, 5)) {
    VecX a(x.size()), b(x.size());
    // M_hat for the law; the twists the law asked for are the plant's (computed once).
    EXPECT_EQ(rhsCounts(shared, t, x, a), (Counts{1, 1, 1, 1, 1, 1}));
    own.rhs(t, x, b);
    ASSERT_TRUE(a.allFinite());
    EXPECT_EQ(a, b) << "max |diff| " << (a - b).cwiseAbs().maxCoeff();

    // The law's tau from the stages of this state on a workspace of its own.
    const ClosedLoop::Signals& sig = own.evaluateSignals(t, x);
    const VecX& s = *own_control->slidingVariable();
    DynamicsWorkspace ws(controller_model);
    updateKinematics(controller_model, ws, sig.plant.config);
    updateVelocities(controller_model, ws, sig.plant.zeta);
    computeRestoringForce(controller_model, ws);
    computeMassMatrix(controller_model, ws);
    VecX v(s.size());
    for (Eigen::Index i = 0; i < s.size(); ++i)
      v[i] = 1.5 * s[i] + 2.0 * saturate(s[i] / 0.07);
    VecX tau = ws.restoring_force - ws.mass_matrix * v;
    tau.head<6>() -= 3.0 * ws.nu_rel_link[0];
    EXPECT_EQ(sig.command.tau, tau);
  }
}

}  // namespace
}  // namespace aiauv
