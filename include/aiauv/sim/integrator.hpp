#pragma once
// Time integrators for a first-order system x_dot = f(t, x). Both advance to an exact target
// time (no step straddles it), so scheduled events and output samples are hit exactly.
#include <atomic>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "aiauv/math/types.hpp"

namespace aiauv {

/// The right-hand side. May throw; integrators turn exceptions into IntegrationError (and,
/// for CVODE, never let them cross the C callback).
using OdeRhs =
    std::function<void(double t, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> x_dot)>;

/// The integration could not continue (non-finite state, solver failure, step size too small).
class IntegrationError : public std::runtime_error {
 public:
  IntegrationError(const std::string& message, double time_s)
      : std::runtime_error(message), time_s_(time_s) {}
  double time() const { return time_s_; }

 private:
  double time_s_;
};

/// The interrupt flag (RunOptions::interrupt) was raised inside a long advanceTo: the state is
/// left at some step before the target. Not a failure; the run loop ends `interrupted`.
class IntegrationInterrupted : public std::runtime_error {
 public:
  IntegrationInterrupted() : std::runtime_error("interrupted by signal") {}
};

struct IntegratorStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long error_test_failures = 0;
  long nonlinear_iterations = 0;
  long nonlinear_convergence_failures = 0;
  long jacobian_evaluations = 0;
  long reinitialisations = 0;
  long reaching_substeps = 0;  ///< sliding_mode: steps taken in parts while s reaches
  double last_step_s = 0.0;
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  /// (Re)starts at (t0, x0): after a discontinuity in f or a jump in x.
  virtual void reset(double t0, const VecX& x0) = 0;
  /// Integrates from the current time to exactly t_end; x receives x(t_end).
  virtual void advanceTo(double t_end, VecX& x) = 0;
  virtual double time() const = 0;
  virtual const IntegratorStats& stats() const = 0;
  virtual std::string name() const = 0;
  /// advanceTo polls this flag (a segment can hold millions of steps) and throws
  /// IntegrationInterrupted when it is set; nullptr = never interrupted.
  void setInterrupt(const std::atomic<bool>* flag) { interrupt_ = flag; }

 protected:
  bool interruptRequested() const {
    return interrupt_ != nullptr && interrupt_->load(std::memory_order_relaxed);
  }

 private:
  const std::atomic<bool>* interrupt_ = nullptr;
};

/// Classical fixed-step fourth-order Runge-Kutta. The last step before t_end is shortened to
/// land on it exactly.
std::unique_ptr<Integrator> makeRk4Integrator(OdeRhs rhs, int size, double step_s);

enum class CvodeMethod { kBdf, kAdams };

struct CvodeSettings {
  CvodeMethod method = CvodeMethod::kBdf;  ///< BDF uses a dense Newton solver
  double rtol = 1e-6;
  double atol = 1e-8;
  double max_step_s = 0.0;      ///< 0 = unlimited
  /// The stall guard: the integration fails once `mean_step_window` consecutive steps have
  /// covered less than mean_step_window * min_mean_step_s of simulated time. A diverging state,
  /// or a right-hand side that switches where the state sits (Filippov sliding on a
  /// discontinuity), drives CVODE's step towards zero for good, and without the guard it
  /// grinds through millions of right-hand sides before max_num_steps ends it. A single
  /// discontinuity costs a few tiny steps and passes. 0 = no guard.
  double min_mean_step_s = 1e-6;
  int mean_step_window = 1000;
  double initial_step_s = 0.0;  ///< 0 = CVODE's estimate
  long max_num_steps = 100000;  ///< per advanceTo call
  int max_order = 0;            ///< 0 = CVODE's default (5 for BDF, 12 for Adams)
};

/// SUNDIALS CVODE. advanceTo sets the stop time to t_end every call (it is one-shot in 6.4).
std::unique_ptr<Integrator> makeCvodeIntegrator(OdeRhs rhs, int size,
                                                const CvodeSettings& settings);

/// Library version strings, for provenance.
std::string sundialsVersion();

}  // namespace aiauv
