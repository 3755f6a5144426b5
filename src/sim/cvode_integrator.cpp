// CVODE wrapper: RAII over the SUNDIALS context and handles, exceptions caught inside the C
// callback (returned as -1, or +1 "recoverable" for non-finite derivatives so CVODE retries
// with a smaller step), and the error text kept for the caller.
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_version.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "aiauv/dynamics/forward_dynamics.hpp"

#include "aiauv/sim/integrator.hpp"

namespace aiauv {
namespace {

/// CVodeGetReturnFlagName allocates its answer; the caller frees it.
std::string flagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string out = name ? name : "unknown flag " + std::to_string(flag);
  std::free(name);
  return out;
}

/// CVODE's messages of one advanceTo call: the same warning can repeat hundreds of times
/// before the error that ends the integration, so identical texts are counted once.
class MessageLog {
 public:
  void clear() {
    entries_.clear();
    last_ = -1;
  }
  bool empty() const { return entries_.empty(); }
  void add(const std::string& text) {
    const std::string key = withoutNumbers(text);
    for (size_t i = 0; i < entries_.size(); ++i)
      if (entries_[i].key == key) {
        ++entries_[i].count;
        last_ = static_cast<int>(i);
        return;
      }
    entries_.push_back({text, key, 1});
    last_ = static_cast<int>(entries_.size()) - 1;
  }
  /// The last message (the cause) first, then the others with their counts.
  std::string summary() const {
    if (last_ < 0) return "";
    std::string out = describe(entries_[static_cast<size_t>(last_)]);
    std::string before;
    for (size_t i = 0; i < entries_.size(); ++i)
      if (static_cast<int>(i) != last_)
        before += (before.empty() ? "" : "; ") + describe(entries_[i]);
    if (!before.empty()) out += " (earlier: " + before + ")";
    return out;
  }

 private:
  struct Entry {
    std::string text;  ///< the first occurrence
    std::string key;   ///< the text with its numbers replaced: "t = 96.3, h = 5e-15" repeats
    long count;
  };
  static std::string describe(const Entry& e) {
    return e.count > 1 ? e.text + " [" + std::to_string(e.count) + " times]" : e.text;
  }
  /// Every number (a digit and the digits, points, signs and exponents after it) becomes '#'.
  static std::string withoutNumbers(const std::string& text) {
    std::string out;
    for (size_t i = 0; i < text.size();) {
      if (std::isdigit(static_cast<unsigned char>(text[i]))) {
        while (i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) ||
                                   std::strchr(".eE+-", text[i]) != nullptr))
          ++i;
        out += '#';
      } else {
        out += text[i++];
      }
    }
    return out;
  }
  std::vector<Entry> entries_;
  int last_ = -1;
};

/// The stall guard (CvodeSettings::min_mean_step_s): the end times of the last `window` steps
/// in a ring; stalled once they span less than window * min_mean_step_s.
class StallGuard {
 public:
  StallGuard(double min_mean_step_s, int window)
      : min_span_s_(min_mean_step_s * window),
        times_(min_mean_step_s > 0.0 ? static_cast<size_t>(window) : 0u) {}
  void clear() {
    count_ = 0;
    next_ = 0;
  }
  /// A step ended at t_s; true when the window is full and spans too little time.
  bool stalledAfterStep(double t_s) {
    if (times_.empty()) return false;
    const double oldest = times_[next_];  // the step `window` steps ago, once the ring is full
    times_[next_] = t_s;
    next_ = (next_ + 1) % times_.size();
    if (count_ < times_.size()) {
      ++count_;
      return false;
    }
    span_s_ = t_s - oldest;
    return span_s_ < min_span_s_;
  }
  double lastSpan() const { return span_s_; }

 private:
  double min_span_s_;
  std::vector<double> times_;
  size_t count_ = 0;
  size_t next_ = 0;
  double span_s_ = 0.0;
};

class CvodeIntegrator final : public Integrator {
 public:
  CvodeIntegrator(OdeRhs rhs, int size, const CvodeSettings& settings)
      : rhs_(std::move(rhs)),
        size_(size),
        settings_(settings),
        stall_(settings.min_mean_step_s, settings.mean_step_window) {
    if (SUNContext_Create(nullptr, &ctx_) != 0)
      throw std::runtime_error("SUNContext_Create failed");
    y_ = N_VNew_Serial(size_, ctx_);
    if (!y_) throw std::runtime_error("N_VNew_Serial failed");
    N_VConst(0.0, y_);
  }

  ~CvodeIntegrator() override {
    if (mem_) CVodeFree(&mem_);
    if (ls_) SUNLinSolFree(ls_);
    if (nls_) SUNNonlinSolFree(nls_);
    if (A_) SUNMatDestroy(A_);
    if (y_) N_VDestroy(y_);
    if (ctx_) SUNContext_Free(&ctx_);
  }

  void reset(double t0, const VecX& x0) override {
    Eigen::Map<VecX>(N_VGetArrayPointer(y_), size_) = x0;
    t_ = t0;
    if (!mem_) {
      create(t0);
    } else {
      // CVodeReInit zeroes CVODE's counters (and its linear solver's, at the next CVode
      // call): fold the segment that ends here into the running totals first.
      if (advanced_since_init_) {
        collectStats();
        totals_ = stats_;
      }
      check(CVodeReInit(mem_, t0, y_), "CVodeReInit", t0);
      ++stats_.reinitialisations;
    }
    advanced_since_init_ = false;
    stall_.clear();
    steps_seen_ = 0;
  }

  void advanceTo(double t_end, VecX& x) override {
    if (t_end <= t_) {
      x = Eigen::Map<VecX>(N_VGetArrayPointer(y_), size_);
      return;
    }
    check(CVodeSetStopTime(mem_, t_end), "CVodeSetStopTime", t_);
    sunrealtype t_reached = t_;
    messages_.clear();
    rhs_exception_ = nullptr;
    rhs_cause_.clear();
    interrupted_ = false;
    stalled_ = false;
    const int flag = CVode(mem_, t_end, y_, &t_reached, CV_NORMAL);
    advanced_since_init_ = true;
    collectStats();
    if (flag < 0) {
      if (rhs_exception_) std::rethrow_exception(rhs_exception_);  // a programming error
      if (interrupted_) throw IntegrationInterrupted();
      if (stalled_) throw IntegrationError(stallMessage(), stalled_at_s_);
      std::string msg = "CVODE failed (" + flagName(flag) + ")";
      // The cause first: the model's own error if the RHS failed, else CVODE's last message.
      if (!rhs_cause_.empty()) {
        msg += ": " + rhs_cause_;
        if (!messages_.empty()) msg += " (CVODE: " + messages_.summary() + ")";
      } else if (!messages_.empty()) {
        msg += ": " + messages_.summary();
      }
      throw IntegrationError(msg, t_reached);
    }
    t_ = t_end;
    x = Eigen::Map<VecX>(N_VGetArrayPointer(y_), size_);
    if (!x.allFinite()) throw IntegrationError("state became non-finite", t_end);
  }

  double time() const override { return t_; }
  const IntegratorStats& stats() const override { return stats_; }
  std::string name() const override {
    return settings_.method == CvodeMethod::kBdf ? "cvode_bdf" : "cvode_adams";
  }

 private:
  static int rhsCallback(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<CvodeIntegrator*>(user);
    if (self->interruptRequested()) {
      self->interrupted_ = true;
      return -1;  // unrecoverable: CVode returns at once
    }
    if (self->stepCompletedAndStalled()) return -1;
    const Eigen::Map<const VecX> x(N_VGetArrayPointer(y), self->size_);
    Eigen::Map<VecX> xd(N_VGetArrayPointer(ydot), self->size_);
    try {
      self->rhs_(t, x, xd);
    } catch (const NumericalError& e) {
      self->rhs_cause_ = std::string("right-hand side: ") + e.what();
      return -1;
    } catch (...) {
      // Not a numerical failure: rethrown by advanceTo once CVODE has returned.
      self->rhs_exception_ = std::current_exception();
      return -1;
    }
    // A non-finite derivative usually means the trial step went too far: let CVODE retry.
    return xd.allFinite() ? 0 : 1;
  }

  void create(double t0) {
    const bool bdf = settings_.method == CvodeMethod::kBdf;
    mem_ = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, ctx_);
    if (!mem_) throw std::runtime_error("CVodeCreate failed");
    check(CVodeInit(mem_, &CvodeIntegrator::rhsCallback, t0, y_), "CVodeInit", t0);
    check(CVodeSetUserData(mem_, this), "CVodeSetUserData", t0);
    check(CVodeSStolerances(mem_, settings_.rtol, settings_.atol), "CVodeSStolerances", t0);
    check(CVodeSetMaxNumSteps(mem_, settings_.max_num_steps), "CVodeSetMaxNumSteps", t0);
    if (settings_.max_step_s > 0.0)
      check(CVodeSetMaxStep(mem_, settings_.max_step_s), "CVodeSetMaxStep", t0);
    if (settings_.initial_step_s > 0.0)
      check(CVodeSetInitStep(mem_, settings_.initial_step_s), "CVodeSetInitStep", t0);
    if (settings_.max_order > 0)
      check(CVodeSetMaxOrd(mem_, settings_.max_order), "CVodeSetMaxOrd", t0);
    if (bdf) {
      // Stiff: Newton iteration with a dense difference-quotient Jacobian.
      A_ = SUNDenseMatrix(size_, size_, ctx_);
      ls_ = SUNLinSol_Dense(y_, A_, ctx_);
      check(CVodeSetLinearSolver(mem_, ls_, A_), "CVodeSetLinearSolver", t0);
    } else {
      // Non-stiff Adams: fixed-point iteration, no Jacobian.
      nls_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
      check(CVodeSetNonlinearSolver(mem_, nls_), "CVodeSetNonlinearSolver", t0);
    }
    check(CVodeSetErrHandlerFn(mem_, &CvodeIntegrator::errorHandler, this), "CVodeSetErrHandlerFn",
          t0);
  }

  /// Called by every RHS evaluation: every step evaluates the RHS at least once after the
  /// step before it was accepted, so a change of CVODE's step count is seen at each step.
  bool stepCompletedAndStalled() {
    long steps = 0;
    if (CVodeGetNumSteps(mem_, &steps) != 0 || steps == steps_seen_) return false;
    steps_seen_ = steps;
    sunrealtype t_n = 0.0;
    CVodeGetCurrentTime(mem_, &t_n);
    if (!stall_.stalledAfterStep(t_n)) return false;
    stalled_ = true;
    stalled_at_s_ = t_n;
    return true;
  }

  std::string stallMessage() const {
    char text[400];
    std::snprintf(text, sizeof text,
                  "CVODE stalled: its last %d steps covered %.3g s up to t = %.6g s (mean step "
                  "%.3g s, below integrator.min_mean_step_s = %.3g s); the state is diverging, "
                  "or the right-hand side is not smooth where the state sits",
                  settings_.mean_step_window, stall_.lastSpan(), stalled_at_s_,
                  stall_.lastSpan() / settings_.mean_step_window, settings_.min_mean_step_s);
    return text;
  }

  static void errorHandler(int, const char* module, const char* function, char* msg, void* user) {
    auto* self = static_cast<CvodeIntegrator*>(user);
    self->messages_.add(std::string(module) + "/" + function + ": " + msg);
  }

  /// stats_ = totals of the segments before the last CVodeReInit + CVODE's current counters.
  void collectStats() {
    long v = 0;
    if (CVodeGetNumSteps(mem_, &v) == 0) stats_.steps = totals_.steps + v;
    if (CVodeGetNumRhsEvals(mem_, &v) == 0) stats_.rhs_evaluations = totals_.rhs_evaluations + v;
    if (CVodeGetNumErrTestFails(mem_, &v) == 0)
      stats_.error_test_failures = totals_.error_test_failures + v;
    if (CVodeGetNumNonlinSolvIters(mem_, &v) == 0)
      stats_.nonlinear_iterations = totals_.nonlinear_iterations + v;
    if (CVodeGetNumNonlinSolvConvFails(mem_, &v) == 0)
      stats_.nonlinear_convergence_failures = totals_.nonlinear_convergence_failures + v;
    if (settings_.method == CvodeMethod::kBdf) {
      if (CVodeGetNumJacEvals(mem_, &v) == 0)
        stats_.jacobian_evaluations = totals_.jacobian_evaluations + v;
      long fe_ls = 0;
      // Difference-quotient Jacobian evaluations cost RHS calls too; count them.
      if (CVodeGetNumLinRhsEvals(mem_, &fe_ls) == 0) stats_.rhs_evaluations += fe_ls;
    }
    sunrealtype h = 0.0;
    if (CVodeGetLastStep(mem_, &h) == 0) stats_.last_step_s = h;
  }

  void check(int flag, const char* what, double t) const {
    if (flag < 0) throw IntegrationError(std::string(what) + " failed (" + flagName(flag) + ")", t);
  }

  OdeRhs rhs_;
  int size_;
  CvodeSettings settings_;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  SUNNonlinearSolver nls_ = nullptr;
  void* mem_ = nullptr;
  double t_ = 0.0;
  IntegratorStats stats_;
  IntegratorStats totals_;  ///< counters of the segments before the last CVodeReInit
  bool advanced_since_init_ = false;
  MessageLog messages_;               ///< CVODE's messages of the current advanceTo
  std::exception_ptr rhs_exception_;  ///< a non-numerical exception of the RHS
  std::string rhs_cause_;             ///< the RHS's numerical failure, if it failed
  bool interrupted_ = false;
  StallGuard stall_;
  long steps_seen_ = 0;        ///< CVODE's step count at the last RHS evaluation
  bool stalled_ = false;       ///< the stall guard ended the last advanceTo
  double stalled_at_s_ = 0.0;  ///< the time of the step at which it did
};

}  // namespace

std::unique_ptr<Integrator> makeCvodeIntegrator(OdeRhs rhs, int size,
                                                const CvodeSettings& settings) {
  return std::make_unique<CvodeIntegrator>(std::move(rhs), size, settings);
}

std::string sundialsVersion() {
  char buf[64];
  if (SUNDIALSGetVersion(buf, sizeof buf) == 0) return buf;
  return "unknown";
}

}  // namespace aiauv
