#include "python_velocity_law.hpp"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/system/output_layout.hpp"

namespace py = pybind11;

namespace aiauv::python {

namespace {

/// A numpy view of *v (no copy) whose base keeps v alive; read-only unless `writeable`.
py::object view(const std::shared_ptr<VecX>& v, bool writeable) {
  if (v->size() == 0) return py::array_t<double>(0);
  auto* keep = new std::shared_ptr<VecX>(v);
  py::capsule owner(keep, [](void* p) { delete static_cast<std::shared_ptr<VecX>*>(p); });
  py::array_t<double> a({static_cast<py::ssize_t>(v->size())},
                        {static_cast<py::ssize_t>(sizeof(double))}, v->data(), owner);
  if (!writeable) a.attr("flags").attr("writeable") = false;
  return std::move(a);
}

std::shared_ptr<VecX> zeros(int n) { return std::make_shared<VecX>(VecX::Zero(n)); }

/// obj.attr(name) when the object has it, else `fallback`.
py::object attrOr(const py::object& obj, const char* name, py::object fallback) {
  return py::hasattr(obj, name) ? obj.attr(name) : std::move(fallback);
}

/// The needs the law declares: an iterable of the names of VelocityLawNeeds' fields.
VelocityLawNeeds readNeeds(const py::object& law) {
  VelocityLawNeeds needs;
  for (py::handle item : attrOr(law, "needs", py::tuple())) {
    const std::string n = py::str(item);
    if (n == "zeta_r_dot")
      needs.zeta_r_dot = true;
    else if (n == "restoring_term")
      needs.restoring_term = true;
    else if (n == "model_dynamics")
      needs.model_dynamics = true;
    else
      throw py::value_error("velocity law: unknown need '" + n +
                            "' (expected zeta_r_dot, restoring_term or model_dynamics)");
  }
  return needs;
}

/// The stages of the controller's model the law declares: an iterable of pythonStageName's.
StageSet readModelStages(const py::object& law) {
  StageSet stages;
  const py::object declared = attrOr(law, "model_stages", py::tuple());
  if (py::isinstance<py::str>(declared))
    throw py::type_error("velocity law: model_stages is a tuple of stage names, not a str");
  for (py::handle item : declared) {
    const std::string n = py::str(item);
    std::string names;
    bool known = false;
    for (int k = 0; k < kNumStages; ++k) {
      const auto stage = static_cast<Stage>(k);
      names += (k == 0 ? "" : ", ") + pythonStageName(stage);
      if (pythonStageName(stage) == n) {
        stages.add(stage);
        known = true;
      }
    }
    if (!known)
      throw py::value_error("velocity law: unknown model stage '" + n + "' (expected " + names +
                            ")");
  }
  return stages;
}

/// A C-ordered float64 array of `shape`, read-only for the law, and its memory.
StageArray makeStageArray(const std::vector<py::ssize_t>& shape) {
  py::array_t<double> a(shape);
  StageArray out;
  out.data = a.mutable_data();
  a.attr("flags").attr("writeable") = false;
  out.array = std::move(a);
  return out;
}

/// The memory of `a`, made with `shape` on the first call (the model fixes the sizes).
double* stageMemory(StageArray& a, const std::vector<py::ssize_t>& shape) {
  if (a.data == nullptr) a = makeStageArray(shape);
  return a.data;
}

std::vector<VelocityLawSignal> readSignals(const py::object& law) {
  std::vector<VelocityLawSignal> out;
  for (py::handle item : attrOr(law, "signals", py::tuple())) {
    py::object s = py::reinterpret_borrow<py::object>(item);
    VelocityLawSignal signal;
    signal.path = py::str(s.attr("path"));
    signal.size = s.attr("size").cast<int>();
    signal.units = py::str(attrOr(s, "units", py::str("")));
    signal.description = py::str(attrOr(s, "description", py::str("")));
    const std::string prefix = outputPath(OutputGroup::kControl) + "/";  // the laws' group
    if (signal.path.rfind(prefix, 0) != 0 || signal.path.size() <= prefix.size())
      throw py::value_error("velocity law: signal path '" + signal.path +
                            "' must name a dataset under " + prefix);
    if (signal.size < 1) throw py::value_error("velocity law: signal " + signal.path +
                                               " must have a size of at least 1");
    out.push_back(std::move(signal));
  }
  return out;
}

/// The values `result` holds, checked to be `size` finite numbers.
void copyChecked(const py::handle& result, VecX& out, int size, const std::string& what) {
  const VecX v = py::cast<VecX>(py::module_::import("numpy").attr("asarray")(
      result, py::arg("dtype") = "float64").attr("reshape")(-1));
  if (v.size() != size)
    throw NumericalError(what + " gave " + std::to_string(v.size()) + " values, expected " +
                         std::to_string(size));
  out = v;
}

}  // namespace

std::string pythonStageName(Stage s) {
  std::string name = stageName(s);
  std::replace(name.begin(), name.end(), ' ', '_');
  return name;
}

LawInputs::LawInputs(int dim, int num_states, const VelocityLawNeeds& needs)
    : s(zeros(dim)), zeta_r_dot(zeros(dim)), g_hat(zeros(dim)), state(zeros(num_states)),
      tau(zeros(dim)), state_dot(zeros(num_states)), scratch(VecX::Zero(dim)) {
  s_array = view(s, false);
  zeta_r_dot_array = needs.zeta_r_dot ? view(zeta_r_dot, false) : py::none();
  g_hat_array = needs.restoring_term ? view(g_hat, false) : py::none();
  state_array = view(state, false);
  tau_array = view(tau, true);
  state_dot_array = view(state_dot, true);
}

void LawInputs::inverseDynamics(const Eigen::Ref<const VecX>& v, Eigen::Ref<VecX> out) {
  if (inverse_dynamics == nullptr)
    throw py::value_error("inverse_dynamics: the law does not declare the need model_dynamics");
  if (v.size() != dim() || out.size() != dim())
    throw py::value_error("inverse_dynamics: v and out must have " + std::to_string(dim()) +
                          " entries");
  scratch = v;
  inverse_dynamics->apply(scratch);
  out = scratch;
}

void LawInputs::copyStages(StageSet stages, const DynamicsWorkspace& ws) {
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const auto links = static_cast<py::ssize_t>(ws.T_world_link.size());
  const py::ssize_t n = dim();
  // Per link, the rows of an array (links, 6) from the workspace's Vec6 of every link.
  const auto copyLinkVectors = [links](StageArray& a, const std::vector<Vec6>& v) {
    double* out = stageMemory(a, {links, 6});
    for (py::ssize_t i = 0; i < links; ++i)
      Eigen::Map<Vec6>(out + 6 * i) = v[static_cast<std::size_t>(i)];
  };
  if (stages.contains(Stage::kKinematics)) {
    double* R = stageMemory(link_rotation, {links, 3, 3});
    double* p = stageMemory(link_position, {links, 3});
    for (py::ssize_t i = 0; i < links; ++i) {
      const Transform& T = ws.T_world_link[static_cast<std::size_t>(i)];
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R + 9 * i) = T.R;
      Eigen::Map<Vec3>(p + 3 * i) = T.p;
    }
  }
  if (stages.contains(Stage::kVelocities)) {
    copyLinkVectors(link_twist, ws.nu_link);
    copyLinkVectors(link_twist_relative, ws.nu_rel_link);
  }
  if (stages.contains(Stage::kRestoringWrenches))
    Eigen::Map<VecX>(stageMemory(restoring_force, {n}), n) = ws.restoring_force;
  if (stages.contains(Stage::kBiasWrenches)) copyLinkVectors(bias_link_wrench, ws.bias_link_wrench);
  if (stages.contains(Stage::kMassMatrix))
    Eigen::Map<RowMajor>(stageMemory(mass_matrix, {n, n}), n, n) = ws.mass_matrix;
  if (stages.contains(Stage::kActuationMatrix)) {
    const auto m = static_cast<py::ssize_t>(ws.actuation_matrix.cols());
    Eigen::Map<RowMajor>(stageMemory(actuation_matrix, {n, m}), n, m) = ws.actuation_matrix;
  }
}

void registerLawInputs(py::module_& m) {
  py::class_<LawInputs>(m, "LawInputs",
                        "What a Python velocity law's evaluate() reads (docs/python.md)")
      .def_property_readonly("dim", &LawInputs::dim)
      .def_readonly("s", &LawInputs::s_array, "s = zeta - zeta_r [m/s, rad/s], shape (N,)")
      .def_readonly("zeta_r_dot", &LawInputs::zeta_r_dot_array,
                    "d/dt zeta_r [m/s^2, rad/s^2] (None unless the law needs zeta_r_dot)")
      .def_readonly("g_hat", &LawInputs::g_hat_array,
                    "restoring_scale * g_hat [N, N m] (None unless the law needs "
                    "restoring_term)")
      .def_readonly("restoring_on", &LawInputs::restoring_on)
      .def(
          "inverse_dynamics",
          [](LawInputs& in, const Eigen::Ref<const VecX>& v, py::object out) -> py::object {
            if (out.is_none()) {
              py::array_t<double> result(in.dim());
              Eigen::Map<VecX> r(result.mutable_data(), in.dim());
              in.inverseDynamics(v, r);
              return std::move(result);
            }
            auto a = out.cast<py::array_t<double, py::array::c_style>>();
            if (a.ndim() != 1 || a.shape(0) != in.dim() || !a.writeable())
              throw py::value_error("inverse_dynamics: out must be a writeable float64 array of " +
                                    std::to_string(in.dim()) + " entries");
            Eigen::Map<VecX> r(a.mutable_data(), in.dim());
            in.inverseDynamics(v, r);
            return out;
          },
          py::arg("v"), py::arg("out") = py::none(),
          "tau = M_hat v + n_hat of the controller's model at the evaluated state (RNEA; "
          "needs model_dynamics); into `out` when given");
  // The arrays of the model stages a law declares (model_stages), None for the others.
  struct StageAttribute {
    const char* name;
    StageArray LawInputs::*field;
    const char* doc;
  };
  static const StageAttribute kStageAttributes[] = {
      {"link_rotation", &LawInputs::link_rotation,
       "R_world_link of every link, (links, 3, 3) (model stage kinematics)"},
      {"link_position", &LawInputs::link_position,
       "p_world_link [m] of every link, (links, 3) (model stage kinematics)"},
      {"link_twist", &LawInputs::link_twist,
       "body twist [m/s, rad/s] of every link in its frame, (links, 6) (model stage velocities)"},
      {"link_twist_relative", &LawInputs::link_twist_relative,
       "body twist relative to the current [m/s, rad/s], (links, 6) (model stage velocities)"},
      {"restoring_force", &LawInputs::restoring_force,
       "g(q, R) of the controller's model [N, N m], unscaled, (N,) (model stage "
       "restoring_wrenches)"},
      {"bias_link_wrench", &LawInputs::bias_link_wrench,
       "each link's bias wrench (Kirchhoff terms, drag, restoring) [N, N m] in its frame, "
       "(links, 6) (model stage bias_wrenches)"},
      {"mass_matrix", &LawInputs::mass_matrix,
       "M_hat by CRBA [kg, kg m, kg m^2], (N, N) (model stage mass_matrix)"},
      {"actuation_matrix", &LawInputs::actuation_matrix,
       "B(q) of the controller's model, (N, thrusters + joints) (model stage actuation_matrix)"},
  };
  auto cls = py::reinterpret_borrow<py::class_<LawInputs>>(m.attr("LawInputs"));
  for (const StageAttribute& a : kStageAttributes)
    cls.def_property_readonly(
        a.name, [field = a.field](const LawInputs& in) { return (in.*field).array; }, a.doc);
}

PythonVelocityLaw::PythonVelocityLaw(py::object law, int dim)
    : law_(std::move(law)), dim_(dim) {
  if (!py::hasattr(law_, "evaluate") || !PyCallable_Check(law_.attr("evaluate").ptr()))
    throw py::type_error("velocity law: the object has no method evaluate(inputs, state, tau, "
                         "state_dot)");
  evaluate_ = law_.attr("evaluate");
  py::object cls = py::reinterpret_borrow<py::object>(py::type::handle_of(law_));
  qualified_name_ = py::str(cls.attr("__module__")).cast<std::string>() + "." +
                    py::str(cls.attr("__qualname__")).cast<std::string>();
  name_ = py::str(attrOr(law_, "name", cls.attr("__name__")));
  if (name_.empty()) throw py::value_error("velocity law: name must not be empty");
  try {
    py::object file = py::module_::import("inspect").attr("getsourcefile")(cls);
    if (!file.is_none()) source_file_ = py::str(file);
  } catch (py::error_already_set&) {
    // Defined interactively or in a compiled module: recorded without a source file.
  }
  if (py::hasattr(law_, "dim") && !law_.attr("dim").is_none() &&
      law_.attr("dim").cast<int>() != dim)
    throw py::value_error("velocity law '" + name_ + "' is built for dim = " +
                          std::to_string(law_.attr("dim").cast<int>()) +
                          ", the scenario's robot has N = 6 + n = " + std::to_string(dim));
  num_states_ = attrOr(law_, "num_states", py::int_(0)).cast<int>();
  if (num_states_ < 0) throw py::value_error("velocity law: num_states must be >= 0");
  needs_ = readNeeds(law_);
  model_stages_ = readModelStages(law_);
  default_restoring_scale_ =
      attrOr(law_, "default_restoring_scale", py::float_(0.0)).cast<double>();
  if (!std::isfinite(default_restoring_scale_))
    throw py::value_error("velocity law: default_restoring_scale must be finite");
  signals_ = readSignals(law_);
  if (!signals_.empty()) {
    if (!py::hasattr(law_, "signal_value"))
      throw py::type_error("velocity law '" + name_ +
                           "' declares signals but has no method signal_value(index, state)");
    signal_value_ = law_.attr("signal_value");
  }
  initial_state_ = VecX::Zero(num_states_);
  if (num_states_ > 0 && py::hasattr(law_, "initial_state")) {
    try {
      copyChecked(law_.attr("initial_state")(), initial_state_, num_states_,
                  "velocity law '" + name_ + "': initial_state()");
    } catch (const NumericalError& e) {
      throw py::value_error(e.what());
    }
  }

  auto inputs = std::make_unique<LawInputs>(dim, num_states_, needs_);
  inputs_ = inputs.get();
  inputs_object_ = py::cast(std::move(inputs));
}

PythonVelocityLaw::~PythonVelocityLaw() {
  // The last owner may be C++ code that runs without the GIL (a Scenario destroyed after a run).
  py::gil_scoped_acquire gil;
  inputs_object_ = evaluate_ = signal_value_ = law_ = py::object();
  failure_.reset();
}

void PythonVelocityLaw::initialState(Eigen::Ref<VecX> state) const { state = initial_state_; }

void PythonVelocityLaw::fail(const char* where, py::error_already_set& e) const {
  if (!failure_) failure_ = std::make_shared<py::error_already_set>(std::move(e));
  throw NumericalError("velocity law '" + name_ + "' (Python, " + qualified_name_ +
                       ") failed in " + where + ": " + failure_->what());
}

void PythonVelocityLaw::evaluate(const VelocityLawInputs& in, const Eigen::Ref<const VecX>& state,
                                 Eigen::Ref<VecX> tau, Eigen::Ref<VecX> state_dot) const {
  LawInputs& inputs = *inputs_;
  *inputs.s = *in.s;
  if (in.zeta_r_dot) *inputs.zeta_r_dot = *in.zeta_r_dot;
  if (in.g_hat) *inputs.g_hat = *in.g_hat;
  inputs.restoring_on = in.restoring_on;
  inputs.inverse_dynamics = in.inverse_dynamics;
  *inputs.state = state;
  inputs.tau->setZero();
  inputs.state_dot->setZero();
  // The declared stages, computed or reused on the controller's workspace, as C++ laws ask.
  const DynamicsWorkspace* stages = nullptr;
  if (!model_stages_.empty()) {
    if (in.model_stages == nullptr)
      throw NumericalError("velocity law '" + name_ +
                           "' declares model_stages, but its caller gives no model stages");
    for (int k = 0; k < kNumStages; ++k)
      if (model_stages_.contains(static_cast<Stage>(k)))
        stages = &in.model_stages->stage(static_cast<Stage>(k));
  }
  {
    py::gil_scoped_acquire gil;
    if (stages) inputs.copyStages(model_stages_, *stages);
    try {
      evaluate_(inputs_object_, inputs.state_array, inputs.tau_array, inputs.state_dot_array);
    } catch (py::error_already_set& e) {
      inputs.inverse_dynamics = nullptr;
      fail("evaluate", e);
    }
  }
  inputs.inverse_dynamics = nullptr;
  tau = *inputs.tau;
  state_dot = *inputs.state_dot;
}

void PythonVelocityLaw::signalValue(int signal, const Eigen::Ref<const VecX>& state,
                                    VecX& out) const {
  *inputs_->state = state;
  const VelocityLawSignal& s = signals_[static_cast<std::size_t>(signal)];
  py::gil_scoped_acquire gil;
  try {
    copyChecked(signal_value_(signal, inputs_->state_array), out, s.size,
                "velocity law '" + name_ + "': signal_value for " + s.path);
  } catch (py::error_already_set& e) {
    fail("signal_value", e);
  } catch (const py::cast_error& e) {
    throw NumericalError("velocity law '" + name_ + "': signal_value for " + s.path +
                         " gave no array of numbers: " + e.what());
  }
}

}  // namespace aiauv::python
