#pragma once
// The closed loop as one ODE: x = [plant state (13 + 2n, plant_state.hpp); control states;
// thrust states]. In continuous mode the control law is evaluated at every right-hand-side call
// (every RK4 stage); in sampled-data mode it is evaluated at the sample instants only and its
// command and state derivative are held in between (zero-order hold, forward-Euler control
// states).
//
// Optional, both off by default (and in the paper's scenarios):
//  - first-order thruster dynamics: thruster i with a time constant T_i > 0 has a state f_i,
//    f_i' = (sat(f_cmd,i) - f_i) / T_i, and applies f_i (so it never exceeds its limit);
//  - measurement noise on the state the control system sees (sampled mode only: one draw per
//    control sample, measurement_noise.hpp).
#include <limits>

#include "aiauv/dynamics/workspace.hpp"
#include "aiauv/sim/actuators.hpp"
#include "aiauv/system/control_system.hpp"
#include "aiauv/sim/measurement_noise.hpp"

namespace aiauv {

struct ClosedLoopOptions {
  /// Per-thruster time constants [s]; empty or 0 = the thrust follows its command at once.
  VecX thruster_time_constant_s;
  MeasurementNoiseConfig noise;
  /// Sampled mode's control rate, to number the noise draws (sample k at t = k / rate).
  double control_rate_hz = 1000.0;
  /// Lend the plant's workspace to the control system when that is exact (see
  /// ClosedLoop::sharesWorkspace); false computes everything twice (tests, comparisons).
  bool share_controller_workspace = true;
};

class ClosedLoop {
 public:
  ClosedLoop(const RobotModel& plant, ControlSystem& control,
             ClosedLoopOptions options = ClosedLoopOptions{});
  ~ClosedLoop();
  ClosedLoop(const ClosedLoop&) = delete;  // the control system may hold a pointer to ws_
  ClosedLoop& operator=(const ClosedLoop&) = delete;

  const RobotModel& plant() const { return plant_; }
  ControlSystem& control() { return control_; }
  int plantStateSize() const { return n_plant_; }
  int stateSize() const { return n_plant_ + n_control_ + n_lag_; }

  VecX initialState(double t0, const PlantState& initial) const;

  /// Sampled-data control. Measurement noise needs it (throws std::invalid_argument when
  /// switched off with noise configured).
  void setSampled(bool sampled);
  bool sampled() const { return sampled_; }

  /// Whether the plant's workspace is lent to the control system (ControlSystem::lendWorkspace),
  /// so that the kinematics, link wrenches and B(q) the controller computes for a state are not
  /// computed again by the plant. Only when all hold: the option is on; the control system has
  /// a model of the plant's content (the same object or sameModelContent of the descriptions);
  /// it sees the true state (no measurement noise) at every right-hand side (continuous
  /// control). The plant reuses a stage only where the workspace's stamp says it belongs to the
  /// state it integrates, bit for bit (dynamics/stages.hpp).
  bool sharesWorkspace() const { return lending_; }
  /// The plant's workspace (its stages, their stamps and computation counts).
  const DynamicsWorkspace& workspace() const { return ws_; }

  /// The end of the integration segment in progress; the run loop sets it before every
  /// advanceTo. In continuous mode a right-hand-side call at (or, by rounding, after) that time
  /// evaluates the control law at its left limit, std::nextafter(t_end, -inf): the last stage
  /// of a segment that ends at a scheduled step must not see the value after the step.
  void setSegmentEnd(double t_end) { segment_end_ = t_end; }

  void rhs(double t, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> x_dot);

  /// Sampled mode: evaluates the control law at (t, x) and holds its output.
  void sampleControl(double t, const Eigen::Ref<const VecX>& x);

  struct Signals {
    PlantState plant;
    ActuatorCommand command;
    AppliedActuation applied;
  };
  /// Everything recorded at (t, x). Continuous mode re-evaluates the control law; sampled mode
  /// reports the held command.
  const Signals& evaluateSignals(double t, const Eigen::Ref<const VecX>& x);

  /// d zeta_dot / d p at the state of the last rhs() call, for a command that moves with
  /// parameters p as command_gain says: d u / d p (nu x m) with allocation, d tau / d p (nv x m)
  /// with ideal actuation (the kind of the last command). gain = M^-1 B S command_gain, S passing
  /// the inputs that the plant's saturation left as commanded, or M^-1 command_gain; M of the
  /// plant by CRBA and a Cholesky factor (workspace stage kMassMatrix), no right-hand side.
  /// Continuous control without thrust states only (std::logic_error otherwise, and in the
  /// kinematic mode, whose velocity is not a state).
  void velocityRateGain(const Eigen::Ref<const MatX>& command_gain, MatX& gain);

  /// Renormalises the base quaternion in x if its norm is off by more than tol; returns
  /// whether x changed (the integrator must then be reset).
  static bool normaliseQuaternion(Eigen::Ref<VecX> x, double tol);

 private:
  void evaluateControl(double t, const Eigen::Ref<const VecX>& x);
  void plantDerivative(const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> x_dot);
  /// Actuation with the lagged thrusts of x; writes their derivatives (if x_dot is given).
  void actuate(const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX>* x_dot);
  /// Lends ws_ to the control system, or ends the loan, as the conditions now say.
  void updateLoan();

  const RobotModel& plant_;
  ControlSystem& control_;
  ClosedLoopOptions options_;
  DynamicsWorkspace ws_;
  int n_plant_, n_control_, n_lag_ = 0;
  std::vector<int> lagged_thruster_;  ///< thruster index of each thrust state
  PlantState measured_;               ///< what the control system sees (with noise)
  bool sampled_ = false;
  bool share_eligible_ = false;  ///< option, model content and noise allow the loan
  bool lending_ = false;
  double segment_end_ = std::numeric_limits<double>::infinity();
  Signals signals_;
  VecX xc_dot_;
  MatX mass_factor_, force_gain_;  ///< velocityRateGain's scratch
};

}  // namespace aiauv
