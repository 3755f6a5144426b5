#pragma once
// The interface between the simulator and everything that computes actuator commands: the
// open-loop schedules of this module, and the kinematic + dynamic controllers built on it.
// A control system may own continuous states (reference filters, integrators, adaptive gains);
// the simulator integrates them together with the plant.
#include <vector>

#include "aiauv/dynamics/plant_state.hpp"
#include "aiauv/dynamics/workspace.hpp"
#include "aiauv/system/record_sink.hpp"

namespace aiauv {

/// What a control system hands to the actuators at one instant.
struct ActuatorCommand {
  /// Generalized force the controller asks for (dim nv). Informational when !ideal.
  VecX tau;
  /// Actuator inputs [thrusts (k); joint torques (n)] before saturation. Used when !ideal.
  VecX u;
  /// Apply `tau` directly to the plant: no allocation, no saturation ("ideal actuation").
  bool ideal = false;
  /// False when the control system only sets u (open loop): the commanded generalized force
  /// is then B(q) u before saturation.
  bool has_tau = true;
  /// Kinematic-only mode: the plant's velocity is set to `zeta` (no dynamics, no actuators);
  /// the assumption zeta = zeta_r of the kinematic literature, as a baseline.
  bool kinematic = false;
  VecX zeta;

  void resize(int nv, int nu) {
    tau = VecX::Zero(nv);
    u = VecX::Zero(nu);
    zeta = VecX::Zero(nv);
  }
};

class ControlSystem {
 public:
  virtual ~ControlSystem() = default;

  /// Number of continuous states owned by the control system.
  virtual int numStates() const { return 0; }
  virtual void initialState(double /*t0*/, const PlantState& /*plant*/,
                            Eigen::Ref<VecX> /*xc*/) const {}
  /// Times at which the control law changes discontinuously (set-point steps, schedule
  /// changes). Integrators stop and restart there.
  virtual std::vector<double> eventTimes() const { return {}; }

  /// Evaluates the control law at time t for the measured plant state and the control states
  /// xc: fills cmd (already sized) and the control states' derivative xc_dot.
  virtual void evaluate(double t, const PlantState& measured, const Eigen::Ref<const VecX>& xc,
                        ActuatorCommand& cmd, Eigen::Ref<VecX> xc_dot) = 0;

  /// Declares the component's own recorded signals (task errors, gains, ...).
  virtual void declareSignals(RecordSink& /*sink*/) {}
  /// Records the signals of the most recent evaluate() call.
  virtual void recordSignals(RecordSink& /*sink*/) {}
  /// The sliding variable s = zeta - zeta_r of the most recent evaluate() call, for laws that
  /// have one (the divergence guard limits it); nullptr otherwise.
  virtual const VecX* slidingVariable() const { return nullptr; }

  /// The model the control system computes on, if it has one (nullptr: none, e.g. open loop).
  virtual const RobotModel* model() const { return nullptr; }
  /// The simulator lends the plant's workspace when the control system's model is the plant's
  /// (same content) and it sees the true state (no measurement noise, continuous control): the
  /// control system then writes the state it evaluates into it and asks for the stages it needs
  /// (dynamics/stages.hpp); the plant reuses every stage whose stamp is its state's instead of
  /// computing it again, whoever computed it. nullptr ends the loan. Returns whether the
  /// control system uses the workspace.
  virtual bool lendWorkspace(DynamicsWorkspace* /*ws*/) { return false; }
};

}  // namespace aiauv
