#include "aiauv/kinematic_control/srmtp.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "aiauv/dynamics/jacobians.hpp"
#include "aiauv/math/damping.hpp"

namespace aiauv {

MatX dampedPseudoInverse(const MatX& J, double lambda_max, double threshold, double* sigma_min,
                         double* damping_squared) {
  // sigma_min from the eigenvalues of J J^T (m x m, m <= 6): cheaper than an SVD of J.
  const MatX JJt = J * J.transpose();
  Eigen::SelfAdjointEigenSolver<MatX> eig(JJt, Eigen::EigenvaluesOnly);
  const double s_min = std::sqrt(std::max(0.0, eig.eigenvalues().minCoeff()));
  const double lambda2 = dampingSquared(s_min, threshold, lambda_max);
  if (sigma_min) *sigma_min = s_min;
  if (damping_squared) *damping_squared = lambda2;
  const MatX A = JJt + lambda2 * MatX::Identity(J.rows(), J.rows());
  // A is symmetric positive definite unless J loses rank with no damping configured; the
  // complete orthogonal decomposition then still gives the minimum-norm solution.
  Eigen::LDLT<MatX> ldlt(A);
  if (ldlt.info() == Eigen::Success && lambda2 > 0.0)
    return J.transpose() * ldlt.solve(MatX::Identity(J.rows(), J.rows()));
  Eigen::CompleteOrthogonalDecomposition<MatX> cod(A);
  cod.setThreshold(1e-12);
  return J.transpose() * cod.pseudoInverse();
}

MatX nullSpaceProjector(const MatX& J, int n, double rel_tol) {
  MatX N = MatX::Identity(n, n);
  if (J.rows() == 0) return N;
  Eigen::JacobiSVD<MatX> svd(J, Eigen::ComputeFullV);
  const auto& s = svd.singularValues();
  if (s.size() == 0 || s[0] <= 0.0) return N;
  for (Eigen::Index k = 0; k < s.size(); ++k) {
    if (s[k] <= rel_tol * s[0]) break;
    const VecX v = svd.matrixV().col(k);
    N -= v * v.transpose();
  }
  return N;
}

Srmtp::Srmtp(const RobotModel& model, std::vector<Task> tasks, SrmtpSettings settings)
    : tasks_(std::move(tasks)), settings_(settings) {
  if (tasks_.empty()) throw std::invalid_argument("the SRMTP needs at least one task");
  if (!(settings_.damping_max >= 0.0) || !std::isfinite(settings_.damping_max))
    throw std::invalid_argument("SRMTP: damping_max must be finite and >= 0");
  if (settings_.coordinate_link < -1 || settings_.coordinate_link >= model.numLinks())
    throw std::invalid_argument("SRMTP coordinate link out of range");
  // Priority levels: distinct priorities in increasing order.
  std::map<int, std::vector<int>> by_priority;
  for (int i = 0; i < numTasks(); ++i)
    by_priority[tasks_[i].spec().priority].push_back(i);
  level_.assign(tasks_.size(), 0);
  int level = 0;
  for (const auto& [priority, members] : by_priority) {
    if (settings_.null_space == NullSpaceMode::kStacked && members.size() > 1)
      throw std::invalid_argument(
          "tasks '" + tasks_[members[0]].name() + "' and '" + tasks_[members[1]].name() +
          "' share priority " + std::to_string(priority) +
          ": the stacked null-space mode (eq. 7) needs distinct priorities");
    for (int i : members)
      level_[i] = level;
    ++level;
  }
  num_levels_ = level;
  nv_ = model.numVelocities();
  const int nv = nv_;
  for (const Task& t : tasks_) {
    const int m = t.dimension();
    J_.emplace_back(MatX::Zero(m, nv));
    J_model_.emplace_back(MatX::Zero(m, nv));
    JJt_.emplace_back(MatX::Zero(m, m));
    sigma_.emplace_back(VecX::Zero(m));
    error_.emplace_back(VecX::Zero(m));
    rhs_.emplace_back(VecX::Zero(m));
    ff_.emplace_back(VecX::Zero(m));
    y_.emplace_back(VecX::Zero(m));
    // Computed once so that every member is initialised: a vector's reallocation (and a copy
    // of the Srmtp) copies the solvers, and a never-computed one has an indeterminate `info`.
    const MatX identity = MatX::Identity(m, m);
    gram_eigen_.emplace_back(identity, Eigen::EigenvaluesOnly);
    gram_llt_.emplace_back(identity);
  }
  // Level L is projected by the stacked rows of levels 0..L-1.
  int rows_above = 0;
  for (int L = 0; L < num_levels_; ++L) {
    stacked_T_.emplace_back(MatX::Zero(nv, rows_above));
    stacked_qr_.emplace_back(nv, rows_above);
    stacked_qr_.back().setThreshold(settings_.projector_tolerance);
    for (int i = 0; i < numTasks(); ++i)
      if (level_[i] == L) rows_above += tasks_[i].dimension();
  }
  scratch6_ = MatX::Zero(6, nv);
  T_ = MatX::Identity(nv, nv);
  T_inv_ = MatX::Identity(nv, nv);
  zeta_c_ = VecX::Zero(nv);
  v_ = VecX::Zero(nv);
}

void Srmtp::coordinateTransform(const RobotModel& model, const DynamicsWorkspace& ws,
                                MatX& T) const {
  const int nv = model.numVelocities();
  T.resize(nv, nv);  // no-op when sized
  T.setIdentity();
  if (settings_.coordinate_link < 0) return;
  linkJacobian(model, ws, settings_.coordinate_link, T.topRows(6));
}

void Srmtp::evaluateTasks(const RobotModel& model, const DynamicsWorkspace& ws,
                          const Configuration& config, const std::vector<VecX>& desired,
                          const std::vector<VecX>& desired_rate) {
  const int nv = nv_;
  if (static_cast<int>(desired.size()) != numTasks())
    throw std::invalid_argument("SRMTP: one desired value per task");
  for (int i = 0; i < numTasks(); ++i) {
    const Eigen::Index m = tasks_[i].dimension();
    if (desired[i].size() != m)
      throw std::invalid_argument("SRMTP: task '" + tasks_[i].name() + "' has " +
                                  std::to_string(m) + " components, its set-point " +
                                  std::to_string(desired[i].size()));
    // Missing or empty rates are zero rates.
    if (i < static_cast<int>(desired_rate.size()) && desired_rate[i].size() != 0 &&
        desired_rate[i].size() != m)
      throw std::invalid_argument("SRMTP: task '" + tasks_[i].name() + "' has " +
                                  std::to_string(m) + " components, its set-point rate " +
                                  std::to_string(desired_rate[i].size()));
  }

  // zeta_c = T zeta with T = [[J_c]; [0 I]], J_c = [Ad, J_cq]; T^-1 = [[Ad^-1, -Ad^-1 J_cq]; [0
  // I]].
  const bool change = settings_.coordinate_link >= 0;
  if (change) {
    coordinateTransform(model, ws, T_);
    Ad_inv_ = T_.topLeftCorner<6, 6>().inverse();
    T_inv_.topLeftCorner<6, 6>() = Ad_inv_;
    T_inv_.topRightCorner(6, nv - 6).noalias() = -Ad_inv_ * T_.topRightCorner(6, nv - 6);
  }

  for (int i = 0; i < numTasks(); ++i) {
    const Task& task = tasks_[i];
    task.value(ws, config, sigma_[i]);
    task.error(ws, desired[i], sigma_[i], error_[i]);
    if (change) {
      task.jacobian(model, ws, J_model_[i], scratch6_);
      // J T^-1 through the block structure of T^-1 (see above): [J_b Ad^-1, J_q - (J_b Ad^-1)
      // J_cq]. Coefficient-wise (lazy) products: at these sizes Eigen's GEMM path costs more
      // than the arithmetic.
      const Eigen::Index n_joints = nv - 6;
      J_[i].leftCols<6>() = J_model_[i].leftCols<6>().lazyProduct(Ad_inv_);
      J_[i].rightCols(n_joints) = J_model_[i].rightCols(n_joints);
      J_[i].rightCols(n_joints) -= J_[i].leftCols<6>().lazyProduct(T_.topRightCorner(6, n_joints));
    } else {
      task.jacobian(model, ws, J_[i], scratch6_);
    }
    rhs_[i] = task.spec().gain.cwiseProduct(error_[i]);
    if (settings_.feedforward && i < static_cast<int>(desired_rate.size()) &&
        desired_rate[i].size() == task.dimension()) {
      // In the rows of J_i (link-frame positions are body velocities, see Task::feedforward).
      task.feedforward(ws, desired_rate[i], ff_[i]);
      rhs_[i] += ff_[i];
    }
  }
}

void Srmtp::compute(const RobotModel& model, const DynamicsWorkspace& ws,
                    const Configuration& config, const std::vector<VecX>& desired,
                    const std::vector<VecX>& desired_rate, VecX& zeta_r,
                    std::vector<VecX>* errors_out, SrmtpDiagnostics* diagnostics) {
  evaluateTasks(model, ws, config, desired, desired_rate);
  if (diagnostics)
    computeExplicit(zeta_r, *diagnostics);
  else
    computeFast(zeta_r);
  if (errors_out) {
    errors_out->resize(error_.size());
    for (size_t i = 0; i < error_.size(); ++i)
      (*errors_out)[i] = error_[i];
  }
}

namespace {

// v <- (I - Q_r Q_r^T) v = Q (I - E_r) Q^T v for the QR of J_A^T, applying the Householder
// reflectors H_k = I - tau_k u_k u_k^T (u_k = [0; 1; essential_k]) one by one. Written out
// because Eigen's householder application to a vector block allocates a temporary.
void projectOntoNullSpace(const Eigen::ColPivHouseholderQR<MatX>& qr, Eigen::Index rank,
                          VecX& v) {
  const MatX& packed = qr.matrixQR();
  const VecX& tau = qr.hCoeffs();
  const Eigen::Index n = v.size(), reflectors = tau.size();
  const auto reflect = [&](Eigen::Index k) {
    const Eigen::Index tail = n - k - 1;
    const auto essential = packed.col(k).tail(tail);
    const double w = tau[k] * (v[k] + essential.dot(v.tail(tail)));
    v[k] -= w;
    v.tail(tail) -= w * essential;
  };
  for (Eigen::Index k = 0; k < reflectors; ++k)  // Q^T v = H_{m-1} ... H_0 v
    reflect(k);
  v.head(rank).setZero();
  for (Eigen::Index k = reflectors - 1; k >= 0; --k)  // Q w = H_0 ... H_{m-1} w
    reflect(k);
}

// lambda_min of a symmetric positive semi-definite Gram matrix: closed forms for the 1x1 and 2x2
// Grams of one- and two-component tasks (the case study's end tasks), the eigen-solver beyond.
double smallestEigenvalue(const MatX& gram, Eigen::SelfAdjointEigenSolver<MatX>& eig) {
  if (gram.rows() == 1) return gram(0, 0);
  if (gram.rows() == 2) {
    const double mean = 0.5 * (gram(0, 0) + gram(1, 1)), half_diff = 0.5 * (gram(0, 0) - gram(1, 1));
    return mean - std::hypot(half_diff, gram(1, 0));
  }
  eig.compute(gram, Eigen::EigenvaluesOnly);
  return eig.eigenvalues().minCoeff();
}

}  // namespace

void Srmtp::computeFast(VecX& zeta_r) {
  // Level by level: each task's own damped inverse J^T (J J^T + lambda^2 I)^-1 rhs, projected
  // onto the null space of the stacked Jacobian J_A of every higher level: N v = v - Q_r Q_r^T v
  // with J_A^T = Q R P^T (column-pivoted QR, rank r by the relative tolerance); applied as
  // Q (I - E_r) Q^T v so that Q is never formed.
  zeta_c_.setZero();
  for (int L = 0; L < num_levels_; ++L) {
    MatX& AT = stacked_T_[static_cast<size_t>(L)];
    Eigen::ColPivHouseholderQR<MatX>& qr = stacked_qr_[static_cast<size_t>(L)];
    Eigen::Index rank = 0;
    if (L > 0) {
      int row = 0;
      for (int i = 0; i < numTasks(); ++i) {
        if (level_[i] >= L) continue;
        AT.middleCols(row, tasks_[i].dimension()) = J_[i].transpose();
        row += tasks_[i].dimension();
      }
      qr.compute(AT);
      // Eigen's rank() counts |R_kk| > threshold * max |R_kk|; all zero rows give rank 0.
      rank = qr.maxPivot() > 0.0 ? qr.rank() : 0;
    }
    for (int i = 0; i < numTasks(); ++i) {
      if (level_[i] != L) continue;
      const MatX& J = J_[i];
      MatX& JJt = JJt_[i];
      JJt.noalias() = J * J.transpose();
      const double s_min = std::sqrt(std::max(0.0, smallestEigenvalue(JJt, gram_eigen_[i])));
      const double lambda2 =
          dampingSquared(s_min, settings_.singular_threshold, settings_.damping_max);
      JJt.diagonal().array() += lambda2;
      auto& llt = gram_llt_[i];
      // Undamped below the threshold (damping_max = 0) J J^T may be numerically singular with
      // tiny positive pivots: Cholesky would "succeed" with a meaningless inverse, so that case
      // takes the minimum-norm fallback, as the explicit path does.
      const bool regular = lambda2 > 0.0 || s_min >= settings_.singular_threshold;
      if (regular) llt.compute(JJt);
      if (regular && llt.info() == Eigen::Success) {
        y_[i] = rhs_[i];
        llt.solveInPlace(y_[i]);
        v_.noalias() = J.transpose() * y_[i];
      } else {
        // Singular without damping (damping_max = 0): the minimum-norm solution (allocates;
        // only for that configuration).
        v_.noalias() = dampedPseudoInverse(J, settings_.damping_max, settings_.singular_threshold,
                                           nullptr, nullptr) *
                       rhs_[i];
      }
      if (rank > 0) projectOntoNullSpace(qr, rank, v_);
      zeta_c_ += v_;
    }
  }
  zeta_r.resize(nv_);
  if (settings_.coordinate_link >= 0)
    zeta_r.noalias() = T_inv_ * zeta_c_;
  else
    zeta_r = zeta_c_;
}

void Srmtp::computeExplicit(VecX& zeta_r, SrmtpDiagnostics& diagnostics) const {
  const int nv = nv_;
  VecX zeta_c = VecX::Zero(nv);
  std::vector<MatX> projector_of_level(static_cast<size_t>(num_levels_));
  std::vector<MatX> pinv(tasks_.size());
  diagnostics.task_sigma_min.resize(numTasks());
  diagnostics.task_damping_squared.resize(numTasks());
  MatX stacked(0, nv);
  for (int L = 0; L < num_levels_; ++L) {
    projector_of_level[L] = nullSpaceProjector(stacked, nv, settings_.projector_tolerance);
    for (int i = 0; i < numTasks(); ++i) {
      if (level_[i] != L) continue;
      double s_min = 0.0, lambda2 = 0.0;
      pinv[i] = dampedPseudoInverse(J_[i], settings_.damping_max, settings_.singular_threshold,
                                    &s_min, &lambda2);
      zeta_c += projector_of_level[L] * (pinv[i] * rhs_[i]);
      diagnostics.task_sigma_min[i] = s_min;
      diagnostics.task_damping_squared[i] = lambda2;
    }
    for (int i = 0; i < numTasks(); ++i) {
      if (level_[i] != L) continue;
      MatX grown(stacked.rows() + J_[i].rows(), nv);
      grown << stacked, J_[i];
      stacked = std::move(grown);
    }
  }
  zeta_r = T_inv_ * zeta_c;

  Eigen::JacobiSVD<MatX> svd(stacked);
  diagnostics.stacked_sigma_min =
      svd.singularValues().size() ? svd.singularValues().minCoeff() : 0.0;
  // P of eq. (16) from its definition J zeta_r = P sigma_tilde (feed-forward aside): block
  // (i, j) = J_i N_j J_j^+ Lambda_j with N_j the projector applied to task j. Blocks of a
  // lower-priority j in a higher row i vanish (J_i N_j = 0), which gives eq. 16's triangle.
  std::vector<int> offset(tasks_.size());
  int m = 0;
  for (int i = 0; i < numTasks(); ++i) {
    offset[i] = m;
    m += tasks_[i].dimension();
  }
  MatX P(m, m);
  for (int i = 0; i < numTasks(); ++i)
    for (int j = 0; j < numTasks(); ++j)
      P.block(offset[i], offset[j], tasks_[i].dimension(), tasks_[j].dimension()) =
          J_[i] * projector_of_level[level_[j]] * pinv[j] * tasks_[j].spec().gain.asDiagonal();
  const MatX S = 0.5 * (P + P.transpose());
  Eigen::SelfAdjointEigenSolver<MatX> eig(S, Eigen::EigenvaluesOnly);
  diagnostics.p_min_eigenvalue = eig.eigenvalues().minCoeff();
}

}  // namespace aiauv
