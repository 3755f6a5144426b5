// The sliding_mode integrator's G = d zeta_dot / d tau_law, formed directly as M^-1 B S A
// (ClosedLoop::velocityRateGain of DynamicControl::commandJacobian), is the matrix a finite
// difference of the closed loop in the GSTA's z gives (zeta_dot is affine in z), on the paper's
// GSTA loops: one model for plant and controller (the workspace loan), a controller model of
// its own (Table 3 plant, restoring set), ideal actuation, saturated thrusters among the random
// states, the variable damping; and forming it changes no later right-hand side.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "aiauv/control/dynamic_control.hpp"
#include "aiauv/sim/closed_loop.hpp"
#include "aiauv/sim/sliding_mode_integrator.hpp"
#include "support/closed_loop_support.hpp"

namespace aiauv {
namespace {

using test::makeControl;
using test::randomStates;

struct GainCheck {
  double worst_relative = 0.0;  ///< max |G - G_fd| / max |G| over the states
  int saturated_inputs = 0;     ///< inputs the plant's saturation clipped, over the states
};

/// G directly and by a forward difference in z (delta 1e-3 N, N m), at random states with
/// z_offset added to every z (a large one saturates thrusters).
GainCheck compareWithFiniteDifference(const Scenario& sc, int states, unsigned seed,
                                      double z_offset = 0.0) {
  const RobotModel plant(sc.robot), controller_model(sc.controller_robot);
  auto control = makeControl(sc, plant, controller_model);
  auto* dynamic = dynamic_cast<DynamicControl*>(control.get());
  EXPECT_NE(dynamic, nullptr);
  if (dynamic == nullptr) return {};
  ClosedLoop loop(plant, *control, sc.plant_options);
  const int nv = plant.numVelocities();
  const int n_config = loop.plantStateSize() - nv;
  // The GSTA's states [z; k1] are the control system's last 2 nv.
  const int z_begin = loop.stateSize() - 2 * nv;
  GainCheck out;
  for (auto [t, x] : randomStates(loop, sc, states, seed)) {
    x.segment(z_begin, nv).array() += z_offset;
    VecX f(x.size()), f_again(x.size()), f_moved(x.size());
    loop.rhs(t, x, f);
    const auto& sig = loop.evaluateSignals(t, x);
    for (Eigen::Index i = 0; i < sig.applied.u.size(); ++i)
      if (!sig.command.ideal && sig.applied.u[i] != sig.command.u[i]) ++out.saturated_inputs;
    loop.rhs(t, x, f);  // the last right-hand side is x's
    MatX a, g;
    dynamic->commandJacobian(a);
    loop.velocityRateGain(a, g);
    EXPECT_EQ(g.rows(), nv);
    EXPECT_EQ(g.cols(), nv);
    // Forming G leaves the loop's answers as they were, to the bit.
    loop.rhs(t, x, f_again);
    EXPECT_EQ(f, f_again);
    constexpr double kDelta = 1e-3;
    MatX g_fd(nv, nv);
    for (int j = 0; j < nv; ++j) {
      VecX moved = x;
      moved[z_begin + j] += kDelta;
      loop.rhs(t, moved, f_moved);
      g_fd.col(j) = (f_moved.segment(n_config, nv) - f.segment(n_config, nv)) / kDelta;
    }
    const double scale = g.cwiseAbs().maxCoeff();
    EXPECT_GT(scale, 0.0);
    out.worst_relative = std::max(out.worst_relative, (g - g_fd).cwiseAbs().maxCoeff() / scale);
  }
  return out;
}

// The bound: the difference's rounding, eps |zeta_dot| / delta against |G| ~ 1e-2..1.
constexpr double kSameMatrix = 1e-9;

TEST(SlidingModeGain, DirectGainIsTheFiniteDifferenceOnOneModel) {
  const GainCheck c = compareWithFiniteDifference(test::paperScenario("fig3_gsta"), 12, 3);
  EXPECT_LT(c.worst_relative, kSameMatrix);
}

TEST(SlidingModeGain, DirectGainStopsTheSaturatedInputs) {
  // z of 60 N, N m on every component: some thrusters at their limit, whose columns the
  // difference sees as zero.
  const GainCheck c = compareWithFiniteDifference(test::paperScenario("fig3_gsta"), 8, 3, 60.0);
  EXPECT_LT(c.worst_relative, kSameMatrix);
  EXPECT_GT(c.saturated_inputs, 0) << "no state exercised the saturation";
}

TEST(SlidingModeGain, DirectGainIsTheFiniteDifferenceWithTheControllersOwnModel) {
  // Table 3 plant, Table 1 model; restoring plant, CG = CB model: B and M the plant's, the
  // allocation the controller's.
  for (const auto& [name, set] : std::vector<std::pair<std::string, std::string>>{
           {"fig8_gsta_table3", "paper"}, {"fig3_gsta", "paper_restoring"}}) {
    const GainCheck c = compareWithFiniteDifference(test::paperScenario(name, set), 8, 5);
    EXPECT_LT(c.worst_relative, kSameMatrix) << set << "/" << name;
  }
}

TEST(SlidingModeGain, DirectGainIsTheFiniteDifferenceWithIdealOrVariableAllocation) {
  for (const char* mode : {"ideal", "variable"}) {
    const Scenario sc = loadScenario(test::sourcePath("scenarios/paper/fig3_gsta.yaml"),
                                     {{"controller.allocation.mode", mode}});
    const GainCheck c = compareWithFiniteDifference(sc, 8, 11);
    EXPECT_LT(c.worst_relative, kSameMatrix) << mode;
  }
}

TEST(SlidingModeGain, RefusedForSampledControl) {
  const Scenario sc = test::paperScenario("fig3_gsta");
  const RobotModel plant(sc.robot), controller_model(sc.controller_robot);
  auto control = makeControl(sc, plant, controller_model);
  ClosedLoop loop(plant, *control, sc.plant_options);
  loop.setSampled(true);
  const VecX x = loop.initialState(0.0, sc.initial_state);
  loop.sampleControl(0.0, x);
  MatX a, g;
  dynamic_cast<DynamicControl&>(*control).commandJacobian(a);
  EXPECT_THROW(loop.velocityRateGain(a, g), std::logic_error);
}

/// The sliding_mode integrator's statistics after advancing the paper's fig3_gsta loop from rest
/// (no reaching parts) to t_end in segments of segment_s (the output sampling's advances).
IntegratorStats slidingModeStats(double step_s, double gain_interval_s, double t_end,
                                 double segment_s) {
  const Scenario sc = test::paperScenario("fig3_gsta");
  const RobotModel plant(sc.robot), controller_model(sc.controller_robot);
  auto control = makeControl(sc, plant, controller_model);
  ClosedLoop loop(plant, *control, sc.plant_options);
  SlidingModeSettings set;
  set.step_s = step_s;
  set.gain_interval_s = gain_interval_s;
  auto integrator = makeSlidingModeIntegrator(
      [&loop](double t, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> f) { loop.rhs(t, x, f); },
      loop.stateSize(), set, &loop);
  VecX x = loop.initialState(0.0, sc.initial_state);
  integrator->reset(0.0, x);
  const long segments = std::lround(t_end / segment_s);
  for (long k = 1; k <= segments; ++k)
    integrator->advanceTo(static_cast<double>(k) * segment_s, x);
  EXPECT_TRUE(x.allFinite());
  return integrator->stats();
}

TEST(SlidingModeGain, FormingGTakesNoRightHandSide) {
  // From the paper's start at rest (no reaching parts): two right-hand sides per step.
  const IntegratorStats st = slidingModeStats(5e-3, 0.05, 1.0, 1.0);
  EXPECT_EQ(st.steps, 200);
  EXPECT_EQ(st.reaching_substeps, 0);
  EXPECT_EQ(st.rhs_evaluations, 2 * st.steps);
}

TEST(SlidingModeGain, GIsFormedEveryIntervalNotOneStepLate) {
  // G at the first step and then at the first step that starts gain_interval_s or more after
  // the last one: every 10 steps at h = 5e-3 s, 0.05 s (the step times differ from a multiple
  // of 0.05 s by rounding, which must not push G to the 11th step), also when the advance comes
  // in output segments of 0.05 s (20 Hz) and 0.1 s; every 3 steps for 0.012 s (the interval
  // not a multiple of h: the step at or after it).
  EXPECT_EQ(slidingModeStats(5e-3, 0.05, 1.0, 1.0).jacobian_evaluations, 20);
  EXPECT_EQ(slidingModeStats(5e-3, 0.05, 1.0, 0.05).jacobian_evaluations, 20);
  EXPECT_EQ(slidingModeStats(5e-3, 0.05, 1.0, 0.1).jacobian_evaluations, 20);
  EXPECT_EQ(slidingModeStats(5e-3, 0.1, 1.0, 0.05).jacobian_evaluations, 10);
  EXPECT_EQ(slidingModeStats(5e-3, 0.012, 0.5, 0.05).jacobian_evaluations, 34);
  EXPECT_EQ(slidingModeStats(5e-3, 5e-3, 0.5, 0.05).jacobian_evaluations, 100);
}

}  // namespace
}  // namespace aiauv
