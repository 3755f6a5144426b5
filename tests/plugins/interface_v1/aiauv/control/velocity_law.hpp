#pragma once
// include/aiauv/control/velocity_law.hpp of velocity-law plug-in interface version 1, as released (before
// VelocityLawInputs::model_stages): tests/plugins/smc_plugin.cpp built against it is a plug-in
// of version 1, which aiauv-sim still loads (tests/app/test_velocity_law_plugin.cpp).
// The interface of the dynamic layer's velocity-control laws (paper Section 4): a law maps the
// sliding variable s = zeta - zeta_r and the model-based terms it asks for to a generalized
// force tau and the derivative of its own states. DynamicControl computes only what needs()
// asks for, on the controller's model (which may differ from the plant, Section 5.2.2).
//
// A law is immutable once built (gains checked at construction): one instance may serve any
// number of controllers. Its states are continuous states of the closed loop.
#include <string>
#include <vector>

#include "aiauv/math/types.hpp"

namespace aiauv {

/// The model-based terms a law reads; DynamicControl skips the others.
struct VelocityLawNeeds {
  bool zeta_r_dot = false;      ///< d/dt zeta_r (two extra kinematic-layer evaluations)
  bool restoring_term = false;  ///< g_hat = restoring_scale * g of the controller's model
  /// M_hat and n_hat = C zeta + D zeta + restoring_scale * g, or their inverse dynamics
  bool model_dynamics = false;
};

/// The controller model's inverse dynamics, tau = M_hat v + n_hat for an acceleration v (by
/// RNEA: O(n), without forming M_hat), for the laws that need model_dynamics.
class ModelInverseDynamics {
 public:
  virtual ~ModelInverseDynamics() = default;
  /// v_to_tau holds v on entry and tau = M_hat v + n_hat on return (dim N); no allocation.
  virtual void apply(Eigen::Ref<VecX> v_to_tau) = 0;
};

/// One evaluation's inputs, all of dimension N = 6 + n (M_hat N x N). Pointers the law's
/// needs() does not ask for are null. For model_dynamics DynamicControl sets inverse_dynamics
/// only (M_hat is never formed on the right-hand side): a law that needs model_dynamics must
/// accept it; mass_matrix and nonlinear_force are for callers that hold M_hat and n_hat (tests,
/// the law's typed evaluate).
struct VelocityLawInputs {
  const VecX* s = nullptr;           ///< sliding variable zeta - zeta_r [m/s, rad/s]
  const VecX* zeta_r_dot = nullptr;  ///< reference acceleration [m/s^2, rad/s^2]
  /// restoring_scale * g_hat [N, N m]; the zero vector when the restoring term is off.
  const VecX* g_hat = nullptr;
  bool restoring_on = false;  ///< restoring_scale != 0 (g_hat holds the scaled model force)
  const MatX* mass_matrix = nullptr;      ///< M_hat [kg, kg m, kg m^2]
  const VecX* nonlinear_force = nullptr;  ///< n_hat, with the restoring term scaled [N, N m]
  /// M_hat v + n_hat without M_hat (DynamicControl's path); preferred when set.
  ModelInverseDynamics* inverse_dynamics = nullptr;
};

/// A dataset a law records from its states (e.g. GSTA's z, k1 and k2).
struct VelocityLawSignal {
  std::string path;  ///< e.g. "/control/gsta_state"
  int size = 0;
  std::string units;
  std::string description;
};

class VelocityLaw {
 public:
  virtual ~VelocityLaw() = default;

  /// The name it is registered under (scenario `controller.type`, the "controller" attribute).
  virtual const char* name() const = 0;
  virtual int dim() const = 0;
  virtual int numStates() const = 0;
  virtual void initialState(Eigen::Ref<VecX> state) const = 0;
  virtual VelocityLawNeeds needs() const = 0;
  /// The restoring_scale used when the scenario leaves restoring_compensation unset: the
  /// paper's law as written (1 when the law has a g_hat term, 0 otherwise).
  virtual double defaultRestoringScale() const = 0;
  /// tau (dim N) and the law's state derivative; no allocation.
  virtual void evaluate(const VelocityLawInputs& in, const Eigen::Ref<const VecX>& state,
                        Eigen::Ref<VecX> tau, Eigen::Ref<VecX> state_dot) const = 0;

  /// Datasets of the law's own (none by default) and their values for a state.
  virtual std::vector<VelocityLawSignal> signals() const { return {}; }
  virtual void signalValue(int /*signal*/, const Eigen::Ref<const VecX>& /*state*/,
                           VecX& /*out*/) const {}
};

}  // namespace aiauv
