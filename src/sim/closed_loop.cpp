#include "aiauv/sim/closed_loop.hpp"

#include <cmath>
#include <limits>

#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/dynamics/kinematics.hpp"

namespace aiauv {

ClosedLoop::ClosedLoop(const RobotModel& plant, ControlSystem& control)
    : plant_(plant),
      control_(control),
      ws_(plant),
      n_plant_(packedStateSize(plant)),
      n_control_(control.numStates()),
      xc_dot_(VecX::Zero(control.numStates())) {
  signals_.plant = PlantState::zero(plant);
  signals_.command.resize(plant.numVelocities(), plant.numInputs());
  signals_.applied.resize(plant.numVelocities(), plant.numInputs());
}

VecX ClosedLoop::initialState(double t0, const PlantState& initial) const {
  VecX x = VecX::Zero(stateSize());
  packState(initial, x.head(n_plant_));
  control_.initialState(t0, initial, x.tail(n_control_));
  return x;
}

void ClosedLoop::evaluateControl(double t, const Eigen::Ref<const VecX>& x) {
  unpackState(plant_, x.head(n_plant_), signals_.plant);
  control_.evaluate(t, signals_.plant, x.tail(n_control_), signals_.command, xc_dot_);
}

void ClosedLoop::plantDerivative(const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> x_dot) {
  const int n_config = 7 + plant_.numJoints();
  PlantState& s = signals_.plant;
  if (signals_.command.kinematic) {
    // Kinematic-only mode: the configuration moves with zeta_r; zeta is not a state.
    configurationRate(plant_, x.head(n_plant_), signals_.command.zeta, x_dot.head(n_config));
    x_dot.segment(n_config, plant_.numVelocities()).setZero();
    x_dot.tail(n_control_) = xc_dot_;
    return;
  }
  // In continuous mode evaluateControl has just unpacked x into s.
  if (sampled_) unpackState(plant_, x.head(n_plant_), s);
  updateKinematics(plant_, ws_, s.config);
  applyActuators(plant_, ws_, signals_.command, signals_.applied);
  configurationRate(plant_, x.head(n_plant_), x_dot.head(n_config));
  forwardDynamicsAfterKinematics(plant_, ws_, s.zeta, signals_.applied.tau,
                                 x_dot.segment(n_config, plant_.numVelocities()));
  x_dot.tail(n_control_) = xc_dot_;
}

void ClosedLoop::rhs(double t, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> x_dot) {
  if (!sampled_) {
    constexpr double kMinusInf = -std::numeric_limits<double>::infinity();
    const double t_control = t < segment_end_ ? t : std::nextafter(segment_end_, kMinusInf);
    evaluateControl(t_control, x);
  }
  plantDerivative(x, x_dot);
}

void ClosedLoop::sampleControl(double t, const Eigen::Ref<const VecX>& x) {
  evaluateControl(t, x);
}

const ClosedLoop::Signals& ClosedLoop::evaluateSignals(double t, const Eigen::Ref<const VecX>& x) {
  if (!sampled_) evaluateControl(t, x);
  unpackState(plant_, x.head(n_plant_), signals_.plant);
  if (signals_.command.kinematic) signals_.plant.zeta = signals_.command.zeta;
  updateKinematics(plant_, ws_, signals_.plant.config);
  applyActuators(plant_, ws_, signals_.command, signals_.applied);
  return signals_;
}

bool ClosedLoop::normaliseQuaternion(Eigen::Ref<VecX> x, double tol) {
  const double n = x.segment<4>(3).norm();
  if (std::abs(n - 1.0) <= tol) return false;
  x.segment<4>(3) /= n;
  return true;
}

}  // namespace aiauv
