#pragma once
// The kinematic layer as one block: raw set-point schedules per task -> third-order reference
// filters (continuous states) -> SRMTP -> zeta_r. Used on its own by the kinematic-only mode
// (zeta = zeta_r, the assumption of the kinematic literature) and by the dynamic controllers,
// which make zeta follow zeta_r. Works on the controller's model, which may differ from the
// plant (paper Section 5.2.2).
//
// Model + data, as in the dynamics core: KinematicController is immutable once built (tasks,
// schedules, filters, its Srmtp, which copies of the controller share);
// KinematicData is the scratch one user needs (workspace, SrmtpWorkspace);
// evaluate() writes everything one evaluation produces into a KinematicOutputs, and recording
// reads such an outputs struct, so a caller that evaluates at several points (DynamicControl's
// central-difference zeta_r_dot) records the point it chooses. evaluateWithRate also gives the
// exact zeta_r_dot.
#include <memory>
#include <string>
#include <vector>

#include "aiauv/kinematic_control/reference_filter.hpp"
#include "aiauv/kinematic_control/srmtp.hpp"
#include "aiauv/system/control_system.hpp"
#include "aiauv/system/schedule.hpp"

namespace aiauv {

struct TaskSetpoints {
  Schedule setpoint;  ///< raw set-points sigma_d(t), dim = the task's dimension
  /// One filter per component; empty = unfiltered (the raw set-point is the reference, with
  /// zero rate).
  std::vector<ReferenceFilterComponent> filter;
};

struct KinematicControlConfig {
  std::vector<TaskSpec> tasks;
  std::vector<TaskSetpoints> setpoints;  ///< one per task
  SrmtpSettings srmtp;
};

/// What one evaluation produces; per-task vectors in task order, each of the task's dimension.
struct KinematicOutputs {
  VecX zeta_r;  ///< reference velocity, model coordinates of the controller model
  std::vector<VecX> setpoint;        ///< raw set-points sigma_d(t) [m, rad]
  std::vector<VecX> reference;       ///< filtered set-points [m, rad]
  std::vector<VecX> reference_rate;  ///< their rates [m/s, rad/s]
  std::vector<VecX> value;           ///< task values sigma [m, rad]
  std::vector<VecX> error;           ///< sigma_d - sigma [m, rad]
  Configuration config;              ///< the configuration evaluated at
};

/// Scratch of one user of a KinematicController (not shared between threads or controllers).
struct KinematicData {
  DynamicsWorkspace ws;
  SrmtpWorkspace srmtp_workspace;  ///< scratch of the controller's Srmtp
  SrmtpDiagnostics diagnostics;
  VecX zeta_r_explicit;  ///< zeta_r of the explicit SRMTP path (diagnostics; not recorded)
  /// evaluateWithRate: d/dt of each task's reference and of its rate (the feed-forward).
  std::vector<VecX> reference_dot, reference_rate_dot;
  /// The outputs whose evaluation last filled srmtp_workspace (its tasks at their config), so
  /// that recordSignals takes the diagnostics from it instead of evaluating the tasks again.
  const KinematicOutputs* tasks_of = nullptr;
};

/// Sink channels of the kinematic layer's datasets.
struct KinematicChannels {
  struct Task {
    int value, setpoint, reference, reference_rate, error;
  };
  std::vector<Task> tasks;
  int zeta_ref = -1, sigma_min = -1, damping = -1, stacked = -1, p_min = -1;
};

class KinematicController {
 public:
  KinematicController(const RobotModel& controller_model, KinematicControlConfig config);

  int numStates() const { return n_states_; }
  const std::vector<Task>& tasks() const { return srmtp_->tasks(); }
  /// The SRMTP of the tasks (immutable; every KinematicData holds a workspace of it).
  const Srmtp& srmtp() const { return *srmtp_; }
  KinematicData makeData() const;
  KinematicOutputs makeOutputs() const;  ///< sized for this controller

  /// Filters start at rest at the task values of the initial configuration.
  void initialState(const PlantState& initial, Eigen::Ref<VecX> xc) const;
  std::vector<double> eventTimes() const;

  /// zeta_r and the task signals at time t for the measured state and the filter states xc
  /// into out; the filter derivatives into xc_dot. No allocation once out and data are sized.
  void evaluate(double t, const PlantState& measured, const Eigen::Ref<const VecX>& xc,
                KinematicData& data, KinematicOutputs& out, Eigen::Ref<VecX> xc_dot) const;
  /// The same with the kinematics of measured.config already in `ws` (updateKinematics on this
  /// controller's model, or one of the same content): a caller that needs them anyway does not
  /// pay for them twice. data.ws is not touched.
  void evaluateWithKinematics(double t, const PlantState& measured,
                              const Eigen::Ref<const VecX>& xc, const DynamicsWorkspace& ws,
                              KinematicData& data, KinematicOutputs& out,
                              Eigen::Ref<VecX> xc_dot) const;

  /// evaluate() and the exact zeta_r_dot = d/dt zeta_r along the motion: the configuration
  /// moving with measured.zeta, the filter states with xc_dot, the raw set-points with t
  /// (Srmtp::computeWithRate). out and xc_dot are bit-identical to evaluate()'s. References
  /// rates: a filter's output moves at its rate sat(v) and its rate at x_d'' (the right
  /// derivative while the velocity clamp engages or releases); an unfiltered reference at the
  /// schedule's slope from the right (zero for steps). No allocation once sized.
  void evaluateWithRate(double t, const PlantState& measured, const Eigen::Ref<const VecX>& xc,
                        KinematicData& data, KinematicOutputs& out, Eigen::Ref<VecX> xc_dot,
                        VecX& zeta_r_dot) const;
  /// evaluateWithRate with the kinematics of measured.config already in `ws` (as
  /// evaluateWithKinematics); the link twists of measured.zeta are ensured in ws (computed
  /// unless that stage is current, dynamics/stages.hpp).
  void evaluateWithRateAndKinematics(double t, const PlantState& measured,
                                     const Eigen::Ref<const VecX>& xc, DynamicsWorkspace& ws,
                                     KinematicData& data, KinematicOutputs& out,
                                     Eigen::Ref<VecX> xc_dot, VecX& zeta_r_dot) const;

  /// /tasks/<name>/{value,setpoint,reference,reference_rate,error}, /kinematics/* diagnostics,
  /// /control/zeta_ref.
  KinematicChannels declareSignals(RecordSink& sink) const;
  /// Records out, with the SRMTP diagnostics at out's configuration (the explicit path, run
  /// on data: SVDs and P of eq. 16 cost more than zeta_r, so only output samples pay). When
  /// data's last evaluation was out's (the recorder evaluates the sample's state just before),
  /// the diagnostics come from its task Jacobians; otherwise the tasks are evaluated again.
  void recordSignals(RecordSink& sink, const KinematicChannels& channels,
                     const KinematicOutputs& out, KinematicData& data) const;

 private:
  /// Set-points, references and their rates into out, the filter derivatives into xc_dot.
  void evaluateReferences(double t, const Eigen::Ref<const VecX>& xc, KinematicOutputs& out,
                          Eigen::Ref<VecX> xc_dot) const;

  const RobotModel& model_;
  KinematicControlConfig config_;
  /// The tasks and settings, immutable; each KinematicData holds an SrmtpWorkspace of it.
  std::shared_ptr<const Srmtp> srmtp_;
  std::vector<ReferenceFilterBank> filters_;
  std::vector<int> state_offset_;
  int n_states_ = 0;
};

/// ControlSystem of the kinematic-only mode: the plant's velocity is set to zeta_r (no dynamics).
class KinematicOnlyControl final : public ControlSystem {
 public:
  KinematicOnlyControl(const RobotModel& controller_model, KinematicControlConfig config);

  int numStates() const override { return kinematics_.numStates(); }
  void initialState(double t0, const PlantState& plant, Eigen::Ref<VecX> xc) const override;
  std::vector<double> eventTimes() const override { return kinematics_.eventTimes(); }
  void evaluate(double t, const PlantState& measured, const Eigen::Ref<const VecX>& xc,
                ActuatorCommand& cmd, Eigen::Ref<VecX> xc_dot) override;
  void declareSignals(RecordSink& sink) override;
  void recordSignals(RecordSink& sink) override;

 private:
  const KinematicController kinematics_;
  KinematicData data_;
  KinematicOutputs outputs_;  ///< of the last evaluation
  KinematicChannels channels_;
};

}  // namespace aiauv
