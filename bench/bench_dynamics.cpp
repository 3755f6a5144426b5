// Plant-model benchmarks on the paper's Table 1 robot (14 DOF, 7 thrusters) at random states.
// The headline number is BM_ForwardDynamics: one full evaluation of the plant as the simulator
// calls it (kinematics, M, bias, drag, restoring, thruster map B, tau = B u and the solve).
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <random>

#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/math/dense_cholesky.hpp"
#include "aiauv/version.hpp"

namespace {

using namespace aiauv;

const RobotModel& table1() {
  static const RobotModel model =
      loadRobotModel(std::string(AIAUV_SOURCE_DIR) + "/configs/robots/eelume_table1.yaml");
  return model;
}

std::vector<PlantState> randomStates(const RobotModel& model, int count) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<PlantState> states;
  for (int i = 0; i < count; ++i) {
    PlantState s = PlantState::zero(model);
    s.config.p_world_base_m = Vec3(U(rng), U(rng), U(rng));
    s.config.q_world_base = Quat(Vec4(U(rng), U(rng), U(rng), U(rng)).normalized());
    for (int j = 0; j < model.numJoints(); ++j)
      s.config.joint_angles_rad[j] = 0.8 * U(rng);
    for (int k = 0; k < model.numVelocities(); ++k)
      s.zeta[k] = 0.5 * U(rng);
    states.push_back(s);
  }
  return states;
}

void BM_ForwardDynamics(benchmark::State& bench) {
  const RobotModel& model = table1();
  DynamicsWorkspace ws(model);
  const auto states = randomStates(model, 64);
  const VecX u = VecX::Constant(model.numInputs(), 10.0);
  VecX tau(model.numVelocities()), zeta_dot(model.numVelocities());
  size_t i = 0;
  for (auto _ : bench) {
    const PlantState& s = states[i++ % states.size()];
    updateKinematics(model, ws, s.config);
    computeActuationMatrix(model, ws);
    applyActuationMatrix(ws.actuation_matrix, model.numThrusters(), u, tau);  // as the plant does
    forwardDynamicsAfterKinematics(model, ws, s.zeta, tau, zeta_dot);
    benchmark::DoNotOptimize(zeta_dot.data());
  }
  bench.SetLabel(std::string("Table 1, ") + buildType());
}
BENCHMARK(BM_ForwardDynamics);

/// Runs `stage` once per iteration on the next of 64 random states, after kinematics (and
/// twists, when with_velocities), so every stage benchmark measures the same way.
template <typename Stage>
void benchStage(benchmark::State& bench, bool with_velocities, Stage stage) {
  const RobotModel& model = table1();
  DynamicsWorkspace ws(model);
  const auto states = randomStates(model, 64);
  size_t i = 0;
  for (auto _ : bench) {
    const PlantState& s = states[i++ % states.size()];
    updateKinematics(model, ws, s.config);
    if (with_velocities) updateVelocities(model, ws, s.zeta);
    stage(model, ws);
  }
}

void BM_Kinematics(benchmark::State& bench) {
  benchStage(bench, true, [](const RobotModel&, DynamicsWorkspace& ws) {
    benchmark::DoNotOptimize(ws.nu_link.data());
  });
}
BENCHMARK(BM_Kinematics);

void BM_MassMatrix(benchmark::State& bench) {
  benchStage(bench, false, [](const RobotModel& m, DynamicsWorkspace& ws) {
    computeMassMatrix(m, ws);
    benchmark::DoNotOptimize(ws.mass_matrix.data());
  });
}
BENCHMARK(BM_MassMatrix);

void BM_NonlinearForce(benchmark::State& bench) {
  benchStage(bench, true, [](const RobotModel& m, DynamicsWorkspace& ws) {
    computeNonlinearForce(m, ws);
    benchmark::DoNotOptimize(ws.nonlinear_force.data());
  });
}
BENCHMARK(BM_NonlinearForce);

void BM_Drag(benchmark::State& bench) {
  benchStage(bench, true, [](const RobotModel& m, DynamicsWorkspace& ws) {
    computeDragForce(m, ws);
    benchmark::DoNotOptimize(ws.drag_force.data());
  });
}
BENCHMARK(BM_Drag);

/// The 14 x 14 mass matrix at the first random state: the matrix every solve benchmark factors.
MatX benchMassMatrix() {
  const RobotModel& model = table1();
  DynamicsWorkspace ws(model);
  updateKinematics(model, ws, randomStates(model, 1)[0].config);
  computeMassMatrix(model, ws);
  return ws.mass_matrix;
}

/// Factor and solve M x = 1 per iteration, storage allocated before the loop. The project's
/// dense Cholesky (dense_cholesky.hpp, as forwardDynamics uses it) against Eigen's dense LLT and
/// LDLT of dynamic size, for the speed claim of dense_cholesky.hpp.
void BM_MassMatrixSolve(benchmark::State& bench) {
  const MatX M = benchMassMatrix();
  MatX L(M.rows(), M.cols());
  const VecX rhs = VecX::Ones(M.rows());
  VecX x(M.rows());
  for (auto _ : bench) {
    L = M;
    choleskyFactorInPlace(L);
    x = rhs;
    choleskySolveInPlace(L, x);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_MassMatrixSolve);

template <typename Decomposition>
void benchEigenMassMatrixSolve(benchmark::State& bench) {
  const MatX M = benchMassMatrix();
  Decomposition decomposition(M.rows());
  const VecX rhs = VecX::Ones(M.rows());
  VecX x(M.rows());
  for (auto _ : bench) {
    decomposition.compute(M);
    x = rhs;
    decomposition.solveInPlace(x);
    benchmark::DoNotOptimize(x.data());
  }
}

void BM_MassMatrixSolveEigenLLT(benchmark::State& bench) {
  benchEigenMassMatrixSolve<Eigen::LLT<MatX>>(bench);
}
BENCHMARK(BM_MassMatrixSolveEigenLLT);

void BM_MassMatrixSolveEigenLDLT(benchmark::State& bench) {
  benchEigenMassMatrixSolve<Eigen::LDLT<MatX>>(bench);
}
BENCHMARK(BM_MassMatrixSolveEigenLDLT);

void BM_ActuationMatrix(benchmark::State& bench) {
  benchStage(bench, false, [](const RobotModel& m, DynamicsWorkspace& ws) {
    computeActuationMatrix(m, ws);
    benchmark::DoNotOptimize(ws.actuation_matrix.data());
  });
}
BENCHMARK(BM_ActuationMatrix);

}  // namespace

BENCHMARK_MAIN();
