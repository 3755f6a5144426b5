#include "aiauv/sim/set_valued_step.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace aiauv {
namespace {

double signOf(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

/// y >= 0 with p y^2 + q y = m (m >= 0, p, q >= 0, not both 0), without cancellation.
double positiveRoot(double p, double q, double m) {
  if (m <= 0.0) return 0.0;
  return 2.0 * m / (q + std::sqrt(q * q + 4.0 * p * m));
}

double maxAbs(const VecX& v) { return v.size() == 0 ? 0.0 : v.cwiseAbs().maxCoeff(); }

}  // namespace

double inverseSetValuedLaw(const SetValuedLaw& law, double mu) {
  const double m = std::abs(mu) - law.c;
  if (m <= 0.0) return 0.0;
  const double y = positiveRoot(law.b, law.a, m);
  return signOf(mu) * y * y;
}

double inverseSetValuedLawSlope(const SetValuedLaw& law, double mu) {
  const double m = std::abs(mu) - law.c;
  if (m <= 0.0) return 0.0;
  if (law.a == 0.0) return 1.0 / law.b;
  const double y = positiveRoot(law.b, law.a, m);
  return 2.0 * y / (2.0 * law.b * y + law.a);
}

void resolveSetValuedLaw(const SetValuedLaw& law, double w, double r, double& s, double& mu) {
  if (w <= 0.0) {
    s = r;
    mu = s == 0.0 ? 0.0
                  : law.c * signOf(s) + law.a * std::sqrt(std::abs(s)) * signOf(s) + law.b * s;
    return;
  }
  const double m = std::abs(r) - w * law.c;
  if (m <= 0.0) {
    s = 0.0;
    mu = r / w;
    return;
  }
  const double y = positiveRoot(1.0 + w * law.b, w * law.a, m);
  s = signOf(r) * y * y;
  mu = (r - s) / w;
}

SetValuedStepSolver::SetValuedStepSolver(int dim) { resize(dim); }

void SetValuedStepSolver::resize(int dim) {
  jac_.setZero(dim, dim);
  h_.setZero(dim);
  dmu_.setZero(dim);
  trial_mu_.setZero(dim);
  trial_s_.setZero(dim);
  trial_h_.setZero(dim);
}

void SetValuedStepSolver::residual(const MatX& w, const std::vector<SetValuedLaw>& laws,
                                   const VecX& r, const VecX& mu, VecX& s, VecX& h) const {
  for (Eigen::Index i = 0; i < mu.size(); ++i)
    s[i] = inverseSetValuedLaw(laws[static_cast<size_t>(i)], mu[i]);
  h.noalias() = w * mu;
  h += s - r;
}

SetValuedStepResult SetValuedStepSolver::solve(const MatX& w,
                                               const std::vector<SetValuedLaw>& laws,
                                               const VecX& r, VecX& mu, VecX& s,
                                               double tolerance, int max_iterations) {
  const Eigen::Index n = r.size();
  if (jac_.rows() != n) resize(static_cast<int>(n));
  SetValuedStepResult out;
  // Start from the better of the guess and one sweep of componentwise resolvents against it
  // (the other components' mu held).
  residual(w, laws, r, mu, s, h_);
  double norm = maxAbs(h_);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double wii = w(i, i);
    const double ri = r[i] - (w.row(i).dot(mu) - wii * mu[i]);
    double si = 0.0;
    resolveSetValuedLaw(laws[static_cast<size_t>(i)], std::max(wii, 0.0), ri, si, trial_mu_[i]);
  }
  residual(w, laws, r, trial_mu_, trial_s_, trial_h_);
  if (maxAbs(trial_h_) < norm) {
    mu = trial_mu_;
    s = trial_s_;
    h_ = trial_h_;
    norm = maxAbs(h_);
  }
  // Newton with backtracking. The dead zone's zero slope is floored so that J stays regular
  // where W has no authority (an unactuated direction); the residual is exact, so the
  // solution is the generalised equation's.
  const double floor = 1e-12 * std::max(1e-300, w.cwiseAbs().maxCoeff());
  while (norm > tolerance && out.iterations < max_iterations) {
    ++out.iterations;
    jac_ = w;
    for (Eigen::Index i = 0; i < n; ++i)
      jac_(i, i) += std::max(inverseSetValuedLawSlope(laws[static_cast<size_t>(i)], mu[i]), floor);
    dmu_ = jac_.partialPivLu().solve(h_);
    double step = 1.0;
    bool accepted = false;
    for (int k = 0; k < 30; ++k) {
      trial_mu_ = mu - step * dmu_;
      residual(w, laws, r, trial_mu_, trial_s_, trial_h_);
      const double trial = maxAbs(trial_h_);
      if (std::isfinite(trial) && trial < norm) {
        accepted = true;
        mu = trial_mu_;
        s = trial_s_;
        h_ = trial_h_;
        norm = trial;
        break;
      }
      step *= 0.5;
    }
    if (!accepted) break;
  }
  out.residual = norm;
  out.converged = norm <= tolerance;
  return out;
}

}  // namespace aiauv
