#pragma once
// The plant's configuration and velocity, and the packed state vector used by integrators.
#include "aiauv/math/types.hpp"
#include "aiauv/model/robot_model.hpp"

namespace aiauv {

/// Configuration of the floating-base robot. The base is the model's reference link.
struct Configuration {
  Vec3 p_world_base_m = Vec3::Zero();    ///< base link origin in the inertial frame
  Quat q_world_base = Quat::Identity();  ///< base link frame to inertial frame (unit)
  VecX joint_angles_rad;                 ///< dim model.numJoints()

  static Configuration zero(const RobotModel& model);
};

/// Configuration plus generalized velocity zeta = [v_b; w_b; qdot] (paper eq. 2/33).
struct PlantState {
  Configuration config;
  VecX zeta;  ///< dim model.numVelocities(); base twist in the base link frame

  static PlantState zero(const RobotModel& model);
};

/// Packed state x = [p (3); quaternion w x y z (4); q (n); zeta (6+n)], dim 13 + 2n.
int packedStateSize(const RobotModel& model);
void packState(const PlantState& state, Eigen::Ref<VecX> x);
/// Unpacks x; the quaternion is normalised on the way out.
void unpackState(const RobotModel& model, const Eigen::Ref<const VecX>& x, PlantState& state);

/// d/dt of the configuration part of x (first 7 + n entries) from zeta:
/// p_dot = R v_b, quat_dot = 1/2 quat (x) [0; w_b], q_dot = zeta[6:].
void configurationRate(const RobotModel& model, const Eigen::Ref<const VecX>& x,
                       Eigen::Ref<VecX> x_dot_config);
/// The same for a velocity zeta given separately (kinematic-only mode: zeta = zeta_r).
void configurationRate(const RobotModel& model, const Eigen::Ref<const VecX>& x,
                       const Eigen::Ref<const VecX>& zeta, Eigen::Ref<VecX> x_dot_config);

/// Advance a configuration along zeta for dt seconds: the base by the exponential of the
/// constant body twist, the joints linearly. Used by finite differences and by tests.
/// In place into `out` (allocation-free once out is sized; out may not alias config).
void integrateConfiguration(const Configuration& config, const Eigen::Ref<const VecX>& zeta,
                            double dt, Configuration& out);
Configuration integrateConfiguration(const Configuration& config, const VecX& zeta, double dt);

}  // namespace aiauv
