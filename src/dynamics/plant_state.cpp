#include "aiauv/dynamics/plant_state.hpp"

#include <cmath>

#include "aiauv/math/rotation.hpp"
#include "aiauv/math/spatial.hpp"

namespace aiauv {

Configuration Configuration::zero(const RobotModel& model) {
  Configuration c;
  c.joint_angles_rad = VecX::Zero(model.numJoints());
  return c;
}

PlantState PlantState::zero(const RobotModel& model) {
  PlantState s;
  s.config = Configuration::zero(model);
  s.zeta = VecX::Zero(model.numVelocities());
  return s;
}

int packedStateSize(const RobotModel& model) {
  return 7 + model.numJoints() + model.numVelocities();
}

void packState(const PlantState& state, Eigen::Ref<VecX> x) {
  const Eigen::Index n = state.config.joint_angles_rad.size();
  x.segment<3>(0) = state.config.p_world_base_m;
  const Quat& q = state.config.q_world_base;
  x.segment<4>(3) << q.w(), q.x(), q.y(), q.z();
  x.segment(7, n) = state.config.joint_angles_rad;
  x.segment(7 + n, state.zeta.size()) = state.zeta;
}

void unpackState(const RobotModel& model, const Eigen::Ref<const VecX>& x, PlantState& state) {
  const int n = model.numJoints();
  state.config.p_world_base_m = x.segment<3>(0);
  state.config.q_world_base = Quat(x[3], x[4], x[5], x[6]).normalized();
  state.config.joint_angles_rad = x.segment(7, n);
  state.zeta = x.segment(7 + n, model.numVelocities());
}

void configurationRate(const RobotModel& model, const Eigen::Ref<const VecX>& x,
                       Eigen::Ref<VecX> x_dot_config) {
  configurationRate(model, x, x.segment(7 + model.numJoints(), model.numVelocities()),
                    x_dot_config);
}

void configurationRate(const RobotModel& model, const Eigen::Ref<const VecX>& x,
                       const Eigen::Ref<const VecX>& zeta, Eigen::Ref<VecX> x_dot_config) {
  const int n = model.numJoints();
  const Quat quat(x[3], x[4], x[5], x[6]);
  const Vec3 v = zeta.segment<3>(0), w = zeta.segment<3>(3);
  x_dot_config.segment<3>(0) = quat.normalized().toRotationMatrix() * v;
  // q_dot = 1/2 q (x) [0; w] with w in the body frame.
  const Quat qd = quat * Quat(0.0, w.x(), w.y(), w.z());
  x_dot_config.segment<4>(3) << 0.5 * qd.w(), 0.5 * qd.x(), 0.5 * qd.y(), 0.5 * qd.z();
  x_dot_config.segment(7, n) = zeta.tail(n);
}

void integrateConfiguration(const Configuration& config, const Eigen::Ref<const VecX>& zeta,
                            double dt, Configuration& out) {
  // Exact SE(3) exponential of the constant body twist [v; w] dt.
  const Vec3 phi = zeta.segment<3>(3) * dt, rho = zeta.segment<3>(0) * dt;
  const double theta = phi.norm();
  const Mat3 S = skew(phi);
  Mat3 V = Mat3::Identity();
  Mat3 dR = Mat3::Identity();
  if (theta > 1e-9) {
    dR = axisAngleRotation(phi / theta, theta);
    V += (1.0 - std::cos(theta)) / (theta * theta) * S +
         (theta - std::sin(theta)) / (theta * theta * theta) * S * S;
  } else {
    dR += S + 0.5 * S * S;
    V += 0.5 * S + S * S / 6.0;
  }
  const Mat3 R = config.q_world_base.toRotationMatrix();
  out.p_world_base_m = config.p_world_base_m + R * (V * rho);
  out.q_world_base = Quat(R * dR).normalized();
  out.joint_angles_rad.resize(config.joint_angles_rad.size());  // no-op when sized
  out.joint_angles_rad.noalias() =
      config.joint_angles_rad + zeta.tail(config.joint_angles_rad.size()) * dt;
}

Configuration integrateConfiguration(const Configuration& config, const VecX& zeta, double dt) {
  Configuration out = config;
  integrateConfiguration(config, zeta, dt, out);
  return out;
}

}  // namespace aiauv
