#pragma once
// Thruster allocation of eq. (32) (docs/control.md): the commanded generalized force
// tau = [tau_b (6); tau_q (n)] becomes actuator inputs u = [f (k thrusts); u_q (n torques)] with
//
//   f   = T+ tau_b,   T+ = T^T (T T^T + lambda^2 I_6)^-1   (damped inverse, LDL^T of the 6x6)
//   u_q = tau_q - T_q f
//
// for B(q) = [T 0; T_q I] (ws.actuation_matrix, see thruster_map.hpp), then |f_k| is saturated
// at each thruster's max_thrust_n and |u_q,j| at each joint's torque_limit_nm where it is > 0
// (saturateInputs, saturation.hpp). u_q uses the unsaturated f (eq. 32 as written); the gap this
// leaves is in tau_applied. lambda^2 is q of T^T (T T^T + Q)^-1 with Q = q I_6: the option
// `damping` is that damping *squared*, unlike the SRMTP's damping_max (lambda itself).
//
// "Ideal" actuation (the paper's Fig. 6: tau applied directly, no allocation, no saturation) is
// not handled here: the caller skips the allocator and sets ActuatorCommand::ideal with the
// commanded tau (sim/control_system.hpp).
#include "aiauv/dynamics/workspace.hpp"
#include "aiauv/math/types.hpp"
#include "aiauv/model/robot_model.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace aiauv {

enum class AllocationDamping {
  /// lambda^2 fixed at AllocationOptions::damping_squared (default 0.02). Note that lambda^2 = 0
  /// is allowed but then T must have full rank.
  kConstant,
  /// The variable damping of math/damping.hpp (Nakamura-Hanafusa / Chiaverini 1997) with
  /// lambda_max^2 = damping_squared: lambda^2 = damping * (1 - (sigma_min / singular_threshold)^2)
  /// while sigma_min < singular_threshold and 0 above it, sigma_min the smallest singular value
  /// of T. A feasible command with a well-conditioned T is then met exactly; lambda^2 grows
  /// continuously to `damping_squared` as T loses rank.
  kVariable,
};

struct AllocationOptions {
  AllocationDamping mode = AllocationDamping::kConstant;
  /// lambda^2 (the damping squared, q of Q = q I_6) of the constant mode; lambda_max^2 of the
  /// variable mode. >= 0.
  double damping_squared = 0.02;
  /// sigma_min below which the variable mode starts damping (units of T: N/N and Nm/N). > 0.
  double singular_threshold = 0.05;
};

struct AllocationResult {
  VecX u_command;       ///< [f; u_q] before saturation (dim k + n)
  VecX u;               ///< [f; u_q] after saturation
  VecX tau_achievable;  ///< B u_command (dim nv): what allocation can produce without limits
  VecX tau_applied;     ///< B u: what the actuators produce
  double damping_squared = 0.0;  ///< lambda^2 used for this call
  /// Smallest singular value of T; computed in the variable mode only (NaN otherwise).
  double min_singular_value = 0.0;

  void resize(int nv, int nu) {
    u_command = VecX::Zero(nu);
    u = VecX::Zero(nu);
    tau_achievable = VecX::Zero(nv);
    tau_applied = VecX::Zero(nv);
  }
};

/// Feasibility of a body wrench, independent of the allocation's damping: thrust_required =
/// T+ tau_b with the exact (undamped, minimum-norm least-squares) pseudo-inverse of T, the
/// top-left 6 x k block of ws.actuation_matrix (computeActuationMatrix first). Returns
/// sigma_min(T), the smallest of its 6 singular values (0 if k < 6). Uses an SVD and
/// allocates: for diagnostics at output samples, not the right-hand side.
double requiredThrusts(const DynamicsWorkspace& ws, int num_thrusters,
                       const Eigen::Ref<const Vec6>& tau_b, VecX& thrust_required);

/// Holds preallocated scratch: allocate() does not touch the heap after construction (given an
/// out of the right size, see makeResult()).
class ThrusterAllocator {
 public:
  /// Throws std::invalid_argument for negative damping or a non-positive threshold.
  explicit ThrusterAllocator(const RobotModel& model, AllocationOptions options = {});

  const AllocationOptions& options() const { return options_; }

  /// A result sized for the model.
  AllocationResult makeResult() const;

  /// tau: dim nv. Requires computeActuationMatrix(model, ws) at the current configuration.
  /// out is resized if needed (no allocation when it already has the model's sizes).
  void allocate(const RobotModel& model, const DynamicsWorkspace& ws,
                const Eigen::Ref<const VecX>& tau, AllocationResult& out);
  /// The part of allocate() a controller needs: out.u_command, damping_squared and
  /// min_singular_value only (u, tau_achievable and tau_applied are left as they are; the
  /// plant saturates and applies u itself). The same numbers as allocate().
  void allocateCommand(const DynamicsWorkspace& ws, const Eigen::Ref<const VecX>& tau,
                       AllocationResult& out);

 private:
  AllocationOptions options_;
  int nv_ = 6, nt_ = 0, nj_ = 0;
  Mat6 gram_;         // T T^T + q I (lower triangle)
  Mat6 gram_factor_;  // its LDL^T factor
  Vec6 y_;     // (T T^T + q I)^-1 tau_b
  Eigen::LDLT<Mat6> ldlt_;
  Eigen::SelfAdjointEigenSolver<Mat6> eig_;
};

}  // namespace aiauv
