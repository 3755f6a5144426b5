// The implicit (Moreau-type) steps of the sliding_mode integrator (sim/set_valued_step.hpp) on
// systems with closed forms: the scalar resolvent, the relay of Acary & Brogliato (2010), the
// scalar adaptive GSTA on s_dot = tau + d(t) (finite-time reaching, the sliding motion
// z = -d, second order where smooth) and the adaptation switch at a known time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "aiauv/control/velocity_controllers.hpp"
#include "aiauv/sim/set_valued_step.hpp"

namespace aiauv::test {
namespace {

double psiOf(const SetValuedLaw& l, double s, double sigma) {
  const double root = std::sqrt(std::abs(s)) * (s > 0 ? 1.0 : (s < 0 ? -1.0 : 0.0));
  return l.c * sigma + l.a * root + l.b * s;
}

TEST(SetValuedStep, ScalarResolventSolvesTheInclusion) {
  const std::vector<SetValuedLaw> laws = {{0.5, 0.3, 2.0}, {0.0, 1.0, 0.1}, {1.0, 0.0, 0.0},
                                          {0.2, 0.0, 3.0}};
  for (const SetValuedLaw& l : laws) {
    for (double w : {1e-3, 0.1, 2.0}) {
      for (double r : {-3.0, -0.4, -1e-6, 0.0, 2e-4, 0.05, 1.7}) {
        double s = 0, mu = 0;
        resolveSetValuedLaw(l, w, r, s, mu);
        if (s == 0.0) {
          EXPECT_LE(std::abs(mu), l.c * (1 + 1e-15) + 1e-300) << r;  // mu in c Sgn(0)
          EXPECT_NEAR(w * mu, r, 1e-15);
        } else {
          const double sigma = s > 0 ? 1.0 : -1.0;
          EXPECT_NEAR(s + w * psiOf(l, s, sigma), r, 1e-13 * (1 + std::abs(r)));
          EXPECT_NEAR(mu, psiOf(l, s, sigma), 1e-14 * (1 + std::abs(r)) / w);
          // Psi^-1(mu) gives s back.
          if (l.b > 0 || l.a > 0) {
            EXPECT_NEAR(inverseSetValuedLaw(l, mu), s, 1e-14 * (1 + std::abs(r)) / w);
          }
        }
      }
    }
  }
}

TEST(SetValuedStep, VectorSolverMatchesTheInclusionWithCoupling) {
  MatX w(3, 3);
  w << 0.02, 0.008, -0.003, 0.006, 0.03, 0.004, -0.002, 0.005, 0.01;
  const std::vector<SetValuedLaw> laws = {{0.3, 0.4, 3.0}, {0.01, 0.4, 3.0}, {2.0, 0.4, 3.0}};
  VecX r(3);
  r << 0.05, -0.02, 0.001;  // the third component is held at 0 by its large relay
  VecX mu = VecX::Zero(3), s = VecX::Zero(3);
  SetValuedStepSolver solver(3);
  const SetValuedStepResult res = solver.solve(w, laws, r, mu, s, 1e-14, 30);
  ASSERT_TRUE(res.converged) << res.residual;
  EXPECT_EQ(s[2], 0.0);  // exactly
  EXPECT_LE(std::abs(mu[2]), laws[2].c);
  for (int i = 0; i < 2; ++i) {
    ASSERT_NE(s[i], 0.0);
    EXPECT_NEAR(mu[i], psiOf(laws[static_cast<size_t>(i)], s[i], s[i] > 0 ? 1 : -1), 1e-12);
  }
  EXPECT_LT(((s + w * mu) - r).cwiseAbs().maxCoeff(), 1e-14);
}

// Acary & Brogliato (2010): x_dot = -Sgn(x) + d(t), |d| <= 1/2. Implicit Euler reaches x = 0
// exactly after finitely many steps and stays there (no chattering), at any step.
TEST(SetValuedStep, RelayReachesZeroExactlyAndStaysThere) {
  const SetValuedLaw relay{1.0, 0.0, 0.0};
  for (double h : {0.2, 0.01, 1e-3}) {
    double x = 1.0;
    long reached = -1;
    const long n = static_cast<long>(std::lround(5.0 / h));
    for (long k = 0; k < n; ++k) {
      const double t = static_cast<double>(k + 1) * h;
      double mu = 0;
      resolveSetValuedLaw(relay, h, x + h * 0.5 * std::sin(3 * t), x, mu);
      if (x == 0.0 && reached < 0) reached = k + 1;
      if (reached >= 0) {
        ASSERT_EQ(x, 0.0) << "h " << h << " step " << k;  // no chattering
      }
    }
    ASSERT_GE(reached, 0) << h;
    // |x| decreases by at least h (1 - 1/2) per step until it reaches 0.
    EXPECT_LE(static_cast<double>(reached) * h, 1.0 / 0.5 + h) << h;
  }
}

GstaGains scalarGains() {
  GstaGains g;
  g.beta = VecX::Constant(1, 2.0);
  g.epsilon = VecX::Constant(1, 1e-3);
  g.lambda = VecX::Constant(1, 4.0);
  g.gamma1 = VecX::Constant(1, 2.0);
  g.omega1 = VecX::Constant(1, 1.0);
  g.alpha_m = VecX::Constant(1, 1e-3);
  g.k1_0 = VecX::Constant(1, 1.5);
  return g;
}

struct ScalarRun {
  std::vector<double> t, s, z, k1;
};

/// The scalar loop s_dot = g tau + d(t), stepped as the integrator steps the closed loop.
ScalarRun runScalar(const GstaGains& gains, double g, const std::function<double(double)>& d,
                    double s0, double h, double t_end) {
  GstaImplicitStep step(gains, 1);
  MatX gm = MatX::Constant(1, 1, g);
  VecX s = VecX::Constant(1, s0), z = VecX::Zero(1), k1 = gains.k1_0, s1, z1, k11;
  ScalarRun run;
  run.t.push_back(0);
  run.s.push_back(s[0]);
  run.z.push_back(z[0]);
  run.k1.push_back(k1[0]);
  const long n = static_cast<long>(std::lround(t_end / h));
  for (long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * h;
    const VecX s_free = s + VecX::Constant(1, 0.5 * h * (d(t) + d(t + h)));
    const auto res = step.step(h, gm, s_free, s, z, k1, s1, z1, k11, 1e-15, 40);
    EXPECT_TRUE(res.converged);
    s = s1;
    z = z1;
    k1 = k11;
    run.t.push_back(t + h);
    run.s.push_back(s[0]);
    run.z.push_back(z[0]);
    run.k1.push_back(k1[0]);
  }
  return run;
}

double disturbance(double t) { return 0.3 + 0.4 * std::sin(t); }  // |d'| <= 0.4 < k2 / 2

// Finite-time reaching, then the sliding motion: s = 0 exactly at every step (no chattering)
// and z = -d, the equivalent control. The trapezoidal rule leaves z's alternating mode (the
// multiplier of an index-2 constraint) undamped, so the mean of two consecutive z is the
// second-order value: -(d(t) + d(t + h)) / 2, -d at the midpoint within h^2 max|d''| / 8 = 0.05 h^2.
TEST(GstaImplicitStep, ScalarSuperTwistingReachesInFiniteTimeAndSlides) {
  std::vector<double> reach;
  for (double h : {5e-3, 1e-3}) {
    const ScalarRun run = runScalar(scalarGains(), 1.0, disturbance, 0.5, h, 10.0);
    size_t first = 0;
    while (first < run.s.size() && run.s[first] != 0.0) ++first;
    ASSERT_LT(first, run.s.size()) << h;
    reach.push_back(run.t[first]);
    double worst_s = 0, worst_z = 0;
    for (size_t k = static_cast<size_t>(std::lround(3.0 / h)); k < run.s.size(); ++k) {
      worst_s = std::max(worst_s, std::abs(run.s[k]));
      const double z_mid = 0.5 * (run.z[k] + run.z[k - 1]);
      worst_z = std::max(worst_z, std::abs(z_mid + disturbance(run.t[k] - 0.5 * h)));
    }
    EXPECT_EQ(worst_s, 0.0) << h;  // exactly on the surface from 3 s on
    EXPECT_LT(worst_z, 0.051 * h * h) << h;
  }
  // Finite time, the same at both steps (0.73 s).
  EXPECT_GT(reach[0], 0.5);
  EXPECT_LT(reach[0], 1.0);
  EXPECT_NEAR(reach[0], reach[1], 0.02);
}

// Before reaching (s > 0, smooth) the scheme is second order: self-convergence on [0, 0.1].
TEST(GstaImplicitStep, SecondOrderWhereTheMotionIsSmooth) {
  const double t_end = 0.1;
  const ScalarRun fine = runScalar(scalarGains(), 1.0, disturbance, 0.5, t_end / 6400, t_end);
  ASSERT_GT(fine.s.back(), 0.0);
  std::vector<double> err;
  for (int n : {25, 50, 100, 200}) {
    const ScalarRun r = runScalar(scalarGains(), 1.0, disturbance, 0.5, t_end / n, t_end);
    err.push_back(std::abs(r.s.back() - fine.s.back()) + std::abs(r.z.back() - fine.z.back()));
  }
  for (size_t i = 1; i < err.size(); ++i) {
    const double order = std::log2(err[i - 1] / err[i]);
    EXPECT_GT(order, 1.8) << "h = " << t_end / (25 << (i - 1)) << ": " << err[i - 1] << " -> "
                          << err[i];
  }
}

// The adaptation switch is located on the step. With no control authority (g = 0) s moves with
// the drift alone: s = -0.01 + 0.05 t leaves the dead band |s| <= alpha_m = 1e-3 at t = 0.18 s
// and re-enters it at 0.22 s, and k1 grows at omega1 sqrt(gamma1 / 2) = 1 per second outside:
// k1(T) = k1(0) + 0.18 + (T - 0.22) to rounding, at steps that put both switches inside a step
// (sampling |s| at the steps would be off by up to 2 h).
TEST(GstaImplicitStep, AdaptationSwitchIsLocatedOnTheStep) {
  const GstaGains gains = scalarGains();
  for (double h : {0.03, 0.07, 0.3 / 7}) {
    const ScalarRun run = runScalar(gains, 0.0, [](double) { return 0.05; }, -0.01, h, 1.0);
    EXPECT_NEAR(run.k1.back(), 1.5 + 0.18 + (run.t.back() - 0.22), 1e-11) << h;
  }
  // A curved crossing: s = -0.01 + t^2 / 2 (drift t) is in the dead band on
  // [sqrt(0.018), sqrt(0.022)] s; each switch is located by the step's chord, to second order:
  // k1 within 1.2 h^2 (in s at rate 1), 1.1e-3 at h = 0.03 and 6.8e-5 at h = 0.0075, where
  // sampling would be off by up to 2 h.
  for (double h : {0.03, 0.0075}) {
    const ScalarRun run = runScalar(gains, 0.0, [](double t) { return t; }, -0.01, h, 0.6);
    const double expected = 1.5 + std::sqrt(0.018) + (run.t.back() - std::sqrt(0.022));
    EXPECT_NEAR(run.k1.back(), expected, 1.2 * h * h) << h;
  }
}

// The paper's base gains (beta 80, lambda 0.1, k1 0.4) on a component of little authority
// (g = 0.02, like the base surge): its lightly damped mode keeps s oscillating through 0 (25
// crossings in 20 s) instead of sliding. Implicit Euler on sgn at a crossing costs a z error
// of up to h k2, always on the same side of the crossing, which makes the scheme first order
// (max |s - s_fine| 1.1e-5, 6.5e-6, 3.0e-6 at the three steps); with the relay's mean over the
// chord at the located crossing it is second order (6.5e-6, 1.7e-6, 4.1e-7).
TEST(GstaImplicitStep, CrossingsOfZeroAreLocatedOnTheStep) {
  GstaGains gains;
  gains.beta = VecX::Constant(1, 80.0);
  gains.epsilon = VecX::Constant(1, 1e-5);
  gains.lambda = VecX::Constant(1, 0.1);
  gains.gamma1 = VecX::Constant(1, 1.0);
  gains.omega1 = VecX::Constant(1, 1.0);
  gains.alpha_m = VecX::Constant(1, 1.0);  // no adaptation here
  gains.k1_0 = VecX::Constant(1, 0.4);
  auto d = [](double t) { return 3e-3 * std::sin(4.0 * t); };
  const double t_end = 20.0;
  const long n_fine = 160000;
  const ScalarRun fine = runScalar(gains, 0.02, d, 0.0, t_end / static_cast<double>(n_fine), t_end);
  int crossings = 0;
  for (size_t k = 1; k < fine.s.size(); ++k)
    crossings += fine.s[k] * fine.s[k - 1] < 0.0;
  ASSERT_GE(crossings, 20);
  std::vector<double> err;
  for (long n : {2000L, 4000L, 8000L}) {
    const ScalarRun r = runScalar(gains, 0.02, d, 0.0, t_end / static_cast<double>(n), t_end);
    double worst = 0.0;
    for (size_t k = 0; k < r.s.size(); ++k)
      worst = std::max(worst, std::abs(r.s[k] - fine.s[k * static_cast<size_t>(n_fine / n)]));
    err.push_back(worst);
  }
  for (size_t i = 1; i < err.size(); ++i) {
    const double order = std::log2(err[i - 1] / err[i]);
    EXPECT_GT(order, 1.6) << err[i - 1] << " -> " << err[i];
  }
  EXPECT_LT(err.back(), 1e-6);
}

// A component the law cannot move (g = 0) with s = 0 at rest (the straight robot's base roll):
// the inclusion leaves Sgn(0) free, and the step takes the law's sgn(0) = +1, so z integrates
// -k2 / 2 as the law evaluated on that motion does (an s within the tolerance reads as 0).
TEST(GstaImplicitStep, UnactuatedComponentFollowsTheLawsSignAtZero) {
  const GstaGains gains = scalarGains();
  const double k2 = AdaptiveGsta::k2(gains.k1_0[0], gains.epsilon[0], gains.lambda[0]);
  for (double s0 : {0.0, 1e-16, -1e-16}) {
    const ScalarRun run = runScalar(
        gains, 0.0, [](double) { return 0.0; }, s0, 0.01, 2.0);
    EXPECT_EQ(run.s.back(), s0);
    EXPECT_NEAR(run.z.back(), -0.5 * k2 * 2.0, 1e-6) << s0;  // the root term: 2.4e-7
  }
  // Clearly negative: the law's sgn is -1.
  const ScalarRun neg = runScalar(
      gains, 0.0, [](double) { return 0.0; }, -1e-9, 0.01, 2.0);
  EXPECT_GT(neg.z.back(), 0.5 * k2 * 2.0);
}

}  // namespace
}  // namespace aiauv::test
