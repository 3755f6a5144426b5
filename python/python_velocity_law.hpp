#pragma once
// A velocity law written in Python in the closed loop (docs/python.md, "Velocity laws in
// Python"): PythonVelocityLaw is a VelocityLaw like a built-in or plug-in one, so DynamicControl
// calls it through the same virtual interface under RK4, CVODE or sampled control. What the law
// says of itself (name, needs, model stages, states, signals) is read once, when it is wrapped;
// each evaluation copies the inputs, and the declared stages of the controller's model, into
// buffers that the law sees as numpy arrays made once, takes the GIL, calls
// law.evaluate(inputs, state, tau, state_dot) and copies tau and state_dot back.
// An exception of the law ends the run as failed (a NumericalError, as a plug-in's would); the
// Python exception is kept so that aiauv.run can raise it with its traceback.
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aiauv/control/velocity_law.hpp"
#include "aiauv/dynamics/workspace.hpp"

namespace aiauv::python {

/// The version of the Python law interface (the methods and attributes docs/python.md lists),
/// recorded in run files as plugin_interface_version. 2: the model_stages declaration (a law
/// of version 1 declares none and runs unchanged).
constexpr int kPythonVelocityLawInterfaceVersion = 2;

/// A stage's name in Python (model_stages): stageName with '_' for ' ' ("mass_matrix").
std::string pythonStageName(Stage s);

/// An array of the controller model's stages as a law sees it (read-only) and its memory.
struct StageArray {
  pybind11::object array = pybind11::none();
  double* data = nullptr;
};

/// The `inputs` argument of law.evaluate: the arrays s, zeta_r_dot and g_hat (read-only views
/// of buffers the adapter fills; None when the law does not need them), restoring_on,
/// inverse_dynamics(v, out=None) = M_hat v + n_hat of the controller's model, and the arrays
/// of the model stages the law declares (None for the others).
class LawInputs {
 public:
  /// Buffers of N = dim velocities and `num_states` law states; the arrays of the needs a law
  /// does not declare are None.
  LawInputs(int dim, int num_states, const VelocityLawNeeds& needs);
  int dim() const { return static_cast<int>(s->size()); }
  /// tau = M_hat v + n_hat into `out` (dim N); raises unless the law declared model_dynamics.
  void inverseDynamics(const Eigen::Ref<const VecX>& v, Eigen::Ref<VecX> out);
  /// Copies the declared stages of ws (current for the evaluated state) into their arrays,
  /// made on the first call (the GIL held).
  void copyStages(StageSet stages, const DynamicsWorkspace& ws);

  // Shared with the numpy views (their base holds a reference): an array a law keeps after the
  // call stays valid memory, it is only overwritten by the next call.
  std::shared_ptr<VecX> s, zeta_r_dot, g_hat, state, tau, state_dot;
  pybind11::object s_array, zeta_r_dot_array, g_hat_array;
  pybind11::object state_array, tau_array, state_dot_array;
  bool restoring_on = false;
  ModelInverseDynamics* inverse_dynamics = nullptr;  ///< set for one evaluation
  VecX scratch;
  // The model stages (python/python_velocity_law.cpp, stageArrays, names them).
  StageArray link_rotation, link_position, link_twist, link_twist_relative, restoring_force,
      bias_link_wrench, mass_matrix, actuation_matrix;
};

/// Registers aiauv._core.LawInputs.
void registerLawInputs(pybind11::module_& m);

class PythonVelocityLaw final : public VelocityLaw {
 public:
  /// Wraps `law` for N = dim velocities (the GIL held). Raises TypeError or ValueError for a law
  /// that does not follow the interface (a missing evaluate, a need, model stage or signal it
  /// cannot have).
  PythonVelocityLaw(pybind11::object law, int dim);
  ~PythonVelocityLaw() override;

  const char* name() const override { return name_.c_str(); }
  int dim() const override { return dim_; }
  int numStates() const override { return num_states_; }
  void initialState(Eigen::Ref<VecX> state) const override;
  VelocityLawNeeds needs() const override { return needs_; }
  /// The stages of the controller's model the law declares (model_stages).
  StageSet modelStages() const { return model_stages_; }
  double defaultRestoringScale() const override { return default_restoring_scale_; }
  void evaluate(const VelocityLawInputs& in, const Eigen::Ref<const VecX>& state,
                Eigen::Ref<VecX> tau, Eigen::Ref<VecX> state_dot) const override;
  std::vector<VelocityLawSignal> signals() const override { return signals_; }
  void signalValue(int signal, const Eigen::Ref<const VecX>& state, VecX& out) const override;

  /// "module.Class" of the law object, and its class's source file ("" when it has none).
  const std::string& qualifiedName() const { return qualified_name_; }
  const std::string& sourceFile() const { return source_file_; }
  /// The first exception the law raised during a run (GIL held to use it), if any.
  std::shared_ptr<pybind11::error_already_set> failure() const { return failure_; }

 private:
  [[noreturn]] void fail(const char* where, pybind11::error_already_set& e) const;

  pybind11::object law_, evaluate_, signal_value_, inputs_object_;
  LawInputs* inputs_ = nullptr;  ///< owned by inputs_object_
  std::string name_, qualified_name_, source_file_;
  int dim_ = 0, num_states_ = 0;
  VelocityLawNeeds needs_;
  StageSet model_stages_;
  double default_restoring_scale_ = 0.0;
  VecX initial_state_;
  std::vector<VelocityLawSignal> signals_;
  mutable std::shared_ptr<pybind11::error_already_set> failure_;
};

}  // namespace aiauv::python
