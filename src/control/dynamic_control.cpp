#include "aiauv/control/dynamic_control.hpp"

#include "aiauv/actuation/thruster_map.hpp"

#include <cmath>
#include <stdexcept>
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"

namespace aiauv {

double defaultRestoringScale(VelocityLaw law) {
  return law == VelocityLaw::kSmc || law == VelocityLaw::kFeedbackLinearisation ? 1.0 : 0.0;
}

DynamicControl::DynamicControl(const RobotModel& controller_model,
                               KinematicControlConfig kinematics, DynamicControlConfig config)
    : model_(controller_model),
      kinematics_(controller_model, std::move(kinematics)),
      config_(std::move(config)),
      ws_(controller_model),
      allocator_(controller_model, config_.allocation),
      allocation_(allocator_.makeResult()) {
  const int nv = controller_model.numVelocities();
  switch (config_.law) {
    case VelocityLaw::kSmc:
      smc_ = std::make_unique<FirstOrderSmc>(nv, config_.smc);
      break;
    case VelocityLaw::kGsta:
      gsta_ = std::make_unique<AdaptiveGsta>(nv, config_.gsta);
      n_law_ = gsta_->numStates();
      break;
    case VelocityLaw::kPid:
      pid_ = std::make_unique<Pid>(nv, config_.pid);
      n_law_ = pid_->numStates();
      break;
    case VelocityLaw::kFeedbackLinearisation:
      fl_ = std::make_unique<FeedbackLinearisation>(nv, config_.feedback_linearisation);
      break;
  }
  restoring_scale_ = config_.restoring_scale.value_or(defaultRestoringScale(config_.law));
  if (!std::isfinite(restoring_scale_))
    throw std::invalid_argument("dynamic control: restoring_scale must be finite");
  n_kin_ = kinematics_.numStates();
  s_ = zeta_r_ = zeta_r_dot_ = zeta_r_plus_ = tau_ = g_hat_ = VecX::Zero(nv);
  thrust_required_ = VecX::Zero(controller_model.numThrusters());
  xc_shift_ = kin_dot_scratch_ = last_xk_ = VecX::Zero(n_kin_);
  last_measured_ = PlantState::zero(controller_model);
  law_state_ = VecX::Zero(n_law_);
}

void DynamicControl::initialState(double /*t0*/, const PlantState& plant,
                                  Eigen::Ref<VecX> xc) const {
  kinematics_.initialState(plant, xc.head(n_kin_));
  if (gsta_) gsta_->initialState(xc.tail(n_law_));
  if (pid_) pid_->initialState(xc.tail(n_law_));
}

void DynamicControl::evaluate(double t, const PlantState& measured,
                              const Eigen::Ref<const VecX>& xc, ActuatorCommand& cmd,
                              Eigen::Ref<VecX> xc_dot) {
  const auto xk = xc.head(n_kin_);
  auto xk_dot = xc_dot.head(n_kin_);
  // The centre point first: zeta_r and the filter derivatives of (t, state).
  kinematics_.evaluate(t, measured, xk, xk_dot);
  zeta_r_ = kinematics_.zetaRef();
  // zeta_r_dot by a central difference along the motion (see the header). The shifted
  // evaluations overwrite the kinematic layer's last-evaluation signals; recordSignals restores
  // the centre's (only output samples pay for that, not every right-hand side).
  centre_signals_current_ = !(pid_ || fl_);
  if (!centre_signals_current_) {
    const double h = config_.zeta_r_dot_step_s;
    shifted_.zeta = measured.zeta;  // sized once: no allocation after the first call
    integrateConfiguration(measured.config, measured.zeta, h, shifted_.config);
    xc_shift_ = xk + h * xk_dot;
    kinematics_.evaluate(t + h, shifted_, xc_shift_, kin_dot_scratch_);
    zeta_r_plus_ = kinematics_.zetaRef();
    integrateConfiguration(measured.config, measured.zeta, -h, shifted_.config);
    xc_shift_ = xk - h * xk_dot;
    kinematics_.evaluate(t - h, shifted_, xc_shift_, kin_dot_scratch_);
    zeta_r_dot_ = (zeta_r_plus_ - kinematics_.zetaRef()) / (2.0 * h);
    last_t_ = t;
    last_measured_ = measured;  // same sizes after the first call: no reallocation
    last_xk_ = xk;
  }
  s_ = measured.zeta - zeta_r_;

  const auto law_state = xc.tail(n_law_);
  auto law_dot = xc_dot.tail(n_law_);
  law_state_ = law_state;
  updateKinematics(model_, ws_, measured.config);
  // g_hat = restoring_scale * g of the controller's model; scale 1 passes the model's g
  // itself (no rounding), scale 0 skips it.
  const bool uses_g = restoring_scale_ != 0.0;
  if (uses_g && !fl_) {
    computeRestoringForce(model_, ws_);  // g depends on the configuration only
    if (restoring_scale_ == 1.0) {
      g_hat_ = ws_.restoring_force;
    } else {
      g_hat_.noalias() = restoring_scale_ * ws_.restoring_force;  // no temporary
    }
  }
  if (smc_) {
    if (!uses_g) g_hat_.setZero();
    smc_->evaluate(s_, g_hat_, law_state, tau_, law_dot);
  } else if (gsta_) {
    gsta_->evaluate(s_, law_state, tau_, law_dot);
    if (uses_g) tau_ += g_hat_;
  } else if (pid_) {
    pid_->evaluate(s_, zeta_r_dot_, law_state, tau_, law_dot);
    if (uses_g) tau_ += g_hat_;
  } else {
    updateVelocities(model_, ws_, measured.zeta);
    computeMassMatrix(model_, ws_);
    computeNonlinearForce(model_, ws_);  // C zeta + D zeta + g
    if (restoring_scale_ != 1.0) {
      computeRestoringForce(model_, ws_);
      ws_.nonlinear_force -= (1.0 - restoring_scale_) * ws_.restoring_force;
    }
    fl_->evaluate(s_, zeta_r_dot_, ws_.mass_matrix, ws_.nonlinear_force, law_state, tau_, law_dot);
  }

  cmd.kinematic = false;
  cmd.has_tau = true;
  cmd.tau = tau_;
  if (config_.ideal_actuation) {
    cmd.ideal = true;
    cmd.u.setZero();
    return;
  }
  // Allocation with the controller's own thruster map; the plant applies its own B(q).
  cmd.ideal = false;
  computeActuationMatrix(model_, ws_);
  allocator_.allocate(model_, ws_, tau_, allocation_);
  cmd.u = allocation_.u_command;
}

void DynamicControl::declareSignals(RecordSink& sink) {
  kinematics_.declareSignals(sink);
  const int nv = model_.numVelocities();
  ch_s_ = sink.declare("/control/s", {nv}, "m/s, rad/s", "sliding variable s = zeta - zeta_r");
  ch_zeta_r_dot_ = sink.declare("/control/zeta_ref_rate", {nv}, "m/s^2, rad/s^2",
                                "d/dt zeta_r (directional central difference; zero for SMC/GSTA, "
                                "which do not use it)");
  if (gsta_) {
    ch_law_state_ = sink.declare("/control/gsta_state", {n_law_}, "N, N m / 1",
                                 "GSTA internal states [z (6+n); k1 (6+n)]");
    ch_k2_ = sink.declare("/control/gsta_k2", {nv}, "1",
                          "algebraic gain k2 = 2 eps k1 + lambda + 4 eps^2");
  }
  if (pid_)
    ch_law_state_ = sink.declare("/control/pid_integral", {n_law_}, "m, rad", "PID integral of s");
  ch_thrust_required_ = sink.declare(
      "/actuators/thrust_required", {model_.numThrusters()}, "N",
      "thrusts the commanded body wrench needs through the exact (undamped) pseudo-inverse of T, "
      "no limits: f = T+ tau_b (controller's model); |f| > max_thrust_n means infeasible");
  ch_sigma_min_ = sink.declare("/actuators/allocation_sigma_min", {}, "N/N, N m/N",
                               "smallest singular value of T (controller's model)");
}

void DynamicControl::recordSignals(RecordSink& sink) {
  if (!centre_signals_current_) {
    // Back to the centre point's task signals (the last evaluations were the shifted ones).
    kinematics_.evaluate(last_t_, last_measured_, last_xk_, kin_dot_scratch_);
    centre_signals_current_ = true;
  }
  kinematics_.recordSignals(sink);
  sink.put(ch_s_, s_);
  sink.put(ch_zeta_r_dot_, zeta_r_dot_);
  if (ch_law_state_ >= 0) sink.put(ch_law_state_, law_state_);
  if (gsta_) sink.put(ch_k2_, gsta_->k2(law_state_.tail(model_.numVelocities())));
  // ws_ holds the kinematics of the last evaluation; B(q) is not formed in ideal mode.
  if (config_.ideal_actuation) computeActuationMatrix(model_, ws_);
  sigma_min_ = requiredThrusts(ws_, model_.numThrusters(), tau_.head<6>(), thrust_required_);
  sink.put(ch_thrust_required_, thrust_required_);
  sink.put(ch_sigma_min_, &sigma_min_);
}

}  // namespace aiauv
