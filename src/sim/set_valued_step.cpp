#include "aiauv/sim/set_valued_step.hpp"

#include <algorithm>
#include <cmath>

#include "aiauv/math/dense_lu.hpp"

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
  pivot_.assign(static_cast<size_t>(dim), 0);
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
    if (!luFactorInPlace(jac_, pivot_)) break;
    dmu_ = h_;
    luSolveInPlace(jac_, pivot_, dmu_);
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

double crossingRelay(double s0, double s1) {
  if (!(s0 * s1 < 0.0)) return kSetValued;
  return (std::abs(s1) - std::abs(s0)) / (s1 - s0);
}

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

// The least authority of a component in the step equation [(m/s)/N per step]: a component
// without any (the straight robot's roll) then reads an s at rounding level as s = 0 and
// Sgn(0)'s selection near 0, instead of winding z up by sgn(s) of that rounding.
constexpr double kMinAuthority = 1e-12;

GstaImplicitStep::GstaImplicitStep(const GstaGains& gains, int dim)
    : gains_(gains), dim_(dim), solver_(dim) {
  rate_ = (gains_.omega1.array() * (0.5 * gains_.gamma1.array()).sqrt()).matrix();
  psi0_ = tau0_ = r_ = mu_ = frac_ = relay_ = fixed_ = r_fixed_ = mu_now_ = VecX::Zero(dim);
  for (VecX& m : mu_history_) m = VecX::Zero(dim);
  unactuated_.assign(static_cast<size_t>(dim), false);
  w_ = MatX::Zero(dim, dim);
  laws_.assign(static_cast<size_t>(dim), SetValuedLaw{});
}

void GstaImplicitStep::torque(const VecX& s, const Eigen::Ref<const VecX>& z,
                              const Eigen::Ref<const VecX>& k1, VecX& tau) const {
  for (int i = 0; i < dim_; ++i) tau[i] = z[i] - k1[i] * AdaptiveGsta::phi1(s[i], gains_.beta[i]);
}

GstaImplicitStep::Result GstaImplicitStep::step(double h, const MatX& g, const VecX& s_free,
                                                const VecX& s0, const VecX& z0,
                                                const VecX& k10, VecX& s1, VecX& z1,
                                                VecX& k11, double tolerance,
                                                int max_iterations) {
  Result out;
  torque(s0, z0, k10, tau0_);
  for (int i = 0; i < dim_; ++i) {
    const double beta = gains_.beta[i];
    const double root = std::sqrt(std::abs(s0[i])) * signOf(s0[i]);
    psi0_[i] = AdaptiveGsta::k2(k10[i], gains_.epsilon[i], gains_.lambda[i]) *
               (1.5 * beta * root + beta * beta * s0[i]);
  }
  tau0_ += z0 - 0.5 * h * psi0_;
  r_.noalias() = (0.5 * h) * (g * tau0_);
  r_ += s_free;
  w_ = (0.5 * h) * g;
  w_.diagonal().array() += kMinAuthority;
  // A component that the law cannot move (authority in W below the least authority: the
  // straight robot's base roll) leaves the inclusion's selection of Sgn(0) free; it takes the
  // law's own sgn, with sgn(0) = +1 and an s within the step equation's tolerance read as 0.
  for (int i = 0; i < dim_; ++i) {
    const double authority =
        std::max(g.row(i).cwiseAbs().maxCoeff(), g.col(i).cwiseAbs().maxCoeff());
    unactuated_[static_cast<size_t>(i)] = 0.5 * h * authority <= kMinAuthority;
  }
  auto lawSign = [tolerance](double s) { return std::abs(s) <= tolerance ? 1.0 : signPlus(s); };
  // k1 at the step's end from the located part of the step above the dead band, starting
  // from s+ = s; on a component whose s crosses 0 inside the step (s and s+ of opposite signs:
  // not sliding), the relay's mean over the step at the located crossing instead of Sgn(s+).
  // At most kRounds solves while either changes.
  // Newton's start: on the surface mu alternates about the equivalent control (the trapezoidal
  // rule's undamped mode of z), so it is extrapolated within its parity, 2 mu(n-1) - mu(n-3),
  // when the last four steps had this h; else the last step's mu(n). The solution is the same
  // to the tolerance; the Newton iterations drop by 40-55 % on the paper's runs.
  bool extrapolate = solved_ >= 4;
  for (double hk : h_history_) extrapolate = extrapolate && std::abs(h - hk) <= 1e-9 * h;
  mu_now_ = mu_;
  if (extrapolate) mu_ = 2.0 * mu_history_[0] - mu_history_[2];
  mu_history_[2].swap(mu_history_[1]);
  mu_history_[1].swap(mu_history_[0]);
  mu_history_[0].swap(mu_now_);
  for (int k = 3; k > 0; --k) h_history_[k] = h_history_[k - 1];
  h_history_[0] = h;  // the step of the mu this one computes
  ++solved_;
  s1 = s0;
  k11.resize(dim_);
  for (int round = 0; round < kRounds; ++round) {
    bool changed = round == 0;
    for (int i = 0; i < dim_; ++i) {
      const double frac = fractionAbove(s0[i], s1[i], gains_.alpha_m[i]);
      if (frac != frac_[i]) changed = true;
      frac_[i] = frac;
      double relay = round == 0 ? kSetValued : crossingRelay(s0[i], s1[i]);
      if (unactuated_[static_cast<size_t>(i)]) {
        const double a = std::abs(s0[i]) <= tolerance ? 0.0 : s0[i];
        const double b = round == 0 ? r_[i] : (std::abs(s1[i]) <= tolerance ? 0.0 : s1[i]);
        relay = round == 0 || !(a * b < 0.0) ? lawSign(b) : crossingRelay(a, b);
      }
      if (!(relay == relay_[i] || (std::isnan(relay) && std::isnan(relay_[i])))) changed = true;
      relay_[i] = relay;
    }
    if (!changed) break;
    for (int i = 0; i < dim_; ++i) {
      k11[i] = k10[i] + rate_[i] * h * frac_[i];
      const double k2 = AdaptiveGsta::k2(k11[i], gains_.epsilon[i], gains_.lambda[i]);
      const double beta = gains_.beta[i];
      SetValuedLaw& law = laws_[static_cast<size_t>(i)];
      const double relay_gain = 0.5 * h * k2;
      const bool set_valued = std::isnan(relay_[i]);
      law.c = set_valued ? relay_gain : 0.0;
      law.a = k11[i] + 0.5 * h * k2 * 1.5 * beta;
      law.b = k11[i] * beta + 0.5 * h * k2 * beta * beta;
      fixed_[i] = set_valued ? 0.0 : relay_gain * relay_[i];
    }
    // A relay of known value is a known part of mu: mu = fixed + (the rest of the law).
    r_fixed_ = r_;
    r_fixed_.noalias() -= w_ * fixed_;
    mu_ -= fixed_;
    const SetValuedStepResult res =
        solver_.solve(w_, laws_, r_fixed_, mu_, s1, tolerance, max_iterations);
    mu_ += fixed_;
    // Without authority s+ is the drift's and the law is explicit in it (mu from the solve
    // would be (r - s) / w, rounding divided by the least authority).
    for (int i = 0; i < dim_; ++i) {
      if (!unactuated_[static_cast<size_t>(i)]) continue;
      const SetValuedLaw& law = laws_[static_cast<size_t>(i)];
      s1[i] = r_[i];
      mu_[i] = fixed_[i] + law.a * std::sqrt(std::abs(s1[i])) * signOf(s1[i]) + law.b * s1[i];
    }
    out.newton_iterations += res.iterations;
    out.converged = out.converged && res.converged;
  }
  z1.resize(dim_);
  for (int i = 0; i < dim_; ++i)
    z1[i] =
        z0[i] - 0.5 * h * psi0_[i] - (mu_[i] - k11[i] * AdaptiveGsta::phi1(s1[i], gains_.beta[i]));
  return out;
}

}  // namespace aiauv
