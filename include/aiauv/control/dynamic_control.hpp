#pragma once
// The combined kinematic and dynamic controller of the paper (Section 4, eq. 13): the SRMTP's
// zeta_r (KinematicController) followed by a velocity-control law on s = zeta - zeta_r
// (VelocityLaw) and the thruster allocation of eq. 32, all on the controller's model (which
// may differ from the plant, Section 5.2.2).
//
// zeta_r_dot (for the laws that need it: PID, feedback linearisation) is computed, not
// assumed zero: the derivative of the map (t, q, filter states) -> zeta_r along the current
// motion (the configuration moving with zeta, the filter states with their derivatives, the
// set-points with time). By default exact (KinematicController::evaluateWithRate: analytic
// derivatives through the tasks and the SRMTP); optionally the former central difference, the
// configuration advanced by +-delta along zeta, the filter states by +-delta along their
// derivatives and the time by +-delta (delta = zeta_r_dot_step_s), kept for comparison. The
// shifted evaluations write outputs of their own: the recorded task signals are always the
// centre point's.
#include <memory>
#include <optional>

#include "aiauv/actuation/allocation.hpp"
#include "aiauv/control/velocity_law.hpp"
#include "aiauv/kinematic_control/kinematic_controller.hpp"

namespace aiauv {

/// How DynamicControl obtains zeta_r_dot (scenario key controller.zeta_r_dot).
enum class ZetaRDotMethod {
  kExact,              ///< analytic, one kinematic evaluation with its rate ("exact")
  kCentralDifference,  ///< two extra evaluations at +-delta ("central_difference")
};

struct DynamicControlConfig {
  /// The velocity-control law with its gains (control/velocity_controllers.hpp); required.
  std::shared_ptr<const VelocityLaw> law;
  /// Ideal actuation: the commanded generalized force is applied directly (paper Fig. 6).
  bool ideal_actuation = false;
  AllocationOptions allocation;
  ZetaRDotMethod zeta_r_dot = ZetaRDotMethod::kExact;
  double zeta_r_dot_step_s = 1e-6;  ///< delta of the central difference
  /// What the law assumes about gravity and buoyancy: the restoring term it uses is
  /// restoring_scale * g_hat(q, R), g_hat of the controller's model. 1 = the model's g ("the
  /// controller knows the restoring forces"), 0 = none ("it does not"). Unset: the law's
  /// VelocityLaw::defaultRestoringScale, the paper's laws as written: 1 for SMC (eq. 20) and
  /// FL (eq. 37), 0 for GSTA (eq. 27) and PID (eq. 36), which have no g_hat term; a non-zero
  /// value adds restoring_scale * g_hat to them.
  std::optional<double> restoring_scale;
};

/// ControlSystem for the plant loop; ModelInverseDynamics and ModelStages (private) for the
/// law's M_hat v + n_hat and any further model stage it reads.
class DynamicControl final : public ControlSystem,
                             private ModelInverseDynamics,
                             private ModelStages {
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
  const RobotModel* model() const override { return &model_; }
  /// Accepts the plant's workspace (the caller guarantees the conditions, see ControlSystem).
  bool lendWorkspace(DynamicsWorkspace* ws) override;
  /// The workspace evaluate() computes on: the lent one, or its own.
  const DynamicsWorkspace& workspace() const { return lent_ ? *lent_ : ws_; }

  const VelocityLaw& law() const { return *law_; }
  double restoringScale() const { return restoring_scale_; }
  /// The kinematic layer's outputs at the centre point of the last evaluation.
  const KinematicOutputs& kinematicOutputs() const { return centre_; }
  /// d(command)/d(tau) at the configuration of the last evaluation, tau the law's generalized
  /// force: with allocation the linear map of eq. 32, cmd.u = A tau (nu x nv: the damped T+ for
  /// the base columns, the identity for the joints'), with ideal actuation the identity
  /// (cmd.tau = tau, nv x nv). Saturation is the plant's (ClosedLoop::velocityRateGain).
  void commandJacobian(MatX& a);

 private:
  /// tau = M_hat v + n_hat by RNEA on the controller's model at the evaluated state, from the
  /// bias link wrenches evaluate() computed (n_hat with the scaled restoring term).
  void apply(Eigen::Ref<VecX> v_to_tau) override;
  /// Stage s of the controller model at the state evaluate() is evaluating (the law's request).
  const DynamicsWorkspace& stage(Stage s) override;

  const RobotModel& model_;
  const KinematicController kinematics_;
  DynamicControlConfig config_;
  std::shared_ptr<const VelocityLaw> law_;
  VelocityLawNeeds needs_;
  double restoring_scale_ = 1.0;
  int n_kin_ = 0, n_law_ = 0;
  // Data of the last evaluation: the kinematic layer's at the centre and at +-delta.
  KinematicData kin_data_;
  KinematicOutputs centre_, plus_, minus_;
  DynamicsWorkspace ws_;
  DynamicsWorkspace* lent_ = nullptr;      ///< the plant's, when lent: used instead of ws_
  const PlantState* evaluated_ = nullptr;  ///< the state during evaluate(), for stage()
  DynamicsWorkspace& work() { return lent_ ? *lent_ : ws_; }
  ThrusterAllocator allocator_;
  AllocationResult allocation_;
  AllocationResult unit_allocation_;  ///< commandJacobian's columns
  VecX unit_tau_;
  VecX s_, zeta_r_dot_, tau_, xc_shift_, kin_dot_scratch_, g_hat_;
  VecX accel_;  ///< the law's v, copied for the inverse dynamics (apply)
  // Feasibility diagnostics at output samples (thrusts that tau_b needs through the exact T+).
  VecX thrust_required_;
  double sigma_min_ = 0.0;
  VecX law_state_;
  PlantState shifted_;  ///< the state moved by +-delta along zeta (zeta_r_dot)
  KinematicChannels kin_channels_;
  std::vector<int> ch_law_;  ///< one per law signal
  std::vector<VecX> law_signal_;
  int ch_s_ = -1, ch_zeta_r_dot_ = -1, ch_thrust_required_ = -1, ch_sigma_min_ = -1;
};

}  // namespace aiauv
