#pragma once
// The SRMTP's mutable data (the Pinocchio Model/Data split, as DynamicsWorkspace is to
// RobotModel): everything one evaluation of an Srmtp writes, sized once from the Srmtp, so that
// the Srmtp itself stays immutable and one instance may serve several workspaces, controllers
// and threads. One workspace per concurrent user; it serves the Srmtp it was sized from and that
// Srmtp's copies (they share an id; any other Srmtp refuses it with std::invalid_argument). Only
// the Srmtp's evaluations read or write its contents.
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <cstdint>
#include <vector>

#include "aiauv/math/types.hpp"

namespace aiauv {

class Srmtp;

class SrmtpWorkspace {
 public:
  /// Sized for srmtp's tasks and levels; the constant task Jacobians (and what the selection
  /// tasks' inverses would leave) are copied in from it once here.
  explicit SrmtpWorkspace(const Srmtp& srmtp);

  /// The task Jacobians in SRMTP coordinates from the last evaluation with this workspace.
  const std::vector<MatX>& lastJacobians() const { return J_; }
  /// The task values sigma_i from the last evaluation with this workspace.
  const std::vector<VecX>& lastValues() const { return sigma_; }

 private:
  friend class Srmtp;  // the only reader and writer of the scratch below

  std::uint64_t srmtp_id_ = 0;  ///< Srmtp::id_ of the Srmtp this workspace was sized from

  /// The level factor in use for level l this evaluation: its single task's Gram factor or its
  /// own stacked Gram's.
  const MatX& levelFactor(size_t l) const {
    return level_factor_task_[l] >= 0 ? gram_factor_[static_cast<size_t>(level_factor_task_[l])]
                                      : level_gram_[l];
  }

  // Per task.
  std::vector<MatX> J_, JJt_;  ///< J_ of constant tasks as the Srmtp formed it, never rewritten
  std::vector<VecX> sigma_, error_, rhs_, ff_, y_;
  std::vector<Eigen::SelfAdjointEigenSolver<MatX>> gram_eigen_;  ///< m >= 3, near eps only
  std::vector<MatX> gram_factor_;               ///< Cholesky factor (lower) of J J^T + lambda^2 I
  std::vector<char> task_undamped_factor_;      ///< gram_factor_ is of J J^T itself (no damping)
  std::vector<double> task_inverse_frobenius_;  ///< ||gram_factor_^-1||_F^2, -1 if not formed
  // Per level: the transposed stacked Jacobian of every higher level, the Cholesky factor of
  // its Gram and, when that is ill conditioned, its QR.
  std::vector<MatX> stacked_T_, level_gram_;
  std::vector<int> level_factor_task_;  ///< this evaluation: that task's factor projects, or -1
  std::vector<VecX> level_z_;
  std::vector<Eigen::ColPivHouseholderQR<MatX>> stacked_qr_;
  MatX scratch6_;
  MatX base_rows_;      ///< T^-1's top rows: the base link's Jacobian with respect to zeta_c
  VecX bound_scratch_;  ///< inverseFrobeniusSquared's, max(m, rows above)
  VecX zeta_c_, v_;
  // Of the rate (computeWithRate).
  std::vector<MatX> J_dot_, gram_dot_;
  std::vector<VecX> error_dot_, rhs_dot_, ff_dot_, y_dot_;
  std::vector<Eigen::SelfAdjointEigenSolver<MatX>> gram_eigenvectors_;  ///< m >= 3, damped only
  std::vector<MatX> stacked_T_dot_;  ///< per level: B_dot = d/dt J_A^T
  std::vector<VecX> level_rows_;     ///< per level: scratch, one entry per stacked row
  MatX scratch6_dot_;
  /// Plug-in tasks with a coordinate link: their J and J_dot in model coordinates (m x nv;
  /// empty for the other tasks), and the rate of base_rows_.
  std::vector<MatX> plugin_J_model_, plugin_J_model_dot_;
  MatX base_rows_dot_;
  VecX zeta_c_dot_, v_dot_, u_, w_;
};

}  // namespace aiauv
