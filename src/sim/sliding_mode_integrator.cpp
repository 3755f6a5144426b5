#include "aiauv/sim/sliding_mode_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "aiauv/control/dynamic_control.hpp"
#include "aiauv/control/velocity_controllers.hpp"
#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/dynamics/plant_state.hpp"
#include "aiauv/sim/closed_loop.hpp"
#include "aiauv/sim/set_valued_step.hpp"

namespace aiauv {
namespace {

double signedRoot(double s) { return std::sqrt(std::abs(s)) * (s > 0.0 ? 1.0 : (s < 0.0 ? -1.0 : 0.0)); }

/// The part of [0, 1] in which |A + theta (B - A)| > alpha.
double fractionAbove(double a, double b, double alpha) {
  auto above = [](double p, double q, double level) {  // measure of {p + th (q - p) > level}
    const bool pa = p > level, qa = q > level;
    if (pa && qa) return 1.0;
    if (!pa && !qa) return 0.0;
    const double th = (level - p) / (q - p);
    return pa ? th : 1.0 - th;
  };
  return above(a, b, alpha) + above(-a, -b, alpha);
}

class SlidingModeIntegrator final : public Integrator {
 public:
  SlidingModeIntegrator(OdeRhs rhs, int size, const SlidingModeSettings& settings,
                        ClosedLoop* loop)
      : rhs_(std::move(rhs)), set_(settings), n_(size) {
    if (!(set_.step_s > 0.0)) throw std::invalid_argument("the step must be positive");
    if (!(set_.gain_interval_s > 0.0))
      throw std::invalid_argument("gain_interval_s must be positive");
    x_ = x0_ = xp_ = f0_ = fp_ = xg_ = fg_ = VecX::Zero(n_);
    if (loop != nullptr) bind(*loop);
  }

  void reset(double t0, const VecX& x0) override {
    t_ = t0;
    x_ = x0;
    if (started_) ++stats_.reinitialisations;
    started_ = true;
  }

  void advanceTo(double t_end, VecX& x) override {
    const double t0 = t_;
    const double span = t_end - t0;
    const long n_full = static_cast<long>(std::floor(span / set_.step_s * (1.0 + 1e-12)));
    for (long k = 0; k < n_full; ++k) {
      if ((k & 255) == 255 && interruptRequested()) throw IntegrationInterrupted();
      step(t0 + static_cast<double>(k) * set_.step_s, set_.step_s);
    }
    const double t_grid = t0 + static_cast<double>(n_full) * set_.step_s;
    const double rest = t_end - t_grid;
    if (rest > 1e-12 * std::max(1.0, std::abs(t_end))) step(t_grid, rest);
    t_ = t_end;
    x = x_;
  }

  double time() const override { return t_; }
  const IntegratorStats& stats() const override { return stats_; }
  std::string name() const override { return "sliding_mode"; }

 private:
  void bind(ClosedLoop& loop) {
    auto* control = dynamic_cast<DynamicControl*>(&loop.control());
    if (control == nullptr) return;
    gsta_ = dynamic_cast<const AdaptiveGsta*>(&control->law());
    if (gsta_ == nullptr || gsta_->gains().sign != GstaSign::kExact) {
      gsta_ = nullptr;
      return;
    }
    if (loop.stateSize() != loop.plantStateSize() + control->numStates() || loop.sampled()) {
      gsta_ = nullptr;  // thrust lags or sampled control: not this method's structure
      return;
    }
    loop_ = &loop;
    control_ = control;
    nv_ = loop.plant().numVelocities();
    n_plant_ = loop.plantStateSize();
    n_config_ = n_plant_ - nv_;
    law_ = n_plant_ + control->numStates() - gsta_->numStates();
    n_kin_ = law_ - n_plant_;
    g_ = MatX::Zero(nv_, nv_);
    w_ = MatX::Zero(nv_, nv_);
    laws_.assign(static_cast<size_t>(nv_), SetValuedLaw{});
    s0_ = sp_ = s1_ = mu_ = r_ = tau0_ = taup_ = a0_ = ap_ = zeta_r_ = psi0_ = VecX::Zero(nv_);
    k1_ = k1_prev_ = frac_ = VecX::Zero(nv_);
    qdot_ = VecX::Zero(n_config_);
    solver_.resize(nv_);
    const GstaGains& g = gsta_->gains();
    rate_ = (g.omega1.array() * (0.5 * g.gamma1.array()).sqrt()).matrix();
  }

  void eval(double t, const VecX& x, VecX& f) {
    try {
      rhs_(t, x, f);
    } catch (const NumericalError& e) {
      throw IntegrationError(e.what(), t);
    }
    ++stats_.rhs_evaluations;
  }

  /// The law's torque (without g_hat, which stays in the drift) at s and the law state of x.
  void lawTorque(const VecX& s, const VecX& x, VecX& tau) const {
    const GstaGains& g = gsta_->gains();
    for (int i = 0; i < nv_; ++i)
      tau[i] = x[law_ + i] - x[law_ + nv_ + i] * AdaptiveGsta::phi1(s[i], g.beta[i]);
  }

  /// G = d zeta_dot / d tau at x, whose f = f_x: zeta_dot is affine in the law's z.
  void formGain(double t, const VecX& x, const VecX& f_x) {
    constexpr double kDelta = 1e-3;  // [N, N m]; exact up to rounding (affine)
    for (int j = 0; j < nv_; ++j) {
      xg_ = x;
      xg_[law_ + j] += kDelta;
      eval(t, xg_, fg_);
      g_.col(j) = (fg_.segment(n_config_, nv_) - f_x.segment(n_config_, nv_)) / kDelta;
    }
    ++stats_.jacobian_evaluations;
    gain_time_ = t;
    have_gain_ = true;
  }

  void step(double t, double h) {
    x0_ = x_;
    eval(t, x0_, f0_);
    if (!gsta_) {
      heun(t, h);
      return;
    }
    s0_ = *control_->slidingVariable();
    if (!have_gain_ || t - gain_time_ >= set_.gain_interval_s || t < gain_time_) {
      formGain(t, x0_, f0_);
      eval(t, x0_, f0_);  // leaves the control system at x0 again
      s0_ = *control_->slidingVariable();
    }
    lawTorque(s0_, x0_, tau0_);
    a0_ = f0_.segment(n_config_, nv_) - g_ * tau0_;
    // The prediction: explicit Euler; only its configuration, filter states and drift are used.
    xp_ = x0_ + h * f0_;
    eval(t + h, xp_, fp_);
    sp_ = *control_->slidingVariable();
    lawTorque(sp_, xp_, taup_);
    ap_ = fp_.segment(n_config_, nv_) - g_ * taup_;
    zeta_r_ = xp_.segment(n_config_, nv_) - sp_;

    const GstaGains& gn = gsta_->gains();
    const auto z0 = x0_.segment(law_, nv_);
    const auto k10 = x0_.segment(law_ + nv_, nv_);
    for (int i = 0; i < nv_; ++i) {
      const double beta = gn.beta[i];
      psi0_[i] = AdaptiveGsta::k2(k10[i], gn.epsilon[i], gn.lambda[i]) *
                 (1.5 * beta * signedRoot(s0_[i]) + beta * beta * s0_[i]);
    }
    r_ = x0_.segment(n_config_, nv_) - zeta_r_ + 0.5 * h * (a0_ + ap_) +
         (0.5 * h) * (g_ * (tau0_ + z0 - 0.5 * h * psi0_));
    w_ = (0.5 * h) * g_;
    // k1 at the step's end from the part of the step above the dead band; s_+ from the last
    // solution (first: s), at most three rounds while the located fractions change.
    s1_ = s0_;
    for (int round = 0; round < 3; ++round) {
      bool changed = false;
      for (int i = 0; i < nv_; ++i) {
        const double frac = fractionAbove(s0_[i], s1_[i], gn.alpha_m[i]);
        if (round == 0 || frac != frac_[i]) changed = true;
        frac_[i] = frac;
        k1_[i] = k10[i] + rate_[i] * h * frac;
        const double k2 = AdaptiveGsta::k2(k1_[i], gn.epsilon[i], gn.lambda[i]);
        const double beta = gn.beta[i];
        SetValuedLaw& law = laws_[static_cast<size_t>(i)];
        law.c = 0.5 * h * k2;
        law.a = k1_[i] + 0.5 * h * k2 * 1.5 * beta;
        law.b = k1_[i] * beta + 0.5 * h * k2 * beta * beta;
      }
      if (!changed) break;
      const SetValuedStepResult res =
          solver_.solve(w_, laws_, r_, mu_, s1_, set_.newton_tolerance, set_.max_newton_iterations);
      stats_.nonlinear_iterations += res.iterations;
      if (!res.converged) ++stats_.nonlinear_convergence_failures;
    }
    // The new state.
    auto x1 = x_;  // reuse storage: x_ := x0 + h/2 (f0 + fp) for the smooth states first
    x1 = x0_ + (0.5 * h) * (f0_ + fp_);
    auto zeta1 = x1.segment(n_config_, nv_);
    zeta1 = zeta_r_ + s1_;
    // Configuration: trapezoidal with the new velocity at the predicted configuration.
    configurationRate(loop_->plant(), xp_.head(n_plant_), zeta1, qdot_);
    x1.head(n_config_) = x0_.head(n_config_) + (0.5 * h) * (f0_.head(n_config_) + qdot_);
    for (int i = 0; i < nv_; ++i) {
      const double phi1 = AdaptiveGsta::phi1(s1_[i], gn.beta[i]);
      x1[law_ + i] = z0[i] - 0.5 * h * psi0_[i] - (mu_[i] - k1_[i] * phi1);
      x1[law_ + nv_ + i] = k1_[i];
    }
    (void)n_kin_;
    x_ = x1;
    ++stats_.steps;
    stats_.last_step_s = h;
    if (!x_.allFinite()) throw IntegrationError("state became non-finite", t + h);
  }

  void heun(double t, double h) {
    xp_ = x0_ + h * f0_;
    eval(t + h, xp_, fp_);
    x_ = x0_ + (0.5 * h) * (f0_ + fp_);
    ++stats_.steps;
    stats_.last_step_s = h;
    if (!x_.allFinite()) throw IntegrationError("state became non-finite", t + h);
  }

  OdeRhs rhs_;
  SlidingModeSettings set_;
  int n_;
  double t_ = 0.0;
  bool started_ = false;
  IntegratorStats stats_;
  VecX x_, x0_, xp_, f0_, fp_, xg_, fg_;
  // The GSTA structure (null: Heun).
  const AdaptiveGsta* gsta_ = nullptr;
  ClosedLoop* loop_ = nullptr;
  DynamicControl* control_ = nullptr;
  int nv_ = 0, n_plant_ = 0, n_config_ = 0, law_ = 0, n_kin_ = 0;
  MatX g_, w_;
  bool have_gain_ = false;
  double gain_time_ = 0.0;
  std::vector<SetValuedLaw> laws_;
  SetValuedStepSolver solver_;
  VecX s0_, sp_, s1_, mu_, r_, tau0_, taup_, a0_, ap_, zeta_r_, psi0_, k1_, k1_prev_, frac_,
      qdot_, rate_;
};

}  // namespace

std::unique_ptr<Integrator> makeSlidingModeIntegrator(OdeRhs rhs, int size,
                                                      const SlidingModeSettings& settings,
                                                      ClosedLoop* loop) {
  return std::make_unique<SlidingModeIntegrator>(std::move(rhs), size, settings, loop);
}

}  // namespace aiauv
