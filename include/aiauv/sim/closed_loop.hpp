#pragma once
// The closed loop as one ODE: x = [plant state (13 + 2n, plant_state.hpp); control states].
// In continuous mode the control law is evaluated at every right-hand-side call (every RK4
// stage); in sampled-data mode it is evaluated at the sample instants only and its command and
// state derivative are held in between (zero-order hold, forward-Euler control states).
#include <limits>

#include "aiauv/dynamics/workspace.hpp"
#include "aiauv/sim/actuators.hpp"
#include "aiauv/sim/control_system.hpp"

namespace aiauv {

class ClosedLoop {
 public:
  ClosedLoop(const RobotModel& plant, ControlSystem& control);

  const RobotModel& plant() const { return plant_; }
  ControlSystem& control() { return control_; }
  int plantStateSize() const { return n_plant_; }
  int stateSize() const { return n_plant_ + n_control_; }

  VecX initialState(double t0, const PlantState& initial) const;

  void setSampled(bool sampled) { sampled_ = sampled; }
  bool sampled() const { return sampled_; }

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

  /// Renormalises the base quaternion in x if its norm is off by more than tol; returns
  /// whether x changed (the integrator must then be reset).
  static bool normaliseQuaternion(Eigen::Ref<VecX> x, double tol);

 private:
  void evaluateControl(double t, const Eigen::Ref<const VecX>& x);
  void plantDerivative(const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> x_dot);

  const RobotModel& plant_;
  ControlSystem& control_;
  DynamicsWorkspace ws_;
  int n_plant_, n_control_;
  bool sampled_ = false;
  double segment_end_ = std::numeric_limits<double>::infinity();
  Signals signals_;
  VecX xc_dot_;
};

}  // namespace aiauv
