#include "aiauv/actuation/allocation.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "aiauv/actuation/saturation.hpp"
#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/math/damping.hpp"
#include "aiauv/math/small_spd.hpp"

namespace aiauv {

ThrusterAllocator::ThrusterAllocator(const RobotModel& model, AllocationOptions options)
    : options_(options),
      nv_(model.numVelocities()),
      nt_(model.numThrusters()),
      nj_(model.numJoints()),
      gram_(Mat6::Zero()),
      gram_factor_(Mat6::Zero()),
      y_(Vec6::Zero()) {
  if (!(options_.damping_squared >= 0.0) || !std::isfinite(options_.damping_squared))
    throw std::invalid_argument("allocation: damping must be finite and >= 0");
  if (options_.mode == AllocationDamping::kVariable &&
      (!(options_.singular_threshold > 0.0) || !std::isfinite(options_.singular_threshold)))
    throw std::invalid_argument("allocation: singular_threshold must be finite and > 0");
}

double requiredThrusts(const DynamicsWorkspace& ws, int num_thrusters,
                       const Eigen::Ref<const Vec6>& tau_b, VecX& thrust_required) {
  if (ws.actuation_matrix.rows() < 6 || ws.actuation_matrix.cols() < num_thrusters)
    throw std::invalid_argument("requiredThrusts: dimension mismatch");
  thrust_required.setZero(num_thrusters);
  if (num_thrusters == 0) return 0.0;
  const MatX T = ws.actuation_matrix.topLeftCorner(6, num_thrusters);
  const Eigen::JacobiSVD<MatX> svd(T, Eigen::ComputeThinU | Eigen::ComputeThinV);
  thrust_required = svd.solve(tau_b);  // minimum-norm least squares (rank by Eigen's threshold)
  return num_thrusters < 6 ? 0.0 : svd.singularValues()[5];
}

AllocationResult ThrusterAllocator::makeResult() const {
  AllocationResult r;
  r.resize(nv_, nt_ + nj_);
  return r;
}

void ThrusterAllocator::allocateCommand(const DynamicsWorkspace& ws,
                                        const Eigen::Ref<const VecX>& tau,
                                        AllocationResult& out) {
  const int nu = nt_ + nj_;
  if (tau.size() != nv_ || ws.actuation_matrix.rows() != nv_ || ws.actuation_matrix.cols() != nu)
    throw std::invalid_argument("allocation: dimension mismatch");
  if (out.u.size() != nu || out.u_command.size() != nu || out.tau_applied.size() != nv_ ||
      out.tau_achievable.size() != nv_)
    out.resize(nv_, nu);

  // T T^T as a sum of fixed-size outer products of B's contiguous thruster columns t_k.
  const MatX& B = ws.actuation_matrix;
  gram_.setZero();
  for (int k = 0; k < nt_; ++k) {
    const Vec6 t = B.col(k).head<6>();
    gram_.noalias() += t * t.transpose();
  }

  // lambda^2 (the q of Q = q I_6): options_.damping_squared itself, or its fraction by the variable law.
  double lambda2 = options_.damping_squared;
  out.min_singular_value = std::numeric_limits<double>::quiet_NaN();
  if (options_.mode == AllocationDamping::kVariable) {
    eig_.compute(gram_, Eigen::EigenvaluesOnly);
    const double sigma_min = std::sqrt(std::max(eig_.eigenvalues()[0], 0.0));
    out.min_singular_value = sigma_min;
    lambda2 = options_.damping_squared * dampingFraction(sigma_min, options_.singular_threshold);
  }
  out.damping_squared = lambda2;
  gram_.diagonal().array() += lambda2;
  y_ = tau.head<6>();
  gram_factor_ = gram_;
  // Positive definite whenever lambda^2 > 0 or T has full rank: the unpivoted 6 x 6 LDL^T.
  // Otherwise (lambda^2 = 0 and T rank-deficient, or not finite) Eigen's pivoted LDL^T, as
  // before: its least-squares-like solve of the semidefinite system.
  if (!solveSpd6InPlace(gram_factor_, y_)) {
    ldlt_.compute(gram_);  // reads the lower triangle
    y_ = ldlt_.solve(tau.head<6>());
  }

  // f = T^T y, u_q = tau_q - T_q f (the lower-right block of B is the identity).
  auto f = out.u_command.head(nt_);
  auto uq = out.u_command.tail(nj_);
  uq = tau.tail(nj_);
  for (int k = 0; k < nt_; ++k) {
    const double* b = B.col(k).data();
    double fk = 0.0;
    for (int i = 0; i < 6; ++i) fk += b[i] * y_[i];
    f[k] = fk;
    for (int j = 0; j < nj_; ++j) uq[j] -= b[6 + j] * fk;
  }
}

void ThrusterAllocator::allocate(const RobotModel& model, const DynamicsWorkspace& ws,
                                 const Eigen::Ref<const VecX>& tau, AllocationResult& out) {
  allocateCommand(ws, tau, out);
  saturateInputs(model, out.u_command, out.u);
  applyActuationMatrix(ws.actuation_matrix, nt_, out.u_command, out.tau_achievable);
  applyActuationMatrix(ws.actuation_matrix, nt_, out.u, out.tau_applied);
}

}  // namespace aiauv
