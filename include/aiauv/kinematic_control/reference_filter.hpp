#pragma once
// Third-order reference filters for task set-points (docs/control.md, paper Remark 4).
//
// One independent filter per set-point component i, driven by the raw set-point r_i(t):
//
//   x_d''' + (2 zeta + 1) w x_d'' + (2 zeta + 1) w^2 x_d' + w^3 x_d = w^3 r,
//
// i.e. x_d / r = w^3 / ((s + w)(s^2 + 2 zeta w s + w^2)): a first-order low-pass in series with a
// second-order mass-damper-spring model (critically damped for the default zeta = 1, where the
// transfer function is w^3 / (s + w)^3). The DC gain is 1.
//
// State. Three continuous states per component, owned by the caller (they are part of the
// simulated state) and laid out component by component: state[3i + 0] = x_d, state[3i + 1] = v,
// state[3i + 2] = a. The bank itself holds only parameters; derivative() is a pure function.
//
//   x_d' = sat(v),   v' = a,   a' = w^3 e - (2 zeta + 1) w^2 v - (2 zeta + 1) w a,
//
// with sat(v) = clamp(v, -v_max, v_max) and e the set-point error below.
//
// Velocity clamp. Without a clamp (v_max = infinity, the default) sat is the identity, v = x_d'
// and a = x_d'' and the filter is the linear system above. With a clamp the saturation acts on
// the velocity state's contribution to the position (the saturating element after the velocity
// integrator of Fossen's reference models), so the filter's output velocity x_d' = sat(v) never
// exceeds v_max, for any integrator. The velocity state v itself is not clamped and keeps its
// linear damping term -(2 zeta + 1) w^2 v: it leads the output while the clamp is active, but its
// excess is bounded (quasi-statically v ~ w e / (2 zeta + 1)) and decays as x_d approaches the
// set-point, so there is no integrator wind-up of the kind a saturated damping term would cause.
// The right-hand side is piecewise linear and Lipschitz continuous in the state (no switching
// logic, no state resets), so RK4 and CVODE integrate it as it stands; while |v| < v_max it is
// exactly the linear filter. The outputs x_d'' and x_d''' are the derivatives of sat(v): equal to
// a and a' while |v| < v_max and 0 while the clamp holds, so they jump when the clamp engages or
// releases (x_d and x_d' stay continuous).
//
// Angles. For an angular component the filter is driven towards x_d + ssa(r - x_d) instead of r,
// i.e. e = ssa(r - x_d) with ssa = wrapToPi (wrap to [-pi, pi)), so a step across +-pi takes the
// short way. x_d itself is not wrapped (it is a continuous state and may leave [-pi, pi)); use
// wrapToPi(x_d) where a wrapped angle is wanted. For other components e = r - x_d.
//
// Allocation. derivative() and all accessors writing into Eigen::Ref outputs do not allocate.
#include <limits>
#include <vector>

#include "aiauv/math/types.hpp"

namespace aiauv {

/// Parameters of the filter of one set-point component.
struct ReferenceFilterComponent {
  /// w [rad/s], > 0. The paper gives none; its scenarios here use 0.3 rad/s (docs/control.md).
  double natural_frequency_rad_s = 0.0;
  /// zeta of the second-order part, > 0 (1 = critically damped).
  double damping = 1.0;
  /// v_max > 0 in the component's unit per second; infinity = no clamp.
  double max_velocity = std::numeric_limits<double>::infinity();
  /// Filter towards x_d + ssa(r - x_d) (short way across +-pi).
  bool angular = false;
};

/// A bank of independent third-order reference filters, one per set-point component.
class ReferenceFilterBank {
 public:
  static constexpr int kStatesPerComponent = 3;

  ReferenceFilterBank() = default;
  /// Throws std::invalid_argument for a non-positive or non-finite w or zeta, or a v_max that is
  /// not positive (NaN included; +infinity means no clamp).
  explicit ReferenceFilterBank(std::vector<ReferenceFilterComponent> components);

  /// Number of set-point components n.
  int size() const { return static_cast<int>(components_.size()); }
  /// Number of continuous states, 3 n.
  int stateSize() const { return kStatesPerComponent * size(); }
  const std::vector<ReferenceFilterComponent>& components() const { return components_; }
  const ReferenceFilterComponent& component(int i) const;

  /// At rest at x0 (dim n): x_d = x0, v = a = 0. x0 is taken as given (angles are not wrapped).
  VecX initialState(const Eigen::Ref<const VecX>& x0) const;
  void initialState(const Eigen::Ref<const VecX>& x0, Eigen::Ref<VecX> state) const;

  /// d/dt of the filter states (dim 3n) for the raw set-points r (dim n). Pure, no allocation;
  /// throws std::invalid_argument on a size mismatch.
  void derivative(const Eigen::Ref<const VecX>& state, const Eigen::Ref<const VecX>& r,
                  Eigen::Ref<VecX> state_dot) const;

  // Outputs, for all components at once (dim n, no allocation) or for component i.
  /// x_d (not wrapped, see above).
  void position(const Eigen::Ref<const VecX>& state, Eigen::Ref<VecX> x_d) const;
  double position(const Eigen::Ref<const VecX>& state, int i) const;
  /// x_d' = sat(v): |x_d'| <= v_max.
  void velocity(const Eigen::Ref<const VecX>& state, Eigen::Ref<VecX> x_d_dot) const;
  double velocity(const Eigen::Ref<const VecX>& state, int i) const;
  /// x_d'' = d/dt sat(v): a while the clamp is inactive, else 0.
  void acceleration(const Eigen::Ref<const VecX>& state, Eigen::Ref<VecX> x_d_ddot) const;
  double acceleration(const Eigen::Ref<const VecX>& state, int i) const;
  /// x_d''' (the feed-forward of the kinematic controller's zeta_r'), which depends on r:
  /// a' while the clamp is inactive, else 0.
  void jerk(const Eigen::Ref<const VecX>& state, const Eigen::Ref<const VecX>& r,
            Eigen::Ref<VecX> x_d_dddot) const;
  double jerk(const Eigen::Ref<const VecX>& state, const Eigen::Ref<const VecX>& r, int i) const;

 private:
  /// Per-component constants of the right-hand side.
  struct Coefficients {
    double w3 = 0.0;  ///< w^3
    double k2 = 0.0;  ///< (2 zeta + 1) w^2
    double k1 = 0.0;  ///< (2 zeta + 1) w
    double v_max = std::numeric_limits<double>::infinity();
    bool angular = false;
  };

  void checkState(const Eigen::Ref<const VecX>& state) const;
  void checkOutput(Eigen::Index size, const char* what) const;
  /// a' of component i.
  double stateAccelerationRate(const Eigen::Ref<const VecX>& state, const Eigen::Ref<const VecX>& r,
                               int i) const;
  /// True while the clamp holds sat(v) at +-v_max (d/dt sat(v) = 0).
  bool clamped(const Eigen::Ref<const VecX>& state, int i) const;

  std::vector<ReferenceFilterComponent> components_;
  std::vector<Coefficients> coefficients_;
};

}  // namespace aiauv
