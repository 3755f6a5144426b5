#include "aiauv/control/dynamic_control.hpp"

#include <cmath>
#include <stdexcept>

#include "aiauv/actuation/stages.hpp"
#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/system/output_layout.hpp"

namespace aiauv {
namespace {

std::shared_ptr<const VelocityLaw> checkedLaw(const DynamicControlConfig& config, int nv) {
  if (!config.law) throw std::invalid_argument("dynamic control: no velocity law");
  if (config.law->dim() != nv)
    throw std::invalid_argument("dynamic control: the velocity law has dimension " +
                                std::to_string(config.law->dim()) + ", the model " +
                                std::to_string(nv) + " velocities");
  return config.law;
}

}  // namespace

DynamicControl::DynamicControl(const RobotModel& controller_model,
                               KinematicControlConfig kinematics, DynamicControlConfig config)
    : model_(controller_model),
      kinematics_(controller_model, std::move(kinematics)),
      config_(std::move(config)),
      law_(checkedLaw(config_, controller_model.numVelocities())),
      needs_(law_->needs()),
      kin_data_(kinematics_.makeData()),
      centre_(kinematics_.makeOutputs()),
      plus_(centre_),
      minus_(centre_),
      ws_(controller_model),
      allocator_(controller_model, config_.allocation),
      allocation_(allocator_.makeResult()),
      unit_allocation_(allocator_.makeResult()) {
  const int nv = controller_model.numVelocities();
  n_law_ = law_->numStates();
  restoring_scale_ = config_.restoring_scale.value_or(law_->defaultRestoringScale());
  if (!std::isfinite(restoring_scale_))
    throw std::invalid_argument("dynamic control: restoring_scale must be finite");
  n_kin_ = kinematics_.numStates();
  s_ = zeta_r_dot_ = tau_ = g_hat_ = accel_ = unit_tau_ = VecX::Zero(nv);
  thrust_required_ = VecX::Zero(controller_model.numThrusters());
  xc_shift_ = kin_dot_scratch_ = VecX::Zero(n_kin_);
  law_state_ = VecX::Zero(n_law_);
}

void DynamicControl::initialState(double /*t0*/, const PlantState& plant,
                                  Eigen::Ref<VecX> xc) const {
  kinematics_.initialState(plant, xc.head(n_kin_));
  law_->initialState(xc.tail(n_law_));
}

void DynamicControl::evaluate(double t, const PlantState& measured,
                              const Eigen::Ref<const VecX>& xc, ActuatorCommand& cmd,
                              Eigen::Ref<VecX> xc_dot) {
  const auto xk = xc.head(n_kin_);
  auto xk_dot = xc_dot.head(n_kin_);
  // The stages of the measured state for the SRMTP, the law's model terms and the allocation,
  // on the plant's workspace when it is lent (what its stamps say is current is reused, and
  // the plant reuses what is computed here).
  DynamicsWorkspace& ws = work();
  ws.setConfiguration(measured.config);
  ensure(model_, ws, Stage::kKinematics);
  evaluated_ = &measured;  // for the law's further stages (stage()), until evaluate() returns
  struct EndOfEvaluation {
    const PlantState*& evaluated;
    ~EndOfEvaluation() { evaluated = nullptr; }
  } end_of_evaluation{evaluated_};
  // The centre point first: zeta_r and the filter derivatives of (t, state), with the exact
  // zeta_r_dot when the law uses it (zero otherwise, as recorded).
  const bool exact_rate = needs_.zeta_r_dot && config_.zeta_r_dot == ZetaRDotMethod::kExact;
  if (exact_rate)
    kinematics_.evaluateWithRateAndKinematics(t, measured, xk, ws, kin_data_, centre_, xk_dot,
                                              zeta_r_dot_);
  else
    kinematics_.evaluateWithKinematics(t, measured, xk, ws, kin_data_, centre_, xk_dot);
  // Or by a central difference along the motion (see the header), on the kinematic layer's
  // own workspace.
  if (needs_.zeta_r_dot && !exact_rate) {
    const double h = config_.zeta_r_dot_step_s;
    shifted_.zeta = measured.zeta;  // sized once: no allocation after the first call
    integrateConfiguration(measured.config, measured.zeta, h, shifted_.config);
    xc_shift_ = xk + h * xk_dot;
    kinematics_.evaluate(t + h, shifted_, xc_shift_, kin_data_, plus_, kin_dot_scratch_);
    integrateConfiguration(measured.config, measured.zeta, -h, shifted_.config);
    xc_shift_ = xk - h * xk_dot;
    kinematics_.evaluate(t - h, shifted_, xc_shift_, kin_data_, minus_, kin_dot_scratch_);
    zeta_r_dot_ = (plus_.zeta_r - minus_.zeta_r) / (2.0 * h);
  }
  s_ = measured.zeta - centre_.zeta_r;

  const auto law_state = xc.tail(n_law_);
  auto law_dot = xc_dot.tail(n_law_);
  law_state_ = law_state;
  VelocityLawInputs in;
  in.s = &s_;
  in.zeta_r_dot = needs_.zeta_r_dot ? &zeta_r_dot_ : nullptr;
  // g_hat = restoring_scale * g of the controller's model; scale 1 passes the model's g
  // itself (no rounding), scale 0 skips it (g_hat is then zero).
  in.restoring_on = restoring_scale_ != 0.0;
  if (needs_.restoring_term) {
    if (!in.restoring_on) {
      g_hat_.setZero();
    } else {
      ensure(model_, ws, Stage::kRestoringWrenches);  // g depends on the configuration only
      if (restoring_scale_ == 1.0) {
        g_hat_ = ws.restoring_force;
      } else {
        g_hat_.noalias() = restoring_scale_ * ws.restoring_force;  // no temporary
      }
    }
    in.g_hat = &g_hat_;
  }
  if (needs_.model_dynamics) {
    // M_hat v + n_hat by RNEA (apply) rather than M_hat by CRBA: O(n), and the plant's ABA
    // reuses the bias link wrenches (C zeta + D zeta + g per link) computed here.
    // The exact rate's evaluation already formed the twists of this state on this workspace.
    ws.setVelocity(measured.zeta);
    if (restoring_scale_ != 1.0)
      ensure(model_, ws, Stage::kRestoringWrenches);  // for n_hat's (restoring_scale - 1) g
    ensure(model_, ws, Stage::kBiasWrenches);
    in.inverse_dynamics = this;
  }
  in.model_stages = this;
  law_->evaluate(in, law_state, tau_, law_dot);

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
  ensureActuationMatrix(model_, ws);
  allocator_.allocateCommand(ws, tau_, allocation_);
  cmd.u = allocation_.u_command;
}

void DynamicControl::commandJacobian(MatX& a) {
  const int nv = model_.numVelocities();
  if (config_.ideal_actuation) {
    a.setIdentity(nv, nv);
    return;
  }
  // The allocation is linear in tau (its damping depends on T only): the base columns are its
  // answers to unit wrenches, the joint columns the identity (u_q = tau_q - T_q T+ tau_b).
  const int nt = model_.numThrusters();
  const int nu = model_.numInputs();
  a.setZero(nu, nv);
  DynamicsWorkspace& ws = work();
  ws.setConfiguration(centre_.config);
  ensureActuationMatrix(model_, ws);
  for (int j = 0; j < 6; ++j) {
    unit_tau_.setZero();
    unit_tau_[j] = 1.0;
    allocator_.allocateCommand(ws, unit_tau_, unit_allocation_);
    a.col(j) = unit_allocation_.u_command;
  }
  for (int j = 6; j < nv; ++j)
    a(nt + j - 6, j) = 1.0;
}

void DynamicControl::apply(Eigen::Ref<VecX> v_to_tau) {
  DynamicsWorkspace& ws = work();
  accel_ = v_to_tau;
  inverseDynamicsWithBias(model_, ws, accel_, v_to_tau);
  if (restoring_scale_ != 1.0) v_to_tau.noalias() -= (1.0 - restoring_scale_) * ws.restoring_force;
}

const DynamicsWorkspace& DynamicControl::stage(Stage s) {
  if (evaluated_ == nullptr)
    throw std::logic_error("dynamic control: model stages are asked for during evaluate() only");
  DynamicsWorkspace& ws = work();
  if (stageReadsVelocity(s)) ws.setVelocity(evaluated_->zeta);
  ensureStages(model_, ws, {s});
  return ws;
}

bool DynamicControl::lendWorkspace(DynamicsWorkspace* ws) {
  lent_ = ws;
  return true;
}

void DynamicControl::declareSignals(RecordSink& sink) {
  using D = OutputDataset;
  kin_channels_ = kinematics_.declareSignals(sink);
  OutputSizes sizes;
  sizes.joints = model_.numJoints();
  sizes.thrusters = model_.numThrusters();
  ch_s_ = declareOutput(sink, D::kSlidingVariable, sizes);
  OutputDeclaration method;
  method.detail = !needs_.zeta_r_dot ? "not computed: zero, the law does not use it"
                  : config_.zeta_r_dot == ZetaRDotMethod::kExact
                      ? "exact: analytic derivative through the tasks and the SRMTP"
                      : "central difference at +-zeta_r_dot_step_s";
  ch_zeta_r_dot_ = declareOutput(sink, D::kZetaRefRate, sizes, method);
  ch_law_.clear();
  law_signal_.clear();
  for (const VelocityLawSignal& s : law_->signals()) {
    ch_law_.push_back(sink.declare(s.path, {s.size}, s.units, s.description));
    law_signal_.emplace_back(VecX::Zero(s.size));
  }
  ch_thrust_required_ = declareOutput(sink, D::kThrustRequired, sizes);
  ch_sigma_min_ = declareOutput(sink, D::kAllocationSigmaMin, sizes);
}

void DynamicControl::recordSignals(RecordSink& sink) {
  kinematics_.recordSignals(sink, kin_channels_, centre_, kin_data_);
  sink.put(ch_s_, s_);
  sink.put(ch_zeta_r_dot_, zeta_r_dot_);
  for (size_t k = 0; k < ch_law_.size(); ++k) {
    law_->signalValue(static_cast<int>(k), law_state_, law_signal_[k]);
    sink.put(ch_law_[k], law_signal_[k]);
  }
  // B(q) of the last evaluation's configuration: current unless in ideal mode (not formed
  // there) or a lent workspace has moved on to another state since.
  DynamicsWorkspace& ws = work();
  ws.setConfiguration(centre_.config);
  ensureActuationMatrix(model_, ws);
  sigma_min_ = requiredThrusts(ws, model_.numThrusters(), tau_.head<6>(), thrust_required_);
  sink.put(ch_thrust_required_, thrust_required_);
  sink.put(ch_sigma_min_, &sigma_min_);
}

}  // namespace aiauv
