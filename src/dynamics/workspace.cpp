#include "aiauv/dynamics/workspace.hpp"

#include <cstring>

namespace aiauv {
namespace {

// Exact comparison of the bits: +0 and -0 differ, a NaN equals itself (the same bits give the
// same stage values, which == on doubles does not promise).
bool sameBits(const double* a, const double* b, Eigen::Index n) {
  return n == 0 || std::memcmp(a, b, static_cast<size_t>(n) * sizeof(double)) == 0;
}

}  // namespace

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

void DynamicsWorkspace::setConfiguration(const Configuration& config) {
  const VecX& q = config.joint_angles_rad;
  if (q.size() == config_.joint_angles_rad.size() &&
      sameBits(config.p_world_base_m.data(), config_.p_world_base_m.data(), 3) &&
      sameBits(config.q_world_base.coeffs().data(), config_.q_world_base.coeffs().data(), 4) &&
      sameBits(q.data(), config_.joint_angles_rad.data(), q.size()))
    return;
  config_.p_world_base_m = config.p_world_base_m;
  config_.q_world_base = config.q_world_base;
  config_.joint_angles_rad = q;  // sized alike: no allocation
  config_generation_ = state_generation_ = ++generation_;
}

void DynamicsWorkspace::setVelocity(const Eigen::Ref<const VecX>& zeta) {
  if (zeta.size() == zeta_.size() && sameBits(zeta.data(), zeta_.data(), zeta.size())) return;
  zeta_ = zeta;
  state_generation_ = ++generation_;
}

void DynamicsWorkspace::markComputed(Stage s) {
  const StageSet required = stagePrerequisites(s);
  bool prerequisites_current = true;
  for (int k = 0; k < kNumStages; ++k) {
    const auto p = static_cast<Stage>(k);
    if (required.contains(p) && !isCurrent(p)) prerequisites_current = false;
  }
  const std::uint64_t input = stageReadsVelocity(s) ? state_generation_ : config_generation_;
  stamp_[static_cast<int>(s)] = prerequisites_current ? input : 0;
  ++count_[static_cast<int>(s)];
}

}  // namespace aiauv
