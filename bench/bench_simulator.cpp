// End-to-end simulator benchmarks: a 100 s open-loop run of the Table 1 robot
// (scenarios/examples/open_loop_surge.yaml, HDF5 output at 50 Hz included) with fixed-step RK4
// at h = 1e-4 s (the paper's step) and with CVODE BDF at rtol 1e-6; and the closed loops of the
// paper study (scenarios/paper/: SRMTP + velocity law + allocation, 20 Hz output), RK4 at 1e-4 s
// over 20 s and the fast variants over the whole 160 s. Reported per run: wall time, real-time
// factor, right-hand-side evaluations per simulated second and microseconds per evaluation
// (wall time / evaluations, so it includes the integrator's own work).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/app/scenario_runner.hpp"
#include "aiauv/version.hpp"

namespace {

using namespace aiauv;

void runScenarioBench(benchmark::State& bench, const std::string& relative_path,
                      const std::vector<ScenarioOverride>& overrides) {
  const Scenario scenario =
      loadScenario(std::string(AIAUV_SOURCE_DIR) + "/" + relative_path, overrides);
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

void runOpenLoop(benchmark::State& bench, std::vector<ScenarioOverride> overrides) {
  overrides.push_back({"duration_s", "100"});
  runScenarioBench(bench, "scenarios/examples/open_loop_surge.yaml", overrides);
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

// The paper's closed loops. SMC: one kinematic-layer evaluation per RHS; PID and feedback
// linearisation: three (zeta_r_dot by a central difference).
void BM_PaperSmc20s_Rk4(benchmark::State& bench) {
  runScenarioBench(bench, "scenarios/paper/fig2_smc.yaml", {{"duration_s", "20"}});
}
BENCHMARK(BM_PaperSmc20s_Rk4)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3);

void BM_PaperPid20s_Rk4(benchmark::State& bench) {
  runScenarioBench(bench, "scenarios/paper/fig4_pid.yaml", {{"duration_s", "20"}});
}
BENCHMARK(BM_PaperPid20s_Rk4)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3);

void BM_PaperSmc160s_CvodeBdf(benchmark::State& bench) {
  runScenarioBench(bench, "scenarios/paper/fig2_smc_fast.yaml", {});
}
BENCHMARK(BM_PaperSmc160s_CvodeBdf)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5);

void BM_PaperGsta160s_Rk4h5e4(benchmark::State& bench) {
  runScenarioBench(bench, "scenarios/paper/fig3_gsta_fast.yaml", {});
}
BENCHMARK(BM_PaperGsta160s_Rk4h5e4)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3);

}  // namespace

BENCHMARK_MAIN();
