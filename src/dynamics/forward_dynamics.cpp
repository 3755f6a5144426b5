#include "aiauv/dynamics/forward_dynamics.hpp"

#include "aiauv/dynamics/articulated_body.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/math/dense_cholesky.hpp"

namespace aiauv {

void forwardDynamics(const RobotModel& model, DynamicsWorkspace& ws, const PlantState& state,
                     const Eigen::Ref<const VecX>& tau, Eigen::Ref<VecX> zeta_dot) {
  updateKinematics(model, ws, state.config);
  forwardDynamicsAfterKinematics(model, ws, state.zeta, tau, zeta_dot);
}

void forwardDynamicsAfterKinematics(const RobotModel& model, DynamicsWorkspace& ws,
                                    const Eigen::Ref<const VecX>& zeta,
                                    const Eigen::Ref<const VecX>& tau, Eigen::Ref<VecX> zeta_dot) {
  updateVelocities(model, ws, zeta);
  articulatedBodyForwardDynamics(model, ws, tau, zeta_dot);
}

void forwardDynamicsFromTerms(DynamicsWorkspace& ws, const Eigen::Ref<const VecX>& tau,
                              Eigen::Ref<VecX> zeta_dot) {
  ws.mass_cholesky = ws.mass_matrix;
  if (!choleskyFactorInPlace(ws.mass_cholesky))
    throw NumericalError("mass matrix is not positive definite (non-finite state?)");
  ws.rhs = tau - ws.nonlinear_force;
  choleskySolveInPlace(ws.mass_cholesky, ws.rhs);
  zeta_dot = ws.rhs;
}

void plantStateDerivative(const RobotModel& model, DynamicsWorkspace& ws, PlantState& scratch,
                          const Eigen::Ref<const VecX>& x, const Eigen::Ref<const VecX>& tau,
                          Eigen::Ref<VecX> x_dot) {
  const int n_config = 7 + model.numJoints();
  unpackState(model, x, scratch);
  configurationRate(model, x, x_dot.head(n_config));
  forwardDynamics(model, ws, scratch, tau, x_dot.tail(model.numVelocities()));
}

}  // namespace aiauv
