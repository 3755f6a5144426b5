#pragma once
// The four velocity-control laws of the paper's dynamic layer (Section 4, eqs. 20, 27-29/35,
// 36, 37), written on the sliding variable s = zeta - zeta_r (eq. 8). Each law is a small class
// with explicit internal state, so a simulator integrates the controller states together with
// the plant as continuous states:
//
//   int numStates();                         size of the controller state x_c
//   void initialState(Ref<VecX> x_c);        x_c(0)
//   void evaluate(s, <law inputs>, x_c, tau, x_c_dot);
//
// Every gain is a per-component vector of the dimension N given at construction (6 + n for the
// AIAUV). Gain vectors of the wrong length, non-finite entries or non-positive entries where
// the theory needs positive gains throw std::invalid_argument. evaluate checks the sizes of its
// arguments (std::invalid_argument) and does not allocate.
//
// The laws know nothing of the robot: the model-based quantities (g_hat for SMC, M and
// C zeta + D zeta + g for FL) are computed by the caller from the controller's own model and
// workspace (which may differ from the plant, paper Section 5.2.2) and passed in. Each law is
// also a VelocityLaw (velocity_law.hpp), the interface DynamicControl runs them through; the
// typed evaluate() is the same arithmetic with the law's own arguments.
#include "aiauv/control/velocity_law.hpp"

namespace aiauv {

/// sgn with sgn(0) = +1 (eq. 20).
inline double signPlus(double x) {
  return x >= 0.0 ? 1.0 : -1.0;
}
/// Boundary-layer saturation: x for |x| <= 1, sign(x) otherwise.
inline double saturate(double x) {
  return x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x);
}

// ---- first-order SMC (eq. 20) -----------------------------------------------------------------

struct SmcGains {
  VecX k;                   ///< switching gain K, > 0
  VecX k_d;                 ///< linear gain K_d, >= 0
  VecX phi;                 ///< boundary-layer width, > 0 (unused with ideal_sign)
  bool ideal_sign = false;  ///< sat(s/phi) -> sgn(s) (sgn(0) = +1)
};

/// tau = g_hat - K_d s - K sat(s / phi)   (or - K sgn(s) with the ideal sign). No states.
class FirstOrderSmc final : public VelocityLaw {
 public:
  static constexpr const char* kName = "smc";
  FirstOrderSmc(int dim, SmcGains gains);

  const char* name() const override { return kName; }
  int dim() const override { return dim_; }
  int numStates() const override { return 0; }
  void initialState(Eigen::Ref<VecX> state) const override;
  VelocityLawNeeds needs() const override { return {false, true, false}; }
  double defaultRestoringScale() const override { return 1.0; }  // eq. 20 has g_hat
  /// The typed law with in.g_hat (zero when the restoring term is off).
  void evaluate(const VelocityLawInputs& in, const Eigen::Ref<const VecX>& state,
                Eigen::Ref<VecX> tau, Eigen::Ref<VecX> state_dot) const override;
  /// g_hat: restoring force of the controller model, dim N.
  void evaluate(const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& g_hat,
                const Eigen::Ref<const VecX>& state, Eigen::Ref<VecX> tau,
                Eigen::Ref<VecX> state_dot) const;
  const SmcGains& gains() const { return gains_; }

 private:
  int dim_;
  SmcGains gains_;
};

// ---- GSTA with adaptive gains (eqs. 27-29, 35) ------------------------------------------------

/// The GSTA's discontinuous terms sgn(s) and |s|^1/2 sgn(s) (eqs. 27-28), elementwise, with
/// a band of half-width delta per component (docs/scenario.md, docs/performance.md):
///  - kExact: as written, sgn(0) = +1. Not Lipschitz at s = 0, where s sits once sliding:
///    fixed-step RK4 only (CVODE fails).
///  - kBand: exactly the law except sgn on [-2 delta, 0) and the root on |s| < delta, where C1
///    cubics (value and slope matched at the band's ends) replace them. One-sided, so sgn(0) =
///    +1 stays exact: a component held at s = 0 (an unactuated direction) behaves as in kExact.
///  - kSmooth: s / sqrt(s^2 + delta^2) and s / (s^2 + delta^2)^1/4, C-infinity, within a
///    relative delta^2 / (2 s^2) of the law outside the band; sgn(0) = 0 (MATLAB's sign).
/// Either regularisation makes the loop Lipschitz, so CVODE BDF can integrate it.
enum class GstaSign { kExact, kBand, kSmooth };

/// The largest band allowed relative to the adaptation threshold alpha_m.
inline constexpr double kGstaMaxBandRatio = 0.1;

struct GstaGains {
  VecX beta;     ///< > 0
  VecX epsilon;  ///< > 0
  VecX lambda;   ///< > 0
  VecX gamma1;   ///< > 0
  VecX omega1;   ///< > 0
  VecX alpha_m;  ///< dead band of the adaptation, > 0
  VecX k1_0;     ///< k_1(0), > 0 (not given in the paper)
  /// How sgn(s) and |s|^1/2 sgn(s) are evaluated (GstaSign). kExact is the paper's law.
  GstaSign sign = GstaSign::kExact;
  /// delta, the half-width of the regularisation band (unused with kExact); > 0 and at most
  /// kGstaMaxBandRatio * alpha_m per component, so the k1 adaptation never sees the band.
  VecX sign_band;
};

/// tau = -k1 phi1(s) + z,  z_dot = -k2 phi2(s),
/// k1_dot = omega1 sqrt(gamma1 / 2) if |s| > alpha_m else 0,
/// k2 = 2 eps k1 + lambda + 4 eps^2 (algebraic: the dot in eq. 29b is a misprint).
/// State x_c = [z (N); k1 (N)], x_c(0) = [0; k1_0].
class AdaptiveGsta final : public VelocityLaw {
 public:
  static constexpr const char* kName = "gsta";
  AdaptiveGsta(int dim, GstaGains gains);

  const char* name() const override { return kName; }
  int dim() const override { return dim_; }
  int numStates() const override { return 2 * dim_; }
  void initialState(Eigen::Ref<VecX> state) const override;
  VelocityLawNeeds needs() const override { return {false, true, false}; }
  double defaultRestoringScale() const override { return 0.0; }  // eq. 27 has no g_hat
  /// The typed law, plus in.g_hat when the restoring term is on.
  void evaluate(const VelocityLawInputs& in, const Eigen::Ref<const VecX>& state,
                Eigen::Ref<VecX> tau, Eigen::Ref<VecX> state_dot) const override;
  void evaluate(const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& state,
                Eigen::Ref<VecX> tau, Eigen::Ref<VecX> state_dot) const;
  const GstaGains& gains() const { return gains_; }
  /// /control/gsta_state (the states [z; k1]) and /control/gsta_k2.
  std::vector<VelocityLawSignal> signals() const override;
  void signalValue(int signal, const Eigen::Ref<const VecX>& state, VecX& out) const override;

  /// Scalar building blocks (elementwise laws), exact.
  static double phi1(double s, double beta);  ///< |s|^1/2 sgn(s) + beta s
  static double phi2(double s, double beta);  ///< 1/2 sgn(s) + 3/2 beta |s|^1/2 sgn(s) + beta^2 s
  /// sgn(s) and |s|^1/2 sgn(s) in the given form with band delta (kExact ignores delta).
  static double sign(double s, GstaSign form, double delta);
  static double signedRoot(double s, GstaSign form, double delta);
  /// phi1 and phi2 with the regularised sign and root (the exact ones with kExact).
  static double phi1(double s, double beta, GstaSign form, double delta);
  static double phi2(double s, double beta, GstaSign form, double delta);
  static double k2(double k1, double epsilon, double lambda);  ///< 2 eps k1 + lambda + 4 eps^2
  /// k2 for the current k1 vector (dim N); allocates (diagnostics and tests).
  VecX k2(const Eigen::Ref<const VecX>& k1) const;

 private:
  int dim_;
  GstaGains gains_;
};

// ---- PID (eq. 36) -----------------------------------------------------------------------------

struct PidGains {
  VecX k_p;  ///< > 0
  VecX k_i;  ///< >= 0
  VecX k_d;  ///< >= 0, multiplies zeta_r_dot (reference-acceleration feed-forward)
};

/// tau = -k_p s - k_i int(s) + k_d zeta_r_dot. State x_c = int(s) dt (N), x_c(0) = 0.
class Pid final : public VelocityLaw {
 public:
  static constexpr const char* kName = "pid";
  Pid(int dim, PidGains gains);

  const char* name() const override { return kName; }
  int dim() const override { return dim_; }
  int numStates() const override { return dim_; }
  void initialState(Eigen::Ref<VecX> state) const override;
  VelocityLawNeeds needs() const override { return {true, true, false}; }
  double defaultRestoringScale() const override { return 0.0; }  // eq. 36 has no g_hat
  /// The typed law, plus in.g_hat when the restoring term is on.
  void evaluate(const VelocityLawInputs& in, const Eigen::Ref<const VecX>& state,
                Eigen::Ref<VecX> tau, Eigen::Ref<VecX> state_dot) const override;
  /// /control/pid_integral (the state).
  std::vector<VelocityLawSignal> signals() const override;
  void signalValue(int signal, const Eigen::Ref<const VecX>& state, VecX& out) const override;
  void evaluate(const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& zeta_r_dot,
                const Eigen::Ref<const VecX>& state, Eigen::Ref<VecX> tau,
                Eigen::Ref<VecX> state_dot) const;
  const PidGains& gains() const { return gains_; }

 private:
  int dim_;
  PidGains gains_;
};

// ---- feedback linearisation (eq. 37) ----------------------------------------------------------

struct FeedbackLinearisationGains {
  VecX k_p;  ///< > 0
};

/// tau = M (-k_p s + zeta_r_dot) + n, n = C zeta + D zeta + g, of the controller model: through
/// the interface by its inverse dynamics (in.inverse_dynamics, DynamicControl's RNEA), else with
/// M and n given (e.g. computeMassMatrix, computeNonlinearForce). With a perfect model the
/// closed loop is s_dot = -k_p s. No states.
class FeedbackLinearisation final : public VelocityLaw {
 public:
  static constexpr const char* kName = "feedback_linearisation";
  FeedbackLinearisation(int dim, FeedbackLinearisationGains gains);

  const char* name() const override { return kName; }
  int dim() const override { return dim_; }
  int numStates() const override { return 0; }
  void initialState(Eigen::Ref<VecX> state) const override;
  /// n_hat carries the restoring term (scaled by the caller); g_hat itself is not used.
  VelocityLawNeeds needs() const override { return {true, false, true}; }
  double defaultRestoringScale() const override { return 1.0; }  // eq. 37's n has g
  /// With in.inverse_dynamics if set, else the typed law with in.mass_matrix and
  /// in.nonlinear_force.
  void evaluate(const VelocityLawInputs& in, const Eigen::Ref<const VecX>& state,
                Eigen::Ref<VecX> tau, Eigen::Ref<VecX> state_dot) const override;
  void evaluate(const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& zeta_r_dot,
                const Eigen::Ref<const MatX>& mass_matrix,
                const Eigen::Ref<const VecX>& nonlinear_force, const Eigen::Ref<const VecX>& state,
                Eigen::Ref<VecX> tau, Eigen::Ref<VecX> state_dot) const;
  const FeedbackLinearisationGains& gains() const { return gains_; }

 private:
  int dim_;
  FeedbackLinearisationGains gains_;
};

}  // namespace aiauv
