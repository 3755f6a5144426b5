#include <cmath>

#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/sim/integrator.hpp"
#include "sim/fixed_step.hpp"

namespace aiauv {
namespace {

class Rk4Integrator final : public Integrator {
 public:
  Rk4Integrator(OdeRhs rhs, int size, double step_s)
      : rhs_(std::move(rhs)),
        h_(step_s),
        x_(size),
        k1_(size),
        k2_(size),
        k3_(size),
        k4_(size),
        tmp_(size) {
    if (!(step_s > 0.0)) throw std::invalid_argument("RK4 step must be positive");
  }

  void reset(double t0, const VecX& x0) override {
    t_ = t0;
    x_ = x0;
    // The first reset is the start; later ones are restarts (as counted by CVODE's wrapper).
    if (started_) ++stats_.reinitialisations;
    started_ = true;
  }

  void advanceTo(double t_end, VecX& x) override {
    sim_detail::advanceFixedSteps(
        t_, t_end, h_, [this](double t, double h) { step(t, h); },
        [this] { return interruptRequested(); });
    t_ = t_end;
    x = x_;
  }

  double time() const override { return t_; }
  const IntegratorStats& stats() const override { return stats_; }
  std::string name() const override { return "rk4"; }

 private:
  void step(double t, double h) {
    try {
      rhs_(t, x_, k1_);
      tmp_ = x_ + 0.5 * h * k1_;
      rhs_(t + 0.5 * h, tmp_, k2_);
      tmp_ = x_ + 0.5 * h * k2_;
      rhs_(t + 0.5 * h, tmp_, k3_);
      tmp_ = x_ + h * k3_;
      rhs_(t + h, tmp_, k4_);
    } catch (const NumericalError& e) {
      // A numerical breakdown of the model; anything else is a programming error and
      // propagates as it is (the run loop reports it as an internal error).
      throw IntegrationError(e.what(), t);
    }
    x_ += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
    stats_.rhs_evaluations += 4;
    ++stats_.steps;
    stats_.last_step_s = h;
    if (!x_.allFinite()) throw IntegrationError("state became non-finite", t + h);
  }

  OdeRhs rhs_;
  double h_;
  double t_ = 0.0;
  bool started_ = false;
  VecX x_, k1_, k2_, k3_, k4_, tmp_;
  IntegratorStats stats_;
};

}  // namespace

std::unique_ptr<Integrator> makeRk4Integrator(OdeRhs rhs, int size, double step_s) {
  return std::make_unique<Rk4Integrator>(std::move(rhs), size, step_s);
}

}  // namespace aiauv
