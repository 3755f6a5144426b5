#include "aiauv/dynamics/workspace.hpp"

namespace aiauv {

const char* stageName(Stage s) {
  switch (s) {
    case Stage::kKinematics:
      return "kinematics";
    case Stage::kVelocities:
      return "velocities";
    case Stage::kRestoringWrenches:
      return "restoring wrenches";
    case Stage::kBiasWrenches:
      return "bias wrenches";
    case Stage::kMassMatrix:
      return "mass matrix";
    case Stage::kActuationMatrix:
      return "actuation matrix";
  }
  return "?";
}

DynamicsWorkspace::DynamicsWorkspace(const RobotModel& model)
    : T_parent_link(model.numLinks()),
      T_world_link(model.numLinks()),
      joint_axis_world(model.numJoints(), Vec3::Zero()),
      joint_point_world(model.numJoints(), Vec3::Zero()),
      nu_link(model.numLinks(), Vec6::Zero()),
      nu_rel_link(model.numLinks(), Vec6::Zero()),
      nu_dot_bias_link(model.numLinks(), Vec6::Zero()),
      composite_inertia(model.numLinks(), Mat6::Zero()),
      link_wrench(model.numLinks(), Vec6::Zero()),
      bias_link_wrench(model.numLinks(), Vec6::Zero()),
      restoring_link_wrench(model.numLinks(), Vec6::Zero()),
      link_accel(model.numLinks(), Vec6::Zero()),
      articulated_inertia(model.numLinks(), Mat6::Zero()),
      articulated_bias(model.numLinks(), Vec6::Zero()),
      articulated_U(model.numJoints(), Vec6::Zero()),
      articulated_D_inv(VecX::Zero(model.numJoints())),
      articulated_u(VecX::Zero(model.numJoints())),
      mass_matrix(MatX::Zero(model.numVelocities(), model.numVelocities())),
      bias_force(VecX::Zero(model.numVelocities())),
      drag_force(VecX::Zero(model.numVelocities())),
      restoring_force(VecX::Zero(model.numVelocities())),
      nonlinear_force(VecX::Zero(model.numVelocities())),
      actuation_matrix(MatX::Zero(model.numVelocities(), model.numInputs())),
      rhs(VecX::Zero(model.numVelocities())),
      mass_cholesky(MatX::Zero(model.numVelocities(), model.numVelocities())),
      config_(Configuration::zero(model)),
      zeta_(VecX::Zero(model.numVelocities())) {}

void DynamicsWorkspace::assignConfiguration(const Configuration& config) {
  config_.p_world_base_m = config.p_world_base_m;
  config_.q_world_base = config.q_world_base;
  config_.joint_angles_rad = config.joint_angles_rad;  // sized alike: no allocation
  config_generation_ = state_generation_ = ++generation_;
}

void DynamicsWorkspace::assignVelocity(const Eigen::Ref<const VecX>& zeta) {
  zeta_ = zeta;
  state_generation_ = ++generation_;
}

}  // namespace aiauv
