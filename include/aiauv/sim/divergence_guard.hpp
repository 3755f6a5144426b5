#pragma once
// The divergence guard: limits on the plant's motion and the controller's outputs that no
// sensible run reaches, so a run that blows up (a controller gone unstable, a step too large
// for RK4) ends `failed` at once instead of "completing" with astronomically large values.
// Checked by the run loop at every stop (docs/scenario.md, `divergence_guard`).
#include <limits>
#include <optional>
#include <string>

#include "aiauv/sim/closed_loop.hpp"

namespace aiauv {

/// Per-component limits (absolute values); infinity = no limit. The defaults are far beyond
/// anything a vehicle-manipulator does underwater (the paper's runs stay below 0.3 m/s,
/// 0.3 rad/s and 6e3 N), yet far below where a diverging run ends.
struct DivergenceLimits {
  bool enabled = true;
  double max_linear_speed_m_s = 50.0;     ///< |u|, |v|, |w| of zeta
  double max_angular_speed_rad_s = 50.0;  ///< |p|, |q|, |r| of zeta
  double max_joint_rate_rad_s = 50.0;     ///< |q_dot_i|
  double max_distance_m = 1.0e5;          ///< base origin from its initial position
  double max_generalized_force = 1.0e8;   ///< |tau_command_i| and |tau_applied_i|, N or N m
  double max_thrust_command_n = 1.0e8;    ///< |u_i| before saturation (thrusts, joint torques)
  double max_sliding_variable = 1.0e3;    ///< |s_i| of the dynamic controllers, m/s or rad/s
  /// Check tau and u: off for open-loop schedules, whose commands are the user's input rather
  /// than a controller's output (set by the scenario runner, not a scenario key).
  bool check_commands = true;
};

class DivergenceGuard {
 public:
  DivergenceGuard(const RobotModel& plant, const DivergenceLimits& limits);

  /// Remembers the initial position (x: the packed closed-loop state).
  void start(const Eigen::Ref<const VecX>& x);
  /// The first violated limit of the state x (zeta and distance), as a status message.
  std::optional<std::string> checkState(const Eigen::Ref<const VecX>& x) const;
  /// The same for the signals of an output sample, and the sliding variable when there is one.
  std::optional<std::string> checkSignals(const ClosedLoop::Signals& signals,
                                          const VecX* sliding_variable) const;

 private:
  std::optional<std::string> checkZeta(const Eigen::Ref<const VecX>& zeta) const;

  const RobotModel& plant_;
  DivergenceLimits limits_;
  Vec3 start_m_ = Vec3::Zero();
};

}  // namespace aiauv
