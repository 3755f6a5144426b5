// The four velocity-control laws (first-order SMC, adaptive GSTA, PID, feedback linearisation)
// in isolation on a rigid body with known dynamics M zeta_dot + n(zeta) = tau + d(t), with the
// controller states integrated together with the plant by the library's RK4.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "aiauv/control/velocity_controllers.hpp"
#include "aiauv/sim/integrator.hpp"

namespace aiauv::test {
namespace {

constexpr int kDim = 3;

VecX vec(double a, double b, double c) {
  VecX v(3);
  v << a, b, c;
  return v;
}
VecX filled(double x) {
  return VecX::Constant(kDim, x);
}

/// Control law: tau from (t, s, controller state), writes the controller state derivative.
using Law =
    std::function<void(double t, const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& xc,
                       Eigen::Ref<VecX> tau, Eigen::Ref<VecX> xc_dot)>;

/// diag(m) s_dot = tau + d(t) (zeta_r = 0, so s = zeta), x = [s; xc]. Calls sample(t, x) after
/// every step (and at t = 0).
void simulate(const VecX& m, const std::function<VecX(double)>& d, const Law& law, int n_states,
              VecX x, double t_end, double h,
              const std::function<void(double, const VecX&)>& sample) {
  const int n = static_cast<int>(m.size());
  OdeRhs rhs = [&, n, n_states](double t, const Eigen::Ref<const VecX>& xx, Eigen::Ref<VecX> xd) {
    VecX tau(n);
    law(t, xx.head(n), xx.tail(n_states), tau, xd.tail(n_states));
    xd.head(n) = (tau + d(t)).cwiseQuotient(m);
  };
  auto integrator = makeRk4Integrator(rhs, n + n_states, h);
  integrator->reset(0.0, x);
  sample(0.0, x);
  const long steps = std::lround(t_end / h);
  for (long k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) * h;
    integrator->advanceTo(t, x);
    sample(t, x);
  }
}

// ---- first-order SMC --------------------------------------------------------------------------

SmcGains smcGains(bool ideal) {
  SmcGains g;
  g.k = vec(20.0, 25.0, 30.0);
  g.k_d = vec(2.0, 3.0, 1.0);
  g.phi = vec(0.05, 0.1, 0.07);
  g.ideal_sign = ideal;
  return g;
}

TEST(VelocityControllerSmc, EvaluatesTheLawWithSaturationAndIdealSign) {
  const FirstOrderSmc smc(kDim, smcGains(false));
  const VecX s = vec(0.01, -0.5, 0.0);
  const VecX g_hat = vec(1.0, 2.0, 3.0);
  VecX tau(kDim), none(0), none_dot(0);
  smc.evaluate(s, g_hat, none, tau, none_dot);
  EXPECT_DOUBLE_EQ(tau[0], 1.0 - 2.0 * 0.01 - 20.0 * (0.01 / 0.05));
  EXPECT_DOUBLE_EQ(tau[1], 2.0 + 3.0 * 0.5 + 25.0);  // saturated at -1
  EXPECT_DOUBLE_EQ(tau[2], 3.0);
  const FirstOrderSmc ideal(kDim, smcGains(true));
  ideal.evaluate(s, g_hat, none, tau, none_dot);
  EXPECT_DOUBLE_EQ(tau[0], 1.0 - 2.0 * 0.01 - 20.0);
  EXPECT_DOUBLE_EQ(tau[2], 3.0 - 30.0);  // sgn(0) = +1 (eq. 20)
  EXPECT_EQ(signPlus(0.0), 1.0);
  EXPECT_EQ(saturate(1.0), 1.0);
  EXPECT_EQ(saturate(-3.0), -1.0);
}

// With the ideal sign and |d_i| <= D_i < K_i, for s_i != 0:
//   d|s|/dt = (-K_d |s| - K + sgn(s) d) / m  in  [-(K_d|s| + K + D)/m, -(K_d|s| + K - D)/m].
// Comparison with the linear ODEs gives
//   reaching 0 no later than   T_up  = m/K_d ln(1 + K_d |s0| / (K - D)),
//   reaching tol no earlier than T_low = m/K_d ln((K + D + K_d |s0|) / (K + D + K_d tol)).
// After reaching, RK4 with step h chatters within one step's travel, |s| <= h (K + D + K_d tol)/m.
TEST(VelocityControllerSmc, IdealSignReachesZeroInFiniteTimeUnderBoundedDisturbance) {
  const SmcGains g = smcGains(true);
  const FirstOrderSmc smc(kDim, g);
  const VecX m = vec(1.0, 2.0, 0.5);
  const VecX dist = vec(5.0, 10.0, 8.0);  // D < K
  const VecX s0 = vec(1.0, -0.5, 0.8);
  const auto d = [&](double t) -> VecX {
    return dist.cwiseProduct(vec(std::sin(3.0 * t), std::cos(2.0 * t), std::sin(5.0 * t + 1.0)));
  };
  const Law law = [&](double, const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& xc,
                      Eigen::Ref<VecX> tau, Eigen::Ref<VecX> xc_dot) {
    smc.evaluate(s, VecX::Zero(kDim), xc, tau, xc_dot);
  };
  const double h = 1e-5;
  VecX tol(kDim), t_up(kDim), t_low(kDim);
  for (int i = 0; i < kDim; ++i) {
    tol[i] = 2.0 * h * (g.k[i] + dist[i] + g.k_d[i]) / m[i];
    t_up[i] = m[i] / g.k_d[i] * std::log(1.0 + g.k_d[i] * std::abs(s0[i]) / (g.k[i] - dist[i]));
    t_low[i] = m[i] / g.k_d[i] *
               std::log((g.k[i] + dist[i] + g.k_d[i] * std::abs(s0[i])) /
                        (g.k[i] + dist[i] + g.k_d[i] * tol[i]));
    ASSERT_LT(t_low[i], t_up[i]);
  }
  int failures_before = 0, failures_after = 0;
  VecX reached = VecX::Constant(kDim, -1.0);
  simulate(m, d, law, 0, s0, 0.3, h, [&](double t, const VecX& x) {
    for (int i = 0; i < kDim; ++i) {
      const double a = std::abs(x[i]);
      if (t < t_low[i] && a <= tol[i]) ++failures_before;
      if (t >= t_up[i] + h && a > tol[i]) ++failures_after;
      if (reached[i] < 0.0 && a <= tol[i]) reached[i] = t;
    }
  });
  EXPECT_EQ(failures_before, 0);
  EXPECT_EQ(failures_after, 0);
  for (int i = 0; i < kDim; ++i) {
    EXPECT_GE(reached[i], t_low[i]) << i;
    EXPECT_LE(reached[i], t_up[i] + h) << i;
    EXPECT_LT(tol[i], 2e-3);
  }
}

// With sat(s/phi) and a constant disturbance |d| < K, the equilibrium lies in the boundary layer:
//   0 = -K_d s - K s/phi + d   =>   s* = d phi / (K + K_d phi)  (~ d phi / K when K_d phi << K).
TEST(VelocityControllerSmc, BoundaryLayerLeavesTheExpectedResidual) {
  const SmcGains g = smcGains(false);
  const FirstOrderSmc smc(kDim, g);
  const VecX m = vec(1.0, 2.0, 0.5);
  const VecX dist = vec(5.0, -10.0, 8.0);
  const Law law = [&](double, const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& xc,
                      Eigen::Ref<VecX> tau, Eigen::Ref<VecX> xc_dot) {
    smc.evaluate(s, VecX::Zero(kDim), xc, tau, xc_dot);
  };
  VecX final_x;
  simulate(
      m, [&](double) { return dist; }, law, 0, vec(1.0, -0.5, 0.8), 3.0, 1e-4,
      [&](double, const VecX& x) { final_x = x; });
  for (int i = 0; i < kDim; ++i) {
    const double expected = dist[i] * g.phi[i] / (g.k[i] + g.k_d[i] * g.phi[i]);
    EXPECT_NEAR(final_x[i], expected, 1e-9) << i;
    // |s* - d phi/K| = |d| phi/K * K_d phi/(K + K_d phi) <= |d| phi/K * K_d phi/K.
    const double approx = dist[i] * g.phi[i] / g.k[i];
    EXPECT_NEAR(final_x[i], approx, std::abs(approx) * g.k_d[i] * g.phi[i] / g.k[i] + 1e-9) << i;
    EXPECT_LT(std::abs(final_x[i]), g.phi[i]);                  // inside the layer
    EXPECT_GT(std::abs(final_x[i]), 0.5 * std::abs(expected));  // not removed
  }
}

// ---- adaptive GSTA ----------------------------------------------------------------------------

GstaGains gstaGains() {
  GstaGains g;
  g.beta = filled(1.0);
  g.epsilon = filled(1e-2);
  g.lambda = filled(20.0);
  g.gamma1 = filled(1.0);
  g.omega1 = filled(1.0);
  g.alpha_m = filled(1e-3);
  g.k1_0 = filled(10.0);
  return g;
}

TEST(VelocityControllerGsta, Phi2IsPhi1PrimeTimesPhi1) {
  for (double beta : {0.5, 1.0, 80.0}) {
    for (double s : {-2.0, -0.3, -1e-3, 1e-3, 0.04, 0.7, 3.0}) {
      const double dh = 1e-7 * std::abs(s);
      const double d1 =
          (AdaptiveGsta::phi1(s + dh, beta) - AdaptiveGsta::phi1(s - dh, beta)) / (2.0 * dh);
      const double expected = d1 * AdaptiveGsta::phi1(s, beta);
      EXPECT_NEAR(AdaptiveGsta::phi2(s, beta), expected, 1e-6 * std::abs(expected))
          << "beta " << beta << " s " << s;
    }
  }
  EXPECT_DOUBLE_EQ(AdaptiveGsta::phi1(0.0, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(AdaptiveGsta::phi2(0.0, 2.0), 0.5);  // sgn(0) = +1
  EXPECT_DOUBLE_EQ(AdaptiveGsta::phi1(-4.0, 2.0), -2.0 - 8.0);
}

TEST(VelocityControllerGsta, K1GrowsOnlyOutsideTheDeadBandAndK2IsAlgebraic) {
  GstaGains g = gstaGains();
  g.gamma1 = vec(1.0, 2.0, 8.0);
  g.omega1 = vec(1.0, 3.0, 0.5);
  g.alpha_m = vec(0.005, 0.005, 5e-5);
  const AdaptiveGsta gsta(kDim, g);
  ASSERT_EQ(gsta.numStates(), 2 * kDim);
  VecX x(2 * kDim), xd(2 * kDim), tau(kDim);
  gsta.initialState(x);
  EXPECT_TRUE(x.head(kDim).isZero());
  EXPECT_EQ(x.tail(kDim), g.k1_0);
  x << 0.3, -0.2, 0.1, 4.0, 5.0, 6.0;
  const VecX s = vec(0.006, -0.004, -6e-5);
  gsta.evaluate(s, x, tau, xd);
  EXPECT_DOUBLE_EQ(xd[kDim + 0], 1.0 * std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(xd[kDim + 1], 0.0);
  EXPECT_DOUBLE_EQ(xd[kDim + 2], 0.5 * std::sqrt(4.0));
  const VecX k2 = gsta.k2(x.tail(kDim));
  for (int i = 0; i < kDim; ++i) {
    const double k1 = x[kDim + i];
    EXPECT_DOUBLE_EQ(k2[i],
                     2.0 * g.epsilon[i] * k1 + g.lambda[i] + 4.0 * g.epsilon[i] * g.epsilon[i]);
    EXPECT_DOUBLE_EQ(tau[i], -k1 * AdaptiveGsta::phi1(s[i], g.beta[i]) + x[i]);
    EXPECT_DOUBLE_EQ(xd[i], -k2[i] * AdaptiveGsta::phi2(s[i], g.beta[i]));
  }
}

// Bounded, Lipschitz disturbance (|d| <= 1, |d_dot| <= 3 per unit mass with the masses below)
// against k2 ~ 20 (per unit mass >= 10). The GSTA reaches s = 0 in finite time: after a
// deadline |s| stays below tol (RK4 discretisation level) for good. No closed-form reaching time
// for the adaptive GSTA is used here: the deadline is a fixed 3 s (reaching is observed well
// before it). The lower bound is rigorous: |s(t)| >= |s0| - t max|s_dot|.
TEST(VelocityControllerGsta, ReachesZeroInFiniteTimeUnderBoundedDisturbance) {
  const GstaGains g = gstaGains();
  const AdaptiveGsta gsta(kDim, g);
  const VecX m = vec(1.0, 1.5, 0.8);
  const VecX s0 = vec(1.0, -0.5, 0.8);
  const auto d = [](double t) -> VecX {
    return vec(std::sin(2.0 * t), 0.8 * std::cos(3.0 * t), std::sin(1.5 * t + 0.5));
  };
  const Law law = [&](double, const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& xc,
                      Eigen::Ref<VecX> tau,
                      Eigen::Ref<VecX> xc_dot) { gsta.evaluate(s, xc, tau, xc_dot); };
  VecX x0(3 * kDim);
  x0.head(kDim) = s0;
  gsta.initialState(x0.tail(2 * kDim));
  const double h = 1e-4, t_end = 6.0, deadline = 3.0, tol = 1e-6;
  std::vector<double> times;
  std::vector<VecX> traj;
  simulate(m, d, law, 2 * kDim, x0, t_end, h, [&](double t, const VecX& x) {
    times.push_back(t);
    traj.push_back(x);
  });
  for (int i = 0; i < kDim; ++i) {
    double max_rate = 0.0, reached = -1.0, k1_at_reach = 0.0;
    int late_failures = 0;
    for (std::size_t k = 1; k < traj.size(); ++k) {
      max_rate = std::max(max_rate, std::abs(traj[k][i] - traj[k - 1][i]) / h);
      const double a = std::abs(traj[k][i]);
      if (reached < 0.0 && a <= tol) {
        reached = times[k];
      }
      if (times[k] >= deadline && a > tol) ++late_failures;
    }
    const double t_low = (std::abs(s0[i]) - tol) / max_rate;
    int early_failures = 0;
    for (std::size_t k = 0; k < traj.size() && times[k] < t_low; ++k) {
      if (std::abs(traj[k][i]) <= tol) ++early_failures;
    }
    EXPECT_EQ(early_failures, 0) << i;
    EXPECT_EQ(late_failures, 0) << i;
    ASSERT_GT(reached, 0.0) << i;
    EXPECT_LT(reached, deadline) << i;
    // k1 grew while |s| > alpha_m and then froze: its value at the end equals its value at the
    // first time |s| entered the band for good.
    std::size_t last_out = 0;
    for (std::size_t k = 0; k < traj.size(); ++k) {
      if (std::abs(traj[k][i]) > g.alpha_m[i]) last_out = k;
    }
    k1_at_reach = traj[std::min(last_out + 1, traj.size() - 1)][2 * kDim + i];
    EXPECT_NEAR(traj.back()[2 * kDim + i], k1_at_reach, 1e-12) << i;
    EXPECT_GT(k1_at_reach, g.k1_0[i]) << i;
    EXPECT_LE(k1_at_reach - g.k1_0[i],
              std::sqrt(0.5) * (times[std::min(last_out + 1, traj.size() - 1)] + h) + 1e-9);
    // The integral state z cancels the disturbance on the sliding surface: z -> -d, up to the
    // discrete chattering of k1 phi1(s) ~ k1 sqrt(|s|), |s| <= tol (observed ~1e-3).
    EXPECT_NEAR(traj.back()[kDim + i], -d(t_end)[i], 5e-3) << i;
  }
}

// ---- GSTA sign regularisations (fast mode) ----------------------------------------------------

// kBand is the exact law outside its band: sgn for s >= 0 (sgn(0) = +1) and s <= -2 delta, the
// root for |s| >= delta, bit for bit; inside, its cubics meet the law with equal value and slope
// (C1, checked by one-sided differences) and stay monotone.
TEST(VelocityControllerGstaRegularised, BandIsTheExactLawOutsideItsBandAndC1) {
  const double delta = 1e-6;
  for (double s : {0.0, 1e-12, 1e-6, 3e-6, 0.01, -2e-6, -2.000001e-6, -1e-3, -5.0}) {
    EXPECT_EQ(AdaptiveGsta::sign(s, GstaSign::kBand, delta), signPlus(s)) << s;
  }
  for (double s : {1e-6, -1e-6, 2.5e-6, -4e-5, 0.3}) {
    EXPECT_EQ(AdaptiveGsta::signedRoot(s, GstaSign::kBand, delta),
              AdaptiveGsta::signedRoot(s, GstaSign::kExact, delta))
        << s;
    EXPECT_EQ(AdaptiveGsta::phi1(s, 80.0, GstaSign::kBand, delta), AdaptiveGsta::phi1(s, 80.0))
        << s;
  }
  for (double s : {0.0, 5e-6, -3e-6, 0.2}) {  // outside both bands: phi2 as written
    EXPECT_EQ(AdaptiveGsta::phi2(s, 80.0, GstaSign::kBand, delta), AdaptiveGsta::phi2(s, 80.0))
        << s;
  }
  // Value and slope continuous at the band ends (one-sided differences, step 1e-4 delta).
  const double e = 1e-4 * delta;
  const auto slopes = [e](const std::function<double(double)>& f, double at) {
    return std::pair<double, double>{(f(at) - f(at - e)) / e, (f(at + e) - f(at)) / e};
  };
  const auto sgn = [delta](double s) { return AdaptiveGsta::sign(s, GstaSign::kBand, delta); };
  const auto root = [delta](double s) {
    return AdaptiveGsta::signedRoot(s, GstaSign::kBand, delta);
  };
  for (double at : {0.0, -2.0 * delta}) {
    EXPECT_NEAR(sgn(at - 1e-3 * e), sgn(at + 1e-3 * e), 1e-6) << at;
    const auto [left, right] = slopes(sgn, at);
    EXPECT_NEAR(left, right, 1e-3 / delta) << at;  // both ~0 against a peak slope 1.5 / delta
  }
  for (double at : {-delta, delta}) {
    // Across 2e-3 e the root moves by its slope 0.5 / sqrt(delta) times 2e-3 e: no jump.
    EXPECT_NEAR(root(at - 1e-3 * e), root(at + 1e-3 * e), 2e-3 * e / std::sqrt(delta)) << at;
    const auto [left, right] = slopes(root, at);
    EXPECT_NEAR(left, right, 1e-3 / std::sqrt(delta)) << at;
    EXPECT_NEAR(left, 0.5 / std::sqrt(delta), 1e-3 / std::sqrt(delta)) << at;  // d sqrt(s)/ds
  }
  double prev_sgn = -1.0, prev_root = root(-2.0 * delta);
  for (int k = 0; k <= 400; ++k) {
    const double s = -2.0 * delta + k * 1e-2 * delta;
    EXPECT_GE(sgn(s), prev_sgn) << s;
    EXPECT_GE(root(s), prev_root) << s;
    prev_sgn = sgn(s);
    prev_root = root(s);
  }
  EXPECT_EQ(sgn(-delta), 0.0);  // the band's centre: where a sliding component settles
}

// kSmooth is C-infinity and odd, and outside its band within the relative bounds of the
// header: |sgn_d - sgn| <= d^2 / (2 s^2), |root_d - root| <= |root| d^2 / (4 s^2).
TEST(VelocityControllerGstaRegularised, SmoothIsWithinItsBoundOfTheExactLaw) {
  const double delta = 1e-6;
  EXPECT_EQ(AdaptiveGsta::sign(0.0, GstaSign::kSmooth, delta), 0.0);
  for (double s : {3e-6, 1e-5, 1e-3, 0.7}) {
    for (double x : {s, -s}) {
      const double bound = delta * delta / (2.0 * x * x);
      EXPECT_LE(std::abs(AdaptiveGsta::sign(x, GstaSign::kSmooth, delta) - signPlus(x)), bound)
          << x;
      const double exact = AdaptiveGsta::signedRoot(x, GstaSign::kExact, delta);
      EXPECT_LE(std::abs(AdaptiveGsta::signedRoot(x, GstaSign::kSmooth, delta) - exact),
                std::abs(exact) * (0.5 * bound + 1e-15))
          << x;
      EXPECT_EQ(AdaptiveGsta::sign(-x, GstaSign::kSmooth, delta),
                -AdaptiveGsta::sign(x, GstaSign::kSmooth, delta));
    }
  }
}

// The banded law under CVODE BDF (the fast mode; the exact law makes CVODE fail): finite-time
// convergence as for the exact law under RK4 above, to the band's level: after the deadline
// |s| <= 3 delta for good, never before the rigorous lower bound on the reaching time, and the
// integral state cancels the disturbance.
TEST(VelocityControllerGstaRegularised, BandedLawUnderCvodeReachesTheBandInFiniteTime) {
  GstaGains g = gstaGains();
  const double delta = 1e-6;
  g.sign = GstaSign::kBand;
  g.sign_band = filled(delta);
  const AdaptiveGsta gsta(kDim, g);
  const VecX m = vec(1.0, 1.5, 0.8);
  const VecX s0 = vec(1.0, -0.5, 0.8);
  const auto d = [](double t) -> VecX {
    return vec(std::sin(2.0 * t), 0.8 * std::cos(3.0 * t), std::sin(1.5 * t + 0.5));
  };
  OdeRhs plant = [&](double t, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> xd) {
    VecX tau(kDim);
    gsta.evaluate(x.head(kDim), x.tail(2 * kDim), tau, xd.tail(2 * kDim));
    xd.head(kDim) = (tau + d(t)).cwiseQuotient(m);
  };
  CvodeSettings cs;
  cs.rtol = 1e-6;
  cs.atol = 1e-9;
  cs.max_order = 2;
  auto integrator = makeCvodeIntegrator(plant, 3 * kDim, cs);
  VecX x(3 * kDim);
  x.head(kDim) = s0;
  gsta.initialState(x.tail(2 * kDim));
  integrator->reset(0.0, x);
  const double h = 1e-3, t_end = 6.0, deadline = 3.0;
  std::vector<VecX> traj{x};
  for (int k = 1; k <= static_cast<int>(std::lround(t_end / h)); ++k) {
    integrator->advanceTo(k * h, x);
    traj.push_back(x);
  }
  EXPECT_LT(integrator->stats().steps, 20000);  // it steps over the sliding motion
  for (int i = 0; i < kDim; ++i) {
    double max_rate = 0.0, reached = -1.0;
    int late_failures = 0;
    for (std::size_t k = 1; k < traj.size(); ++k) {
      const double t = static_cast<double>(k) * h;
      max_rate = std::max(max_rate, std::abs(traj[k][i] - traj[k - 1][i]) / h);
      if (reached < 0.0 && std::abs(traj[k][i]) <= 3.0 * delta) reached = t;
      if (t >= deadline && std::abs(traj[k][i]) > 3.0 * delta) ++late_failures;
    }
    EXPECT_EQ(late_failures, 0) << i;
    ASSERT_GT(reached, 0.0) << i;
    EXPECT_LT(reached, deadline) << i;
    EXPECT_GE(reached, (std::abs(s0[i]) - 3.0 * delta) / max_rate) << i;
    // In the band tau = -k1 phi1(s) + z with |k1 phi1(s)| <= k1 (sqrt(delta) 5/4 + beta 2 delta).
    EXPECT_NEAR(traj.back()[kDim + i], -d(t_end)[i], 2e-2) << i;
  }
}

// ---- PID --------------------------------------------------------------------------------------

PidGains pidGains() {
  PidGains g;
  g.k_p = vec(250.0, 100.0, 40.0);
  g.k_i = vec(10.0, 20.0, 5.0);
  g.k_d = vec(80.0, 0.0, 3.0);
  return g;
}

TEST(VelocityControllerPid, EvaluatesTheLawWithFeedForward) {
  const Pid pid(kDim, pidGains());
  const VecX s = vec(0.1, -0.2, 0.3), zr_dot = vec(1.0, 2.0, -1.0), integ = vec(0.5, 1.0, -2.0);
  VecX tau(kDim), xd(kDim);
  pid.evaluate(s, zr_dot, integ, tau, xd);
  EXPECT_DOUBLE_EQ(tau[0], -25.0 - 5.0 + 80.0);
  EXPECT_DOUBLE_EQ(tau[1], 20.0 - 20.0 + 0.0);
  EXPECT_DOUBLE_EQ(tau[2], -12.0 + 10.0 - 3.0);
  EXPECT_EQ(xd, s);
}

// m s_dot = -k_p s - k_i I + d, I_dot = s: the equilibrium is s = 0, I = d / k_i.
TEST(VelocityControllerPid, RemovesAConstantDisturbance) {
  const PidGains g = pidGains();
  const Pid pid(kDim, g);
  const VecX m = vec(1.0, 2.0, 0.5);
  const VecX dist = vec(5.0, -10.0, 8.0);
  const Law law = [&](double, const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& xc,
                      Eigen::Ref<VecX> tau, Eigen::Ref<VecX> xc_dot) {
    pid.evaluate(s, VecX::Zero(kDim), xc, tau, xc_dot);
  };
  VecX x0(2 * kDim);
  x0.head(kDim) = vec(1.0, -0.5, 0.8);
  pid.initialState(x0.tail(kDim));
  VecX final_x;
  // Slowest mode ~ k_i / k_p = 0.04 .. 0.2 1/s: run long enough.
  simulate(
      m, [&](double) { return dist; }, law, kDim, x0, 400.0, 1e-3,
      [&](double, const VecX& x) { final_x = x; });
  for (int i = 0; i < kDim; ++i) {
    EXPECT_NEAR(final_x[i], 0.0, 1e-8) << i;
    EXPECT_NEAR(final_x[kDim + i], dist[i] / g.k_i[i], 1e-6) << i;
  }
}

// ---- feedback linearisation -------------------------------------------------------------------

// Plant M zeta_dot + n(zeta) = tau with a full SPD M and n = C zeta + D zeta + g nonlinear;
// zeta_r(t) moving. With the perfect model, s_dot = -k_p s exactly: s(t) = s0 exp(-k_p t).
TEST(VelocityControllerFeedbackLinearisation, PerfectModelGivesExponentialDecay) {
  const FeedbackLinearisationGains g{vec(10.0, 2.0, 5.0)};
  const FeedbackLinearisation fl(kDim, g);
  MatX mass(3, 3);
  mass << 4.0, 0.5, 0.2, 0.5, 3.0, -0.4, 0.2, -0.4, 2.0;
  const auto nonlinear = [](const VecX& z) -> VecX {
    VecX n(3);
    n << 2.0 * z[1] * z[2] + 3.0 * std::abs(z[0]) * z[0] + 1.0,
        -z[0] * z[2] + 0.5 * z[1] * z[1] * z[1] - 2.0, z[0] * z[1] + 4.0 * z[2] + 0.3;
    return n;
  };
  const auto zeta_r = [](double t) { return vec(std::sin(t), 0.5 * std::cos(2.0 * t), t); };
  const auto zeta_r_dot = [](double t) { return vec(std::cos(t), -std::sin(2.0 * t), 1.0); };
  // State x = zeta; s = zeta - zeta_r(t).
  OdeRhs rhs = [&](double t, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> xd) {
    const VecX zeta = x;
    const VecX s = zeta - zeta_r(t);
    const VecX n = nonlinear(zeta);
    VecX tau(kDim), none(0), none_dot(0);
    fl.evaluate(s, zeta_r_dot(t), mass, n, none, tau, none_dot);
    xd = mass.llt().solve(tau - n);
  };
  const VecX s0 = vec(1.0, -0.5, 0.8);
  VecX x = s0 + zeta_r(0.0);
  auto integrator = makeRk4Integrator(rhs, kDim, 1e-3);
  integrator->reset(0.0, x);
  double worst = 0.0;
  for (int k = 1; k <= 200; ++k) {
    const double t = 0.01 * k;
    integrator->advanceTo(t, x);
    const VecX s = x - zeta_r(t);
    for (int i = 0; i < kDim; ++i) {
      const double exact = s0[i] * std::exp(-g.k_p[i] * t);
      worst = std::max(worst, std::abs(s[i] - exact));
    }
  }
  EXPECT_LT(worst, 1e-9);  // RK4 truncation only
  // The law itself, once: tau = M (-k_p s + zeta_r_dot) + n.
  VecX tau(kDim), none(0), none_dot(0);
  const VecX s = vec(0.1, 0.2, -0.3), zr = vec(1.0, -1.0, 0.5), n = vec(3.0, 2.0, 1.0);
  fl.evaluate(s, zr, mass, n, none, tau, none_dot);
  const VecX expected = mass * (-g.k_p.cwiseProduct(s) + zr) + n;
  EXPECT_LT((tau - expected).norm(), 1e-12);
}

// ---- validation -------------------------------------------------------------------------------

template <typename F>
std::string thrownMessage(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no exception>";
}

TEST(VelocityControllerValidation, RejectsWrongLengthsAndNonPositiveGains) {
  SmcGains smc = smcGains(false);
  smc.k = VecX::Constant(2, 1.0);
  EXPECT_NE(thrownMessage([&] { FirstOrderSmc(kDim, smc); }).find("'k' must have 3 components"),
            std::string::npos);
  smc = smcGains(false);
  smc.phi[1] = 0.0;
  EXPECT_NE(thrownMessage([&] { FirstOrderSmc(kDim, smc); }).find("'phi' component 1 must be"),
            std::string::npos);
  smc = smcGains(false);
  smc.k_d[0] = 0.0;  // K_d = 0 is allowed
  EXPECT_NO_THROW(FirstOrderSmc(kDim, smc));
  smc.k_d[0] = -1.0;
  EXPECT_THROW(FirstOrderSmc(kDim, smc), std::invalid_argument);

  for (int which = 0; which < 7; ++which) {
    GstaGains g = gstaGains();
    VecX* fields[] = {&g.beta, &g.epsilon, &g.lambda, &g.gamma1, &g.omega1, &g.alpha_m, &g.k1_0};
    (*fields[which])[2] = 0.0;
    EXPECT_THROW(AdaptiveGsta(kDim, g), std::invalid_argument) << which;
    *fields[which] = filled(1.0).head(2);
    EXPECT_THROW(AdaptiveGsta(kDim, g), std::invalid_argument) << which;
  }
  GstaGains gn = gstaGains();
  gn.lambda[0] = std::nan("");
  EXPECT_NE(thrownMessage([&] { AdaptiveGsta(kDim, gn); }).find("AdaptiveGsta gain 'lambda'"),
            std::string::npos);

  PidGains p = pidGains();
  p.k_p[0] = -1.0;
  EXPECT_THROW(Pid(kDim, p), std::invalid_argument);
  p = pidGains();
  p.k_i = VecX::Constant(4, 1.0);
  EXPECT_THROW(Pid(kDim, p), std::invalid_argument);
  p = pidGains();
  p.k_i.setZero();
  p.k_d.setZero();
  EXPECT_NO_THROW(Pid(kDim, p));

  EXPECT_THROW(FeedbackLinearisation(kDim, {filled(0.0)}), std::invalid_argument);
  EXPECT_THROW(FeedbackLinearisation(kDim, {VecX::Ones(5)}), std::invalid_argument);
  EXPECT_THROW(FeedbackLinearisation(0, {VecX()}), std::invalid_argument);

  // Argument sizes are checked at evaluation.
  const Pid pid(kDim, pidGains());
  VecX tau(kDim), xd(kDim);
  EXPECT_THROW(pid.evaluate(VecX::Zero(2), VecX::Zero(kDim), VecX::Zero(kDim), tau, xd),
               std::invalid_argument);
  const AdaptiveGsta gsta(kDim, gstaGains());
  VecX xg(kDim);
  EXPECT_THROW(gsta.initialState(xg), std::invalid_argument);
}

// ---- the VelocityLaw interface ---------------------------------------------------------------

// Through the interface each law computes what its typed evaluate gives (the arithmetic
// DynamicControl used before the interface): SMC with g_hat, GSTA and PID plus g_hat only when
// the restoring term is on, FL with M and n.
TEST(VelocityLawInterface, GivesTheTypedLawsTau) {
  const VecX s = vec(0.3, -0.02, 0.0), zeta_r_dot = vec(-1.0, 0.5, 2.0), g = vec(4.0, -7.0, 1.5);
  MatX M(kDim, kDim);
  M << 3.0, 0.2, 0.1, 0.2, 4.0, -0.3, 0.1, -0.3, 5.0;
  const VecX n = vec(0.7, -0.1, 2.5);
  VelocityLawInputs in;
  in.s = &s;
  in.zeta_r_dot = &zeta_r_dot;
  in.g_hat = &g;
  in.mass_matrix = &M;
  in.nonlinear_force = &n;
  VecX tau(kDim), expected(kDim);

  const FirstOrderSmc smc(kDim, smcGains(false));
  VecX none(0), none_dot(0);
  smc.evaluate(s, g, none, expected, none_dot);
  for (bool on : {false, true}) {  // SMC always uses g_hat (zero when off, see DynamicControl)
    in.restoring_on = on;
    smc.evaluate(in, none, tau, none_dot);
    EXPECT_EQ(tau, expected);
  }

  const AdaptiveGsta gsta(kDim, gstaGains());
  VecX xg(2 * kDim), xg_dot(2 * kDim), xg_dot_typed(2 * kDim);
  gsta.initialState(xg);
  xg.head(kDim) = vec(0.5, -0.5, 0.1);
  gsta.evaluate(s, xg, expected, xg_dot_typed);
  in.restoring_on = false;
  gsta.evaluate(in, xg, tau, xg_dot);
  EXPECT_EQ(tau, expected);
  EXPECT_EQ(xg_dot, xg_dot_typed);
  in.restoring_on = true;
  gsta.evaluate(in, xg, tau, xg_dot);
  EXPECT_EQ(tau, VecX(expected + g));

  const Pid pid(kDim, pidGains());
  VecX xp = vec(0.1, 0.2, -0.3), xp_dot(kDim), xp_dot_typed(kDim);
  pid.evaluate(s, zeta_r_dot, xp, expected, xp_dot_typed);
  in.restoring_on = false;
  pid.evaluate(in, xp, tau, xp_dot);
  EXPECT_EQ(tau, expected);
  EXPECT_EQ(xp_dot, xp_dot_typed);
  in.restoring_on = true;
  pid.evaluate(in, xp, tau, xp_dot);
  EXPECT_EQ(tau, VecX(expected + g));

  const FeedbackLinearisation fl(kDim, {vec(10.0, 20.0, 5.0)});
  fl.evaluate(s, zeta_r_dot, M, n, none, expected, none_dot);
  fl.evaluate(in, none, tau, none_dot);
  EXPECT_EQ(tau, expected);

  // With an inverse dynamics (DynamicControl's RNEA) it hands v = -k_p s + zeta_r_dot over and
  // returns what that gives: here M v + n of the same M and n, summed in another order.
  struct DenseInverseDynamics final : ModelInverseDynamics {
    const MatX* M;
    const VecX* n;
    VecX v_seen;
    void apply(Eigen::Ref<VecX> v_to_tau) override {
      v_seen = v_to_tau;
      v_to_tau = *M * v_seen + *n;
    }
  } id;
  id.M = &M;
  id.n = &n;
  in.inverse_dynamics = &id;
  fl.evaluate(in, none, tau, none_dot);
  EXPECT_EQ(id.v_seen, VecX(zeta_r_dot - vec(10.0, 20.0, 5.0).cwiseProduct(s)));
  EXPECT_LE((tau - expected).cwiseAbs().maxCoeff(), 1e-14 * expected.cwiseAbs().maxCoeff());
  in.mass_matrix = nullptr;  // not read when the inverse dynamics is there
  in.nonlinear_force = nullptr;
  fl.evaluate(in, none, tau, none_dot);
  EXPECT_LE((tau - expected).cwiseAbs().maxCoeff(), 1e-14 * expected.cwiseAbs().maxCoeff());
}

TEST(VelocityLawInterface, NamesNeedsAndRestoringDefaults) {
  const FirstOrderSmc smc(kDim, smcGains(false));
  const AdaptiveGsta gsta(kDim, gstaGains());
  const Pid pid(kDim, pidGains());
  const FeedbackLinearisation fl(kDim, {filled(10.0)});
  const std::vector<const VelocityLaw*> laws = {&smc, &gsta, &pid, &fl};
  const std::vector<std::string> names = {"smc", "gsta", "pid", "feedback_linearisation"};
  // The paper's laws as written: g_hat in SMC (eq. 20) and FL (eq. 37), none in GSTA and PID.
  const std::vector<double> restoring = {1.0, 0.0, 0.0, 1.0};
  const std::vector<bool> zeta_r_dot = {false, false, true, true};
  for (size_t i = 0; i < laws.size(); ++i) {
    EXPECT_EQ(laws[i]->name(), names[i]);
    EXPECT_EQ(laws[i]->defaultRestoringScale(), restoring[i]) << names[i];
    EXPECT_EQ(laws[i]->needs().zeta_r_dot, zeta_r_dot[i]) << names[i];
    EXPECT_EQ(laws[i]->needs().model_dynamics, i == 3) << names[i];
    EXPECT_EQ(laws[i]->dim(), kDim);
  }
  // A needed input that is not given is an error, not a null dereference.
  VelocityLawInputs in;
  const VecX s = filled(0.1);
  in.s = &s;
  VecX tau(kDim), xp(kDim), xd(kDim), none(0);
  EXPECT_THROW(pid.evaluate(in, xp, tau, xd), std::invalid_argument);
  EXPECT_THROW(fl.evaluate(in, none, tau, none), std::invalid_argument);
}

TEST(VelocityLawInterface, GstaAndPidRecordTheirStatesAndK2) {
  const AdaptiveGsta gsta(kDim, gstaGains());
  const std::vector<VelocityLawSignal> signals = gsta.signals();
  ASSERT_EQ(signals.size(), 2u);
  EXPECT_EQ(signals[0].path, "/control/gsta_state");
  EXPECT_EQ(signals[0].size, 2 * kDim);
  EXPECT_EQ(signals[1].path, "/control/gsta_k2");
  VecX x(2 * kDim), out;
  x << 0.1, 0.2, 0.3, 1.0, 2.0, 3.0;
  gsta.signalValue(0, x, out);
  EXPECT_EQ(out, x);
  gsta.signalValue(1, x, out);
  EXPECT_EQ(out, gsta.k2(x.tail(kDim)));

  const Pid pid(kDim, pidGains());
  ASSERT_EQ(pid.signals().size(), 1u);
  EXPECT_EQ(pid.signals()[0].path, "/control/pid_integral");
  pid.signalValue(0, x.head(kDim), out);
  EXPECT_EQ(out, VecX(x.head(kDim)));
  EXPECT_TRUE(FirstOrderSmc(kDim, smcGains(false)).signals().empty());
}

TEST(VelocityControllerGstaRegularised, TheBandMustStayFarBelowTheAdaptationThreshold) {
  GstaGains g = gstaGains();  // alpha_m = 1e-3
  g.sign = GstaSign::kBand;
  EXPECT_THROW(AdaptiveGsta(kDim, g), std::invalid_argument);  // no band given
  g.sign_band = filled(0.99e-4);                                // just below 0.1 alpha_m
  EXPECT_NO_THROW(AdaptiveGsta(kDim, g));
  g.sign_band[1] = 1.01e-4;
  EXPECT_NE(thrownMessage([&] { AdaptiveGsta(kDim, g); }).find("at most 0.1 alpha_m"),
            std::string::npos);
  g.sign_band[1] = 0.0;
  EXPECT_THROW(AdaptiveGsta(kDim, g), std::invalid_argument);
  g.sign = GstaSign::kExact;  // the exact law ignores the band
  EXPECT_NO_THROW(AdaptiveGsta(kDim, g));
}

}  // namespace
}  // namespace aiauv::test
