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
#include "sim/fixed_step.hpp"

namespace aiauv {
namespace {

class SlidingModeIntegrator final : public Integrator {
 public:
  SlidingModeIntegrator(OdeRhs rhs, int size, const SlidingModeSettings& settings, ClosedLoop* loop)
      : rhs_(std::move(rhs)), set_(settings), n_(size) {
    if (!(set_.step_s > 0.0)) throw std::invalid_argument("the step must be positive");
    if (!(set_.gain_interval_s > 0.0))
      throw std::invalid_argument("gain_interval_s must be positive");
    if (!(set_.reaching_ratio >= 0.0))
      throw std::invalid_argument("reaching_ratio must be non-negative");
    if (set_.reaching_substeps < 1)
      throw std::invalid_argument("reaching_substeps must be at least 1");
    x_ = x0_ = xp_ = f0_ = fp_ = VecX::Zero(n_);
    if (loop != nullptr) bind(*loop);
  }

  void reset(double t0, const VecX& x0) override {
    t_ = t0;
    x_ = x0;
    history_ = 0;  // a restart (event, renormalisation) has no usable history
    if (started_) ++stats_.reinitialisations;
    started_ = true;
  }

  void advanceTo(double t_end, VecX& x) override {
    sim_detail::advanceFixedSteps(
        t_, t_end, set_.step_s, [this](double t, double h) { step(t, h); },
        [this] { return interruptRequested(); });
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
    g_ = MatX::Zero(nv_, nv_);
    s0_ = sp_ = s1_ = tau0_ = taup_ = a0_ = ap_ = zeta_r_ = s_free_ = z0_ = k10_ = z1_ = k11_ =
        VecX::Zero(nv_);
    qdot_ = VecX::Zero(n_config_);
    gsta_step_ = std::make_unique<GstaImplicitStep>(gsta_->gains(), nv_);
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
    gsta_step_->torque(s, x.segment(law_, nv_), x.segment(law_ + nv_, nv_), tau);
  }

  /// G = d zeta_dot / d tau = M^-1 B S A at the state of the last right-hand side (the
  /// allocation's linear map A, the saturation's pass S, the plant's B and M): zeta_dot is
  /// affine in the law's tau, and tau is z plus the rest. No right-hand side.
  void formGain(double t) {
    control_->commandJacobian(command_gain_);
    try {
      loop_->velocityRateGain(command_gain_, g_);
    } catch (const NumericalError& e) {
      throw IntegrationError(e.what(), t);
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
    if (!reaching()) {
      implicitStep(t, h);
      return;
    }
    // Reaching: s is far outside the band and moves faster than h resolves (a moving start:
    // joints' s at 400 alpha_m reach in ~0.15 s), so the step is taken in equal parts, each
    // with its own right-hand sides (the first part's at x0 is the one above).
    const int parts = set_.reaching_substeps;
    const double part = h / parts;
    for (int k = 0; k < parts; ++k) {
      if (k > 0) {
        x0_ = x_;
        eval(t + k * part, x0_, f0_);
        s0_ = *control_->slidingVariable();
      }
      implicitStep(t + k * part, part);
      ++stats_.reaching_substeps;
    }
  }

  bool reaching() const {
    if (!(set_.reaching_ratio > 0.0) || set_.reaching_substeps <= 1) return false;
    return (s0_.cwiseAbs().array() > set_.reaching_ratio * gsta_->gains().alpha_m.array()).any();
  }

  /// One step from (t, x0_) whose f0_ and s0_ are evaluated.
  void implicitStep(double t, double h) {
    // The last right-hand side was f0_'s, at x0_. G is due at the first step that starts
    // gain_interval_s after the last one: the steps' times t0 + k h differ from the interval's
    // multiples by rounding, so a millionth of a step is allowed (else every 11th step at
    // h = 5e-3 s, 0.05 s).
    if (!have_gain_ || t - gain_time_ >= set_.gain_interval_s - 1e-6 * h || t < gain_time_)
      formGain(t);
    lawTorque(s0_, x0_, tau0_);
    a0_ = f0_.segment(n_config_, nv_) - g_ * tau0_;
    // The prediction: its configuration, filter states and time give zeta_r+, its law value
    // tau~ = tau(s~, z~) enters through (G(x~) - G) (tau~ - tau+) with the held G. While a
    // component slides zeta+ = zeta_r+, so an O(h^2) error in zeta_r+ (explicit Euler) would
    // reach the next step's s and, through the root, make z first order: the configuration
    // and the filters are extrapolated by Adams-Bashforth (order 3 on equal steps, else 2).
    // tau~ is kept near tau+ by predicting the velocity linearly from the last step and z by
    // its value one step back (the trapezoidal rule's alternating mode of z). Without
    // history (the first step, after a restart) it is explicit Euler.
    xp_ = x0_ + h * f0_;
    if (history_ >= 1) {
      const bool equal = history_ >= 2 && std::abs(h - h_previous_) <= 1e-9 * h &&
                         std::abs(h - h_previous2_) <= 1e-9 * h;
      auto extrapolate = [&](int begin, int count) {
        auto d = xp_.segment(begin, count);
        if (equal) {
          d += (h / 12.0) *
               (11.0 * f0_.segment(begin, count) - 16.0 * f_previous_.segment(begin, count) +
                5.0 * f_previous2_.segment(begin, count));
        } else {
          d += (0.5 * h * h / h_previous_) *
               (f0_.segment(begin, count) - f_previous_.segment(begin, count));
        }
      };
      extrapolate(0, n_config_);
      extrapolate(n_plant_, law_ - n_plant_);
      xp_.segment(n_config_, nv_) =
          x0_.segment(n_config_, nv_) +
          (h / h_previous_) * (x0_.segment(n_config_, nv_) - x_previous_.segment(n_config_, nv_));
      xp_.segment(law_, nv_) = x_previous_.segment(law_, nv_);
    }
    x_previous_ = x0_;
    f_previous2_.swap(f_previous_);
    f_previous_ = f0_;
    h_previous2_ = h_previous_;
    h_previous_ = h;
    ++history_;
    eval(t + h, xp_, fp_);
    sp_ = *control_->slidingVariable();
    lawTorque(sp_, xp_, taup_);
    ap_ = fp_.segment(n_config_, nv_) - g_ * taup_;
    zeta_r_ = xp_.segment(n_config_, nv_) - sp_;

    s_free_ = x0_.segment(n_config_, nv_) - zeta_r_ + 0.5 * h * (a0_ + ap_);
    z0_ = x0_.segment(law_, nv_);
    k10_ = x0_.segment(law_ + nv_, nv_);
    const GstaImplicitStep::Result res =
        gsta_step_->step(h, g_, s_free_, s0_, z0_, k10_, s1_, z1_, k11_, set_.newton_tolerance,
                         set_.max_newton_iterations);
    stats_.nonlinear_iterations += res.newton_iterations;
    if (!res.converged) ++stats_.nonlinear_convergence_failures;
    // The new state: the smooth states (filters) by the trapezoidal rule, then the rest.
    x_ = x0_ + (0.5 * h) * (f0_ + fp_);
    auto zeta1 = x_.segment(n_config_, nv_);
    zeta1 = zeta_r_ + s1_;
    // Configuration: trapezoidal with the new velocity at the predicted configuration.
    configurationRate(loop_->plant(), xp_.head(n_plant_), zeta1, qdot_);
    x_.head(n_config_) = x0_.head(n_config_) + (0.5 * h) * (f0_.head(n_config_) + qdot_);
    x_.segment(law_, nv_) = z1_;
    x_.segment(law_ + nv_, nv_) = k11_;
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
  VecX x_, x0_, xp_, f0_, fp_;
  // The GSTA structure (null: Heun).
  const AdaptiveGsta* gsta_ = nullptr;
  ClosedLoop* loop_ = nullptr;
  DynamicControl* control_ = nullptr;
  int nv_ = 0, n_plant_ = 0, n_config_ = 0, law_ = 0;
  MatX g_, command_gain_;
  // The last two steps' start (rates, state) for the prediction.
  VecX f_previous_, f_previous2_, x_previous_;
  double h_previous_ = 0.0, h_previous2_ = 0.0;
  long history_ = 0;
  bool have_gain_ = false;
  double gain_time_ = 0.0;
  std::unique_ptr<GstaImplicitStep> gsta_step_;
  VecX s0_, sp_, s1_, tau0_, taup_, a0_, ap_, zeta_r_, s_free_, z0_, k10_, z1_, k11_, qdot_;
};

}  // namespace

std::unique_ptr<Integrator> makeSlidingModeIntegrator(OdeRhs rhs, int size,
                                                      const SlidingModeSettings& settings,
                                                      ClosedLoop* loop) {
  return std::make_unique<SlidingModeIntegrator>(std::move(rhs), size, settings, loop);
}

}  // namespace aiauv
