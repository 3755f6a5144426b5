#include "aiauv/control/velocity_controllers.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "aiauv/system/output_layout.hpp"

namespace aiauv {
namespace {

/// A law's recorded signal as the output layout declares it.
VelocityLawSignal tableSignal(OutputDataset id, int size) {
  const OutputDatasetSpec& spec = outputDataset(id);
  return {outputPath(id), size, spec.units, spec.description};
}

enum class Sign { kPositive, kNonNegative };

void checkDim(int dim, const char* law) {
  if (dim <= 0) {
    throw std::invalid_argument(std::string(law) + ": dimension must be positive, got " +
                                std::to_string(dim));
  }
}

void checkGain(const VecX& gain, int dim, Sign sign, const char* law, const char* name) {
  const std::string where = std::string(law) + " gain '" + name + "'";
  if (gain.size() != dim) {
    throw std::invalid_argument(where + " must have " + std::to_string(dim) + " components, got " +
                                std::to_string(gain.size()));
  }
  for (Eigen::Index i = 0; i < gain.size(); ++i) {
    const double g = gain[i];
    const bool ok = std::isfinite(g) && (sign == Sign::kPositive ? g > 0.0 : g >= 0.0);
    if (!ok) {
      throw std::invalid_argument(where + " component " + std::to_string(i) + " must be " +
                                  (sign == Sign::kPositive ? "positive" : "non-negative") +
                                  " and finite, got " + std::to_string(g));
    }
  }
}

void checkArg(Eigen::Index size, Eigen::Index expected, const char* law, const char* name) {
  if (size != expected) {
    throw std::invalid_argument(std::string(law) + ": argument '" + name + "' has size " +
                                std::to_string(size) + ", expected " + std::to_string(expected));
  }
}

void checkInput(const void* input, const char* law, const char* name) {
  if (input == nullptr)
    throw std::invalid_argument(std::string(law) + ": input '" + name + "' not given");
}

}  // namespace

// ---- FirstOrderSmc ----------------------------------------------------------------------------

FirstOrderSmc::FirstOrderSmc(int dim, SmcGains gains) : dim_(dim), gains_(std::move(gains)) {
  checkDim(dim, "FirstOrderSmc");
  checkGain(gains_.k, dim, Sign::kPositive, "FirstOrderSmc", "k");
  checkGain(gains_.k_d, dim, Sign::kNonNegative, "FirstOrderSmc", "k_d");
  checkGain(gains_.phi, dim, Sign::kPositive, "FirstOrderSmc", "phi");
}

void FirstOrderSmc::initialState(Eigen::Ref<VecX> state) const {
  checkArg(state.size(), 0, "FirstOrderSmc", "state");
}

void FirstOrderSmc::evaluate(const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& g_hat,
                             const Eigen::Ref<const VecX>& state, Eigen::Ref<VecX> tau,
                             Eigen::Ref<VecX> state_dot) const {
  checkArg(s.size(), dim_, "FirstOrderSmc", "s");
  checkArg(g_hat.size(), dim_, "FirstOrderSmc", "g_hat");
  checkArg(state.size(), 0, "FirstOrderSmc", "state");
  checkArg(tau.size(), dim_, "FirstOrderSmc", "tau");
  checkArg(state_dot.size(), 0, "FirstOrderSmc", "state_dot");
  for (Eigen::Index i = 0; i < dim_; ++i) {
    const double sw = gains_.ideal_sign ? signPlus(s[i]) : saturate(s[i] / gains_.phi[i]);
    tau[i] = g_hat[i] - gains_.k_d[i] * s[i] - gains_.k[i] * sw;
  }
}

void FirstOrderSmc::evaluate(const VelocityLawInputs& in, const Eigen::Ref<const VecX>& state,
                             Eigen::Ref<VecX> tau, Eigen::Ref<VecX> state_dot) const {
  checkInput(in.s, "FirstOrderSmc", "s");
  checkInput(in.g_hat, "FirstOrderSmc", "g_hat");
  evaluate(*in.s, *in.g_hat, state, tau, state_dot);
}

// ---- AdaptiveGsta -----------------------------------------------------------------------------

AdaptiveGsta::AdaptiveGsta(int dim, GstaGains gains) : dim_(dim), gains_(std::move(gains)) {
  checkDim(dim, "AdaptiveGsta");
  checkGain(gains_.beta, dim, Sign::kPositive, "AdaptiveGsta", "beta");
  checkGain(gains_.epsilon, dim, Sign::kPositive, "AdaptiveGsta", "epsilon");
  checkGain(gains_.lambda, dim, Sign::kPositive, "AdaptiveGsta", "lambda");
  checkGain(gains_.gamma1, dim, Sign::kPositive, "AdaptiveGsta", "gamma1");
  checkGain(gains_.omega1, dim, Sign::kPositive, "AdaptiveGsta", "omega1");
  checkGain(gains_.alpha_m, dim, Sign::kPositive, "AdaptiveGsta", "alpha_m");
  checkGain(gains_.k1_0, dim, Sign::kPositive, "AdaptiveGsta", "k1_0");
  if (gains_.sign == GstaSign::kExact) return;
  checkGain(gains_.sign_band, dim, Sign::kPositive, "AdaptiveGsta", "sign_band");
  for (Eigen::Index i = 0; i < dim; ++i) {
    const double limit = kGstaMaxBandRatio * gains_.alpha_m[i];
    if (!(gains_.sign_band[i] <= limit)) {
      std::ostringstream msg;
      msg << "AdaptiveGsta gain 'sign_band' component " << i << " must be at most "
          << kGstaMaxBandRatio << " alpha_m = " << limit << " (the band must stay far below "
          << "the adaptation threshold), got " << gains_.sign_band[i];
      throw std::invalid_argument(msg.str());
    }
  }
}

double AdaptiveGsta::phi1(double s, double beta) {
  return std::sqrt(std::abs(s)) * signPlus(s) + beta * s;
}

double AdaptiveGsta::phi2(double s, double beta) {
  return 0.5 * signPlus(s) + 1.5 * beta * std::sqrt(std::abs(s)) * signPlus(s) + beta * beta * s;
}

double AdaptiveGsta::sign(double s, GstaSign form, double delta) {
  switch (form) {
    case GstaSign::kSmooth:
      return s / std::sqrt(s * s + delta * delta);
    case GstaSign::kBand: {
      // One-sided, so that sgn(0) = +1 stays exact: the C1 cubic (3u - u^3) / 2 of
      // u = s / delta + 1 on [-2 delta, 0), +-1 outside.
      if (s >= 0.0) return 1.0;
      if (s <= -2.0 * delta) return -1.0;
      const double u = s / delta + 1.0;
      return 0.5 * u * (3.0 - u * u);
    }
    case GstaSign::kExact:
      break;
  }
  return signPlus(s);
}

double AdaptiveGsta::signedRoot(double s, GstaSign form, double delta) {
  switch (form) {
    case GstaSign::kSmooth:
      return s / std::sqrt(std::sqrt(s * s + delta * delta));
    case GstaSign::kBand:
      if (std::abs(s) < delta) {
        // The odd cubic sqrt(delta) (5u - u^3) / 4 of u = s / delta: value and slope of
        // |s|^1/2 sgn(s) at |s| = delta, finite slope 5 / (4 sqrt(delta)) at 0.
        const double u = s / delta;
        return std::sqrt(delta) * 0.25 * u * (5.0 - u * u);
      }
      break;
    case GstaSign::kExact:
      break;
  }
  return std::sqrt(std::abs(s)) * signPlus(s);
}

double AdaptiveGsta::phi1(double s, double beta, GstaSign form, double delta) {
  if (form == GstaSign::kExact) return phi1(s, beta);
  return signedRoot(s, form, delta) + beta * s;
}

double AdaptiveGsta::phi2(double s, double beta, GstaSign form, double delta) {
  if (form == GstaSign::kExact) return phi2(s, beta);
  return 0.5 * sign(s, form, delta) + 1.5 * beta * signedRoot(s, form, delta) + beta * beta * s;
}

double AdaptiveGsta::k2(double k1, double epsilon, double lambda) {
  return 2.0 * epsilon * k1 + lambda + 4.0 * epsilon * epsilon;
}

VecX AdaptiveGsta::k2(const Eigen::Ref<const VecX>& k1) const {
  checkArg(k1.size(), dim_, "AdaptiveGsta", "k1");
  VecX out(dim_);
  for (Eigen::Index i = 0; i < dim_; ++i) {
    out[i] = k2(k1[i], gains_.epsilon[i], gains_.lambda[i]);
  }
  return out;
}

void AdaptiveGsta::initialState(Eigen::Ref<VecX> state) const {
  checkArg(state.size(), 2 * dim_, "AdaptiveGsta", "state");
  state.head(dim_).setZero();
  state.tail(dim_) = gains_.k1_0;
}

void AdaptiveGsta::evaluate(const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& state,
                            Eigen::Ref<VecX> tau, Eigen::Ref<VecX> state_dot) const {
  checkArg(s.size(), dim_, "AdaptiveGsta", "s");
  checkArg(state.size(), 2 * dim_, "AdaptiveGsta", "state");
  checkArg(tau.size(), dim_, "AdaptiveGsta", "tau");
  checkArg(state_dot.size(), 2 * dim_, "AdaptiveGsta", "state_dot");
  const bool exact = gains_.sign == GstaSign::kExact;
  for (Eigen::Index i = 0; i < dim_; ++i) {
    const double z = state[i];
    const double k1 = state[dim_ + i];
    const double beta = gains_.beta[i];
    const double delta = exact ? 0.0 : gains_.sign_band[i];
    tau[i] = -k1 * phi1(s[i], beta, gains_.sign, delta) + z;
    state_dot[i] = -k2(k1, gains_.epsilon[i], gains_.lambda[i]) * phi2(s[i], beta, gains_.sign, delta);
    state_dot[dim_ + i] = std::abs(s[i]) > gains_.alpha_m[i]
                              ? gains_.omega1[i] * std::sqrt(0.5 * gains_.gamma1[i])
                              : 0.0;
  }
}

void AdaptiveGsta::evaluate(const VelocityLawInputs& in, const Eigen::Ref<const VecX>& state,
                            Eigen::Ref<VecX> tau, Eigen::Ref<VecX> state_dot) const {
  checkInput(in.s, "AdaptiveGsta", "s");
  evaluate(*in.s, state, tau, state_dot);
  if (in.restoring_on) {
    checkInput(in.g_hat, "AdaptiveGsta", "g_hat");
    tau += *in.g_hat;
  }
}

std::vector<VelocityLawSignal> AdaptiveGsta::signals() const {
  return {tableSignal(OutputDataset::kGstaState, 2 * dim_),
          tableSignal(OutputDataset::kGstaK2, dim_)};
}

void AdaptiveGsta::signalValue(int signal, const Eigen::Ref<const VecX>& state,
                               VecX& out) const {
  checkArg(state.size(), 2 * dim_, "AdaptiveGsta", "state");
  if (signal == 0) {
    out = state;
    return;
  }
  out.resize(dim_);
  for (Eigen::Index i = 0; i < dim_; ++i)
    out[i] = k2(state[dim_ + i], gains_.epsilon[i], gains_.lambda[i]);
}

// ---- Pid --------------------------------------------------------------------------------------

Pid::Pid(int dim, PidGains gains) : dim_(dim), gains_(std::move(gains)) {
  checkDim(dim, "Pid");
  checkGain(gains_.k_p, dim, Sign::kPositive, "Pid", "k_p");
  checkGain(gains_.k_i, dim, Sign::kNonNegative, "Pid", "k_i");
  checkGain(gains_.k_d, dim, Sign::kNonNegative, "Pid", "k_d");
}

void Pid::initialState(Eigen::Ref<VecX> state) const {
  checkArg(state.size(), dim_, "Pid", "state");
  state.setZero();
}

void Pid::evaluate(const Eigen::Ref<const VecX>& s, const Eigen::Ref<const VecX>& zeta_r_dot,
                   const Eigen::Ref<const VecX>& state, Eigen::Ref<VecX> tau,
                   Eigen::Ref<VecX> state_dot) const {
  checkArg(s.size(), dim_, "Pid", "s");
  checkArg(zeta_r_dot.size(), dim_, "Pid", "zeta_r_dot");
  checkArg(state.size(), dim_, "Pid", "state");
  checkArg(tau.size(), dim_, "Pid", "tau");
  checkArg(state_dot.size(), dim_, "Pid", "state_dot");
  tau = -gains_.k_p.cwiseProduct(s) - gains_.k_i.cwiseProduct(state) +
        gains_.k_d.cwiseProduct(zeta_r_dot);
  state_dot = s;
}

void Pid::evaluate(const VelocityLawInputs& in, const Eigen::Ref<const VecX>& state,
                   Eigen::Ref<VecX> tau, Eigen::Ref<VecX> state_dot) const {
  checkInput(in.s, "Pid", "s");
  checkInput(in.zeta_r_dot, "Pid", "zeta_r_dot");
  evaluate(*in.s, *in.zeta_r_dot, state, tau, state_dot);
  if (in.restoring_on) {
    checkInput(in.g_hat, "Pid", "g_hat");
    tau += *in.g_hat;
  }
}

std::vector<VelocityLawSignal> Pid::signals() const {
  return {tableSignal(OutputDataset::kPidIntegral, dim_)};
}

void Pid::signalValue(int /*signal*/, const Eigen::Ref<const VecX>& state, VecX& out) const {
  checkArg(state.size(), dim_, "Pid", "state");
  out = state;
}

// ---- FeedbackLinearisation --------------------------------------------------------------------

FeedbackLinearisation::FeedbackLinearisation(int dim, FeedbackLinearisationGains gains)
    : dim_(dim), gains_(std::move(gains)) {
  checkDim(dim, "FeedbackLinearisation");
  checkGain(gains_.k_p, dim, Sign::kPositive, "FeedbackLinearisation", "k_p");
}

void FeedbackLinearisation::initialState(Eigen::Ref<VecX> state) const {
  checkArg(state.size(), 0, "FeedbackLinearisation", "state");
}

void FeedbackLinearisation::evaluate(const Eigen::Ref<const VecX>& s,
                                     const Eigen::Ref<const VecX>& zeta_r_dot,
                                     const Eigen::Ref<const MatX>& mass_matrix,
                                     const Eigen::Ref<const VecX>& nonlinear_force,
                                     const Eigen::Ref<const VecX>& state, Eigen::Ref<VecX> tau,
                                     Eigen::Ref<VecX> state_dot) const {
  const char* law = "FeedbackLinearisation";
  checkArg(s.size(), dim_, law, "s");
  checkArg(zeta_r_dot.size(), dim_, law, "zeta_r_dot");
  checkArg(mass_matrix.rows(), dim_, law, "mass_matrix (rows)");
  checkArg(mass_matrix.cols(), dim_, law, "mass_matrix (cols)");
  checkArg(nonlinear_force.size(), dim_, law, "nonlinear_force");
  checkArg(state.size(), 0, law, "state");
  checkArg(tau.size(), dim_, law, "tau");
  checkArg(state_dot.size(), 0, law, "state_dot");
  // tau = M v + n with v = -k_p s + zeta_r_dot; written without a temporary.
  tau = nonlinear_force;
  for (Eigen::Index j = 0; j < dim_; ++j) {
    tau += mass_matrix.col(j) * (-gains_.k_p[j] * s[j] + zeta_r_dot[j]);
  }
}

void FeedbackLinearisation::evaluate(const VelocityLawInputs& in,
                                     const Eigen::Ref<const VecX>& state, Eigen::Ref<VecX> tau,
                                     Eigen::Ref<VecX> state_dot) const {
  const char* law = "FeedbackLinearisation";
  checkInput(in.s, law, "s");
  checkInput(in.zeta_r_dot, law, "zeta_r_dot");
  if (in.inverse_dynamics) {
    const VecX& s = *in.s;
    const VecX& zeta_r_dot = *in.zeta_r_dot;
    checkArg(s.size(), dim_, law, "s");
    checkArg(zeta_r_dot.size(), dim_, law, "zeta_r_dot");
    checkArg(state.size(), 0, law, "state");
    checkArg(tau.size(), dim_, law, "tau");
    checkArg(state_dot.size(), 0, law, "state_dot");
    // tau = M v + n by inverse dynamics, v = -k_p s + zeta_r_dot.
    tau = zeta_r_dot - gains_.k_p.cwiseProduct(s);
    in.inverse_dynamics->apply(tau);
    return;
  }
  checkInput(in.mass_matrix, law, "mass_matrix");
  checkInput(in.nonlinear_force, law, "nonlinear_force");
  evaluate(*in.s, *in.zeta_r_dot, *in.mass_matrix, *in.nonlinear_force, state, tau, state_dot);
}

}  // namespace aiauv
