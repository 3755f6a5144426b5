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

namespace aiauv {

MatX dampedPseudoInverse(const MatX& J, double damping_max, double threshold, double* sigma_min,
                         double* damping) {
  // sigma_min from the eigenvalues of J J^T (m x m, m <= 6): cheaper than an SVD of J.
  const MatX JJt = J * J.transpose();
  Eigen::SelfAdjointEigenSolver<MatX> eig(JJt, Eigen::EigenvaluesOnly);
  const double s_min = std::sqrt(std::max(0.0, eig.eigenvalues().minCoeff()));
  double lambda2 = 0.0;
  if (s_min < threshold) {
    const double ratio = s_min / threshold;
    lambda2 = (1.0 - ratio * ratio) * damping_max * damping_max;
  }
  if (sigma_min) *sigma_min = s_min;
  if (damping) *damping = lambda2;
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
  const int nv = model.numVelocities();
  for (const Task& t : tasks_) {
    J_.emplace_back(MatX::Zero(t.dimension(), nv));
    sigma_.emplace_back(VecX::Zero(t.dimension()));
    error_.emplace_back(VecX::Zero(t.dimension()));
  }
  scratch6_ = MatX::Zero(6, nv);
  T_ = MatX::Identity(nv, nv);
  T_inv_ = MatX::Identity(nv, nv);
}

void Srmtp::coordinateTransform(const RobotModel& model, const DynamicsWorkspace& ws,
                                MatX& T) const {
  const int nv = model.numVelocities();
  T = MatX::Identity(nv, nv);
  if (settings_.coordinate_link < 0) return;
  MatX Jc(6, nv);
  linkJacobian(model, ws, settings_.coordinate_link, Jc);
  T.topRows(6) = Jc;
}

void Srmtp::compute(const RobotModel& model, const DynamicsWorkspace& ws,
                    const Configuration& config, const std::vector<VecX>& desired,
                    const std::vector<VecX>& desired_rate, VecX& zeta_r,
                    std::vector<VecX>* errors_out, SrmtpDiagnostics* diagnostics) {
  const int nv = model.numVelocities();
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
  coordinateTransform(model, ws, T_);
  T_inv_.setIdentity();
  if (settings_.coordinate_link >= 0) {
    const Mat6 Ad_inv = T_.topLeftCorner<6, 6>().inverse();
    T_inv_.topLeftCorner<6, 6>() = Ad_inv;
    T_inv_.topRightCorner(6, nv - 6) = -Ad_inv * T_.topRightCorner(6, nv - 6);
  }

  std::vector<VecX> rhs(tasks_.size());
  for (int i = 0; i < numTasks(); ++i) {
    const Task& task = tasks_[i];
    task.value(ws, config, sigma_[i]);
    task.error(ws, desired[i], sigma_[i], error_[i]);
    task.jacobian(model, ws, J_[i], scratch6_);
    J_[i] = J_[i] * T_inv_;
    rhs[i] = task.spec().gain.cwiseProduct(error_[i]);
    if (settings_.feedforward && i < static_cast<int>(desired_rate.size()) &&
        desired_rate[i].size() == task.dimension()) {
      // In the rows of J_i (link-frame positions are body velocities, see Task::feedforward).
      VecX ff(task.dimension());
      task.feedforward(ws, desired_rate[i], ff);
      rhs[i] += ff;
    }
  }

  // Level by level: each task's own damped inverse, projected onto the null space of the
  // stacked Jacobian of every higher level.
  VecX zeta_c = VecX::Zero(nv);
  std::vector<MatX> projector_of_level(static_cast<size_t>(num_levels_));
  std::vector<MatX> pinv(tasks_.size());
  if (diagnostics) {
    diagnostics->task_sigma_min.resize(numTasks());
    diagnostics->task_damping.resize(numTasks());
  }
  MatX stacked(0, nv);
  for (int L = 0; L < num_levels_; ++L) {
    projector_of_level[L] = nullSpaceProjector(stacked, nv, settings_.projector_tolerance);
    for (int i = 0; i < numTasks(); ++i) {
      if (level_[i] != L) continue;
      double s_min = 0.0, damping = 0.0;
      pinv[i] = dampedPseudoInverse(J_[i], settings_.damping_max, settings_.singular_threshold,
                                    &s_min, &damping);
      zeta_c += projector_of_level[L] * (pinv[i] * rhs[i]);
      if (diagnostics) {
        diagnostics->task_sigma_min[i] = s_min;
        diagnostics->task_damping[i] = damping;
      }
    }
    for (int i = 0; i < numTasks(); ++i) {
      if (level_[i] != L) continue;
      MatX grown(stacked.rows() + J_[i].rows(), nv);
      grown << stacked, J_[i];
      stacked = std::move(grown);
    }
  }
  zeta_r = T_inv_ * zeta_c;
  if (errors_out) *errors_out = error_;

  if (diagnostics) {
    Eigen::JacobiSVD<MatX> svd(stacked);
    diagnostics->stacked_sigma_min =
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
    diagnostics->p_min_eigenvalue = eig.eigenvalues().minCoeff();
  }
}

}  // namespace aiauv
