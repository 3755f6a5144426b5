#include "aiauv/sim/divergence_guard.hpp"

#include <cmath>
#include <cstdio>

namespace aiauv {
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// "divergence guard: |zeta[2]| (w) = 61.2 m/s exceeds max_linear_speed_m_s = 50"
std::string violation(const std::string& quantity, double value, const std::string& unit,
                      const char* key, double limit) {
  return "divergence guard: " + quantity + " = " + number(value) + (unit.empty() ? "" : " ") +
         unit + " exceeds " + key + " = " + number(limit);
}

/// Index of the largest |v_i| in [begin, end), or -1 when all are within limit (NaN counts as
/// a violation: it is never within a limit).
int firstOver(const Eigen::Ref<const VecX>& v, int begin, int end, double limit) {
  for (int i = begin; i < end; ++i)
    if (!(std::abs(v[i]) <= limit)) return i;
  return -1;
}

const char* const kZetaNames[] = {"u", "v", "w", "p", "q", "r"};

}  // namespace

DivergenceGuard::DivergenceGuard(const RobotModel& plant, const DivergenceLimits& limits)
    : plant_(plant), limits_(limits) {}

void DivergenceGuard::start(const Eigen::Ref<const VecX>& x) {
  start_m_ = x.head<3>();
}

std::optional<std::string> DivergenceGuard::checkZeta(const Eigen::Ref<const VecX>& zeta) const {
  if (int i = firstOver(zeta, 0, 3, limits_.max_linear_speed_m_s); i >= 0)
    return violation("linear speed |zeta[" + std::to_string(i) + "]| (" + kZetaNames[i] + ")",
                     std::abs(zeta[i]), "m/s", "max_linear_speed_m_s",
                     limits_.max_linear_speed_m_s);
  if (int i = firstOver(zeta, 3, 6, limits_.max_angular_speed_rad_s); i >= 0)
    return violation("angular speed |zeta[" + std::to_string(i) + "]| (" + kZetaNames[i] + ")",
                     std::abs(zeta[i]), "rad/s", "max_angular_speed_rad_s",
                     limits_.max_angular_speed_rad_s);
  if (int i = firstOver(zeta, 6, static_cast<int>(zeta.size()), limits_.max_joint_rate_rad_s);
      i >= 0)
    return violation("joint rate |q_dot| of " + plant_.joints()[static_cast<size_t>(i - 6)].name,
                     std::abs(zeta[i]), "rad/s", "max_joint_rate_rad_s",
                     limits_.max_joint_rate_rad_s);
  return std::nullopt;
}

std::optional<std::string> DivergenceGuard::checkState(const Eigen::Ref<const VecX>& x) const {
  if (!limits_.enabled) return std::nullopt;
  const int n = plant_.numJoints();
  if (auto v = checkZeta(x.segment(7 + n, 6 + n))) return v;
  const double distance = (x.head<3>() - start_m_).norm();
  if (!(distance <= limits_.max_distance_m))
    return violation("distance from the start", distance, "m", "max_distance_m",
                     limits_.max_distance_m);
  return std::nullopt;
}

std::optional<std::string> DivergenceGuard::checkSignals(const ClosedLoop::Signals& sig,
                                                         const VecX* s) const {
  if (!limits_.enabled) return std::nullopt;
  // The recorded velocity: zeta_r itself in the kinematic-only mode.
  if (auto v = checkZeta(sig.plant.zeta)) return v;
  if (!limits_.check_commands) return std::nullopt;
  const double f_max = limits_.max_generalized_force;
  if (int i = firstOver(sig.applied.tau_command, 0, static_cast<int>(sig.applied.tau_command.size()),
                        f_max);
      i >= 0)
    return violation("|tau_command[" + std::to_string(i) + "]|", std::abs(sig.applied.tau_command[i]),
                     i < 3 ? "N" : "N m", "max_generalized_force", f_max);
  if (int i = firstOver(sig.applied.tau, 0, static_cast<int>(sig.applied.tau.size()), f_max); i >= 0)
    return violation("|tau_applied[" + std::to_string(i) + "]|", std::abs(sig.applied.tau[i]),
                     i < 3 ? "N" : "N m", "max_generalized_force", f_max);
  const VecX& u = sig.command.u;
  if (int i = firstOver(u, 0, static_cast<int>(u.size()), limits_.max_thrust_command_n); i >= 0)
    return violation("|actuator command u[" + std::to_string(i) + "]|", std::abs(u[i]),
                     i < plant_.numThrusters() ? "N" : "N m", "max_thrust_command_n",
                     limits_.max_thrust_command_n);
  if (s) {
    if (int i = firstOver(*s, 0, static_cast<int>(s->size()), limits_.max_sliding_variable); i >= 0)
      return violation("|s[" + std::to_string(i) + "]| (sliding variable)", std::abs((*s)[i]),
                       i < 3 ? "m/s" : "rad/s", "max_sliding_variable",
                       limits_.max_sliding_variable);
  }
  return std::nullopt;
}

}  // namespace aiauv
