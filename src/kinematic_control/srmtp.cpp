#include "aiauv/kinematic_control/srmtp.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "aiauv/dynamics/jacobian_rates.hpp"
#include "aiauv/dynamics/jacobians.hpp"
#include "aiauv/math/damping.hpp"
#include "aiauv/math/dense_cholesky.hpp"
#include "aiauv/math/spatial.hpp"
#include "kinematic_control/small_gram.hpp"

namespace aiauv {
namespace {

// Largest bound on cond(A A^T) (trace / lambda_min bound, below) for which a level is projected
// through its Gram. The normal equations lose up to cond(A)^2 eps where the QR loses cond(A)
// eps: this keeps the difference to ~30 eps (the case study's [I 0] has the bound 36, cond 1),
// and far inside the QR's own full-rank test |R_kk| > tol |R_11| (cond(A) < 1 / tol).
double maxGramCondition(double projector_tolerance) {
  const double qr_limit = 0.1 / projector_tolerance;
  return std::min(1e3, qr_limit * qr_limit);
}

// sigma_min as computeFast finds it for a Gram J J^T = I of m rows (a selection): the closed
// forms (1) for one and two rows; beyond, the bound 1 / ||L^-1||_F^2 = 1 / m of the factor L = I
// where it clears eps^2, else the eigenvalues (1).
double selectionSigmaMin(int m, double eps) {
  if (m <= 2) return 1.0;
  const double inverse_frobenius = m;
  if (inverse_frobenius * eps * eps < 1.0 && 1.0 / std::sqrt(inverse_frobenius) > eps)
    return 1.0 / std::sqrt(inverse_frobenius);
  return 1.0;
}

}  // namespace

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
  // complete orthogonal decomposition then still gives the minimum-norm solution. Undamped, A
  // is inverted by LDL^T too while its condition number stays below 1e6 (the COD would invert
  // every eigenvalue above its 1e-12 threshold alike, at several times the cost).
  const bool conditioned = s_min * s_min >= 1e-6 * eig.eigenvalues().maxCoeff();
  Eigen::LDLT<MatX> ldlt(A);
  if (ldlt.info() == Eigen::Success && (lambda2 > 0.0 || conditioned))
    return J.transpose() * ldlt.solve(MatX::Identity(J.rows(), J.rows()));
  Eigen::CompleteOrthogonalDecomposition<MatX> cod(A);
  cod.setThreshold(1e-12);
  return J.transpose() * cod.pseudoInverse();
}

double smallestSingularValue(const MatX& J) {
  if (J.size() == 0) return 0.0;
  // From the eigenvalues of the smaller Gram, a fraction of the SVD's cost, while
  // sigma_min >= 1e-3 sigma_max: its rounding, eps sigma_max^2 / sigma_min, then stays below
  // 1e-10 sigma_min. Closer to rank loss the SVD.
  const MatX G = J.rows() <= J.cols() ? MatX(J * J.transpose()) : MatX(J.transpose() * J);
  Eigen::SelfAdjointEigenSolver<MatX> eig(G, Eigen::EigenvaluesOnly);
  const double g_min = eig.eigenvalues().minCoeff(), g_max = eig.eigenvalues().maxCoeff();
  if (g_max > 0.0 && g_min >= 1e-6 * g_max) return std::sqrt(g_min);
  Eigen::JacobiSVD<MatX> svd(J);
  return svd.singularValues().minCoeff();
}

MatX nullSpaceProjector(const MatX& J, int n, double rel_tol) {
  MatX N = MatX::Identity(n, n);
  if (J.rows() == 0) return N;
  if (J.rows() < n && rel_tol < 0.1) {
    // Full row rank with sigma_min >= 0.1 sigma_max (far above rel_tol): I - J^T (J J^T)^-1 J,
    // the same projector to a few eps at a fraction of the SVD's cost.
    const MatX G = J * J.transpose();
    Eigen::SelfAdjointEigenSolver<MatX> eig(G, Eigen::EigenvaluesOnly);
    if (eig.eigenvalues().minCoeff() >= 1e-2 * eig.eigenvalues().maxCoeff() &&
        eig.eigenvalues().maxCoeff() > 0.0) {
      N.noalias() -= J.transpose() * G.llt().solve(J);
      return N;
    }
  }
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

namespace {
std::uint64_t nextSrmtpId() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

Srmtp::Srmtp(const RobotModel& model, std::vector<Task> tasks, SrmtpSettings settings)
    : id_(nextSrmtpId()), tasks_(std::move(tasks)), settings_(settings) {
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
  // Tasks whose Jacobian in centre-link coordinates is known in closed form.
  int max_rows = 0;
  for (const Task& t : tasks_) {
    const bool joint = t.spec().type == TaskType::kJointConfiguration;
    const bool on_link = !joint && t.spec().link == settings_.coordinate_link;
    direct_.push_back(settings_.coordinate_link >= 0 && (joint || on_link) ? 1 : 0);
    // nu_point = [v + omega x r; omega] = [[I, -[r]x]; [0, I]] nu_link, in the link's axes.
    MatX X = MatX::Zero(6, nv);
    X.leftCols<6>().setIdentity();
    X.block<3, 3>(0, 3) = -skew(t.spec().point_m);
    direct_point_jacobian_.push_back(X);
    max_rows = std::max(max_rows, t.dimension());
  }
  zero_6xnv_ = MatX::Zero(6, nv);
  // Constant Jacobians, formed once (identity poses: the rows they copy read no pose).
  const DynamicsWorkspace identity_ws(model);
  for (int i = 0; i < numTasks(); ++i) {
    const Task& t = tasks_[i];
    const bool joint = t.spec().type == TaskType::kJointConfiguration;
    constant_.push_back((joint || direct_[i]) && t.rowsCopyPointJacobian() ? 1 : 0);
    constant_jacobian_.emplace_back();
    selection_.emplace_back();
    if (!constant_[i]) continue;
    MatX& J = constant_jacobian_[i];
    J = MatX::Zero(t.dimension(), nv);
    t.jacobianFromPointJacobian(identity_ws, direct_point_jacobian_[i], J);
    std::vector<int> columns = srmtp_detail::selectedColumns(J);
    const double s_min = selectionSigmaMin(t.dimension(), settings_.singular_threshold);
    if (columns.empty() || !(s_min >= settings_.singular_threshold) ||
        dampingSquared(s_min, settings_.singular_threshold, settings_.damping_max) != 0.0)
      continue;
    selection_[i] = std::move(columns);  // SrmtpWorkspace starts it as factored undamped, G = I
  }
  // Level L is projected by the stacked rows of levels 0..L-1.
  int rows_above = 0;
  for (int L = 0; L < num_levels_; ++L) {
    max_rows = std::max(max_rows, rows_above);
    level_rows_above_.push_back(rows_above);
    // The one task above level L, if the stack is a single task (level 1 under a lone task):
    // its own undamped Gram factor then projects.
    int single = -1;
    for (int i = 0; i < numTasks(); ++i)
      if (level_[i] < L) single = single == -1 && tasks_[i].dimension() == rows_above ? i : -2;
    level_single_task_.push_back(single >= 0 ? single : -1);
    // Rows selecting distinct columns: G = I, and factorLevelGram's bound is rows^2.
    bool constant = true, selection = rows_above > 0 &&
        static_cast<double>(rows_above) * rows_above <= maxGramCondition(settings_.projector_tolerance);
    std::vector<int> columns;
    for (int i = 0; i < numTasks(); ++i) {
      if (level_[i] >= L) continue;
      constant = constant && constant_[i];
      selection = selection && !selection_[i].empty();
      if (selection) columns.insert(columns.end(), selection_[i].begin(), selection_[i].end());
    }
    std::vector<int> sorted = columns;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) selection = false;
    level_constant_.push_back(constant ? 1 : 0);
    level_selection_.push_back(selection ? columns : std::vector<int>{});
    for (int i = 0; i < numTasks(); ++i)
      if (level_[i] == L) rows_above += tasks_[i].dimension();
  }
  max_rows_ = max_rows;
}

SrmtpWorkspace::SrmtpWorkspace(const Srmtp& srmtp) : srmtp_id_(srmtp.id_) {
  const int nv = srmtp.nv_;
  for (int i = 0; i < srmtp.numTasks(); ++i) {
    const size_t k = static_cast<size_t>(i);
    const int m = srmtp.tasks_[k].dimension();
    J_.emplace_back(srmtp.constant_[k] ? srmtp.constant_jacobian_[k] : MatX::Zero(m, nv));
    JJt_.emplace_back(MatX::Zero(m, m));
    sigma_.emplace_back(VecX::Zero(m));
    error_.emplace_back(VecX::Zero(m));
    rhs_.emplace_back(VecX::Zero(m));
    ff_.emplace_back(VecX::Zero(m));
    y_.emplace_back(VecX::Zero(m));
    // Computed once so that every member is initialised: a vector's reallocation (and a copy
    // of the workspace) copies the solvers, and a never-computed one has an indeterminate `info`.
    const MatX identity = MatX::Identity(m, m);
    gram_eigen_.emplace_back(identity, Eigen::EigenvaluesOnly);
    gram_factor_.emplace_back(identity);
    task_undamped_factor_.push_back(0);
    task_inverse_frobenius_.push_back(-1.0);
    if (!srmtp.selection_[k].empty()) {
      // Never inverted (scattered instead): what computeFast's general path would leave, the
      // Gram J J^T = I factored undamped, for factorLevelGram's single-task stack.
      JJt_[k].setIdentity();
      task_undamped_factor_[k] = 1;
      task_inverse_frobenius_[k] = m >= 3 ? m : -1.0;
    }
    J_dot_.emplace_back(MatX::Zero(m, nv));
    const bool plugin_change = srmtp.tasks_[k].plugin() && srmtp.settings_.coordinate_link >= 0;
    plugin_J_model_.emplace_back(plugin_change ? MatX::Zero(m, nv) : MatX());
    plugin_J_model_dot_.emplace_back(plugin_change ? MatX::Zero(m, nv) : MatX());
    gram_dot_.emplace_back(MatX::Zero(m, m));
    error_dot_.emplace_back(VecX::Zero(m));
    rhs_dot_.emplace_back(VecX::Zero(m));
    ff_dot_.emplace_back(VecX::Zero(m));
    y_dot_.emplace_back(VecX::Zero(m));
    gram_eigenvectors_.emplace_back(identity, Eigen::ComputeEigenvectors);
  }
  for (const int rows_above : srmtp.level_rows_above_) {
    stacked_T_.emplace_back(MatX::Zero(nv, rows_above));
    level_gram_.emplace_back(MatX::Identity(rows_above, rows_above));
    level_factor_task_.push_back(-1);
    level_z_.emplace_back(VecX::Zero(rows_above));
    stacked_qr_.emplace_back(nv, rows_above);
    stacked_qr_.back().setThreshold(srmtp.settings_.projector_tolerance);
    stacked_T_dot_.emplace_back(MatX::Zero(nv, rows_above));
    level_rows_.emplace_back(VecX::Zero(rows_above));
  }
  scratch6_ = MatX::Zero(6, nv);
  base_rows_ = MatX::Zero(6, nv);
  base_rows_.leftCols<6>().setIdentity();
  bound_scratch_ = VecX::Zero(srmtp.max_rows_);
  zeta_c_ = VecX::Zero(nv);
  v_ = VecX::Zero(nv);
  scratch6_dot_ = MatX::Zero(6, nv);
  base_rows_dot_ = MatX::Zero(6, nv);
  zeta_c_dot_ = v_dot_ = u_ = w_ = VecX::Zero(nv);
}

void Srmtp::coordinateTransform(const RobotModel& model, const DynamicsWorkspace& ws,
                                MatX& T) const {
  const int nv = model.numVelocities();
  T.resize(nv, nv);  // no-op when sized
  T.setIdentity();
  if (settings_.coordinate_link < 0) return;
  linkJacobian(model, ws, settings_.coordinate_link, T.topRows(6));
}

void Srmtp::evaluateTasks(SrmtpWorkspace& work, const RobotModel& model,
                          const DynamicsWorkspace& ws, const Configuration& config,
                          const std::vector<VecX>& desired, const std::vector<VecX>& desired_rate,
                          bool with_rate) const {
  if (work.srmtp_id_ != id_)
    throw std::invalid_argument("SRMTP: the workspace was made for another Srmtp");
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

  // zeta_c = T zeta with T = [[J_c]; [0 I]]: T^-1 = [[J_b]; [0 I]] with J_b the base link's
  // twist in terms of zeta_c, its Jacobian in the tree re-rooted at the coordinate link (only
  // the joints between the two links; neither T nor an inverse is formed).
  const bool change = settings_.coordinate_link >= 0;
  if (change)
    pointJacobianFromLink(model, ws, settings_.coordinate_link, model.baseLink(), Vec3::Zero(),
                          work.base_rows_);

  bool base_rate_formed = false;
  for (int i = 0; i < numTasks(); ++i) {
    const Task& task = tasks_[i];
    task.value(ws, config, work.sigma_[i]);
    task.error(ws, desired[i], work.sigma_[i], work.error_[i]);
    if (constant_[i]) {
      // J_ formed at the workspace's construction, J_dot_ zero.
    } else if (task.plugin()) {
      pluginJacobian(work, model, ws, i, with_rate, base_rate_formed);
    } else if (direct_[i]) {
      // J_model T^-1 in closed form: the coordinate link's own point Jacobian is [X_r 0] in
      // these coordinates (constant), a joint task's rows are unchanged.
      if (with_rate)
        task.jacobianWithRateFromPointJacobian(ws, direct_point_jacobian_[i], zero_6xnv_,
                                               work.J_[i], work.J_dot_[i]);
      else
        task.jacobianFromPointJacobian(ws, direct_point_jacobian_[i], work.J_[i]);
    } else if (change) {
      // J_model T^-1 from the tree re-rooted at the coordinate link (its rate likewise): no
      // products with T^-1, and only the joints between the two links.
      const int root = settings_.coordinate_link;
      if (with_rate)
        task.jacobianWithRateFromLink(model, ws, root, work.J_[i], work.J_dot_[i], work.scratch6_,
                                      work.scratch6_dot_);
      else
        task.jacobianFromLink(model, ws, root, work.J_[i], work.scratch6_);
    } else if (with_rate) {
      task.jacobianWithRate(model, ws, work.J_[i], work.J_dot_[i], work.scratch6_,
                            work.scratch6_dot_);
    } else {
      task.jacobian(model, ws, work.J_[i], work.scratch6_);
    }
    work.rhs_[i] = task.spec().gain.cwiseProduct(work.error_[i]);
    if (settings_.feedforward && i < static_cast<int>(desired_rate.size()) &&
        desired_rate[i].size() == task.dimension()) {
      // In the rows of J_i (link-frame positions are body velocities, see Task::feedforward).
      task.feedforward(ws, desired_rate[i], work.ff_[i]);
      work.rhs_[i] += work.ff_[i];
    }
  }
}

void Srmtp::pluginJacobian(SrmtpWorkspace& work, const RobotModel& model,
                           const DynamicsWorkspace& ws, int i, bool with_rate,
                           bool& base_rate_formed) const {
  const Task& task = tasks_[i];
  MatX& J = work.J_[i];
  if (settings_.coordinate_link < 0) {  // model coordinates: the plug-in's J as it is
    if (with_rate)
      task.jacobianWithRate(model, ws, J, work.J_dot_[i], work.scratch6_, work.scratch6_dot_);
    else
      task.jacobian(model, ws, J, work.scratch6_);
    return;
  }
  MatX& J_model = work.plugin_J_model_[i];
  MatX& J_model_dot = work.plugin_J_model_dot_[i];
  if (with_rate)
    task.jacobianWithRate(model, ws, J_model, J_model_dot, work.scratch6_, work.scratch6_dot_);
  else
    task.jacobian(model, ws, J_model, work.scratch6_);
  const Eigen::Index n = nv_ - 6;
  J.noalias() = J_model.leftCols<6>() * work.base_rows_;
  J.rightCols(n) += J_model.rightCols(n);
  if (!with_rate) return;
  if (!base_rate_formed) {
    pointJacobianFromLinkRate(model, ws, settings_.coordinate_link, model.baseLink(),
                              Vec3::Zero(), work.base_rows_dot_);
    base_rate_formed = true;
  }
  MatX& J_dot = work.J_dot_[i];
  J_dot.noalias() = J_model_dot.leftCols<6>() * work.base_rows_;
  J_dot.noalias() += J_model.leftCols<6>() * work.base_rows_dot_;
  J_dot.rightCols(n) += J_model_dot.rightCols(n);
}

void Srmtp::compute(const RobotModel& model, const DynamicsWorkspace& ws, SrmtpWorkspace& work,
                    const Configuration& config, const std::vector<VecX>& desired,
                    const std::vector<VecX>& desired_rate, VecX& zeta_r,
                    std::vector<VecX>* errors_out, SrmtpDiagnostics* diagnostics) const {
  evaluateTasks(work, model, ws, config, desired, desired_rate, false);
  if (diagnostics)
    computeExplicit(work, &zeta_r, *diagnostics);
  else
    computeFast(work, zeta_r);
  if (errors_out) {
    errors_out->resize(work.error_.size());
    for (size_t i = 0; i < work.error_.size(); ++i)
      (*errors_out)[i] = work.error_[i];
  }
}

void Srmtp::computeWithRate(const RobotModel& model, const DynamicsWorkspace& ws,
                            SrmtpWorkspace& work, const Configuration& config,
                            const Eigen::Ref<const VecX>& zeta, const std::vector<VecX>& desired,
                            const std::vector<VecX>& desired_rate,
                            const std::vector<VecX>& desired_dot,
                            const std::vector<VecX>& desired_rate_dot, VecX& zeta_r,
                            VecX& zeta_r_dot, std::vector<VecX>* errors_out) const {
  if (zeta.size() != nv_) throw std::invalid_argument("SRMTP: zeta of the wrong size");
  if (static_cast<int>(desired_dot.size()) != numTasks())
    throw std::invalid_argument("SRMTP: one desired rate per task");
  for (int i = 0; i < numTasks(); ++i)
    if (desired_dot[i].size() != tasks_[i].dimension())
      throw std::invalid_argument("SRMTP: task '" + tasks_[i].name() +
                                  "': d/dt of its set-point has the wrong size");
  evaluateTasks(work, model, ws, config, desired, desired_rate, true);
  evaluateTaskRates(work, ws, zeta, desired_rate, desired_dot, desired_rate_dot);
  computeFast(work, zeta_r, &zeta_r_dot);
  // zeta_r = T^-1 zeta_c: computeFast added T^-1 zeta_c_dot, here [J_b_dot zeta_c; 0].
  if (settings_.coordinate_link >= 0)
    zeta_r_dot.head<6>() += pointJacobianFromLinkRateTimes(
        model, ws, settings_.coordinate_link, model.baseLink(), Vec3::Zero(), work.zeta_c_);
  if (errors_out) {
    errors_out->resize(work.error_.size());
    for (size_t i = 0; i < work.error_.size(); ++i)
      (*errors_out)[i] = work.error_[i];
  }
}

void Srmtp::evaluateTaskRates(SrmtpWorkspace& work, const DynamicsWorkspace& ws,
                              const Eigen::Ref<const VecX>& zeta,
                              const std::vector<VecX>& desired_rate,
                              const std::vector<VecX>& desired_dot,
                              const std::vector<VecX>& desired_rate_dot) const {
  for (int i = 0; i < numTasks(); ++i) {
    const Task& task = tasks_[i];
    const int m = task.dimension();
    task.errorRate(ws, zeta, desired_dot[i], work.error_[i], work.error_dot_[i]);
    work.rhs_dot_[i] = task.spec().gain.cwiseProduct(work.error_dot_[i]);
    if (settings_.feedforward && i < static_cast<int>(desired_rate.size()) &&
        desired_rate[i].size() == m) {
      const bool given = i < static_cast<int>(desired_rate_dot.size()) &&
                         desired_rate_dot[i].size() == m;
      if (!given) work.y_dot_[i].setZero();  // scratch here: a zero second derivative
      task.feedforwardRate(ws, desired_rate[i], given ? desired_rate_dot[i] : work.y_dot_[i],
                           work.ff_dot_[i]);
      work.rhs_dot_[i] += work.ff_dot_[i];
    }
  }
}

namespace {

// v <- (I - Q_r Q_r^T) v = Q (I - E_r) Q^T v for the QR of J_A^T, applying the Householder
// reflectors H_k = I - tau_k u_k u_k^T (u_k = [0; 1; essential_k]) one by one. Written out
// because Eigen's householder application to a vector block allocates a temporary.
void reflect(const Eigen::ColPivHouseholderQR<MatX>& qr, Eigen::Index k, VecX& v) {
  const Eigen::Index tail = v.size() - k - 1;
  const auto essential = qr.matrixQR().col(k).tail(tail);
  const double w = qr.hCoeffs()[k] * (v[k] + essential.dot(v.tail(tail)));
  v[k] -= w;
  v.tail(tail) -= w * essential;
}

void applyQt(const Eigen::ColPivHouseholderQR<MatX>& qr, VecX& v) {
  for (Eigen::Index k = 0; k < qr.hCoeffs().size(); ++k)  // Q^T v = H_{m-1} ... H_0 v
    reflect(qr, k, v);
}

void applyQ(const Eigen::ColPivHouseholderQR<MatX>& qr, VecX& v) {
  for (Eigen::Index k = qr.hCoeffs().size() - 1; k >= 0; --k)  // Q w = H_0 ... H_{m-1} w
    reflect(qr, k, v);
}

void projectOntoNullSpace(const Eigen::ColPivHouseholderQR<MatX>& qr, Eigen::Index rank,
                          VecX& v) {
  applyQt(qr, v);
  v.head(rank).setZero();
  applyQ(qr, v);
}

// d/dt lambda_min(G) for the Gram G = J J^T (+ any multiple of I) and its rate G_dot: closed
// forms for 1x1 and 2x2 (at a double eigenvalue the right derivative of the smaller branch),
// u^T G_dot u with the unit eigenvector u beyond (a simple smallest eigenvalue).
double smallestEigenvalueRate(const MatX& gram, const MatX& gram_dot,
                              Eigen::SelfAdjointEigenSolver<MatX>& eig) {
  if (gram.rows() == 1) return gram_dot(0, 0);
  if (gram.rows() == 2) {
    const double mean_dot = 0.5 * (gram_dot(0, 0) + gram_dot(1, 1));
    const double half_diff = 0.5 * (gram(0, 0) - gram(1, 1));
    const double half_diff_dot = 0.5 * (gram_dot(0, 0) - gram_dot(1, 1));
    const double radius = std::hypot(half_diff, gram(1, 0));
    if (radius > 0.0)
      return mean_dot - (half_diff * half_diff_dot + gram(1, 0) * gram_dot(1, 0)) / radius;
    return mean_dot - std::hypot(half_diff_dot, gram_dot(1, 0));
  }
  eig.compute(gram, Eigen::ComputeEigenvectors);
  const auto u = eig.eigenvectors().col(0);
  return u.dot(gram_dot * u);
}

}  // namespace

void Srmtp::inverseRate(SrmtpWorkspace& work, int i, double s_min, double lambda2,
                        bool regular) const {
  const MatX& J = work.J_[i];
  const MatX& J_dot = work.J_dot_[i];
  const double eps = settings_.singular_threshold, lambda_max = settings_.damping_max;
  if (regular || lambda2 > 0.0) {
    // y = A^-1 rhs, A = J J^T + lambda^2 I, v = J^T y:
    // y_dot = A^-1 (rhs_dot - A_dot y), A_dot y = J_dot v + J (J_dot^T y) + (lambda^2)_dot y.
    double lambda2_dot = 0.0;
    if (lambda_max > 0.0 && s_min <= eps) {  // the damping may move
      MatX& G_dot = work.gram_dot_[i];
      G_dot.noalias() = J_dot.lazyProduct(J.transpose());
      for (Eigen::Index a = 0; a < G_dot.rows(); ++a)
        for (Eigen::Index b = a; b < G_dot.cols(); ++b)
          G_dot(a, b) = G_dot(b, a) = G_dot(a, b) + G_dot(b, a);
      double rate = smallestEigenvalueRate(work.JJt_[i], G_dot, work.gram_eigenvectors_[i]);
      if (s_min == 0.0) rate = std::max(0.0, rate);  // sigma^2 = max(0, lambda_min)
      lambda2_dot = dampingFractionRate(s_min, rate, eps) * lambda_max * lambda_max;
    }
    using srmtp_detail::Store;
    const bool moving = !constant_[static_cast<size_t>(i)];  // else J_dot = 0: its terms vanish
    if (moving) srmtp_detail::wideTransposedProduct<Store::kSet>(J_dot, work.y_[i], work.u_);
    VecX& y_dot = work.y_dot_[i];
    y_dot = work.rhs_dot_[i];
    if (moving) {
      srmtp_detail::wideProduct<Store::kSubtract>(J_dot, work.v_, y_dot);
      srmtp_detail::wideProduct<Store::kSubtract>(J, work.u_, y_dot);
    }
    y_dot -= lambda2_dot * work.y_[i];
    if (regular) {
      choleskySolveInPlace(work.gram_factor_[i], y_dot);
    } else {  // Cholesky failed on a damped Gram (not expected): as the fallback of compute
      y_dot = Eigen::LDLT<MatX>(work.JJt_[i]).solve(y_dot);
    }
    if (moving) {
      work.v_dot_ = work.u_;
      srmtp_detail::wideTransposedProduct<Store::kAdd>(J, y_dot, work.v_dot_);
    } else {
      srmtp_detail::wideTransposedProduct<Store::kSet>(J, y_dot, work.v_dot_);
    }
    return;
  }
  // Undamped and singular-ish: v = J^+ rhs (minimum norm). At constant rank (Golub & Pereyra)
  // d(J^+) = -J^+ J_dot J^+ + J^+ J^+T J_dot^T (I - J J^+) + (I - J^+ J) J_dot^T J^+T J^+.
  const MatX Jp = dampedPseudoInverse(J, 0.0, eps, nullptr, nullptr);
  const VecX& b = work.rhs_[i];
  const VecX x = Jp * b;
  const VecX residual = b - J * x;
  const VecX back = Jp.transpose() * x;
  const VecX along = J_dot.transpose() * back;
  work.v_dot_ =
      Jp * (work.rhs_dot_[i] - J_dot * x + Jp.transpose() * (J_dot.transpose() * residual)) +
      along - Jp * (J * along);
}

void Srmtp::projectWithRate(SrmtpWorkspace& work, int L, Eigen::Index rank) const {
  // w = N v with N = I - B B^+, B = J_A^T = Q_r C Pi^T (column-pivoted QR, C = [R11 R12] of full
  // row rank r): w_dot = N (v_dot - B_dot B^+ v) - B^+T B_dot^T w, with B^+ v = Pi C^+ (Q^T v)_r
  // and B^+T = Q_r (C^+)^T Pi^T; C^+ = R^-1 at full column rank, C^T (C C^T)^-1 below it
  // (allocates). In Q's basis N x is [0; (Q^T x)_tail] and Q_r g is [g; 0], so w_dot is one
  // Q^T, Q pair; v's own projection (the same steps as projectOntoNullSpace) lends Q^T v.
  const Eigen::ColPivHouseholderQR<MatX>& qr = work.stacked_qr_[static_cast<size_t>(L)];
  const Eigen::Index m = qr.cols();
  const auto& perm = qr.colsPermutation().indices();
  const bool full = rank == m;
  MatX C, CCt;
  if (!full) {
    C = qr.matrixQR().topRows(rank).triangularView<Eigen::Upper>();
    CCt = C * C.transpose();
  }
  VecX& rows = work.level_rows_[static_cast<size_t>(L)];  // one entry per stacked row
  applyQt(qr, work.v_);
  // B^+ v into rows, from (Q^T v)_r.
  if (full) {
    work.w_.head(m) = work.v_.head(m);
    qr.matrixQR().topLeftCorner(m, m).triangularView<Eigen::Upper>().solveInPlace(work.w_.head(m));
    for (Eigen::Index k = 0; k < m; ++k)
      rows[perm[k]] = work.w_[k];
  } else {
    const VecX z = C.transpose() * CCt.llt().solve(work.v_.head(rank));
    for (Eigen::Index k = 0; k < m; ++k)
      rows[perm[k]] = z[k];
  }
  work.v_.head(rank).setZero();
  applyQ(qr, work.v_);  // w, bit-identical to projectOntoNullSpace
  work.v_dot_.noalias() -= work.stacked_T_dot_[static_cast<size_t>(L)] * rows;
  applyQt(qr, work.v_dot_);
  // g = (C^+)^T Pi^T B_dot^T w into the head.
  rows.noalias() = work.stacked_T_dot_[static_cast<size_t>(L)].transpose() * work.v_;
  if (full) {
    for (Eigen::Index k = 0; k < m; ++k)
      work.w_[k] = rows[perm[k]];
    qr.matrixQR().topLeftCorner(m, m).triangularView<Eigen::Upper>().transpose().solveInPlace(
        work.w_.head(m));
    work.v_dot_.head(m) = -work.w_.head(m);
  } else {
    VecX x(m);
    for (Eigen::Index k = 0; k < m; ++k)
      x[k] = rows[perm[k]];
    work.v_dot_.head(rank) = -CCt.llt().solve(C * x);
  }
  applyQ(qr, work.v_dot_);
}

namespace {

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

// v <- N v = v - A^T G^-1 A v for a level's stacked A (At = A^T) of full row rank, G = A A^T
// given by its Cholesky factor; z = G^-1 A v = (A^T)^+ v on return.
void projectThroughGram(const MatX& At, const MatX& gram_factor, VecX& z, VecX& v) {
  srmtp_detail::tallTransposedProduct<srmtp_detail::Store::kSet>(At, v, z);
  choleskySolveInPlace(gram_factor, z);
  srmtp_detail::tallProduct<srmtp_detail::Store::kSubtract>(At, z, v);
}

}  // namespace

void Srmtp::projectThroughGramWithRate(SrmtpWorkspace& work, int L) const {
  // w = N v, N = I - B B^+ with B = A^T of full column rank, B^+ = G^-1 A, G = A A^T:
  // w_dot = N (v_dot - B_dot B^+ v) - B^+T B_dot^T w = t - A^T G^-1 (A t + B_dot^T w) with
  // t = v_dot - B_dot B^+ v (the QR form of projectWithRate, through G's factor).
  const size_t l = static_cast<size_t>(L);
  const MatX& At = work.stacked_T_[l];
  const MatX& At_dot = work.stacked_T_dot_[l];
  VecX& z = work.level_z_[l];
  const MatX& factor = work.levelFactor(l);
  projectThroughGram(At, factor, z, work.v_);  // bit-identical to computeFast's
  using srmtp_detail::Store;
  const bool moving = !level_constant_[l];  // else B_dot = 0: its terms vanish
  if (moving) srmtp_detail::tallProduct<Store::kSubtract>(At_dot, z, work.v_dot_);
  VecX& h = work.level_rows_[l];
  srmtp_detail::tallTransposedProduct<Store::kSet>(At, work.v_dot_, h);
  if (moving) srmtp_detail::tallTransposedProduct<Store::kAdd>(At_dot, work.v_, h);
  choleskySolveInPlace(factor, h);
  srmtp_detail::tallProduct<Store::kSubtract>(At, h, work.v_dot_);
}

bool Srmtp::factorLevelGram(SrmtpWorkspace& work, int L) const {
  const size_t l = static_cast<size_t>(L);
  const double max_cond = maxGramCondition(settings_.projector_tolerance);
  const int single = level_single_task_[l];
  work.level_factor_task_[l] = -1;
  if (single >= 0 && work.task_undamped_factor_[static_cast<size_t>(single)]) {
    // The stack is that task's J: its Gram (no damping added) is factored already.
    const size_t i = static_cast<size_t>(single);
    if (work.task_inverse_frobenius_[i] < 0.0)
      work.task_inverse_frobenius_[i] =
          srmtp_detail::inverseFrobeniusSquared(work.gram_factor_[i], work.bound_scratch_);
    work.level_factor_task_[l] = single;
    return work.JJt_[i].diagonal().sum() * work.task_inverse_frobenius_[i] <= max_cond;
  }
  MatX& G = work.level_gram_[l];
  srmtp_detail::gramFromTransposed(work.stacked_T_[l], G);
  const double trace = G.diagonal().sum();  // >= lambda_max(G)
  if (!choleskyFactorInPlace(G)) return false;
  // cond(G) <= trace / lambda_min and 1 / lambda_min <= ||L^-1||_F^2.
  return trace * srmtp_detail::inverseFrobeniusSquared(G, work.bound_scratch_) <= max_cond;
}

void Srmtp::toModelCoordinates(const SrmtpWorkspace& work, const VecX& x_c, VecX& x) const {
  // T^-1 = [[J_b]; [0, I]]: x = [J_b x_c; x_c,q].
  x.resize(nv_);
  if (settings_.coordinate_link < 0) {
    x = x_c;
    return;
  }
  const Eigen::Index n_joints = nv_ - 6;
  x.head<6>().noalias() = work.base_rows_.lazyProduct(x_c);
  x.tail(n_joints) = x_c.tail(n_joints);
}

void Srmtp::computeFast(SrmtpWorkspace& work, VecX& zeta_r, VecX* zeta_r_dot) const {
  // Level by level: each task's own damped inverse J^T (J J^T + lambda^2 I)^-1 rhs, projected
  // onto the null space of the stacked Jacobian J_A of every higher level, N v = v - J_A^+ J_A v:
  // through the Cholesky factor of J_A J_A^T while that is well conditioned (factorLevelGram),
  // else with J_A^T = Q R P^T (column-pivoted QR, rank r by the relative tolerance) as
  // Q (I - E_r) Q^T v so that Q is never formed.
  // With zeta_r_dot, every step is differentiated alongside (computeWithRate).
  const bool rate = zeta_r_dot != nullptr;
  const int num_tasks = numTasks();  // hoisted: the stores below may alias tasks_ for the compiler
  work.zeta_c_.setZero();
  if (rate) work.zeta_c_dot_.setZero();
  for (int L = 0; L < num_levels_; ++L) {
    const size_t l = static_cast<size_t>(L);
    MatX& AT = work.stacked_T_[l];
    Eigen::ColPivHouseholderQR<MatX>& qr = work.stacked_qr_[l];
    Eigen::Index rank = 0;  // of the QR path
    bool through_gram = false;
    const std::vector<int>& selected_above = level_selection_[l];  // N v zeroes these
    if (L > 0 && selected_above.empty()) {
      int row = 0;
      for (int i = 0; i < num_tasks; ++i) {
        if (level_[i] >= L) continue;
        AT.middleCols(row, tasks_[i].dimension()) = work.J_[i].transpose();
        row += tasks_[i].dimension();
      }
      through_gram = factorLevelGram(work, L);
      if (!through_gram) {
        qr.compute(AT);
        // Eigen's rank() counts |R_kk| > threshold * max |R_kk|; all zero rows give rank 0.
        rank = qr.maxPivot() > 0.0 ? qr.rank() : 0;
      }
    }
    if (rate && !level_constant_[l] && (through_gram || rank > 0)) {
      MatX& AT_dot = work.stacked_T_dot_[l];
      int row = 0;
      for (int i = 0; i < num_tasks; ++i) {
        if (level_[i] >= L) continue;
        AT_dot.middleCols(row, tasks_[i].dimension()) = work.J_dot_[i].transpose();
        row += tasks_[i].dimension();
      }
    }
    for (int i = 0; i < num_tasks; ++i) {
      if (level_[i] != L) continue;
      if (!selection_[i].empty()) {
        // J selects columns, undamped: v = J^T rhs, and its rate J^T rhs_dot (J_dot = 0).
        srmtp_detail::scatterRows(selection_[i], work.rhs_[i], work.v_);
        if (rate) srmtp_detail::scatterRows(selection_[i], work.rhs_dot_[i], work.v_dot_);
      } else {
        invertTask(work, i, rate);
      }
      if (!selected_above.empty()) {
        srmtp_detail::zeroEntries(selected_above, work.v_);
        if (rate) srmtp_detail::zeroEntries(selected_above, work.v_dot_);
      } else if (rate) {
        if (through_gram)
          projectThroughGramWithRate(work, L);  // work.v_ and work.v_dot_ both
        else if (rank > 0)
          projectWithRate(work, L, rank);
      } else if (through_gram) {
        projectThroughGram(AT, work.levelFactor(l), work.level_z_[l], work.v_);
      } else if (rank > 0) {
        projectOntoNullSpace(qr, rank, work.v_);
      }
      if (rate) work.zeta_c_dot_ += work.v_dot_;
      work.zeta_c_ += work.v_;
    }
  }
  toModelCoordinates(work, work.zeta_c_, zeta_r);
  if (!rate) return;
  // zeta_r = T^-1 zeta_c: zeta_r_dot = T^-1 zeta_c_dot + [J_b_dot zeta_c; 0] (computeWithRate
  // adds the second term).
  toModelCoordinates(work, work.zeta_c_dot_, *zeta_r_dot);
}

void Srmtp::invertTask(SrmtpWorkspace& work, int i, bool rate) const {
  const double eps = settings_.singular_threshold;
  const MatX& J = work.J_[i];
  MatX& JJt = work.JJt_[i];
  MatX& factor = work.gram_factor_[i];
  srmtp_detail::gramOfRows(J, JJt);
  // sigma_min decides the damping. Closed forms for one and two rows; beyond, the
  // undamped Gram's Cholesky factor bounds lambda_min from below, and only when that bound
  // does not clear eps^2 (near or below the threshold) are the eigenvalues computed.
  double s_min = 0.0, inverse_frobenius = -1.0;
  bool factored_undamped = false;
  if (J.rows() <= 2) {
    s_min = std::sqrt(std::max(0.0, smallestEigenvalue(JJt, work.gram_eigen_[i])));
  } else {
    factor = JJt;
    if (choleskyFactorInPlace(factor)) {
      factored_undamped = true;
      inverse_frobenius = srmtp_detail::inverseFrobeniusSquared(factor, work.bound_scratch_);
      if (inverse_frobenius * eps * eps < 1.0)
        s_min = 1.0 / std::sqrt(inverse_frobenius);  // > eps
    }
    if (!(s_min > eps))
      s_min = std::sqrt(std::max(0.0, smallestEigenvalue(JJt, work.gram_eigen_[i])));
  }
  const double lambda2 = dampingSquared(s_min, eps, settings_.damping_max);
  JJt.diagonal().array() += lambda2;
  // Undamped below the threshold (damping_max = 0) J J^T may be numerically singular with
  // tiny positive pivots: Cholesky would "succeed" with a meaningless inverse, so that case
  // takes the minimum-norm fallback, as the explicit path does.
  const bool regular = lambda2 > 0.0 || s_min >= eps;
  bool cholesky = false;
  if (regular) {
    if (!(lambda2 == 0.0 && factored_undamped)) {
      factor = JJt;
      factored_undamped = choleskyFactorInPlace(factor);
    }
    cholesky = factored_undamped;
  }
  work.task_undamped_factor_[static_cast<size_t>(i)] = cholesky && lambda2 == 0.0 ? 1 : 0;
  work.task_inverse_frobenius_[static_cast<size_t>(i)] = inverse_frobenius;
  if (cholesky) {
    work.y_[i] = work.rhs_[i];
    choleskySolveInPlace(factor, work.y_[i]);
    srmtp_detail::wideTransposedProduct<srmtp_detail::Store::kSet>(J, work.y_[i], work.v_);
  } else {
    // Singular without damping (damping_max = 0): the minimum-norm solution (allocates;
    // only for that configuration).
    work.v_.noalias() = dampedPseudoInverse(J, settings_.damping_max, settings_.singular_threshold,
                                            nullptr, nullptr) *
                        work.rhs_[i];
    // The rate of a damped Gram whose Cholesky failed (not expected) reads y = A^-1 rhs: this
    // evaluation's, not a stale one.
    if (rate && lambda2 > 0.0) work.y_[i] = Eigen::LDLT<MatX>(JJt).solve(work.rhs_[i]);
  }
  if (rate) inverseRate(work, i, s_min, lambda2, cholesky);
}

void Srmtp::diagnose(const SrmtpWorkspace& work, SrmtpDiagnostics& diagnostics) const {
  if (work.srmtp_id_ != id_)
    throw std::invalid_argument("SRMTP: the workspace was made for another Srmtp");
  computeExplicit(work, nullptr, diagnostics);
}

void Srmtp::computeExplicit(const SrmtpWorkspace& work, VecX* zeta_r,
                            SrmtpDiagnostics& diagnostics) const {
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
      pinv[i] = dampedPseudoInverse(work.J_[i], settings_.damping_max, settings_.singular_threshold,
                                    &s_min, &lambda2);
      if (zeta_r) zeta_c += projector_of_level[L] * (pinv[i] * work.rhs_[i]);
      diagnostics.task_sigma_min[i] = s_min;
      diagnostics.task_damping_squared[i] = lambda2;
    }
    for (int i = 0; i < numTasks(); ++i) {
      if (level_[i] != L) continue;
      MatX grown(stacked.rows() + work.J_[i].rows(), nv);
      grown << stacked, work.J_[i];
      stacked = std::move(grown);
    }
  }
  if (zeta_r) toModelCoordinates(work, zeta_c, *zeta_r);

  diagnostics.stacked_sigma_min = smallestSingularValue(stacked);
  // P of eq. (16) from its definition J zeta_r = P sigma_tilde (feed-forward aside): block
  // (i, j) = J_i N_j J_j^+ Lambda_j with N_j the projector applied to task j. Blocks of a
  // lower-priority j in a higher row i vanish (J_i N_j = 0), which gives eq. 16's triangle.
  // The column N_j J_j^+ Lambda_j is formed once per task j, not once per block.
  std::vector<int> offset(tasks_.size());
  int m = 0;
  for (int i = 0; i < numTasks(); ++i) {
    offset[i] = m;
    m += tasks_[i].dimension();
  }
  MatX P(m, m);
  MatX column;
  for (int j = 0; j < numTasks(); ++j) {
    column.noalias() = projector_of_level[level_[j]] * pinv[j];
    column *= tasks_[j].spec().gain.asDiagonal();
    for (int i = 0; i < numTasks(); ++i)
      P.block(offset[i], offset[j], tasks_[i].dimension(), tasks_[j].dimension()).noalias() =
          work.J_[i] * column;
  }
  const MatX S = 0.5 * (P + P.transpose());
  Eigen::SelfAdjointEigenSolver<MatX> eig(S, Eigen::EigenvaluesOnly);
  diagnostics.p_min_eigenvalue = eig.eigenvalues().minCoeff();
}

}  // namespace aiauv
