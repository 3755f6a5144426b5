#pragma once
// The combined kinematic and dynamic controller of the paper (Section 4, eq. 13): the SRMTP's
// zeta_r (KinematicController) followed by a velocity-control law on s = zeta - zeta_r and the
// thruster allocation of eq. 32, all on the controller's model (which may differ from the plant,
// Section 5.2.2).
//
// zeta_r_dot (needed by PID, feedback linearisation and the SMC's bound) is computed, not
// assumed zero: a central difference of the map (t, q, filter states) -> zeta_r along the current
// motion, i.e. the configuration advanced by +-delta along zeta, the filter states by +-delta
// along their derivatives and the time by +-delta (a directional derivative; delta = 1e-6 s).
#include <memory>
#include <optional>

#include "aiauv/actuation/allocation.hpp"
#include "aiauv/control/velocity_controllers.hpp"
#include "aiauv/kinematic_control/kinematic_controller.hpp"

namespace aiauv {

enum class VelocityLaw { kSmc, kGsta, kPid, kFeedbackLinearisation };

struct DynamicControlConfig {
  VelocityLaw law = VelocityLaw::kSmc;
  SmcGains smc;
  GstaGains gsta;
  PidGains pid;
  FeedbackLinearisationGains feedback_linearisation;
  /// Ideal actuation: the commanded generalized force is applied directly (paper Fig. 6).
  bool ideal_actuation = false;
  AllocationOptions allocation;
  double zeta_r_dot_step_s = 1e-6;
  /// What the law assumes about gravity and buoyancy: the restoring term it uses is
  /// restoring_scale * g_hat(q, R), g_hat of the controller's model. 1 = the model's g ("the
  /// controller knows the restoring forces"), 0 = none ("it does not"). Unset: the paper's laws
  /// as written, 1 for SMC (eq. 20) and FL (eq. 37), 0 for GSTA (eq. 27) and PID (eq. 36),
  /// which have no g_hat term; a non-zero value adds restoring_scale * g_hat to them.
  std::optional<double> restoring_scale;
};

/// The restoring_scale a law uses when the configuration leaves it unset (see above).
double defaultRestoringScale(VelocityLaw law);

class DynamicControl final : public ControlSystem {
 public:
  DynamicControl(const RobotModel& controller_model, KinematicControlConfig kinematics,
                 DynamicControlConfig config);

  int numStates() const override { return n_kin_ + n_law_; }
  void initialState(double t0, const PlantState& plant, Eigen::Ref<VecX> xc) const override;
  std::vector<double> eventTimes() const override { return kinematics_.eventTimes(); }
  void evaluate(double t, const PlantState& measured, const Eigen::Ref<const VecX>& xc,
                ActuatorCommand& cmd, Eigen::Ref<VecX> xc_dot) override;
  void declareSignals(RecordSink& sink) override;
  void recordSignals(RecordSink& sink) override;
  const VecX* slidingVariable() const override { return &s_; }

 private:
  const RobotModel& model_;
  mutable KinematicController kinematics_;
  DynamicControlConfig config_;
  DynamicsWorkspace ws_;
  ThrusterAllocator allocator_;
  AllocationResult allocation_;
  std::unique_ptr<FirstOrderSmc> smc_;
  std::unique_ptr<AdaptiveGsta> gsta_;
  std::unique_ptr<Pid> pid_;
  std::unique_ptr<FeedbackLinearisation> fl_;
  int n_kin_ = 0, n_law_ = 0;
  // scratch and last evaluation
  double restoring_scale_ = 1.0;
  VecX s_, zeta_r_, zeta_r_dot_, zeta_r_plus_, tau_, xc_shift_, kin_dot_scratch_, g_hat_;
  // Feasibility diagnostics at output samples (thrusts that tau_b needs through the exact T+).
  VecX thrust_required_;
  double sigma_min_ = 0.0;
  VecX law_state_;
  PlantState shifted_;  ///< the state moved by +-delta along zeta (zeta_r_dot)
  // The centre point of the last evaluation, to restore its task signals for recording.
  bool centre_signals_current_ = true;
  double last_t_ = 0.0;
  PlantState last_measured_;
  VecX last_xk_;
  int ch_s_ = -1, ch_zeta_r_dot_ = -1, ch_law_state_ = -1, ch_k2_ = -1;
  int ch_thrust_required_ = -1, ch_sigma_min_ = -1;
};

}  // namespace aiauv
