#include "aiauv/sim/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/dynamics/articulated_body.hpp"
#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"
#include "aiauv/dynamics/stages.hpp"
#include "aiauv/math/dense_cholesky.hpp"

namespace aiauv {

ClosedLoop::ClosedLoop(const RobotModel& plant, ControlSystem& control,
                       ClosedLoopOptions options)
    : plant_(plant),
      control_(control),
      options_(std::move(options)),
      ws_(plant),
      n_plant_(packedStateSize(plant)),
      n_control_(control.numStates()),
      xc_dot_(VecX::Zero(control.numStates())) {
  const VecX& tc = options_.thruster_time_constant_s;
  if (tc.size() != 0 && tc.size() != plant.numThrusters())
    throw std::invalid_argument("one thruster time constant per thruster");
  for (int i = 0; i < tc.size(); ++i) {
    if (!(tc[i] >= 0.0)) throw std::invalid_argument("thruster time constants must be >= 0");
    if (tc[i] > 0.0) lagged_thruster_.push_back(i);
  }
  n_lag_ = static_cast<int>(lagged_thruster_.size());
  signals_.plant = PlantState::zero(plant);
  measured_ = PlantState::zero(plant);
  signals_.command.resize(plant.numVelocities(), plant.numInputs());
  signals_.applied.resize(plant.numVelocities(), plant.numInputs());
  const RobotModel* control_model = control.model();
  share_eligible_ = options_.share_controller_workspace && !options_.noise.enabled() &&
                    control_model != nullptr &&
                    (control_model == &plant ||
                     sameModelContent(control_model->description(), plant.description()));
  updateLoan();
}

ClosedLoop::~ClosedLoop() {
  if (lending_) control_.lendWorkspace(nullptr);
}

void ClosedLoop::updateLoan() {
  // Sampled control holds the command of a sample while the plant moves on: no loan.
  const bool lend = share_eligible_ && !sampled_;
  if (lend == lending_) return;
  lending_ = lend && control_.lendWorkspace(&ws_);
  if (!lend) control_.lendWorkspace(nullptr);
}

void ClosedLoop::setSampled(bool sampled) {
  if (!sampled && options_.noise.enabled())
    throw std::invalid_argument(
        "measurement noise needs sampled-data control (one draw per control sample)");
  sampled_ = sampled;
  updateLoan();
}

VecX ClosedLoop::initialState(double t0, const PlantState& initial) const {
  VecX x = VecX::Zero(stateSize());  // thrust states start at zero thrust
  packState(initial, x.head(n_plant_));
  control_.initialState(t0, initial, x.segment(n_plant_, n_control_));
  return x;
}

void ClosedLoop::evaluateControl(double t, const Eigen::Ref<const VecX>& x) {
  unpackState(plant_, x.head(n_plant_), signals_.plant);
  const auto xc = x.segment(n_plant_, n_control_);
  if (!options_.noise.enabled()) {
    control_.evaluate(t, signals_.plant, xc, signals_.command, xc_dot_);
    return;
  }
  measured_ = signals_.plant;  // same sizes: no reallocation
  const double k = std::round(t * options_.control_rate_hz);
  addMeasurementNoise(options_.noise, static_cast<std::uint64_t>(std::max(0.0, k)), measured_);
  control_.evaluate(t, measured_, xc, signals_.command, xc_dot_);
}

void ClosedLoop::actuate(const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX>* x_dot) {
  applyActuators(plant_, ws_, signals_.command, signals_.applied);
  if (n_lag_ == 0 || signals_.command.ideal) {
    if (x_dot && n_lag_ > 0) x_dot->tail(n_lag_).setZero();
    return;
  }
  // applyActuators left the saturated commands in u; the lagged thrusters apply their state.
  const auto f = x.tail(n_lag_);
  for (int s = 0; s < n_lag_; ++s) {
    const int i = lagged_thruster_[static_cast<size_t>(s)];
    if (x_dot)
      (*x_dot)[x_dot->size() - n_lag_ + s] =
          (signals_.applied.u[i] - f[s]) / options_.thruster_time_constant_s[i];
    signals_.applied.u[i] = f[s];
  }
  applyActuationMatrix(ws_.actuation_matrix, plant_.numThrusters(), signals_.applied.u,
                       signals_.applied.tau);
}

void ClosedLoop::plantDerivative(const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> x_dot) {
  const int n_config = 7 + plant_.numJoints();
  PlantState& s = signals_.plant;
  if (signals_.command.kinematic) {
    // Kinematic-only mode: the configuration moves with zeta_r; zeta is not a state.
    configurationRate(plant_, x.head(n_plant_), signals_.command.zeta, x_dot.head(n_config));
    x_dot.segment(n_config, plant_.numVelocities()).setZero();
    x_dot.segment(n_plant_, n_control_) = xc_dot_;
    x_dot.tail(n_lag_).setZero();
    return;
  }
  // In continuous mode evaluateControl has just unpacked x into s.
  if (sampled_) unpackState(plant_, x.head(n_plant_), s);
  // The stages of this state: what the control system computed on the lent workspace for the
  // same state (bit for bit) is current there and not computed again; the rest is computed.
  ws_.setConfiguration(s.config);
  ensure(plant_, ws_, Stage::kKinematics);
  actuate(x, &x_dot);  // B(q), ensured unless the command is ideal
  configurationRate(plant_, x.head(n_plant_), x_dot.head(n_config));
  ws_.setVelocity(s.zeta);
  // With the twists; the restoring link wrenches (g_hat) are reused when current.
  ensure(plant_, ws_, Stage::kBiasWrenches);
  auto zeta_dot = x_dot.segment(n_config, plant_.numVelocities());
  articulatedBodyForwardDynamicsWithBias(plant_, ws_, signals_.applied.tau, zeta_dot);
  x_dot.segment(n_plant_, n_control_) = xc_dot_;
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
  ws_.setConfiguration(signals_.plant.config);
  ensure(plant_, ws_, Stage::kKinematics);
  actuate(x, nullptr);
  return signals_;
}

void ClosedLoop::velocityRateGain(const Eigen::Ref<const MatX>& command_gain, MatX& gain) {
  if (sampled_ || n_lag_ > 0 || signals_.command.kinematic)
    throw std::logic_error(
        "velocityRateGain: continuous control without thrust states and with dynamics only");
  const int nv = plant_.numVelocities();
  const AppliedActuation& applied = signals_.applied;
  const ActuatorCommand& cmd = signals_.command;
  // The generalized force's gain: tau = B sat(u), whose derivative passes the unsaturated inputs
  // (sat leaves them as commanded, bit for bit) and stops the saturated ones.
  if (cmd.ideal) {
    if (command_gain.rows() != nv) throw std::invalid_argument("velocityRateGain: nv rows");
    force_gain_ = command_gain;
  } else {
    const int nu = plant_.numInputs();
    if (command_gain.rows() != nu) throw std::invalid_argument("velocityRateGain: nu rows");
    force_gain_.setZero(nv, command_gain.cols());
    ensureActuationMatrix(plant_, ws_);  // current: the last rhs applied it
    for (int i = 0; i < nu; ++i) {
      if (applied.u[i] != cmd.u[i]) continue;
      force_gain_.noalias() += ws_.actuation_matrix.col(i) * command_gain.row(i);
    }
  }
  ensure(plant_, ws_, Stage::kMassMatrix);
  mass_factor_ = ws_.mass_matrix;
  if (!choleskyFactorInPlace(mass_factor_))
    throw NumericalError("velocityRateGain: the mass matrix is not positive definite");
  gain = force_gain_;
  for (Eigen::Index j = 0; j < gain.cols(); ++j)
    choleskySolveInPlace(mass_factor_, gain.col(j));
}

bool ClosedLoop::normaliseQuaternion(Eigen::Ref<VecX> x, double tol) {
  const double n = x.segment<4>(3).norm();
  if (std::abs(n - 1.0) <= tol) return false;
  x.segment<4>(3) /= n;
  return true;
}

}  // namespace aiauv
