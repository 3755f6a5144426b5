// Study planning and robot validation against the size of the study and of the robot
// (docs/sweeps.md, "Cost"): both must grow linearly.
//   BM_PlanStudyCases/N     planStudy of N grid cases of a short scenario (validated and
//                           written case by case): time per case flat in N
//   BM_PlanRelativeLinks/N  planStudy of 4 cases with a relative axis over links[*] of an
//                           N-link chain: time per link flat in N (it was quadratic)
//   BM_ValidateChain/N      parse and validate an N-link chain robot and build its model
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>

#include "aiauv/app/study.hpp"
#include "aiauv/io/robot_loader.hpp"

namespace {

namespace fs = std::filesystem;

/// A directory under the temporary directory, removed at the end.
struct ScratchDir {
  fs::path path;
  ScratchDir() {
    path = fs::temp_directory_path() / ("aiauv_bench_study_" + std::to_string(::getpid()));
    fs::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return (path / name).string();
  }
};

/// A chain robot of n cylinders joined by yaw joints, as a robot file's text.
std::string chainRobot(int n) {
  std::string out =
      "name: chain\nlinks:\n  - {name: l1, length_m: 0.1, radius_m: 0.05, mass_kg: 1.0}\n";
  for (int i = 2; i <= n; ++i)
    out += "  - {name: l" + std::to_string(i) + ", parent: l" + std::to_string(i - 1) +
           ", length_m: 0.1, radius_m: 0.05, mass_kg: 1.0, joint: {name: j" +
           std::to_string(i - 1) + ", axis: [0, 0, 1]}}\n";
  return out;
}

std::string chainScenario(const std::string& robot_file) {
  return "name: chain\nrobot: " + robot_file +
         "\nduration_s: 1\nintegrator: {method: rk4, step_s: 1.0e-3}\noutput: {rate_hz: 10}\n";
}

void planOnce(benchmark::State& state, const ScratchDir& dir, const aiauv::Study& study) {
  int k = 0;
  for (auto _ : state) {
    const std::string out = (dir.path / ("plan" + std::to_string(k++))).string();
    const aiauv::StudyPlan plan = aiauv::planStudy(study, out, "aiauv-sim");
    benchmark::DoNotOptimize(plan.cases.size());
    state.PauseTiming();
    fs::remove_all(out);
    state.ResumeTiming();
  }
}

void BM_PlanStudyCases(benchmark::State& state) {
  const int cases = static_cast<int>(state.range(0));
  const ScratchDir dir;
  const std::string scenario = dir.write("robot.yaml", chainRobot(9));
  const std::string base = dir.write("base.yaml", chainScenario(scenario));
  const std::string study_file = dir.write(
      "study.yaml", "name: b\nscenario: " + base +
                        "\naxes:\n  - {key: integrator.step_s, linspace: [1.0e-3, 2.0e-3, " +
                        std::to_string(cases) + "]}\n");
  const aiauv::Study study = aiauv::loadStudy(study_file);
  planOnce(state, dir, study);
  state.SetItemsProcessed(state.iterations() * cases);
  state.SetComplexityN(cases);
}
BENCHMARK(BM_PlanStudyCases)
    ->Arg(16)
    ->Arg(64)
    ->Arg(256)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

void BM_PlanRelativeLinks(benchmark::State& state) {
  const int links = static_cast<int>(state.range(0));
  const ScratchDir dir;
  const std::string robot = dir.write("robot.yaml", chainRobot(links));
  const std::string base = dir.write("base.yaml", chainScenario(robot));
  const std::string study_file = dir.write(
      "study.yaml", "name: b\nscenario: " + base +
                        "\nsamples: 4\naxes:\n  - {key: 'links[*].length_m', target: plant, "
                        "relative: true, uniform: [-0.2, 0.2]}\n");
  const aiauv::Study study = aiauv::loadStudy(study_file);
  planOnce(state, dir, study);
  state.SetItemsProcessed(state.iterations() * links);
  state.SetComplexityN(links);
}
BENCHMARK(BM_PlanRelativeLinks)
    ->Arg(25)
    ->Arg(100)
    ->Arg(400)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

void BM_ValidateChain(benchmark::State& state) {
  const int links = static_cast<int>(state.range(0));
  const std::string text = chainRobot(links);
  for (auto _ : state) {
    const aiauv::RobotModel model(aiauv::parseRobotDescription(text, "chain.yaml"));
    benchmark::DoNotOptimize(model.numLinks());
  }
  state.SetItemsProcessed(state.iterations() * links);
  state.SetComplexityN(links);
}
BENCHMARK(BM_ValidateChain)
    ->Arg(1000)
    ->Arg(4000)
    ->Arg(16000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

}  // namespace

BENCHMARK_MAIN();
