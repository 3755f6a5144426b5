#pragma once
// Measurement noise on the controller's inputs (off unless configured): zero-mean Gaussian
// errors on the position, orientation, joint angles and velocities the control system sees; the
// plant, and what is recorded as the state, stay exact.
//
// Each control sample k gets its own draw, a pure function of (seed, k): a counter-based
// generator (splitmix64) with Box-Muller, so runs are reproducible bit for bit across machines
// and standard libraries (std::normal_distribution is not specified exactly) and do not depend
// on how often the loop happens to sample at the same instant.
#include <cstdint>

#include "aiauv/dynamics/plant_state.hpp"

namespace aiauv {

struct MeasurementNoiseConfig {
  double position_m = 0.0;              ///< std. dev. of each base position component
  double orientation_rad = 0.0;         ///< std. dev. of each component of a body-frame rotation vector
  double joint_angle_rad = 0.0;         ///< std. dev. of each joint angle
  double linear_velocity_m_s = 0.0;     ///< base linear velocity (body frame)
  double angular_velocity_rad_s = 0.0;  ///< base angular velocity (body frame)
  double joint_rate_rad_s = 0.0;        ///< joint rates
  std::uint64_t seed = 1;

  bool enabled() const {
    return position_m > 0.0 || orientation_rad > 0.0 || joint_angle_rad > 0.0 ||
           linear_velocity_m_s > 0.0 || angular_velocity_rad_s > 0.0 || joint_rate_rad_s > 0.0;
  }
};

/// The k-th standard normal deviate of stream `seed` (deterministic, any k in any order).
double standardNormal(std::uint64_t seed, std::uint64_t k);

/// Adds the noise of control sample `sample` to a measured state (the base quaternion is
/// rotated by the exponential of the body-frame rotation-vector error and stays unit).
void addMeasurementNoise(const MeasurementNoiseConfig& noise, std::uint64_t sample,
                         PlantState& measured);

}  // namespace aiauv
