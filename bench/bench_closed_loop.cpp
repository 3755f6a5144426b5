// One evaluation of the closed-loop right-hand side (ClosedLoop::rhs: the controller's SRMTP,
// velocity law and allocation, then the plant's actuators and forward dynamics) of the paper
// scenarios, at the representative state of closed_loop_fixture.hpp (t = 12 s of the run). The
// issue-14 targets: <= 5 us for SMC and GSTA, <= 6 us for PID and FL (one core, Release).
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "closed_loop_fixture.hpp"
#include "aiauv/version.hpp"

namespace {

void benchClosedLoopRhs(benchmark::State& bench, const char* scenario,
                        std::vector<aiauv::ScenarioOverride> overrides = {}) {
  aiauv::bench::PaperClosedLoop cl(scenario, overrides);
  for (auto _ : bench) {
    cl.rhs();
    benchmark::DoNotOptimize(cl.x_dot.data());
  }
  bench.SetLabel(std::string(scenario) + ", " + aiauv::buildType());
}

BENCHMARK_CAPTURE(benchClosedLoopRhs, SMC, "scenarios/paper/fig2_smc_fast.yaml")
    ->Name("BM_ClosedLoopRhs/SMC");
#ifdef AIAUV_BENCH_SMC_PLUGIN
// The same SMC as a plug-in (tests/plugins/smc_plugin.cpp, built as a user builds one): the
// target is BM_ClosedLoopRhs/SMC within 5 % (docs/extending.md, "What each way costs").
const std::vector<aiauv::ScenarioOverride> kSmcPlugin = {
    {"controller",
     "{type: plugin, library: " AIAUV_BENCH_SMC_PLUGIN ", gains: {k: [50, 50, 50, 50, 50, 50, "
     "75, 75, 75, 75, 75, 75, 75, 75], k_d: [30, 30, 30, 30, 30, 30, 45, 45, 45, 45, 45, 45, 45, "
     "45], phi: 0.07}, allocation: {mode: damped, damping: 0.02}}"}};
BENCHMARK_CAPTURE(benchClosedLoopRhs, SMC_plugin, "scenarios/paper/fig2_smc_fast.yaml",
                  kSmcPlugin)
    ->Name("BM_ClosedLoopRhs/SMC_plugin");
#endif
BENCHMARK_CAPTURE(benchClosedLoopRhs, GSTA, "scenarios/paper/fig3_gsta_fast.yaml")
    ->Name("BM_ClosedLoopRhs/GSTA");
BENCHMARK_CAPTURE(benchClosedLoopRhs, PID, "scenarios/paper/fig4_pid_fast.yaml")
    ->Name("BM_ClosedLoopRhs/PID");
BENCHMARK_CAPTURE(benchClosedLoopRhs, FL, "scenarios/paper/fig5_fl_alloc_fast.yaml")
    ->Name("BM_ClosedLoopRhs/FL");
BENCHMARK_CAPTURE(benchClosedLoopRhs, FL_ideal, "scenarios/paper/fig6_fl_ideal_fast.yaml")
    ->Name("BM_ClosedLoopRhs/FL_ideal");
// The laws that use zeta_r_dot with the former central difference (two more kinematic-layer
// evaluations per RHS), for the cost of the exact rate (docs/performance.md, "Exact zeta_r_dot").
const std::vector<aiauv::ScenarioOverride> kCentralDifference = {
    {"controller.zeta_r_dot", "central_difference"}};
BENCHMARK_CAPTURE(benchClosedLoopRhs, PID_cd, "scenarios/paper/fig4_pid_fast.yaml",
                  kCentralDifference)
    ->Name("BM_ClosedLoopRhs/PID_central_difference");
BENCHMARK_CAPTURE(benchClosedLoopRhs, FL_cd, "scenarios/paper/fig5_fl_alloc_fast.yaml",
                  kCentralDifference)
    ->Name("BM_ClosedLoopRhs/FL_central_difference");
BENCHMARK_CAPTURE(benchClosedLoopRhs, FL_ideal_cd, "scenarios/paper/fig6_fl_ideal_fast.yaml",
                  kCentralDifference)
    ->Name("BM_ClosedLoopRhs/FL_ideal_central_difference");

}  // namespace
