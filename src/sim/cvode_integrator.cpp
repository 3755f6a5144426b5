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

#include <cmath>
#include <string>

#include "aiauv/sim/integrator.hpp"

namespace aiauv {
namespace {

class CvodeIntegrator final : public Integrator {
 public:
  CvodeIntegrator(OdeRhs rhs, int size, const CvodeSettings& settings)
      : rhs_(std::move(rhs)), size_(size), settings_(settings) {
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
  }

  void advanceTo(double t_end, VecX& x) override {
    if (t_end <= t_) {
      x = Eigen::Map<VecX>(N_VGetArrayPointer(y_), size_);
      return;
    }
    check(CVodeSetStopTime(mem_, t_end), "CVodeSetStopTime", t_);
    sunrealtype t_reached = t_;
    error_.clear();
    const int flag = CVode(mem_, t_end, y_, &t_reached, CV_NORMAL);
    advanced_since_init_ = true;
    collectStats();
    if (flag < 0) {
      std::string msg = std::string("CVODE failed (") + CVodeGetReturnFlagName(flag) + ")";
      if (!error_.empty()) msg += ": " + error_;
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
    const Eigen::Map<const VecX> x(N_VGetArrayPointer(y), self->size_);
    Eigen::Map<VecX> xd(N_VGetArrayPointer(ydot), self->size_);
    try {
      self->rhs_(t, x, xd);
    } catch (const std::exception& e) {
      self->error_ = e.what();
      return -1;
    } catch (...) {
      self->error_ = "unknown exception in the right-hand side";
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

  static void errorHandler(int, const char* module, const char* function, char* msg, void* user) {
    auto* self = static_cast<CvodeIntegrator*>(user);
    std::string text = std::string(module) + "/" + function + ": " + msg;
    if (!self->error_.empty()) text = self->error_ + "; " + text;
    self->error_ = text;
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
    if (flag < 0)
      throw IntegrationError(std::string(what) + " failed (" + CVodeGetReturnFlagName(flag) + ")",
                             t);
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
  std::string error_;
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
