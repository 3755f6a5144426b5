// End-to-end simulator benchmarks: a 100 s open-loop run of the Table 1 robot
// (scenarios/examples/open_loop_surge.yaml, HDF5 output at 50 Hz included) with fixed-step RK4
// at h = 1e-4 s (the paper's step) and with CVODE BDF at rtol 1e-6. Reported per run: wall
// time, real-time factor, right-hand-side evaluations per simulated second and microseconds
// per evaluation (wall time / evaluations, so it includes the integrator's own work).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "aiauv/io/scenario_loader.hpp"
#include "aiauv/io/scenario_runner.hpp"
#include "aiauv/version.hpp"

namespace {

using namespace aiauv;

void runOpenLoop(benchmark::State& bench, std::vector<ScenarioOverride> overrides) {
  const std::string scenario_path =
      std::string(AIAUV_SOURCE_DIR) + "/scenarios/examples/open_loop_surge.yaml";
  overrides.push_back({"duration_s", "100"});
  const Scenario scenario = loadScenario(scenario_path, overrides);
  const std::string out =
      (std::filesystem::temp_directory_path() / "aiauv_bench_open_loop.h5").string();
  ScenarioRunResult r;
  for (auto _ : bench) {
    RunOptions options;
    options.output_path = out;
    r = runScenario(scenario, options);
    if (r.run.status != RunStatus::kCompleted) bench.SkipWithError(r.run.message.c_str());
  }
  std::filesystem::remove(out);
  const double wall = r.run.wall_time_s, sim = r.run.end_time_s;
  const double evals = static_cast<double>(r.stats.rhs_evaluations);
  bench.counters["real_time_factor"] = sim / wall;
  bench.counters["rhs_per_sim_s"] = evals / sim;
  bench.counters["us_per_rhs"] = 1e6 * wall / evals;
  bench.counters["steps"] = static_cast<double>(r.stats.steps);
  bench.SetLabel(r.integrator + ", " + buildType());
}

void BM_OpenLoop100s_Rk4(benchmark::State& bench) {
  runOpenLoop(bench, {{"integrator.method", "rk4"}, {"integrator.step_s", "1e-4"}});
}
BENCHMARK(BM_OpenLoop100s_Rk4)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3);

void BM_OpenLoop100s_CvodeBdf(benchmark::State& bench) {
  runOpenLoop(bench, {{"integrator.method", "cvode_bdf"},
                      {"integrator.rtol", "1e-6"},
                      {"integrator.atol", "1e-8"}});
}
BENCHMARK(BM_OpenLoop100s_CvodeBdf)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5);

void BM_OpenLoop100s_CvodeAdams(benchmark::State& bench) {
  runOpenLoop(bench, {{"integrator.method", "cvode_adams"},
                      {"integrator.rtol", "1e-6"},
                      {"integrator.atol", "1e-8"}});
}
BENCHMARK(BM_OpenLoop100s_CvodeAdams)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5);

}  // namespace

BENCHMARK_MAIN();
