// MuJoCo beside us (issue 14): the Table 1 chain in MuJoCo (mjcf_from_model.hpp) stepped open
// loop with RK4 at h = 1e-4 s, timed in the same process run as our open-loop plant (RK4,
// 1e-4 s) and our SMC closed loop (RK4, 1e-4 s, fig2_smc at t = 12 s), and mj_forward alone
// against our forward dynamics; the ratios at the end (from the medians of CPU time). Every
// stepping benchmark integrates 0.2 s (2000 steps) from the same state per iteration.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "../closed_loop_fixture.hpp"
#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/math/rotation.hpp"
#include "aiauv/sim/integrator.hpp"
#include "mjcf_from_model.hpp"

namespace {

using namespace aiauv;
constexpr double kStep = 1e-4;
constexpr int kSteps = 2000;

bench::PaperClosedLoop& smcLoop() {
  static bench::PaperClosedLoop cl("scenarios/paper/fig2_smc.yaml");
  return cl;
}

/// The plant state of the SMC run at t = 12 s: every plant benchmark starts there.
const PlantState& plantState() {
  static const PlantState s = [] {
    bench::PaperClosedLoop& cl = smcLoop();
    PlantState p = PlantState::zero(*cl.plant);
    unpackState(*cl.plant, cl.x.head(cl.loop->plantStateSize()), p);
    return p;
  }();
  return s;
}

struct MuJoCo {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  MuJoCo() {
    const RobotModel& model = *smcLoop().plant;
    const auto path = std::filesystem::temp_directory_path() / "aiauv_bench_table1.xml";
    std::ofstream(path) << bench::mjcfFromModel(model, kStep);
    char error[1000] = "";
    m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    std::filesystem::remove(path);
    if (!m) throw std::runtime_error(std::string("MuJoCo: ") + error);
    d = mj_makeData(m);
  }
  ~MuJoCo() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  /// Our state in MuJoCo's coordinates: free joint [p; quat w x y z], its velocity [v_world;
  /// w_body], then the hinges (same angles and rates).
  void setState(const PlantState& s) const {
    mj_resetData(m, d);
    const auto& c = s.config;
    for (int i = 0; i < 3; ++i)
      d->qpos[i] = c.p_world_base_m[i];
    d->qpos[3] = c.q_world_base.w();
    d->qpos[4] = c.q_world_base.x();
    d->qpos[5] = c.q_world_base.y();
    d->qpos[6] = c.q_world_base.z();
    const Vec3 v_world = c.q_world_base.toRotationMatrix() * s.zeta.head<3>();
    for (int i = 0; i < 3; ++i) {
      d->qvel[i] = v_world[i];
      d->qvel[3 + i] = s.zeta[3 + i];
    }
    for (int j = 0; j < c.joint_angles_rad.size(); ++j) {
      d->qpos[7 + j] = c.joint_angles_rad[j];
      d->qvel[6 + j] = s.zeta[6 + j];
    }
  }
};

MuJoCo& mujoco() {
  static MuJoCo mj;
  return mj;
}

void BM_MuJoCoPlantRk4(benchmark::State& bench) {
  MuJoCo& mj = mujoco();
  for (auto _ : bench) {
    mj.setState(plantState());
    for (int k = 0; k < kSteps; ++k)
      mj_step(mj.m, mj.d);
    benchmark::DoNotOptimize(mj.d->qacc);
  }
  bench.counters["real_time_factor"] =
      benchmark::Counter(kSteps * kStep, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_MuJoCoPlantRk4)->Unit(benchmark::kMillisecond);

void BM_OurPlantRk4(benchmark::State& bench) {
  const RobotModel& model = *smcLoop().plant;
  DynamicsWorkspace ws(model);
  PlantState scratch = PlantState::zero(model);
  const VecX tau = VecX::Zero(model.numVelocities());  // the bare plant, as MuJoCo's
  const int n = packedStateSize(model);
  auto rk4 = makeRk4Integrator(
      [&](double, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> x_dot) {
        plantStateDerivative(model, ws, scratch, x, tau, x_dot);
      },
      n, kStep);
  VecX x0(n), x(n);
  packState(plantState(), x0);
  for (auto _ : bench) {
    x = x0;
    rk4->reset(0.0, x);
    rk4->advanceTo(kSteps * kStep, x);
    benchmark::DoNotOptimize(x.data());
  }
  bench.counters["real_time_factor"] =
      benchmark::Counter(kSteps * kStep, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_OurPlantRk4)->Unit(benchmark::kMillisecond);

void BM_OurSmcClosedLoopRk4(benchmark::State& bench) {
  bench::PaperClosedLoop& cl = smcLoop();
  ClosedLoop& loop = *cl.loop;
  auto rk4 = makeRk4Integrator(
      [&](double t, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> x_dot) {
        loop.rhs(t, x, x_dot);
      },
      loop.stateSize(), kStep);
  VecX x = cl.x;
  for (auto _ : bench) {
    x = cl.x;
    rk4->reset(cl.t, x);
    rk4->advanceTo(cl.t + kSteps * kStep, x);
    benchmark::DoNotOptimize(x.data());
  }
  bench.counters["real_time_factor"] =
      benchmark::Counter(kSteps * kStep, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_OurSmcClosedLoopRk4)->Unit(benchmark::kMillisecond);

void BM_MjForward(benchmark::State& bench) {
  MuJoCo& mj = mujoco();
  mj.setState(plantState());
  for (auto _ : bench) {
    mj_forward(mj.m, mj.d);
    benchmark::DoNotOptimize(mj.d->qacc);
  }
}
BENCHMARK(BM_MjForward);

void BM_OurForwardDynamics(benchmark::State& bench) {
  // As BM_ForwardDynamics of bench_dynamics.cpp: kinematics, B(q), tau = B u and the solve.
  const RobotModel& model = *smcLoop().plant;
  DynamicsWorkspace ws(model);
  const PlantState& s = plantState();
  const VecX u = VecX::Constant(model.numInputs(), 10.0);
  VecX tau(model.numVelocities()), zeta_dot(model.numVelocities());
  for (auto _ : bench) {
    updateKinematics(model, ws, s.config);
    computeActuationMatrix(model, ws);
    applyActuationMatrix(ws.actuation_matrix, model.numThrusters(), u, tau);  // as the plant does
    forwardDynamicsAfterKinematics(model, ws, s.zeta, tau, zeta_dot);
    benchmark::DoNotOptimize(zeta_dot.data());
  }
}
BENCHMARK(BM_OurForwardDynamics);

/// The console report, and the median CPU time of each benchmark for the ratios.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> median_cpu_ns;
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      const bool single = r.run_type == Run::RT_Iteration && r.repetitions <= 1;
      if (median || single)
        median_cpu_ns[r.run_name.function_name] =
            r.GetAdjustedCPUTime() * (r.time_unit == benchmark::kMillisecond ? 1e6 : 1.0);
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::printf("MuJoCo %d (header %d); chain: %s, %d DOF, RK4 h = %g s\n", mj_version(),
              mjVERSION_HEADER, smcLoop().plant->name().c_str(), smcLoop().plant->numVelocities(),
              kStep);
  {
    const MuJoCo& mj = mujoco();
    double mass = 0.0;
    for (int b = 0; b < mj.m->nbody; ++b)
      mass += mj.m->body_mass[b];
    std::printf("MuJoCo model: %d bodies, nv = %d, mass %.2f kg (ours %.2f kg)\n",
                mj.m->nbody - 1, mj.m->nv, mass, [] {
                  double m = 0.0;
                  for (const LinkModel& l : smcLoop().plant->links())
                    m += l.mass_kg;
                  return m;
                }());
  }
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto& t = reporter.median_cpu_ns;
  auto ratio = [&](const char* what, const char* a, const char* b) {
    if (t.count(a) && t.count(b))
      std::printf("%-62s %6.2f\n", what, t.at(a) / t.at(b));
  };
  std::printf("\nRatios of CPU time (> 1: ours is faster):\n");
  ratio("MuJoCo bare plant RK4 / our bare plant RK4", "BM_MuJoCoPlantRk4", "BM_OurPlantRk4");
  ratio("MuJoCo bare plant RK4 / our SMC closed loop RK4 (target >= 1)", "BM_MuJoCoPlantRk4",
        "BM_OurSmcClosedLoopRk4");
  ratio("mj_forward / our forward dynamics", "BM_MjForward", "BM_OurForwardDynamics");
  benchmark::Shutdown();
  return 0;
}
