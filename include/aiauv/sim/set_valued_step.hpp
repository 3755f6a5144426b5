#pragma once
// The generalised equation of one implicit (Moreau-type) step of a sliding-mode law,
//
//     s + W Psi(s)  contains  r,      Psi_i(s) = c_i Sgn(s) + a_i |s|^1/2 sgn(s) + b_i s,
//
// with Sgn the set-valued sign (Sgn(0) = [-1, 1]), c, a >= 0, b > 0 per component and W the
// step's gain from the law's output to s (h/2 times M^-1 B A for the closed loop). Psi is the
// subdifferential of a separable convex function, so its inverse is single-valued, monotone and
// Lipschitz, and C1 when a > 0 (slope 0 on both sides of |mu| = c). The solver works on
// mu = Psi(s): H(mu) = Psi^-1(mu) + W mu - r = 0 by Newton's method from the componentwise
// resolvents, so that a sliding component comes out with s_i = 0 exactly and its multiplier
// sigma_i = (mu_i - ...)/c_i in [-1, 1].
#include <array>
#include <limits>
#include <vector>

#include "aiauv/control/velocity_controllers.hpp"
#include "aiauv/math/types.hpp"

namespace aiauv {

/// The scalar law of one component.
struct SetValuedLaw {
  double c = 0.0;  ///< relay gain (>= 0)
  double a = 0.0;  ///< gain of |s|^1/2 sgn(s) (>= 0)
  double b = 0.0;  ///< linear gain (> 0 for the vector solver; >= 0 for the resolvent)
};

/// Psi^-1(mu) of one component (b > 0 or a > 0 beyond |mu| > c): 0 on |mu| <= c.
double inverseSetValuedLaw(const SetValuedLaw& law, double mu);
/// Its derivative (>= 0; 0 on |mu| <= c).
double inverseSetValuedLawSlope(const SetValuedLaw& law, double mu);
/// The exact solution s of the scalar s + w Psi(s) contains r (w >= 0), and mu = (r - s)/w
/// (the law's value at s, a selection of Psi(s); 0 when w = 0).
void resolveSetValuedLaw(const SetValuedLaw& law, double w, double r, double& s, double& mu);

struct SetValuedStepResult {
  int iterations = 0;
  bool converged = false;
  double residual = 0.0;  ///< max |H(mu)| at the end [units of s]
};

/// Solves s + W Psi(s) contains r for mu (mu holds the starting guess on entry, e.g. the
/// previous step's) and s = Psi^-1(mu) (exactly 0 on the sliding components). Allocation-free
/// once sized.
class SetValuedStepSolver {
 public:
  explicit SetValuedStepSolver(int dim = 0);
  void resize(int dim);
  /// tolerance: on max |H| [units of s]; max_iterations of Newton.
  SetValuedStepResult solve(const MatX& w, const std::vector<SetValuedLaw>& laws,
                            const VecX& r, VecX& mu, VecX& s, double tolerance,
                            int max_iterations);

 private:
  void residual(const MatX& w, const std::vector<SetValuedLaw>& laws, const VecX& r,
                const VecX& mu, VecX& s, VecX& h) const;
  MatX jac_;                // factored in place (math/dense_lu.hpp)
  std::vector<int> pivot_;  // sized once: no allocation per iteration
  VecX h_, dmu_, trial_mu_, trial_s_, trial_h_;
};

/// One step of the exact adaptive GSTA (eqs. 27-28, 35) on a loop whose s moves as
/// ds/dt = (drift) + G tau, G = d s_dot / d tau (M^-1 B A for the closed loop):
///     s+ = s_free + h/2 G (tau + tau+),      tau = z - k1 phi1(s),
///     z+ = z - h/2 k2 psi(s) - h/2 k2 psi(s+) - h k2 Sgn(s+) / 2,  psi(s) = 3/2 beta |s|^1/2 sgn(s) + beta^2 s,
/// s_free = s + the drift's trapezoidal increment (the caller's). The trapezoidal rule on all but
/// sgn, which is implicit Euler: exact while sgn keeps its value, and a sliding component stays at
/// s = 0 exactly. k1 grows at omega1 sqrt(gamma1 / 2) over the part of the step in which
/// |s_i| > alpha_m on the line from s to s+ (located, re-solved while that part changes).
class GstaImplicitStep {
 public:
  GstaImplicitStep(const GstaGains& gains, int dim);
  struct Result {
    int newton_iterations = 0;
    bool converged = true;
  };
  Result step(double h, const MatX& g, const VecX& s_free, const VecX& s0, const VecX& z0,
              const VecX& k10, VecX& s1, VecX& z1, VecX& k11, double tolerance,
              int max_iterations);
  /// The law's tau (without g_hat) at s for the states z, k1.
  void torque(const VecX& s, const Eigen::Ref<const VecX>& z, const Eigen::Ref<const VecX>& k1,
              VecX& tau) const;
  /// Of the last step: per component the part of it in which |s_i| > alpha_m.
  const VecX& adaptingFraction() const { return frac_; }
  /// Of the last step: mu = the implicit law value (the multiplier of Sgn is in it).
  const VecX& multiplier() const { return mu_; }

 private:
  GstaGains gains_;
  int dim_;
  static constexpr int kRounds = 4;
  VecX rate_, psi0_, tau0_, r_, mu_, frac_;
  // The multipliers of the last three steps before the last, mu(n-1), mu(n-2), mu(n-3), and the
  // steps of mu(n) ... mu(n-3): Newton's starting guess.
  std::array<VecX, 3> mu_history_;
  std::array<double, 4> h_history_{};
  VecX mu_now_;
  long solved_ = 0;
  // Per component: the relay's mean value over the step where s crosses 0 inside it
  // (kSetValued: Sgn(s+), implicit Euler) and the resulting known part of mu.
  VecX relay_, fixed_, r_fixed_;
  std::vector<bool> unactuated_;
  MatX w_;
  std::vector<SetValuedLaw> laws_;
  SetValuedStepSolver solver_;
};

/// Marks a relay that is the set-valued Sgn(s+) of the step's end.
constexpr double kSetValued = std::numeric_limits<double>::quiet_NaN();
/// The mean of sgn over the chord from s0 to s1 when it crosses 0 inside (s0 s1 < 0):
/// (|s1| - |s0|) / (s1 - s0); kSetValued otherwise (same signs, or an end at 0).
double crossingRelay(double s0, double s1);

/// The part of [0, 1] in which |a + theta (b - a)| > alpha (alpha >= 0).
double fractionAbove(double a, double b, double alpha);

}  // namespace aiauv
