// The cost of a velocity law written in Python (python/python_velocity_law.cpp, docs/python.md,
// "Cost"), beside the built-in SMC, with an embedded interpreter:
//   BM_VelocityLawEvaluate/builtin_smc   FirstOrderSmc::evaluate
//   BM_VelocityLawEvaluate/python_noop   a Python law whose evaluate does nothing: the adapter's
//                                        own cost (copies, the GIL, one Python call)
//   BM_VelocityLawEvaluate/python_smc    the SMC of examples/python_law/smc_law.py
//   BM_ClosedLoopRhs/SMC_python          one closed-loop right-hand side of fig2_smc_fast with
//                                        the Python SMC (compare BM_ClosedLoopRhs/SMC of
//                                        aiauv_bench)
// The laws are defined below in Python without the aiauv package (the adapter needs only the
// attributes of the interface), with the code of smc_law.py.
#include <pybind11/embed.h>

#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include "aiauv/control/velocity_controllers.hpp"
#include "aiauv/version.hpp"
#include "closed_loop_fixture.hpp"
#include "python_velocity_law.hpp"

namespace py = pybind11;

PYBIND11_EMBEDDED_MODULE(aiauv_bench_law, m) { aiauv::python::registerLawInputs(m); }

namespace {

const char* const kLaws = R"(
import numpy as np

class Noop:
    name = "python_noop"
    needs = ("restoring_term",)
    def evaluate(self, inputs, state, tau, state_dot):
        pass

class PythonSmc:
    name = "python_smc"
    needs = ("restoring_term",)
    default_restoring_scale = 1.0
    def __init__(self, dim, gains):
        self.dim = dim
        self.k = np.broadcast_to(np.asarray(gains["k"], dtype=float), (dim,)).copy()
        self.k_d = np.broadcast_to(np.asarray(gains["k_d"], dtype=float), (dim,)).copy()
        self.phi = np.broadcast_to(np.asarray(gains["phi"], dtype=float), (dim,)).copy()
        self._switch = np.empty(dim)
    def evaluate(self, inputs, state, tau, state_dot):
        s = inputs.s
        np.clip(s / self.phi, -1.0, 1.0, out=self._switch)
        tau[:] = inputs.g_hat - self.k_d * s - self.k * self._switch

GAINS = {"k": [50.0] * 6 + [75.0] * 8, "k_d": [30.0] * 6 + [45.0] * 8, "phi": 0.07}
)";

constexpr int kDim = 14;

/// The interpreter, started once for the whole benchmark binary; the GIL released between
/// calls, as during a run.
struct Interpreter {
  Interpreter() {
    py::module_::import("aiauv_bench_law");
    py::exec(kLaws, globals);
    release = std::make_unique<py::gil_scoped_release>();
  }
  py::scoped_interpreter guard;
  py::dict globals = py::globals();
  std::unique_ptr<py::gil_scoped_release> release;
};

Interpreter& interpreter() {
  static Interpreter* it = new Interpreter();  // never finalised: benchmarks end with exit
  return *it;
}

std::shared_ptr<aiauv::VelocityLaw> pythonLaw(const char* expression) {
  Interpreter& it = interpreter();
  py::gil_scoped_acquire gil;
  py::object law = py::eval(expression, it.globals);
  return std::make_shared<aiauv::python::PythonVelocityLaw>(law, kDim);
}

void benchEvaluate(benchmark::State& bench, const aiauv::VelocityLaw& law) {
  aiauv::VecX s = aiauv::VecX::LinSpaced(kDim, -0.2, 0.2);
  aiauv::VecX g_hat = aiauv::VecX::LinSpaced(kDim, -3.0, 3.0);
  aiauv::VelocityLawInputs in;
  in.s = &s;
  in.g_hat = &g_hat;
  in.restoring_on = true;
  aiauv::VecX state(0), state_dot(0), tau(kDim);
  for (auto _ : bench) {
    law.evaluate(in, state, tau, state_dot);
    benchmark::DoNotOptimize(tau.data());
  }
  bench.SetLabel(aiauv::buildType());
}

void BM_BuiltinSmc(benchmark::State& bench) {
  aiauv::SmcGains gains;
  gains.k = aiauv::VecX::Constant(kDim, 75.0);
  gains.k.head(6).setConstant(50.0);
  gains.k_d = aiauv::VecX::Constant(kDim, 45.0);
  gains.k_d.head(6).setConstant(30.0);
  gains.phi = aiauv::VecX::Constant(kDim, 0.07);
  benchEvaluate(bench, aiauv::FirstOrderSmc(kDim, gains));
}
BENCHMARK(BM_BuiltinSmc)->Name("BM_VelocityLawEvaluate/builtin_smc");

void BM_PythonNoop(benchmark::State& bench) { benchEvaluate(bench, *pythonLaw("Noop()")); }
BENCHMARK(BM_PythonNoop)->Name("BM_VelocityLawEvaluate/python_noop");

void BM_PythonSmc(benchmark::State& bench) {
  benchEvaluate(bench, *pythonLaw("PythonSmc(14, GAINS)"));
}
BENCHMARK(BM_PythonSmc)->Name("BM_VelocityLawEvaluate/python_smc");

void BM_ClosedLoopRhsPythonSmc(benchmark::State& bench) {
  std::shared_ptr<aiauv::VelocityLaw> law = pythonLaw("PythonSmc(14, GAINS)");
  aiauv::bench::PaperClosedLoop cl("scenarios/paper/fig2_smc_fast.yaml", {}, 12.0,
                                   [&law](aiauv::Scenario& sc) { sc.dynamic_control.law = law; });
  for (auto _ : bench) {
    cl.rhs();
    benchmark::DoNotOptimize(cl.x_dot.data());
  }
  bench.SetLabel(std::string("scenarios/paper/fig2_smc_fast.yaml, ") + aiauv::buildType());
}
BENCHMARK(BM_ClosedLoopRhsPythonSmc)->Name("BM_ClosedLoopRhs/SMC_python");

}  // namespace

BENCHMARK_MAIN();
