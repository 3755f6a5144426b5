#pragma once
#include "aiauv/dynamics/plant_state.hpp"
#include "aiauv/dynamics/workspace.hpp"

namespace aiauv {

/// Thrown when M(q) cannot be factorised (non-finite state or a broken model).
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// zeta_dot = M^-1 (tau - C zeta - D zeta - g): kinematics, twists and the articulated-body
/// algorithm (articulated_body.hpp; O(n), faster than CRBA + Cholesky at n = 14,
/// docs/performance.md). tau, zeta_dot: dim nv. Does not compute M or the generalized
/// nonlinear force: who needs them calls computeMassMatrix / computeNonlinearForce.
void forwardDynamics(const RobotModel& model, DynamicsWorkspace& ws, const PlantState& state,
                     const Eigen::Ref<const VecX>& tau, Eigen::Ref<VecX> zeta_dot);

/// forwardDynamics for a workspace whose kinematics (updateKinematics) are already current,
/// so a caller that needed the poses first (e.g. for B(q)) does not compute them twice.
void forwardDynamicsAfterKinematics(const RobotModel& model, DynamicsWorkspace& ws,
                                    const Eigen::Ref<const VecX>& zeta,
                                    const Eigen::Ref<const VecX>& tau, Eigen::Ref<VecX> zeta_dot);

/// zeta_dot = M^-1 (tau - n) for the M and n = C zeta + D zeta + g already in ws
/// (computeMassMatrix, computeNonlinearForce), by a Cholesky solve (factor left in ws): the
/// CRBA path, a cross-check of ABA in tests. The plant runs ABA (feedback linearisation's
/// controller uses RNEA, no M: DynamicControl).
void forwardDynamicsFromTerms(DynamicsWorkspace& ws, const Eigen::Ref<const VecX>& tau,
                              Eigen::Ref<VecX> zeta_dot);

/// Time derivative of the packed state x (plant_state.hpp) under generalized force tau.
void plantStateDerivative(const RobotModel& model, DynamicsWorkspace& ws, PlantState& scratch,
                          const Eigen::Ref<const VecX>& x, const Eigen::Ref<const VecX>& tau,
                          Eigen::Ref<VecX> x_dot);

}  // namespace aiauv
