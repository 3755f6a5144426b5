#include "aiauv/kinematic_control/kinematic_controller.hpp"

#include <algorithm>
#include <stdexcept>

#include "aiauv/dynamics/kinematics.hpp"

namespace aiauv {
namespace {

std::vector<Task> makeTasks(const RobotModel& model, const std::vector<TaskSpec>& specs) {
  std::vector<Task> tasks;
  for (const TaskSpec& s : specs)
    tasks.emplace_back(model, s);
  return tasks;
}

}  // namespace

KinematicController::KinematicController(const RobotModel& controller_model,
                                         KinematicControlConfig config)
    : model_(controller_model),
      config_(std::move(config)),
      srmtp_(controller_model, makeTasks(controller_model, config_.tasks), config_.srmtp),
      ws_(controller_model) {
  if (config_.setpoints.size() != config_.tasks.size())
    throw std::invalid_argument("one set-point schedule per task");
  for (int i = 0; i < srmtp_.numTasks(); ++i) {
    const Task& task = srmtp_.tasks()[i];
    const TaskSetpoints& sp = config_.setpoints[i];
    if (sp.setpoint.dimension() != task.dimension())
      throw std::invalid_argument("task '" + task.name() + "': set-points of the wrong dimension");
    std::vector<ReferenceFilterComponent> components = sp.filter;
    if (!components.empty()) {
      if (static_cast<int>(components.size()) != task.dimension())
        throw std::invalid_argument("task '" + task.name() + "': one filter per component");
      for (int c = 0; c < task.dimension(); ++c)
        components[c].angular = task.isAngular(c);
    }
    filters_.emplace_back(components);
    state_offset_.push_back(n_states_);
    n_states_ += filters_.back().stateSize();
    const int m = task.dimension();
    raw_.emplace_back(VecX::Zero(m));
    desired_.emplace_back(VecX::Zero(m));
    desired_rate_.emplace_back(VecX::Zero(m));
    value_.emplace_back(VecX::Zero(m));
    error_.emplace_back(VecX::Zero(m));
  }
  zeta_r_ = VecX::Zero(controller_model.numVelocities());
}

void KinematicController::initialState(const PlantState& initial, Eigen::Ref<VecX> xc) {
  updateKinematics(model_, ws_, initial.config);
  for (int i = 0; i < srmtp_.numTasks(); ++i) {
    if (filters_[i].size() == 0) continue;
    srmtp_.tasks()[i].value(ws_, initial.config, value_[i]);
    filters_[i].initialState(value_[i], xc.segment(state_offset_[i], filters_[i].stateSize()));
  }
}

std::vector<double> KinematicController::eventTimes() const {
  std::vector<double> t;
  for (const TaskSetpoints& sp : config_.setpoints)
    for (double b : sp.setpoint.breakpoints())
      t.push_back(b);
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

void KinematicController::evaluate(double t, const PlantState& measured,
                                   const Eigen::Ref<const VecX>& xc, Eigen::Ref<VecX> xc_dot) {
  for (int i = 0; i < srmtp_.numTasks(); ++i) {
    config_.setpoints[i].setpoint.evaluate(t, raw_[i]);
    const ReferenceFilterBank& f = filters_[i];
    if (f.size() == 0) {
      desired_[i] = raw_[i];
      desired_rate_[i].setZero();
      continue;
    }
    const auto state = xc.segment(state_offset_[i], f.stateSize());
    f.derivative(state, raw_[i], xc_dot.segment(state_offset_[i], f.stateSize()));
    f.position(state, desired_[i]);
    f.velocity(state, desired_rate_[i]);
  }
  updateKinematics(model_, ws_, measured.config);
  last_config_ = measured.config;  // no reallocation once sized (same-size Eigen assignment)
  // Diagnostics (SVDs, P of eq. 16) cost more than zeta_r itself: computed when recording.
  srmtp_.compute(model_, ws_, measured.config, desired_, desired_rate_, zeta_r_, &error_);
  for (int i = 0; i < srmtp_.numTasks(); ++i)
    value_[i] = srmtp_.lastValues()[i];
}

void KinematicController::declareSignals(RecordSink& sink) {
  const int nv = model_.numVelocities();
  for (int i = 0; i < srmtp_.numTasks(); ++i) {
    const Task& task = srmtp_.tasks()[i];
    const std::string base = "/tasks/" + task.name();
    const int m = task.dimension();
    TaskChannels c{};
    c.value = sink.declare(base + "/value", {m}, "m, rad", "task value sigma");
    c.setpoint = sink.declare(base + "/setpoint", {m}, "m, rad", "raw set-point");
    c.reference = sink.declare(base + "/reference", {m}, "m, rad",
                               "filtered set-point sigma_d (reference filter output)");
    c.reference_rate =
        sink.declare(base + "/reference_rate", {m}, "m/s, rad/s", "rate of the filtered set-point");
    c.error = sink.declare(base + "/error", {m}, "m, rad",
                           "sigma_d - sigma (angles wrapped; link-frame positions rotated)");
    channels_.push_back(c);
    std::vector<double> comps(task.spec().components.begin(), task.spec().components.end());
    sink.writeArray(base + "/components", comps, {m}, "");
    sink.writeArray(base + "/gain",
                    std::vector<double>(task.spec().gain.data(), task.spec().gain.data() + m), {m},
                    "1/s");
  }
  const int k = srmtp_.numTasks();
  ch_zeta_ref_ = sink.declare("/control/zeta_ref", {nv}, "m/s, rad/s",
                              "reference velocity zeta_r of the SRMTP (model coordinates)");
  ch_sigma_min_ = sink.declare("/kinematics/task_sigma_min", {k}, "1",
                               "smallest singular value of each task Jacobian");
  ch_damping_ = sink.declare("/kinematics/task_damping", {k}, "1",
                             "damping lambda^2 of each task's damped least-squares inverse");
  ch_stacked_ = sink.declare("/kinematics/stacked_sigma_min", {}, "1",
                             "smallest singular value of the stacked task Jacobian");
  ch_p_min_ = sink.declare("/kinematics/p_min_eigenvalue", {}, "1/s",
                           "smallest eigenvalue of sym(P), paper eq. 16");
}

void KinematicController::recordSignals(RecordSink& sink) {
  // The explicit SRMTP path for the diagnostics; it also overwrites the SRMTP's scratch with
  // the same last evaluation (ws_ still holds last_config_'s kinematics).
  VecX zeta_r;
  srmtp_.compute(model_, ws_, last_config_, desired_, desired_rate_, zeta_r, nullptr,
                 &diagnostics_);
  for (int i = 0; i < srmtp_.numTasks(); ++i) {
    const TaskChannels& c = channels_[i];
    sink.put(c.value, value_[i]);
    sink.put(c.setpoint, raw_[i]);
    sink.put(c.reference, desired_[i]);
    sink.put(c.reference_rate, desired_rate_[i]);
    sink.put(c.error, error_[i]);
  }
  sink.put(ch_zeta_ref_, zeta_r_);
  sink.put(ch_sigma_min_, diagnostics_.task_sigma_min);
  sink.put(ch_damping_, diagnostics_.task_damping);
  sink.put(ch_stacked_, &diagnostics_.stacked_sigma_min);
  sink.put(ch_p_min_, &diagnostics_.p_min_eigenvalue);
}

KinematicOnlyControl::KinematicOnlyControl(const RobotModel& controller_model,
                                           KinematicControlConfig config)
    : kinematics_(controller_model, std::move(config)) {}

void KinematicOnlyControl::initialState(double /*t0*/, const PlantState& plant,
                                        Eigen::Ref<VecX> xc) const {
  kinematics_.initialState(plant, xc);
}

void KinematicOnlyControl::evaluate(double t, const PlantState& measured,
                                    const Eigen::Ref<const VecX>& xc, ActuatorCommand& cmd,
                                    Eigen::Ref<VecX> xc_dot) {
  kinematics_.evaluate(t, measured, xc, xc_dot);
  cmd.kinematic = true;
  cmd.zeta = kinematics_.zetaRef();
  cmd.ideal = true;
  cmd.has_tau = true;
  cmd.tau.setZero();
  cmd.u.setZero();
}

}  // namespace aiauv
