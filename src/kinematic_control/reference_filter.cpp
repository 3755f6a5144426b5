#include "aiauv/kinematic_control/reference_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "aiauv/math/rotation.hpp"

namespace aiauv {
namespace {

constexpr int kN = ReferenceFilterBank::kStatesPerComponent;

std::string componentLabel(size_t i) {
  return "reference filter component " + std::to_string(i);
}

}  // namespace

ReferenceFilterBank::ReferenceFilterBank(std::vector<ReferenceFilterComponent> components)
    : components_(std::move(components)) {
  coefficients_.reserve(components_.size());
  for (size_t i = 0; i < components_.size(); ++i) {
    const ReferenceFilterComponent& c = components_[i];
    const double w = c.natural_frequency_rad_s;
    if (!(w > 0.0) || !std::isfinite(w))
      throw std::invalid_argument(componentLabel(i) +
                                  ": natural frequency must be positive and finite");
    if (!(c.damping > 0.0) || !std::isfinite(c.damping))
      throw std::invalid_argument(componentLabel(i) + ": damping must be positive and finite");
    if (!(c.max_velocity > 0.0))
      throw std::invalid_argument(componentLabel(i) +
                                  ": velocity limit must be positive (infinity = no limit)");
    const double c21 = 2.0 * c.damping + 1.0;
    coefficients_.push_back({w * w * w, c21 * w * w, c21 * w, c.max_velocity, c.angular});
  }
}

const ReferenceFilterComponent& ReferenceFilterBank::component(int i) const {
  if (i < 0 || i >= size()) throw std::out_of_range("reference filter component index");
  return components_[static_cast<size_t>(i)];
}

void ReferenceFilterBank::checkState(const Eigen::Ref<const VecX>& state) const {
  if (state.size() != stateSize())
    throw std::invalid_argument("reference filter state has the wrong size");
}

void ReferenceFilterBank::checkOutput(Eigen::Index n, const char* what) const {
  if (n != size())
    throw std::invalid_argument(std::string("reference filter: ") + what + " has the wrong size");
}

VecX ReferenceFilterBank::initialState(const Eigen::Ref<const VecX>& x0) const {
  VecX state(stateSize());
  initialState(x0, state);
  return state;
}

void ReferenceFilterBank::initialState(const Eigen::Ref<const VecX>& x0,
                                       Eigen::Ref<VecX> state) const {
  checkOutput(x0.size(), "initial value");
  checkState(state);
  for (int i = 0; i < size(); ++i) {
    state[kN * i + 0] = x0[i];
    state[kN * i + 1] = 0.0;
    state[kN * i + 2] = 0.0;
  }
}

double ReferenceFilterBank::stateAccelerationRate(const Eigen::Ref<const VecX>& state,
                                                  const Eigen::Ref<const VecX>& r, int i) const {
  const Coefficients& k = coefficients_[static_cast<size_t>(i)];
  const double x = state[kN * i + 0], v = state[kN * i + 1], a = state[kN * i + 2];
  // Angles: towards x + ssa(r - x), so the error is ssa(r - x).
  const double e = k.angular ? wrapToPi(r[i] - x) : r[i] - x;
  return k.w3 * e - k.k2 * v - k.k1 * a;
}

bool ReferenceFilterBank::clamped(const Eigen::Ref<const VecX>& state, int i) const {
  const double v_max = coefficients_[static_cast<size_t>(i)].v_max;
  const double v = state[kN * i + 1], a = state[kN * i + 2];
  const double speed = std::abs(v);
  // On the boundary the right derivative of sat(v) is a only if v moves back inside.
  return speed > v_max || (speed == v_max && a * v >= 0.0);
}

void ReferenceFilterBank::derivative(const Eigen::Ref<const VecX>& state,
                                     const Eigen::Ref<const VecX>& r,
                                     Eigen::Ref<VecX> state_dot) const {
  checkState(state);
  checkOutput(r.size(), "set-point");
  if (state_dot.size() != stateSize())
    throw std::invalid_argument("reference filter state derivative has the wrong size");
  for (int i = 0; i < size(); ++i) {
    const double v_max = coefficients_[static_cast<size_t>(i)].v_max;
    const double v = state[kN * i + 1];
    // Evaluate everything that reads the state before writing: state and state_dot may alias.
    const double x_dot = std::clamp(v, -v_max, v_max);
    const double v_dot = state[kN * i + 2];
    const double a_dot = stateAccelerationRate(state, r, i);
    state_dot[kN * i + 0] = x_dot;
    state_dot[kN * i + 1] = v_dot;
    state_dot[kN * i + 2] = a_dot;
  }
}

void ReferenceFilterBank::position(const Eigen::Ref<const VecX>& state,
                                   Eigen::Ref<VecX> x_d) const {
  checkState(state);
  checkOutput(x_d.size(), "output");
  for (int i = 0; i < size(); ++i)
    x_d[i] = state[kN * i + 0];
}

double ReferenceFilterBank::position(const Eigen::Ref<const VecX>& state, int i) const {
  checkState(state);
  component(i);
  return state[kN * i + 0];
}

void ReferenceFilterBank::velocity(const Eigen::Ref<const VecX>& state,
                                   Eigen::Ref<VecX> x_d_dot) const {
  checkState(state);
  checkOutput(x_d_dot.size(), "output");
  for (int i = 0; i < size(); ++i) {
    const double v_max = coefficients_[static_cast<size_t>(i)].v_max;
    x_d_dot[i] = std::clamp(state[kN * i + 1], -v_max, v_max);
  }
}

double ReferenceFilterBank::velocity(const Eigen::Ref<const VecX>& state, int i) const {
  checkState(state);
  const double v_max = component(i).max_velocity;
  return std::clamp(state[kN * i + 1], -v_max, v_max);
}

void ReferenceFilterBank::acceleration(const Eigen::Ref<const VecX>& state,
                                       Eigen::Ref<VecX> x_d_ddot) const {
  checkState(state);
  checkOutput(x_d_ddot.size(), "output");
  for (int i = 0; i < size(); ++i)
    x_d_ddot[i] = clamped(state, i) ? 0.0 : state[kN * i + 2];
}

double ReferenceFilterBank::acceleration(const Eigen::Ref<const VecX>& state, int i) const {
  checkState(state);
  component(i);
  return clamped(state, i) ? 0.0 : state[kN * i + 2];
}

void ReferenceFilterBank::jerk(const Eigen::Ref<const VecX>& state, const Eigen::Ref<const VecX>& r,
                               Eigen::Ref<VecX> x_d_dddot) const {
  checkState(state);
  checkOutput(r.size(), "set-point");
  checkOutput(x_d_dddot.size(), "output");
  for (int i = 0; i < size(); ++i)
    x_d_dddot[i] = clamped(state, i) ? 0.0 : stateAccelerationRate(state, r, i);
}

double ReferenceFilterBank::jerk(const Eigen::Ref<const VecX>& state,
                                 const Eigen::Ref<const VecX>& r, int i) const {
  checkState(state);
  checkOutput(r.size(), "set-point");
  component(i);
  return clamped(state, i) ? 0.0 : stateAccelerationRate(state, r, i);
}

}  // namespace aiauv
