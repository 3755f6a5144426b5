// Third-order reference filters (kinematic_control/reference_filter.hpp): the step response
// against the closed form for zeta = 1, zeta != 1 against the first-order x second-order cascade
// integrated separately, the DC gain and ramp lag, the velocity clamp (RK4 and CVODE), short-way
// angles across +-pi, parameter checks, and no allocation in the hot path.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/kinematic_control/reference_filter.hpp"
#include "aiauv/math/rotation.hpp"
#include "aiauv/sim/integrator.hpp"
#include "support/allocation_counter.hpp"

namespace aiauv::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kStep = 1e-3;  // RK4 step [s]

ReferenceFilterComponent component(double w, double zeta = 1.0, double v_max = kInf,
                                   bool angular = false) {
  ReferenceFilterComponent c;
  c.natural_frequency_rad_s = w;
  c.damping = zeta;
  c.max_velocity = v_max;
  c.angular = angular;
  return c;
}

VecX vec(std::initializer_list<double> values) {
  VecX v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index k = 0;
  for (double x : values)
    v[k++] = x;
  return v;
}

/// RK4 of the bank for a set-point r(t).
std::unique_ptr<Integrator> rk4(const ReferenceFilterBank& bank,
                                std::function<void(double, Eigen::Ref<VecX>)> set_point) {
  VecX r(bank.size());
  return makeRk4Integrator(
      [&bank, set_point, r](double t, const Eigen::Ref<const VecX>& x,
                            Eigen::Ref<VecX> x_dot) mutable {
        set_point(t, r);
        bank.derivative(x, r, x_dot);
      },
      bank.stateSize(), kStep);
}

std::function<void(double, Eigen::Ref<VecX>)> constant(const VecX& r) {
  return [r](double, Eigen::Ref<VecX> out) { out = r; };
}

/// Unit step response of w^3 / (s + w)^3 from rest and its first three derivatives:
/// y = 1 - e^{-wt} (1 + wt + (wt)^2 / 2), y' = w e^{-wt} (wt)^2 / 2,
/// y'' = w^2 e^{-wt} (wt - (wt)^2 / 2), y''' = w^3 e^{-wt} (1 - 2 wt + (wt)^2 / 2).
struct StepResponse {
  double y, dy, ddy, dddy;
};
StepResponse criticalStep(double w, double t) {
  const double s = w * t, e = std::exp(-s);
  return {1.0 - e * (1.0 + s + 0.5 * s * s), w * e * 0.5 * s * s, w * w * e * (s - 0.5 * s * s),
          w * w * w * e * (1.0 - 2.0 * s + 0.5 * s * s)};
}

struct Outputs {
  VecX x, v, a, j;
  explicit Outputs(int n) : x(n), v(n), a(n), j(n) {}
  void read(const ReferenceFilterBank& bank, const VecX& state, const VecX& r) {
    bank.position(state, x);
    bank.velocity(state, v);
    bank.acceleration(state, a);
    bank.jerk(state, r, j);
  }
};

// ---- zeta = 1 against the closed form ---------------------------------------------------------

TEST(ReferenceFilter, CriticallyDampedStepMatchesClosedForm) {
  const ReferenceFilterBank bank({component(0.2), component(0.5), component(2.0)});
  const VecX x0 = vec({0.0, 1.0, -0.5});
  const VecX r = vec({1.0, -1.5, 0.3});
  const VecX amplitude = r - x0;
  VecX state = bank.initialState(x0);
  auto integrator = rk4(bank, constant(r));
  integrator->reset(0.0, state);

  Outputs out(bank.size());
  double worst_x = 0.0, worst_v = 0.0, worst_a = 0.0, worst_j = 0.0;
  for (int k = 0; k <= 600; ++k) {  // t = 0 ... 150 s (w t up to 30, 75 and 300)
    const double t = 0.25 * k;
    if (k > 0) integrator->advanceTo(t, state);
    out.read(bank, state, r);
    for (int i = 0; i < bank.size(); ++i) {
      const StepResponse y = criticalStep(bank.component(i).natural_frequency_rad_s, t);
      worst_x = std::max(worst_x, std::abs(out.x[i] - (x0[i] + amplitude[i] * y.y)));
      worst_v = std::max(worst_v, std::abs(out.v[i] - amplitude[i] * y.dy));
      worst_a = std::max(worst_a, std::abs(out.a[i] - amplitude[i] * y.ddy));
      worst_j = std::max(worst_j, std::abs(out.j[i] - amplitude[i] * y.dddy));
    }
  }
  EXPECT_LT(worst_x, 1e-9);
  EXPECT_LT(worst_v, 1e-9);
  EXPECT_LT(worst_a, 1e-9);
  EXPECT_LT(worst_j, 1e-9);
  // Steady state: x_d = r, at rest.
  EXPECT_NEAR((out.x - r).cwiseAbs().maxCoeff(), 0.0, 1e-9);
}

TEST(ReferenceFilter, InitialStateIsAtRest) {
  const ReferenceFilterBank bank({component(0.5), component(0.3, 0.7, 0.1, true)});
  const VecX x0 = vec({1.25, -2.0});
  const VecX state = bank.initialState(x0);
  ASSERT_EQ(state.size(), 6);
  EXPECT_EQ(state, vec({1.25, 0.0, 0.0, -2.0, 0.0, 0.0}));
  // At rest at the set-point: no motion at all.
  VecX state_dot(6);
  bank.derivative(state, x0, state_dot);
  EXPECT_EQ(state_dot, VecX::Zero(6));
  EXPECT_EQ(ReferenceFilterComponent{}.damping, 1.0);
  EXPECT_FALSE(std::isfinite(ReferenceFilterComponent{}.max_velocity));
}

// ---- general zeta ------------------------------------------------------------------------------

TEST(ReferenceFilter, RightHandSideIsTheThirdOrderPolynomial) {
  const double w = 0.8, zeta = 0.35;
  const ReferenceFilterBank bank({component(w, zeta)});
  const VecX state = vec({0.3, -0.7, 1.1});
  const VecX r = vec({-0.4});
  VecX state_dot(3);
  bank.derivative(state, r, state_dot);
  EXPECT_EQ(state_dot[0], -0.7);
  EXPECT_EQ(state_dot[1], 1.1);
  // x''' = w^3 (r - x) - (2 zeta + 1) w^2 x' - (2 zeta + 1) w x''
  const double c = 2.0 * zeta + 1.0;
  EXPECT_NEAR(state_dot[2], w * w * w * (-0.7) - c * w * w * (-0.7) - c * w * 1.1, 1e-15);
}

TEST(ReferenceFilter, GeneralDampingEqualsCascadeOfLowPassAndSecondOrder) {
  // x_d / r = w / (s + w) * w^2 / (s^2 + 2 zeta w s + w^2), integrated as the cascade
  // r_f' = w (r - r_f), y'' = w^2 (r_f - y) - 2 zeta w y' with its own RK4.
  struct Case {
    double w, zeta, x0, r;
  };
  const std::vector<Case> cases = {
      {0.4, 0.3, 0.0, 1.0}, {1.0, 0.7, 2.0, -1.0}, {0.6, 2.5, -1.0, 0.5}, {3.0, 0.05, 0.5, 0.6}};
  std::vector<ReferenceFilterComponent> comps;
  VecX x0(4), r(4);
  for (size_t i = 0; i < cases.size(); ++i) {
    comps.push_back(component(cases[i].w, cases[i].zeta));
    x0[static_cast<Eigen::Index>(i)] = cases[i].x0;
    r[static_cast<Eigen::Index>(i)] = cases[i].r;
  }
  const ReferenceFilterBank bank(comps);
  VecX state = bank.initialState(x0);
  auto filter = rk4(bank, constant(r));
  filter->reset(0.0, state);

  const int n = bank.size();
  auto cascade_rhs = [&cases, &r, n](double, const Eigen::Ref<const VecX>& c,
                                     Eigen::Ref<VecX> c_dot) {
    for (int i = 0; i < n; ++i) {
      const Case& p = cases[static_cast<size_t>(i)];
      const double rf = c[3 * i], y = c[3 * i + 1], dy = c[3 * i + 2];
      c_dot[3 * i] = p.w * (r[i] - rf);
      c_dot[3 * i + 1] = dy;
      c_dot[3 * i + 2] = p.w * p.w * (rf - y) - 2.0 * p.zeta * p.w * dy;
    }
  };
  VecX cascade(3 * n);
  for (int i = 0; i < n; ++i)
    cascade.segment(3 * i, 3) << x0[i], x0[i], 0.0;
  auto second = makeRk4Integrator(cascade_rhs, 3 * n, kStep);
  second->reset(0.0, cascade);

  Outputs out(n);
  VecX cascade_dot(3 * n);
  double worst = 0.0;
  for (int k = 1; k <= 250; ++k) {  // t up to 250 s: the slowest modes decay as e^{-0.12 t}
    const double t = 1.0 * k;
    filter->advanceTo(t, state);
    second->advanceTo(t, cascade);
    out.read(bank, state, r);
    cascade_rhs(t, cascade, cascade_dot);
    for (int i = 0; i < n; ++i) {
      const Case& p = cases[static_cast<size_t>(i)];
      const double y = cascade[3 * i + 1], dy = cascade[3 * i + 2], ddy = cascade_dot[3 * i + 2];
      // y''' = w^2 (r_f' - y') - 2 zeta w y''
      const double dddy = p.w * p.w * (cascade_dot[3 * i] - dy) - 2.0 * p.zeta * p.w * ddy;
      worst = std::max({worst, std::abs(out.x[i] - y), std::abs(out.v[i] - dy),
                        std::abs(out.a[i] - ddy), std::abs(out.j[i] - dddy)});
    }
  }
  EXPECT_LT(worst, 1e-9);
  // DC gain 1: x_d -> r, x_d', x_d'', x_d''' -> 0.
  EXPECT_LT((out.x - r).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(out.v.cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(out.a.cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(out.j.cwiseAbs().maxCoeff(), 1e-9);
  // The lightly damped case overshoots (peak 1 + e^{-pi zeta / sqrt(1 - zeta^2)} for the
  // second-order part alone): the filter is not simply critically damped.
}

TEST(ReferenceFilter, RampIsFollowedWithTheVelocityErrorConstant) {
  // For x_d / r = w^3 / p(s), a ramp r = c t is followed with the lag c p'(0) / p(0)
  // = c (2 zeta + 1) / w at x_d' = c.
  const double c = 0.3;
  const ReferenceFilterBank bank({component(0.5, 1.0), component(1.5, 0.4)});
  VecX state = bank.initialState(VecX::Zero(2));
  auto integrator = rk4(bank, [c](double t, Eigen::Ref<VecX> out) { out.setConstant(c * t); });
  integrator->reset(0.0, state);
  const double t_end = 120.0;
  integrator->advanceTo(t_end, state);
  VecX r = VecX::Constant(2, c * t_end);
  Outputs out(2);
  out.read(bank, state, r);
  for (int i = 0; i < 2; ++i) {
    const ReferenceFilterComponent& p = bank.component(i);
    EXPECT_NEAR(r[i] - out.x[i], c * (2.0 * p.damping + 1.0) / p.natural_frequency_rad_s, 1e-9);
    EXPECT_NEAR(out.v[i], c, 1e-9);
    EXPECT_NEAR(out.a[i], 0.0, 1e-9);
  }
}

// ---- velocity clamp ----------------------------------------------------------------------------

TEST(ReferenceFilter, VelocityClampHoldsDuringALargeStepAndTheFilterConverges) {
  const ReferenceFilterBank bank(
      {component(0.5, 1.0, 0.2), component(1.0, 0.7, 0.3), component(0.3, 1.5, 0.05, true)});
  const VecX x0 = vec({0.0, 5.0, 0.0});
  const VecX r = vec({10.0, -5.0, 1.0});  // unclamped peak speeds ~1.35, ~3.9, ~0.07
  VecX state = bank.initialState(x0);
  auto integrator = rk4(bank, constant(r));
  integrator->reset(0.0, state);

  const int n = bank.size();
  Outputs out(n);
  VecX previous_x = x0;
  VecX peak_speed = VecX::Zero(n), overshoot = VecX::Zero(n), clamped_time = VecX::Zero(n);
  const double dt = 0.01;
  for (int k = 1; k <= 20000; ++k) {  // 200 s
    integrator->advanceTo(dt * k, state);
    out.read(bank, state, r);
    for (int i = 0; i < n; ++i) {
      const double v_max = bank.component(i).max_velocity;
      // The output velocity, and the position's actual rate of change, respect the clamp.
      EXPECT_LE(std::abs(out.v[i]), v_max + 1e-12) << "component " << i << " at t=" << dt * k;
      EXPECT_LE(std::abs(out.x[i] - previous_x[i]) / dt, v_max * (1.0 + 1e-9))
          << "component " << i << " at t=" << dt * k;
      peak_speed[i] = std::max(peak_speed[i], std::abs(out.v[i]));
      const double direction = r[i] > x0[i] ? 1.0 : -1.0;
      overshoot[i] = std::max(overshoot[i], direction * (out.x[i] - r[i]));
      if (std::abs(state[3 * i + 1]) > v_max) {
        clamped_time[i] += dt;
        EXPECT_EQ(out.a[i], 0.0);  // d/dt sat(v) = 0 while clamped
        EXPECT_EQ(out.j[i], 0.0);
      }
    }
    previous_x = out.x;
    if (::testing::Test::HasFailure()) break;
  }
  // Component 0 travels 10 at 0.2 per second: clamped for most of the way.
  EXPECT_GT(clamped_time[0], 40.0);
  for (int i = 0; i < n; ++i) {
    // The clamp engaged (the speed reached v_max) and the filter still converged.
    EXPECT_NEAR(peak_speed[i], bank.component(i).max_velocity, 1e-12) << "component " << i;
    EXPECT_GT(clamped_time[i], 0.0) << "component " << i;
    EXPECT_NEAR(out.x[i], r[i], 1e-6) << "component " << i;
    EXPECT_NEAR(out.v[i], 0.0, 1e-6) << "component " << i;
    EXPECT_NEAR(out.a[i], 0.0, 1e-6) << "component " << i;
    // No wind-up: the unclamped velocity state does not throw x_d far past the set-point.
    EXPECT_LT(overshoot[i], 0.02 * std::abs(r[i] - x0[i])) << "component " << i;
  }
  EXPECT_LT(overshoot[0], 1e-9);  // zeta = 1: none at all
}

TEST(ReferenceFilter, InactiveClampLeavesTheLinearFilterUnchanged) {
  // A step small enough never to reach v_max: the clamped bank is the linear one, exactly.
  const ReferenceFilterBank linear({component(0.5), component(1.2, 0.6)});
  const ReferenceFilterBank clamped({component(0.5, 1.0, 1.0), component(1.2, 0.6, 2.0)});
  const VecX x0 = vec({0.0, 1.0});
  const VecX r = vec({0.5, -0.2});
  VecX s1 = linear.initialState(x0), s2 = clamped.initialState(x0);
  auto i1 = rk4(linear, constant(r));
  auto i2 = rk4(clamped, constant(r));
  i1->reset(0.0, s1);
  i2->reset(0.0, s2);
  i1->advanceTo(40.0, s1);
  i2->advanceTo(40.0, s2);
  EXPECT_EQ(s1, s2);
}

TEST(ReferenceFilter, ClampedFilterIntegratesWithCvode) {
  // The clamp keeps the right-hand side continuous, so CVODE (BDF) integrates through the
  // clamp's engagement and release and agrees with fixed-step RK4.
  const ReferenceFilterBank bank({component(0.5, 1.0, 0.2), component(1.0, 0.7, 0.3)});
  const VecX x0 = vec({0.0, 5.0});
  const VecX r = vec({10.0, -5.0});
  VecX reference = bank.initialState(x0), state = reference;
  auto fixed = rk4(bank, constant(r));
  CvodeSettings settings;
  settings.rtol = 1e-9;
  settings.atol = 1e-11;
  VecX r_copy = r;
  auto cvode = makeCvodeIntegrator(
      [&bank, r_copy](double, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> x_dot) {
        bank.derivative(x, r_copy, x_dot);
      },
      bank.stateSize(), settings);
  fixed->reset(0.0, reference);
  cvode->reset(0.0, state);
  double worst_x = 0.0, worst_v = 0.0;
  for (int k = 1; k <= 40; ++k) {
    const double t = 2.5 * k;
    fixed->advanceTo(t, reference);
    cvode->advanceTo(t, state);
    for (int i = 0; i < bank.size(); ++i) {
      worst_x = std::max(worst_x, std::abs(bank.position(state, i) - bank.position(reference, i)));
      worst_v = std::max(worst_v, std::abs(bank.velocity(state, i) - bank.velocity(reference, i)));
      EXPECT_LE(std::abs(bank.velocity(state, i)), bank.component(i).max_velocity + 1e-12);
    }
  }
  EXPECT_LT(worst_x, 1e-6);
  EXPECT_LT(worst_v, 1e-6);
  EXPECT_NEAR(bank.position(state, 0), 10.0, 1e-6);
  EXPECT_NEAR(bank.position(state, 1), -5.0, 1e-6);
}

// ---- angles ------------------------------------------------------------------------------------

TEST(ReferenceFilter, YawStepAcrossPiTakesTheShortWay) {
  // Yaw from 3.0 rad to -3.0 rad: the short way is +(2 pi - 6) ~ +0.283 rad through +pi, not
  // -6 rad through 0. Component 1 is the mirror image through -pi; component 2 is the same step
  // on a non-angular component, which takes the long way.
  const double w = 0.5;
  const ReferenceFilterBank bank(
      {component(w, 1.0, kInf, true), component(w, 1.0, kInf, true), component(w)});
  const VecX x0 = vec({3.0, -3.0, 3.0});
  const VecX r = vec({-3.0, 3.0, -3.0});
  const double short_way = 2.0 * M_PI - 6.0;
  const VecX amplitude = vec({short_way, -short_way, -6.0});
  VecX state = bank.initialState(x0);
  auto integrator = rk4(bank, constant(r));
  integrator->reset(0.0, state);

  VecX x(3), previous = x0;
  double worst = 0.0, crossed_at = -1.0;
  for (int k = 1; k <= 6000; ++k) {  // 60 s
    const double t = 0.01 * k;
    integrator->advanceTo(t, state);
    bank.position(state, x);
    // zeta = 1: monotone, and exactly the linear step response of the short-way amplitude.
    EXPECT_GE(x[0], previous[0] - 1e-15);
    EXPECT_LE(x[1], previous[1] + 1e-15);
    for (int i = 0; i < 3; ++i)
      worst = std::max(worst, std::abs(x[i] - (x0[i] + amplitude[i] * criticalStep(w, t).y)));
    if (crossed_at < 0.0 && x[0] > M_PI) crossed_at = t;
    previous = x;
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(crossed_at, 0.0) << "x_d never passed +pi";
  EXPECT_NEAR(x[0], 2.0 * M_PI - 3.0, 1e-9);  // unwrapped: 3.283 rad
  EXPECT_NEAR(wrapToPi(x[0]), -3.0, 1e-9);
  EXPECT_NEAR(x[1], 3.0 - 2.0 * M_PI, 1e-9);
  EXPECT_NEAR(wrapToPi(x[1]), 3.0, 1e-9);
  EXPECT_NEAR(x[2], -3.0, 1e-9);  // the non-angular component goes the long way
}

TEST(ReferenceFilter, AngularSetPointIsTakenModuloTwoPi) {
  // r and r + 2 pi k drive an angular component identically.
  const ReferenceFilterBank bank({component(0.4, 0.8, 0.1, true), component(0.4, 0.8, 0.1, true),
                                  component(0.4, 0.8, 0.1, true)});
  const VecX x0 = vec({3.0, 3.0, 3.0});
  const VecX r = vec({-3.0, -3.0 + 4.0 * M_PI, -3.0 - 2.0 * M_PI});
  VecX state = bank.initialState(x0);
  auto integrator = rk4(bank, constant(r));
  integrator->reset(0.0, state);
  integrator->advanceTo(30.0, state);
  EXPECT_NEAR(bank.position(state, 1), bank.position(state, 0), 1e-12);
  EXPECT_NEAR(bank.position(state, 2), bank.position(state, 0), 1e-12);
  EXPECT_GT(bank.position(state, 0), 3.0);
}

// ---- parameters and sizes ----------------------------------------------------------------------

TEST(ReferenceFilter, RejectsBadParametersAndSizes) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ReferenceFilterBank({ReferenceFilterComponent{}}), std::invalid_argument);
  EXPECT_THROW(ReferenceFilterBank({component(-1.0)}), std::invalid_argument);
  EXPECT_THROW(ReferenceFilterBank({component(kInf)}), std::invalid_argument);
  EXPECT_THROW(ReferenceFilterBank({component(nan)}), std::invalid_argument);
  EXPECT_THROW(ReferenceFilterBank({component(0.5, 0.0)}), std::invalid_argument);
  EXPECT_THROW(ReferenceFilterBank({component(0.5, nan)}), std::invalid_argument);
  EXPECT_THROW(ReferenceFilterBank({component(0.5, 1.0, 0.0)}), std::invalid_argument);
  EXPECT_THROW(ReferenceFilterBank({component(0.5, 1.0, -0.1)}), std::invalid_argument);
  EXPECT_THROW(ReferenceFilterBank({component(0.5, 1.0, nan)}), std::invalid_argument);
  EXPECT_NO_THROW(ReferenceFilterBank({component(0.5, 1.0, kInf)}));

  const ReferenceFilterBank bank({component(0.5), component(0.5)});
  EXPECT_EQ(bank.size(), 2);
  EXPECT_EQ(bank.stateSize(), 6);
  VecX state(6), state_dot(6), out(2);
  state.setZero();
  EXPECT_THROW(bank.derivative(VecX::Zero(5), VecX::Zero(2), state_dot), std::invalid_argument);
  EXPECT_THROW(bank.derivative(state, VecX::Zero(3), state_dot), std::invalid_argument);
  VecX short_dot(4);
  EXPECT_THROW(bank.derivative(state, VecX::Zero(2), short_dot), std::invalid_argument);
  EXPECT_THROW(bank.initialState(VecX::Zero(3)), std::invalid_argument);
  VecX wrong(3);
  EXPECT_THROW(bank.position(state, wrong), std::invalid_argument);
  EXPECT_THROW(bank.jerk(state, VecX::Zero(1), out), std::invalid_argument);
  EXPECT_THROW(bank.velocity(state, 2), std::out_of_range);
  EXPECT_THROW(bank.component(-1), std::out_of_range);
}

// ---- no allocation -----------------------------------------------------------------------------
// Counted by tests/support/allocation_counter.hpp (operator new and, on glibc, malloc).

TEST(ReferenceFilter, DerivativeAndOutputsDoNotAllocate) {
  AIAUV_SKIP_IF_ASAN();
  // Every kind of component, with the clamp both active and inactive.
  const ReferenceFilterBank bank({component(0.5), component(0.7, 0.4, 0.2),
                                  component(0.3, 1.0, kInf, true), component(1.1, 2.0, 0.1, true),
                                  component(0.2, 1.0, 5.0), component(0.9, 0.8)});
  const int n = bank.size();
  VecX state(3 * n);
  for (int i = 0; i < 3 * n; ++i)
    state[i] = 0.37 * (i % 5) - 0.6 + 0.1 * i;
  const VecX r = VecX::LinSpaced(n, -3.0, 3.0);
  VecX state_dot(3 * n), out(n);
  double sink = 0.0;
  auto hot = [&] {
    bank.derivative(state, r, state_dot);
    bank.position(state, out);
    sink += out.sum();
    bank.velocity(state, out);
    sink += out.sum();
    bank.acceleration(state, out);
    sink += out.sum();
    bank.jerk(state, r, out);
    sink += out.sum();
    for (int i = 0; i < n; ++i)
      sink += bank.position(state, i) + bank.velocity(state, i) + bank.acceleration(state, i) +
              bank.jerk(state, r, i);
    // A segment of a larger state vector, as the simulator will pass it.
    bank.derivative(state.head(3 * n), r.head(n), state_dot.head(3 * n));
  };
  hot();  // warm-up
  const AllocationCounts c = countAllocations(hot);
  EXPECT_EQ(c.news, 0);
  EXPECT_EQ(c.mallocs, 0);
  EXPECT_TRUE(std::isfinite(sink));
  // The counter does see an allocation of the size the filters could make.
  EXPECT_GT(countAllocations([] {
              VecX v = VecX::Constant(18, 1.0);
              double* volatile keep = v.data();
              (void)keep;
            }).total(),
            0);
}

}  // namespace
}  // namespace aiauv::test
