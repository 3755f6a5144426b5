// RK4 and CVODE (BDF and Adams) against closed-form solutions, exact landing on requested
// times, and RK4 against CVODE on the Table 1 AIAUV open loop.
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/math/rotation.hpp"
#include "aiauv/model/robot_model.hpp"
#include "aiauv/sim/closed_loop.hpp"
#include "aiauv/sim/integrator.hpp"
#include "aiauv/sim/open_loop_control.hpp"
#include "aiauv/sim/recorder.hpp"
#include "aiauv/sim/run_loop.hpp"
#include "support/sim_support.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

// ---- damped harmonic oscillator --------------------------------------------------------------
// x'' + 2 zeta w x' + w^2 x = 0, x(0) = 1, x'(0) = 0 (under-damped):
// x(t) = e^{-zeta w t} (cos(wd t) + zeta w / wd sin(wd t)), wd = w sqrt(1 - zeta^2).
struct Oscillator {
  double w = 3.0, zeta = 0.1;

  OdeRhs rhs() const {
    return [w = w, zeta = zeta](double, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> xd) {
      xd[0] = x[1];
      xd[1] = -2.0 * zeta * w * x[1] - w * w * x[0];
    };
  }
  VecX exact(double t) const {
    const double s = zeta * w, wd = w * std::sqrt(1.0 - zeta * zeta);
    const double e = std::exp(-s * t), c = std::cos(wd * t), sn = std::sin(wd * t);
    VecX x(2);
    x[0] = e * (c + s / wd * sn);
    // d/dt: -s x + e (-wd sn + s c) = -e (s^2/wd + wd) sn
    x[1] = -e * (s * s / wd + wd) * sn;
    return x;
  }
  VecX initial() const { return exact(0.0); }
};

/// Largest error against the closed form over output times 0.5, 1.0, ..., t_end.
double maxOscillatorError(Integrator& integrator, const Oscillator& osc, double t_end) {
  VecX x = osc.initial();
  integrator.reset(0.0, x);
  double worst = 0.0;
  for (int k = 1; 0.5 * k <= t_end + 1e-12; ++k) {
    const double t = 0.5 * k;
    integrator.advanceTo(t, x);
    worst = std::max(worst, (x - osc.exact(t)).cwiseAbs().maxCoeff());
  }
  return worst;
}

TEST(SimIntegrators, Rk4OscillatorConvergesAtFourthOrder) {
  const Oscillator osc;
  std::vector<double> errors;
  for (double h : {0.04, 0.02, 0.01, 0.005}) {
    auto rk4 = makeRk4Integrator(osc.rhs(), 2, h);
    errors.push_back(maxOscillatorError(*rk4, osc, 5.0));
  }
  for (size_t i = 0; i + 1 < errors.size(); ++i) {
    const double order = std::log2(errors[i] / errors[i + 1]);
    EXPECT_GT(order, 3.8) << "h -> h/2 step " << i << ": errors " << errors[i] << " -> "
                          << errors[i + 1];
    EXPECT_LT(order, 4.2) << "h -> h/2 step " << i;
  }
  EXPECT_LT(errors.back(), 1e-8);
}

class SimCvodeOscillator : public ::testing::TestWithParam<CvodeMethod> {};

TEST_P(SimCvodeOscillator, WithinAFewTimesRtol) {
  // CVODE controls the local error of each step; over 2.4 periods the global error grows to a
  // few rtol (measured: Adams about 2 rtol, BDF 5 to 15 rtol, BDF's lower orders being less
  // accurate on oscillations). Errors are relative to each component's amplitude (1 for x,
  // w for x').
  const Oscillator osc;
  const double bound = GetParam() == CvodeMethod::kBdf ? 20.0 : 5.0;
  double previous = 0.0;
  for (double rtol : {1e-6, 1e-8}) {
    CvodeSettings s;
    s.method = GetParam();
    s.rtol = rtol;
    s.atol = rtol * 1e-2;
    auto cvode = makeCvodeIntegrator(osc.rhs(), 2, s);
    VecX x = osc.initial();
    cvode->reset(0.0, x);
    double err = 0.0;
    for (int k = 1; k <= 10; ++k) {
      const double t = 0.5 * k;
      cvode->advanceTo(t, x);
      const VecX e = osc.exact(t);
      err = std::max({err, std::abs(x[0] - e[0]), std::abs(x[1] - e[1]) / osc.w});
    }
    EXPECT_LT(err, bound * rtol) << "rtol " << rtol;
    if (previous > 0.0) {
      EXPECT_LT(err, previous / 20.0) << "100x tighter rtol, error must drop";
    }
    previous = err;
    EXPECT_GT(cvode->stats().steps, 10);
    EXPECT_GT(cvode->stats().rhs_evaluations, cvode->stats().steps);
  }
}

std::string cvodeMethodName(const ::testing::TestParamInfo<CvodeMethod>& info) {
  return info.param == CvodeMethod::kBdf ? "Bdf" : "Adams";
}

INSTANTIATE_TEST_SUITE_P(Sim, SimCvodeOscillator,
                         ::testing::Values(CvodeMethod::kBdf, CvodeMethod::kAdams),
                         cvodeMethodName);

TEST_P(SimCvodeOscillator, StatisticsAccumulateAcrossResets) {
  // CVodeReInit zeroes CVODE's own counters; the integrator's statistics must still be the
  // totals of the run: segment 1 + segment 2 = one integrator through both segments.
  const Oscillator osc;
  CvodeSettings s;
  s.method = GetParam();
  auto both = makeCvodeIntegrator(osc.rhs(), 2, s);
  VecX x = osc.initial();
  both->reset(0.0, x);
  both->advanceTo(2.5, x);
  const IntegratorStats first = both->stats();
  const VecX x_mid = x;
  both->reset(2.5, x);
  EXPECT_EQ(both->stats().steps, first.steps);  // a reset alone changes no count
  both->reset(2.5, x);                          // nor does a second one
  both->advanceTo(5.0, x);
  const IntegratorStats total = both->stats();
  EXPECT_EQ(total.reinitialisations, first.reinitialisations + 2);

  auto second = makeCvodeIntegrator(osc.rhs(), 2, s);
  VecX y = x_mid;
  second->reset(2.5, y);
  second->advanceTo(5.0, y);
  const IntegratorStats part = second->stats();
  EXPECT_GT(part.steps, 0);
  EXPECT_EQ(total.steps, first.steps + part.steps);
  EXPECT_EQ(total.rhs_evaluations, first.rhs_evaluations + part.rhs_evaluations);
  EXPECT_EQ(total.error_test_failures, first.error_test_failures + part.error_test_failures);
  EXPECT_EQ(total.nonlinear_iterations, first.nonlinear_iterations + part.nonlinear_iterations);
  EXPECT_EQ(total.nonlinear_convergence_failures,
            first.nonlinear_convergence_failures + part.nonlinear_convergence_failures);
  EXPECT_EQ(total.jacobian_evaluations, first.jacobian_evaluations + part.jacobian_evaluations);
}

// ---- exact landing -----------------------------------------------------------------------

/// x' = 1 (so x(t) = t), remembering the largest time the right-hand side was evaluated at.
struct Clock {
  double latest = -std::numeric_limits<double>::infinity();
  OdeRhs rhs() {
    return [this](double t, const Eigen::Ref<const VecX>&, Eigen::Ref<VecX> xd) {
      latest = std::max(latest, t);
      xd[0] = 1.0;
    };
  }
};

std::vector<std::unique_ptr<Integrator>> allIntegrators(const OdeRhs& rhs, int size) {
  std::vector<std::unique_ptr<Integrator>> out;
  out.push_back(makeRk4Integrator(rhs, size, 0.1));
  CvodeSettings s;
  out.push_back(makeCvodeIntegrator(rhs, size, s));
  s.method = CvodeMethod::kAdams;
  out.push_back(makeCvodeIntegrator(rhs, size, s));
  return out;
}

TEST(SimIntegrators, AdvanceToLandsExactlyOnRequestedTimes) {
  // Targets off the RK4 grid (h = 0.1), one very close to the previous target, one far.
  const std::vector<double> targets{0.05, 0.3337, 0.3337 + 1e-7, 1.0, 1.25, 7.77};
  Clock clock;
  for (auto& integrator : allIntegrators(clock.rhs(), 1)) {
    SCOPED_TRACE(integrator->name());
    VecX x = VecX::Zero(1);
    integrator->reset(0.0, x);
    for (double t : targets) {
      clock.latest = -std::numeric_limits<double>::infinity();
      integrator->advanceTo(t, x);
      EXPECT_EQ(integrator->time(), t);
      EXPECT_NEAR(x[0], t, 1e-12 * std::max(1.0, t));
      // No step straddles the target: the right-hand side never saw a later time.
      EXPECT_LE(clock.latest, t);
    }
    // The first reset is the start, not a restart; every later one counts (both integrators).
    EXPECT_EQ(integrator->stats().reinitialisations, 0);
    integrator->reset(integrator->time(), x);
    EXPECT_EQ(integrator->stats().reinitialisations, 1);
  }
}

TEST(SimIntegrators, Rk4ShortensOnlyTheLastStep) {
  Clock clock;
  auto rk4 = makeRk4Integrator(clock.rhs(), 1, 0.1);
  VecX x = VecX::Zero(1);
  rk4->reset(0.0, x);
  rk4->advanceTo(0.35, x);
  EXPECT_EQ(rk4->stats().steps, 4);  // 3 full steps + one of 0.05
  EXPECT_NEAR(rk4->stats().last_step_s, 0.05, 1e-15);
  rk4->advanceTo(0.65, x);  // the grid restarts at the segment start: 3 full steps exactly
  EXPECT_EQ(rk4->stats().steps, 7);
  EXPECT_NEAR(rk4->stats().last_step_s, 0.1, 1e-15);
}

// ---- the cylinder of docs/model.md under a constant surge force ----------------------------

class SimCylinderSurge : public ::testing::TestWithParam<int> {};

TEST_P(SimCylinderSurge, VelocityGrowsLinearlyPositionQuadratically) {
  // Neutrally buoyant cylinder, drag off, at rest, generalized force F along its axis:
  // u(t) = F t / (m + alpha rho pi r^2 l C_a), and the base moves along its body x axis.
  const RobotDescription d = withoutDrag(singleCylinder(0.8, 0.09));
  const RobotModel model(d);
  const double rho = model.fluid().density_kg_m3, r = 0.09, l = 0.8;
  const double m = model.link(0).mass_kg;
  const double alpha = d.hydrodynamics.added_mass_ratio_surge;
  const double ca = d.hydrodynamics.added_mass_coefficient;
  const double F = 25.0;
  const double a = F / (m + alpha * rho * M_PI * r * r * l * ca);
  EXPECT_NEAR(m, rho * M_PI * r * r * l, 1e-9);

  OpenLoopConfig config;
  VecX tau = VecX::Zero(6);
  tau[0] = F;
  config.generalized_force = Schedule({{0.0, tau}}, Interpolation::kStep, 6);
  OpenLoopControl control(model, config);
  ClosedLoop loop(model, control);
  PlantState s0 = PlantState::zero(model);
  s0.config.p_world_base_m = Vec3(1.0, -2.0, -3.0);
  s0.config.q_world_base = Quat(rotationFromEulerZYX(Vec3(0.3, -0.2, 1.0)));
  const Vec3 axis = s0.config.q_world_base * Vec3::UnitX();

  OdeRhs rhs = [&loop](double t, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> xd) {
    loop.rhs(t, x, xd);
  };
  std::unique_ptr<Integrator> integrator;
  double tol = 0.0;
  CvodeSettings cs;
  cs.rtol = 1e-9;
  cs.atol = 1e-12;
  switch (GetParam()) {
    case 0:
      integrator = makeRk4Integrator(rhs, loop.stateSize(), 0.01);
      tol = 1e-12;  // RK4 is exact for a linear velocity and a quadratic position
      break;
    case 1:
      integrator = makeCvodeIntegrator(rhs, loop.stateSize(), cs);
      tol = 20 * cs.rtol;
      break;
    default:
      cs.method = CvodeMethod::kAdams;
      integrator = makeCvodeIntegrator(rhs, loop.stateSize(), cs);
      tol = 20 * cs.rtol;
      break;
  }
  SCOPED_TRACE(integrator->name());
  VecX x = loop.initialState(0.0, s0);
  integrator->reset(0.0, x);
  for (double t : {0.5, 1.0, 2.0, 3.0}) {
    integrator->advanceTo(t, x);
    PlantState s = PlantState::zero(model);
    unpackState(model, x.head(loop.plantStateSize()), s);
    VecX zeta_expected = VecX::Zero(6);
    zeta_expected[0] = a * t;
    EXPECT_MATRIX_NEAR(s.zeta, zeta_expected, tol * std::max(1.0, a * t));
    const Vec3 p_expected = Vec3(1.0, -2.0, -3.0) + 0.5 * a * t * t * axis;
    EXPECT_MATRIX_NEAR(s.config.p_world_base_m, p_expected, tol * std::max(1.0, a * t * t));
    EXPECT_NEAR(s.config.q_world_base.angularDistance(s0.config.q_world_base), 0.0, tol);
  }
}

std::string cylinderCaseName(const ::testing::TestParamInfo<int>& info) {
  static const char* const kNames[] = {"Rk4", "CvodeBdf", "CvodeAdams"};
  return kNames[info.param];
}

INSTANTIATE_TEST_SUITE_P(Sim, SimCylinderSurge, ::testing::Values(0, 1, 2), cylinderCaseName);

// ---- RK4 against CVODE on the Table 1 AIAUV ------------------------------------------------

struct Trajectory {
  std::vector<double> time;
  std::vector<VecX> state;  // [position; quaternion; joint angles; zeta] per sample
  RunResult result;
};

/// The example scenario, shortened to 3 s with the turn at 1 s and the coast at 2 s, run with
/// the given integrator through the run loop (in memory).
Trajectory runTable1OpenLoop(const std::string& method, double step_or_rtol) {
  const Scenario sc = loadScenario(exampleScenarioPath(), {{"duration_s", "3"},
                                                           {"open_loop.thrust_n[1].time_s", "1"},
                                                           {"open_loop.thrust_n[2].time_s", "2"}});
  const RobotModel plant(sc.robot);
  OpenLoopConfig config;
  config.thrust_n =
      Schedule(sc.open_loop.thrust_n, sc.open_loop.interpolation, plant.numThrusters());
  OpenLoopControl control(plant, config);
  ClosedLoop loop(plant, control);
  OdeRhs rhs = [&loop](double t, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> xd) {
    loop.rhs(t, x, xd);
  };
  std::unique_ptr<Integrator> integrator;
  RunSettings rs;
  rs.duration_s = sc.duration_s;
  rs.output_rate_hz = 20.0;
  if (method == "rk4") {
    integrator = makeRk4Integrator(rhs, loop.stateSize(), step_or_rtol);
    rs.quaternion_tolerance = 1e-9;
  } else {
    CvodeSettings cs;
    cs.method = method == "cvode_bdf" ? CvodeMethod::kBdf : CvodeMethod::kAdams;
    cs.rtol = step_or_rtol;
    cs.atol = step_or_rtol * 1e-2;
    integrator = makeCvodeIntegrator(rhs, loop.stateSize(), cs);
    rs.quaternion_tolerance = 1e-6;
  }
  MemorySink sink;
  Recorder recorder(plant, control, sink, RecorderOptions{false, 30.0, {}});
  recorder.declare();
  Trajectory out;
  out.result = runClosedLoop(loop, *integrator, recorder, sc.initial_state, rs);
  const auto& time = sink.series("/time");
  const auto& pos = sink.series("/base/position");
  const auto& quat = sink.series("/base/quaternion");
  const auto& q = sink.series("/joints/angle");
  const auto& zeta = sink.series("/velocity");
  for (long k = 0; k < time.samples(); ++k) {
    out.time.push_back(time.at(k));
    VecX x(3 + 4 + q.sample_size + zeta.sample_size);
    int j = 0;
    for (int i = 0; i < 3; ++i)
      x[j++] = pos.at(k, i);
    for (int i = 0; i < 4; ++i)
      x[j++] = quat.at(k, i);
    for (int i = 0; i < q.sample_size; ++i)
      x[j++] = q.at(k, i);
    for (int i = 0; i < zeta.sample_size; ++i)
      x[j++] = zeta.at(k, i);
    out.state.push_back(x);
  }
  return out;
}

double maxDifference(const Trajectory& a, const Trajectory& b) {
  EXPECT_EQ(a.time.size(), b.time.size());
  double worst = 0.0;
  for (size_t k = 0; k < std::min(a.time.size(), b.time.size()); ++k) {
    EXPECT_EQ(a.time[k], b.time[k]);
    worst = std::max(worst, (a.state[k] - b.state[k]).cwiseAbs().maxCoeff());
  }
  return worst;
}

TEST(SimIntegrators, Rk4AndCvodeAgreeOnTheTable1OpenLoop) {
  const Trajectory rk4 = runTable1OpenLoop("rk4", 1e-3);
  const Trajectory rk4_half = runTable1OpenLoop("rk4", 5e-4);
  const Trajectory bdf = runTable1OpenLoop("cvode_bdf", 1e-8);
  const Trajectory adams = runTable1OpenLoop("cvode_adams", 1e-8);
  for (const Trajectory* t : {&rk4, &rk4_half, &bdf, &adams}) {
    ASSERT_EQ(t->result.status, RunStatus::kCompleted) << t->result.message;
    ASSERT_EQ(t->time.size(), 61u);
  }
  // The schedule is piecewise constant and every step lands on its breakpoints, so RK4 is
  // in its fourth-order regime: halving h changes the result by ~1e-13 (its error is far below
  // CVODE's). A step that straddles a breakpoint, or a stage that sees the thrust after it,
  // would make this O(h) instead (1e-4 here).
  EXPECT_LT(maxDifference(rk4, rk4_half), 1e-9);
  // CVODE at rtol 1e-8 (atol 1e-10): its global error is a few to ~15 rtol (see the
  // oscillator test) times the size of the state, which stays O(1) (positions of a few
  // metres, angles below 1 rad, rates below 1): allow 30 rtol times that scale.
  double scale = 1.0;
  for (const VecX& x : rk4_half.state)
    scale = std::max(scale, x.cwiseAbs().maxCoeff());
  EXPECT_LT(scale, 10.0);
  const double tol = 30.0 * 1e-8 * scale;
  EXPECT_LT(maxDifference(rk4_half, bdf), tol);
  EXPECT_LT(maxDifference(rk4_half, adams), tol);
  // The manoeuvre is not trivial: the robot surges and turns.
  EXPECT_GT(rk4.state.back().head(3).norm(), 0.1);
  EXPECT_GT(std::abs(rk4.state.back()[3 + 4 + 8 + 5]), 1e-3);  // base yaw rate r
}

}  // namespace
}  // namespace aiauv::test
