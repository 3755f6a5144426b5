#pragma once
// The kinematic layer as one block: raw set-point schedules per task -> third-order reference
// filters (continuous states) -> SRMTP -> zeta_r. Used on its own by the kinematic-only mode
// (zeta = zeta_r, the assumption of the kinematic literature) and by the dynamic controllers,
// which make zeta follow zeta_r. Works on the controller's model, which may differ from the
// plant (paper Section 5.2.2).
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

class KinematicController {
 public:
  KinematicController(const RobotModel& controller_model, KinematicControlConfig config);

  int numStates() const { return n_states_; }
  /// Filters start at rest at the task values of the initial configuration.
  void initialState(const PlantState& initial, Eigen::Ref<VecX> xc);
  std::vector<double> eventTimes() const;

  /// zeta_r (model coordinates of the controller model) at time t for the measured state and
  /// the filter states xc; writes the filter derivatives into xc_dot.
  void evaluate(double t, const PlantState& measured, const Eigen::Ref<const VecX>& xc,
                Eigen::Ref<VecX> xc_dot);
  const VecX& zetaRef() const { return zeta_r_; }
  const Srmtp& srmtp() const { return srmtp_; }

  /// /tasks/<name>/{value,setpoint,reference,error}, /kinematics/* diagnostics, /control/zeta_ref.
  void declareSignals(RecordSink& sink);
  void recordSignals(RecordSink& sink);

 private:
  const RobotModel& model_;
  KinematicControlConfig config_;
  Srmtp srmtp_;
  DynamicsWorkspace ws_;
  std::vector<ReferenceFilterBank> filters_;
  std::vector<int> state_offset_;
  int n_states_ = 0;
  // Last evaluation, for recording.
  std::vector<VecX> raw_, desired_, desired_rate_, value_, error_;
  VecX zeta_r_;
  Configuration last_config_;
  SrmtpDiagnostics diagnostics_;
  struct TaskChannels {
    int value, setpoint, reference, reference_rate, error;
  };
  std::vector<TaskChannels> channels_;
  int ch_zeta_ref_ = -1, ch_sigma_min_ = -1, ch_damping_ = -1, ch_stacked_ = -1, ch_p_min_ = -1;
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
  void declareSignals(RecordSink& sink) override { kinematics_.declareSignals(sink); }
  void recordSignals(RecordSink& sink) override { kinematics_.recordSignals(sink); }

 private:
  mutable KinematicController kinematics_;
};

}  // namespace aiauv
