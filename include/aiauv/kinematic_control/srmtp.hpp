#pragma once
// Singularity-robust multiple task-priority inverse kinematics (paper eq. 7 and eq. 34,
// docs/control.md):
//
//   zeta_r = sum_i N_{A,i-1} J_i^+ (sigma_dot_{i,d} + Lambda_i sigma_tilde_i)
//
// Each J_i is inverted on its own with damped least squares (Chiaverini's variable damping,
// math/damping.hpp: lambda^2 = 0 if sigma_min >= eps, else (1 - (sigma_min/eps)^2) lambda_max^2)
// and then projected;
// N_{A,i-1} = I - J_A^+ J_A projects onto the null space of the stacked Jacobian of the higher
// tasks, with an undamped pseudo-inverse and an explicit relative rank threshold so that it is
// an exact projector. In the "stacked" mode (eq. 7) every task has its own priority and is
// projected by all tasks above it; in the "per_level" mode (eq. 34) several tasks may share a
// priority level and each is projected by the levels above only.
//
// Velocity coordinates. In "centre link" coordinates (the case study's), the SRMTP works on
// zeta_c = [nu_c; q_dot] = T(q) zeta, the twist of a chosen link and the joint rates, so that the
// centre link's pose task has J = [I 0]; zeta_r is mapped back with T^-1. In "model" coordinates
// it works on the model's zeta directly.
//
// Two implementations of the same map: compute() without diagnostics is the hot path (called at
// every right-hand side; no heap allocation once the workspace exists): the task inverses through
// Cholesky (the damping decided by a bound from the factor, the eigenvalues only near the
// threshold), projections through the Cholesky factor of each level's stacked Gram J_A J_A^T
// while it is well conditioned, else through a rank-revealing QR of J_A^T; tasks and stacks
// whose rows select columns (constant unit rows: the centre pose's [I 0], joint tasks) as the
// scatter and the zeroing those forms reduce to, exactly for finite operands. With
// diagnostics it builds the explicit projectors and pseudo-inverses (SVDs, P of eq. 16), which
// the recorder needs at output samples only; the tests check that both give the same zeta_r.
//
// Plan and data (the Pinocchio Model/Data split, as RobotModel and DynamicsWorkspace): Srmtp
// is what the tasks and settings fix, immutable; SrmtpWorkspace holds every evaluation's
// scratch and results. Both paths are const functions of the Srmtp writing into a workspace.
#include <cstdint>
#include <vector>

#include "aiauv/kinematic_control/srmtp_workspace.hpp"
#include "aiauv/kinematic_control/task.hpp"

namespace aiauv {

enum class NullSpaceMode { kStacked, kPerLevel };

struct SrmtpSettings {
  NullSpaceMode null_space = NullSpaceMode::kPerLevel;
  /// Link whose twist replaces the base twist in the SRMTP's coordinates; -1 = the model's
  /// own coordinates.
  int coordinate_link = -1;
  bool feedforward = false;           ///< add sigma_dot_{i,d} (eq. 7); off in eq. 34
  double damping_max = 0.1;           ///< lambda_max (not squared) of the damped least squares
  double singular_threshold = 0.05;   ///< eps: damping starts below this smallest singular value
  double projector_tolerance = 1e-9;  ///< relative singular-value threshold of the projectors
};

struct SrmtpDiagnostics {
  VecX task_sigma_min;  ///< smallest singular value of each J_i
  /// lambda^2 (the damping squared, not lambda) in use for each J_i; recorded as
  /// /kinematics/task_damping (lambda^2).
  VecX task_damping_squared;
  double stacked_sigma_min = 0.0;  ///< of the stacked Jacobian of all tasks
  double p_min_eigenvalue = 0.0;   ///< lambda_min(sym(P)) of eq. 16 (Theorem 1: must be > 0)
};

/// The SRMTP of given tasks and settings: immutable once built (tasks, settings, priority levels
/// and everything fixed by them: the constant Jacobians of constant tasks, which tasks and
/// stacks select columns, which Jacobians are formed directly). Evaluations are const and write
/// only into an SrmtpWorkspace (srmtp_workspace.hpp), so one Srmtp may be shared, by
/// shared_ptr<const Srmtp> say, between controllers and threads, each with its own workspace.
class Srmtp {
 public:
  /// Throws std::invalid_argument for no tasks, a coordinate link out of range, a damping_max
  /// that is negative or not finite, or shared priorities in the stacked mode.
  Srmtp(const RobotModel& model, std::vector<Task> tasks, SrmtpSettings settings);

  const std::vector<Task>& tasks() const { return tasks_; }
  const SrmtpSettings& settings() const { return settings_; }
  int numTasks() const { return static_cast<int>(tasks_.size()); }

  /// zeta_r (model coordinates, dim nv) for the desired values and rates of each task (errors
  /// and Jacobians evaluated at the workspace's kinematics, updateKinematics for config).
  /// work: an SrmtpWorkspace made from this Srmtp or a copy of it (std::invalid_argument
  /// otherwise); it holds the task values and Jacobians afterwards (lastValues, lastJacobians).
  /// errors_out: per-task errors sigma_tilde (may be null; no allocation when its vectors are
  /// sized). Without diagnostics: the allocation-free path; with: the explicit one (above).
  void compute(const RobotModel& model, const DynamicsWorkspace& ws, SrmtpWorkspace& work,
               const Configuration& config, const std::vector<VecX>& desired,
               const std::vector<VecX>& desired_rate, VecX& zeta_r,
               std::vector<VecX>* errors_out = nullptr,
               SrmtpDiagnostics* diagnostics = nullptr) const;

  /// compute() on the hot path together with the exact rate zeta_r_dot = d/dt zeta_r along the
  /// motion: the configuration moving with the model's zeta, desired and desired_rate with the
  /// rates desired_dot and desired_rate_dot (one per task; desired_rate_dot may be empty or hold
  /// empty vectors: zero). Requires updateKinematics and updateVelocities (ws.nu_link, for the
  /// same zeta) on ws. zeta_r is bit-identical to compute()'s. The rate is the analytic
  /// derivative of each step (docs/performance.md, "Exact zeta_r_dot"), reusing its
  /// factorisations: Jacobian rates from the link twists, d/dt (J J^T + lambda^2 I)^-1 through the
  /// same Cholesky factor, the damping's rate through the rate of the smallest eigenvalue of
  /// J J^T, the projectors' rate N_dot = -(N B_dot B^+ + (N B_dot B^+)^T) (B = J_A^T of constant
  /// rank) through the same Gram factor or QR. At the non-smooth points it is the right
  /// derivative (the rate the motion sees next): at the damping threshold, the damping's; a
  /// change of the projectors'
  /// rank has no derivative and gives the rate at the current rank. No allocation, except in
  /// the rank-deficient projector and the undamped singular fallback (as compute()).
  void computeWithRate(const RobotModel& model, const DynamicsWorkspace& ws, SrmtpWorkspace& work,
                       const Configuration& config, const Eigen::Ref<const VecX>& zeta,
                       const std::vector<VecX>& desired, const std::vector<VecX>& desired_rate,
                       const std::vector<VecX>& desired_dot,
                       const std::vector<VecX>& desired_rate_dot, VecX& zeta_r, VecX& zeta_r_dot,
                       std::vector<VecX>* errors_out = nullptr) const;

  /// The diagnostics of the tasks the last compute() or computeWithRate() evaluated into work
  /// (its Jacobians and right-hand sides): compute()'s with diagnostics, without evaluating the
  /// tasks again and without zeta_r. work: as compute()'s.
  void diagnose(const SrmtpWorkspace& work, SrmtpDiagnostics& diagnostics) const;

  /// The coordinate change zeta_c = T zeta (identity in model coordinates). Requires kinematics.
  /// Not used by compute (which applies T^-1 = [[J_b]; [0 I]] without T); for tests and tools.
  void coordinateTransform(const RobotModel& model, const DynamicsWorkspace& ws, MatX& T) const;

 private:
  friend class SrmtpWorkspace;  // sized from the levels below, seeded with the constant J

  /// J_i (SRMTP coordinates), errors and right-hand sides Lambda_i sigma_tilde_i (+ ff); with
  /// with_rate also the Jacobians' rates J_dot_ (the same coordinates).
  void evaluateTasks(SrmtpWorkspace& work, const RobotModel& model, const DynamicsWorkspace& ws,
                     const Configuration& config, const std::vector<VecX>& desired,
                     const std::vector<VecX>& desired_rate, bool with_rate) const;
  /// The rates rhs_dot_ of evaluateTasks' right-hand sides; after evaluateTasks(with_rate),
  /// which forms J_dot_.
  /// A plug-in task's J (and J_dot) in the SRMTP's coordinates from its model-coordinate ones:
  /// J_model T^-1 with T^-1 = [[J_b]; [0 I]] (base_rows_), d/dt adds J_model [[J_b_dot]; [0]].
  void pluginJacobian(SrmtpWorkspace& work, const RobotModel& model, const DynamicsWorkspace& ws,
                      int i, bool with_rate, bool& base_rate_formed) const;
  void evaluateTaskRates(SrmtpWorkspace& work, const DynamicsWorkspace& ws,
                         const Eigen::Ref<const VecX>& zeta, const std::vector<VecX>& desired_rate,
                         const std::vector<VecX>& desired_dot,
                         const std::vector<VecX>& desired_rate_dot) const;
  /// zeta_r; with zeta_r_dot, also its rate (after evaluateTaskRates) but for the coordinate
  /// change's own rate, [J_b_dot zeta_c; 0], which computeWithRate adds.
  void computeFast(SrmtpWorkspace& work, VecX& zeta_r, VecX* zeta_r_dot = nullptr) const;
  /// Task i's damped inverse applied to its rhs into v_ (and with rate, inverseRate).
  void invertTask(SrmtpWorkspace& work, int i, bool rate) const;
  /// d/dt of task i's unprojected v = v_ into v_dot_: through the Cholesky factor when
  /// computeFast used it (regular), else the minimum-norm fallback's.
  void inverseRate(SrmtpWorkspace& work, int i, double s_min, double lambda2, bool regular) const;
  /// Projects v_ as computeFast does (N v, level L's QR) and v_dot_ into d/dt (N v).
  void projectWithRate(SrmtpWorkspace& work, int L, Eigen::Index rank) const;
  /// The same through level L's factored stacked Gram (full rank, well conditioned).
  void projectThroughGramWithRate(SrmtpWorkspace& work, int L) const;
  /// Factors level L's stacked Gram (stacked_T_ filled); false if it is not well enough
  /// conditioned for the normal equations (the QR decides the rank then).
  bool factorLevelGram(SrmtpWorkspace& work, int L) const;
  /// x = T^-1 x_c through its block structure (x_c itself in model coordinates), T^-1's top
  /// rows from work (evaluateTasks).
  void toModelCoordinates(const SrmtpWorkspace& work, const VecX& x_c, VecX& x) const;
  /// The explicit path on work's tasks: the diagnostics, and zeta_r unless it is null.
  void computeExplicit(const SrmtpWorkspace& work, VecX* zeta_r,
                       SrmtpDiagnostics& diagnostics) const;

  /// Unique per construction and shared by copies: a workspace records the id of the Srmtp it
  /// was sized from, and the evaluations refuse another's (whose sizes and constant Jacobians
  /// would not be this one's).
  std::uint64_t id_ = 0;
  std::vector<Task> tasks_;
  SrmtpSettings settings_;
  std::vector<int> level_;  ///< priority level of each task, 0 = highest
  int num_levels_ = 0;
  int nv_ = 0;
  /// J formed directly in the SRMTP's coordinates: a task on the coordinate link (its point
  /// Jacobian there is [X_r 0], constant: direct_point_jacobian_) or a joint task.
  std::vector<char> direct_;
  std::vector<MatX> direct_point_jacobian_;
  MatX zero_6xnv_;  ///< the rate of direct_point_jacobian_
  /// J constant in these coordinates (formed here into constant_jacobian_, J_dot zero): joint
  /// tasks and direct tasks whose rows copy the point Jacobian (the case study's centre pose:
  /// [I 0]). constant_jacobian_[i] is empty for the others.
  std::vector<char> constant_;
  std::vector<MatX> constant_jacobian_;
  /// A constant J whose rows select distinct columns and that these settings leave undamped:
  /// its inverse J^T (J J^T)^-1 rhs = J^T rhs scatters rhs into those columns; else empty.
  std::vector<std::vector<int>> selection_;
  // Per level (level L is projected by the stacked rows of levels 0..L-1).
  std::vector<int> level_rows_above_;   ///< the number of those rows
  std::vector<int> level_single_task_;  ///< the one task above a level (its J is the stack), or -1
  /// Per level: the stack above is constant (B_dot = 0), and, if every row above selects a
  /// distinct column and the Gram path would be taken (G = I), those columns (N v zeroes them).
  std::vector<char> level_constant_;
  std::vector<std::vector<int>> level_selection_;
  int max_rows_ = 0;  ///< max(m, rows above): the size of the bound's scratch
};

/// Damped least-squares right inverse J^T (J J^T + lambda^2 I)^-1 with the variable damping
/// lambda^2 = dampingSquared(sigma_min, threshold, lambda_max) (math/damping.hpp); returns
/// sigma_min(J) through *sigma_min and lambda^2 through *damping_squared (either may be null).
MatX dampedPseudoInverse(const MatX& J, double lambda_max, double threshold, double* sigma_min,
                         double* damping_squared);
/// sigma_min(J), the smallest of its min(rows, cols) singular values (0 for an empty J): from
/// the eigenvalues of the smaller Gram while sigma_min >= 1e-3 sigma_max, else by an SVD.
double smallestSingularValue(const MatX& J);
/// I - J^+ J with an undamped pseudo-inverse, singular values below rel_tol * sigma_max dropped
/// (by an SVD; by J^T (J J^T)^-1 J where J has full row rank and sigma_min >= 0.1 sigma_max).
MatX nullSpaceProjector(const MatX& J, int n, double rel_tol);

}  // namespace aiauv
