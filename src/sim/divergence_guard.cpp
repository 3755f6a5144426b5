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

/// Index of the first |v_i| over limit in [begin, end), or -1 (NaN counts as over: it is
/// never within a limit).
int firstOver(const Eigen::Ref<const VecX>& v, int begin, int end, double limit) {
  for (int i = begin; i < end; ++i)
    if (!(std::abs(v[i]) <= limit)) return i;
  return -1;
}

const char* const kZetaNames[] = {"u", "v", "w", "p", "q", "r"};

const char* forceUnit(int i) {
  return i < 3 ? "N" : "N m";
}
const char* velocityUnit(int i) {
  return i < 3 ? "m/s" : "rad/s";
}
const char* thrustUnit(int) {
  return "N";
}
const char* torqueUnit(int) {
  return "N m";
}

/// The first |v_i| over limit as "|name[i]| = ... exceeds key = limit".
std::optional<std::string> checkEach(const Eigen::Ref<const VecX>& v, const char* name,
                                     const char* (*unit)(int), const char* key, double limit) {
  const int i = firstOver(v, 0, static_cast<int>(v.size()), limit);
  if (i < 0) return std::nullopt;
  return violation("|" + std::string(name) + "[" + std::to_string(i) + "]|", std::abs(v[i]),
                   unit(i), key, limit);
}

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
  if (limits_.check_commands) {
    const double f_max = limits_.max_generalized_force;
    if (auto v = checkEach(sig.applied.tau_command, "tau_command", forceUnit,
                           "max_generalized_force", f_max))
      return v;
    if (auto v =
            checkEach(sig.applied.tau, "tau_applied", forceUnit, "max_generalized_force", f_max))
      return v;
    const int k = plant_.numThrusters();
    if (auto v = checkEach(sig.command.u.head(k), "thrust command", thrustUnit,
                           "max_thrust_command_n", limits_.max_thrust_command_n))
      return v;
    if (auto v = checkEach(sig.command.u.tail(plant_.numJoints()), "joint torque command",
                           torqueUnit, "max_thrust_command_n", limits_.max_thrust_command_n))
      return v;
  }
  if (s)
    return checkEach(*s, "s", velocityUnit, "max_sliding_variable", limits_.max_sliding_variable);
  return std::nullopt;
}

}  // namespace aiauv
