#include "aiauv/sim/measurement_noise.hpp"

#include <cmath>

#include "aiauv/math/rotation.hpp"

namespace aiauv {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Uniform in (0, 1]: 53 random bits, never 0 (log in Box-Muller).
double uniform(std::uint64_t bits) {
  return (static_cast<double>(bits >> 11) + 1.0) * 0x1.0p-53;
}

}  // namespace

double standardNormal(std::uint64_t seed, std::uint64_t k) {
  // Two independent uniforms per deviate from the hashed (seed, k, lane) counters.
  const std::uint64_t base = splitmix64(seed ^ splitmix64(k));
  const double u1 = uniform(splitmix64(base)), u2 = uniform(splitmix64(base + 1));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

void addMeasurementNoise(const MeasurementNoiseConfig& noise, std::uint64_t sample,
                         PlantState& measured) {
  const int n = static_cast<int>(measured.config.joint_angles_rad.size());
  const int nv = static_cast<int>(measured.zeta.size());
  // Channel c of sample k: counter k * (stride) + c, so that channels never share a deviate.
  const std::uint64_t stride = static_cast<std::uint64_t>(6 + n + nv);
  std::uint64_t channel = 0;
  const auto draw = [&](double sigma) {
    const double e = sigma > 0.0 ? sigma * standardNormal(noise.seed, sample * stride + channel) : 0.0;
    ++channel;
    return e;
  };
  for (int i = 0; i < 3; ++i)
    measured.config.p_world_base_m[i] += draw(noise.position_m);
  Vec3 rotation_error;
  for (int i = 0; i < 3; ++i)
    rotation_error[i] = draw(noise.orientation_rad);
  const double angle = rotation_error.norm();
  if (angle > 0.0)
    measured.config.q_world_base =
        Quat(measured.config.q_world_base.toRotationMatrix() *
             axisAngleRotation(rotation_error / angle, angle))
            .normalized();
  for (int j = 0; j < n; ++j)
    measured.config.joint_angles_rad[j] += draw(noise.joint_angle_rad);
  for (int i = 0; i < nv; ++i) {
    const double sigma = i < 3   ? noise.linear_velocity_m_s
                         : i < 6 ? noise.angular_velocity_rad_s
                                 : noise.joint_rate_rad_s;
    measured.zeta[i] += draw(sigma);
  }
}

}  // namespace aiauv
