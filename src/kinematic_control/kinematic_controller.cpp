#include "aiauv/kinematic_control/kinematic_controller.hpp"

#include <algorithm>
#include <stdexcept>

#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/stages.hpp"
#include "aiauv/kinematic_control/task_recording.hpp"
#include "aiauv/system/output_layout.hpp"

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
      srmtp_(std::make_shared<const Srmtp>(
          controller_model, makeTasks(controller_model, config_.tasks), config_.srmtp)) {
  if (config_.setpoints.size() != config_.tasks.size())
    throw std::invalid_argument("one set-point schedule per task");
  for (int i = 0; i < srmtp_->numTasks(); ++i) {
    const Task& task = srmtp_->tasks()[i];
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
  }
}

KinematicData KinematicController::makeData() const {
  KinematicData data{DynamicsWorkspace(model_),
                     SrmtpWorkspace(*srmtp_),
                     SrmtpDiagnostics{},
                     VecX::Zero(model_.numVelocities()),
                     {},
                     {},
                     nullptr};
  for (const Task& task : srmtp_->tasks()) {
    data.reference_dot.emplace_back(VecX::Zero(task.dimension()));
    data.reference_rate_dot.emplace_back(VecX::Zero(task.dimension()));
  }
  return data;
}

KinematicOutputs KinematicController::makeOutputs() const {
  KinematicOutputs out;
  out.zeta_r = VecX::Zero(model_.numVelocities());
  for (const Task& task : srmtp_->tasks()) {
    const int m = task.dimension();
    for (std::vector<VecX>* v :
         {&out.setpoint, &out.reference, &out.reference_rate, &out.value, &out.error})
      v->emplace_back(VecX::Zero(m));
  }
  out.config = PlantState::zero(model_).config;
  return out;
}

void KinematicController::initialState(const PlantState& initial, Eigen::Ref<VecX> xc) const {
  // Once per run: a workspace of its own keeps this const (and the caller's data untouched).
  DynamicsWorkspace ws(model_);
  updateKinematics(model_, ws, initial.config);
  VecX value;
  for (int i = 0; i < srmtp_->numTasks(); ++i) {
    if (filters_[i].size() == 0) continue;
    value.resize(srmtp_->tasks()[i].dimension());
    srmtp_->tasks()[i].value(ws, initial.config, value);
    filters_[i].initialState(value, xc.segment(state_offset_[i], filters_[i].stateSize()));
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

void KinematicController::evaluateReferences(double t, const Eigen::Ref<const VecX>& xc,
                                             KinematicOutputs& out,
                                             Eigen::Ref<VecX> xc_dot) const {
  const int num_tasks = srmtp_->numTasks();
  for (int i = 0; i < num_tasks; ++i) {
    config_.setpoints[i].setpoint.evaluate(t, out.setpoint[i]);
    const ReferenceFilterBank& f = filters_[i];
    if (f.size() == 0) {
      out.reference[i] = out.setpoint[i];
      out.reference_rate[i].setZero();
      continue;
    }
    const auto state = xc.segment(state_offset_[i], f.stateSize());
    f.derivative(state, out.setpoint[i], xc_dot.segment(state_offset_[i], f.stateSize()));
    f.position(state, out.reference[i]);
    f.velocity(state, out.reference_rate[i]);
  }
}

void KinematicController::evaluate(double t, const PlantState& measured,
                                   const Eigen::Ref<const VecX>& xc, KinematicData& data,
                                   KinematicOutputs& out, Eigen::Ref<VecX> xc_dot) const {
  updateKinematics(model_, data.ws, measured.config);
  evaluateWithKinematics(t, measured, xc, data.ws, data, out, xc_dot);
}

void KinematicController::evaluateWithKinematics(double t, const PlantState& measured,
                                                 const Eigen::Ref<const VecX>& xc,
                                                 const DynamicsWorkspace& ws, KinematicData& data,
                                                 KinematicOutputs& out,
                                                 Eigen::Ref<VecX> xc_dot) const {
  evaluateReferences(t, xc, out, xc_dot);
  out.config = measured.config;  // sized alike: no reallocation
  srmtp_->compute(model_, ws, data.srmtp_workspace, measured.config, out.reference,
                  out.reference_rate, out.zeta_r, &out.error);
  data.tasks_of = &out;
  const std::vector<VecX>& values = data.srmtp_workspace.lastValues();
  for (size_t i = 0; i < values.size(); ++i)
    out.value[i] = values[i];
}

void KinematicController::evaluateWithRate(double t, const PlantState& measured,
                                           const Eigen::Ref<const VecX>& xc, KinematicData& data,
                                           KinematicOutputs& out, Eigen::Ref<VecX> xc_dot,
                                           VecX& zeta_r_dot) const {
  updateKinematics(model_, data.ws, measured.config);
  evaluateWithRateAndKinematics(t, measured, xc, data.ws, data, out, xc_dot, zeta_r_dot);
}

void KinematicController::evaluateWithRateAndKinematics(
    double t, const PlantState& measured, const Eigen::Ref<const VecX>& xc, DynamicsWorkspace& ws,
    KinematicData& data, KinematicOutputs& out, Eigen::Ref<VecX> xc_dot,
    VecX& zeta_r_dot) const {
  evaluateReferences(t, xc, out, xc_dot);
  for (int i = 0; i < srmtp_->numTasks(); ++i) {
    const ReferenceFilterBank& f = filters_[i];
    if (f.size() == 0) {  // the raw schedule, with a zero rate as its feed-forward
      config_.setpoints[i].setpoint.rate(t, data.reference_dot[i]);
      data.reference_rate_dot[i].setZero();
      continue;
    }
    data.reference_dot[i] = out.reference_rate[i];  // x_d' = sat(v)
    f.acceleration(xc.segment(state_offset_[i], f.stateSize()), data.reference_rate_dot[i]);
  }
  ws.setVelocity(measured.zeta);
  ensure(model_, ws, Stage::kVelocities);  // the link twists the rates need
  out.config = measured.config;
  srmtp_->computeWithRate(model_, ws, data.srmtp_workspace, measured.config, measured.zeta,
                          out.reference, out.reference_rate, data.reference_dot,
                          data.reference_rate_dot, out.zeta_r, zeta_r_dot, &out.error);
  data.tasks_of = &out;
  const std::vector<VecX>& values = data.srmtp_workspace.lastValues();
  for (size_t i = 0; i < values.size(); ++i)
    out.value[i] = values[i];
}

KinematicChannels KinematicController::declareSignals(RecordSink& sink) const {
  using D = OutputDataset;
  KinematicChannels ch;
  OutputSizes sizes;
  sizes.joints = model_.numJoints();
  sizes.tasks = srmtp_->numTasks();
  for (int i = 0; i < srmtp_->numTasks(); ++i) {
    const Task& task = srmtp_->tasks()[i];
    const int m = task.dimension();
    sizes.task_dimension = m;
    OutputDeclaration d;
    d.task = task.name();
    d.units = taskUnitsText(task);
    OutputDeclaration rate = d;
    rate.units = taskUnitsText(task, true);
    KinematicChannels::Task c{};
    c.value = declareOutput(sink, D::kTaskValue, sizes, d);
    c.setpoint = declareOutput(sink, D::kTaskSetpoint, sizes, d);
    c.reference = declareOutput(sink, D::kTaskReference, sizes, d);
    c.reference_rate = declareOutput(sink, D::kTaskReferenceRate, sizes, rate);
    c.error = declareOutput(sink, D::kTaskError, sizes, d);
    ch.tasks.push_back(c);
    writeTaskAttributes(sink, model_, task, i);
    OutputDeclaration fixed;
    fixed.task = task.name();
    writeOutputArray(
        sink, D::kTaskComponentIndices, sizes,
        std::vector<double>(task.spec().components.begin(), task.spec().components.end()), fixed);
    writeOutputArray(sink, D::kTaskGain, sizes,
                     std::vector<double>(task.spec().gain.data(), task.spec().gain.data() + m),
                     fixed);
  }
  ch.zeta_ref = declareOutput(sink, D::kZetaRef, sizes);
  ch.sigma_min = declareOutput(sink, D::kTaskSigmaMin, sizes);
  ch.damping = declareOutput(sink, D::kTaskDamping, sizes);
  ch.stacked = declareOutput(sink, D::kStackedSigmaMin, sizes);
  ch.p_min = declareOutput(sink, D::kPMinEigenvalue, sizes);
  return ch;
}

void KinematicController::recordSignals(RecordSink& sink, const KinematicChannels& ch,
                                        const KinematicOutputs& out, KinematicData& data) const {
  // The explicit SRMTP path at out's configuration, for the diagnostics (the recorded zeta_r
  // is the hot path's). The tasks' Jacobians and right-hand sides are those of out's own
  // evaluation if nothing evaluated on data since (a central-difference zeta_r_dot does).
  if (data.tasks_of == &out) {
    srmtp_->diagnose(data.srmtp_workspace, data.diagnostics);
  } else {
    updateKinematics(model_, data.ws, out.config);
    srmtp_->compute(model_, data.ws, data.srmtp_workspace, out.config, out.reference,
                    out.reference_rate, data.zeta_r_explicit, nullptr, &data.diagnostics);
  }
  for (int i = 0; i < srmtp_->numTasks(); ++i) {
    const KinematicChannels::Task& c = ch.tasks[static_cast<size_t>(i)];
    sink.put(c.value, out.value[i]);
    sink.put(c.setpoint, out.setpoint[i]);
    sink.put(c.reference, out.reference[i]);
    sink.put(c.reference_rate, out.reference_rate[i]);
    sink.put(c.error, out.error[i]);
  }
  sink.put(ch.zeta_ref, out.zeta_r);
  sink.put(ch.sigma_min, data.diagnostics.task_sigma_min);
  sink.put(ch.damping, data.diagnostics.task_damping_squared);
  sink.put(ch.stacked, &data.diagnostics.stacked_sigma_min);
  sink.put(ch.p_min, &data.diagnostics.p_min_eigenvalue);
}

KinematicOnlyControl::KinematicOnlyControl(const RobotModel& controller_model,
                                           KinematicControlConfig config)
    : kinematics_(controller_model, std::move(config)),
      data_(kinematics_.makeData()),
      outputs_(kinematics_.makeOutputs()) {}

void KinematicOnlyControl::initialState(double /*t0*/, const PlantState& plant,
                                        Eigen::Ref<VecX> xc) const {
  kinematics_.initialState(plant, xc);
}

void KinematicOnlyControl::evaluate(double t, const PlantState& measured,
                                    const Eigen::Ref<const VecX>& xc, ActuatorCommand& cmd,
                                    Eigen::Ref<VecX> xc_dot) {
  kinematics_.evaluate(t, measured, xc, data_, outputs_, xc_dot);
  cmd.kinematic = true;
  cmd.zeta = outputs_.zeta_r;
  cmd.ideal = true;
  cmd.has_tau = true;
  cmd.tau.setZero();
  cmd.u.setZero();
}

void KinematicOnlyControl::declareSignals(RecordSink& sink) {
  channels_ = kinematics_.declareSignals(sink);
}

void KinematicOnlyControl::recordSignals(RecordSink& sink) {
  kinematics_.recordSignals(sink, channels_, outputs_, data_);
}

}  // namespace aiauv
