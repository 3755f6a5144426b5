#pragma once
// A classical fixed-step RK4 on the packed plant state, written for the invariant tests (so that
// they do not depend on the simulator's integrators), and the pack/unpack functions around it.
#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/dynamics/plant_state.hpp"

namespace aiauv::test {

/// Classical fixed-step RK4 on x_dot = plantStateDerivative(x, tau), tau held constant.
class Rk4 {
 public:
  explicit Rk4(const RobotModel& model)
      : model_(model), ws_(model), scratch_(PlantState::zero(model)) {
    const int n = packedStateSize(model);
    k1_.resize(n);
    k2_.resize(n);
    k3_.resize(n);
    k4_.resize(n);
    tmp_.resize(n);
  }

  void step(VecX& x, const VecX& tau, double h) {
    plantStateDerivative(model_, ws_, scratch_, x, tau, k1_);
    tmp_ = x + 0.5 * h * k1_;
    plantStateDerivative(model_, ws_, scratch_, tmp_, tau, k2_);
    tmp_ = x + 0.5 * h * k2_;
    plantStateDerivative(model_, ws_, scratch_, tmp_, tau, k3_);
    tmp_ = x + h * k3_;
    plantStateDerivative(model_, ws_, scratch_, tmp_, tau, k4_);
    x += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
    x.segment<4>(3).normalize();  // keep the quaternion on the unit sphere
  }

 private:
  const RobotModel& model_;
  DynamicsWorkspace ws_;
  PlantState scratch_;
  VecX k1_, k2_, k3_, k4_, tmp_;
};

inline PlantState unpacked(const RobotModel& model, const VecX& x) {
  PlantState s = PlantState::zero(model);
  unpackState(model, x, s);
  return s;
}

inline VecX packed(const RobotModel& model, const PlantState& s) {
  VecX x(packedStateSize(model));
  packState(s, x);
  return x;
}

}  // namespace aiauv::test
