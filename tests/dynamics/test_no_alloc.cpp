// The hot path does not allocate once a workspace exists (workspace.hpp). Allocations are
// counted by tests/support/allocation_counter.hpp (operator new and, on glibc, malloc).
#include <atomic>
#include <cstdlib>
#include <functional>
#include <new>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/actuation/saturation.hpp"
#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"
#include "support/allocation_counter.hpp"
#include "support/test_robots.hpp"

namespace aiauv::test {
namespace {

using Counts = AllocationCounts;

std::vector<RobotCase> allocationCases() {
  return {
      {"Eelume", [] { return eelumeTable1(); }},
      {"EelumeCurrentCentreBase",
       [] { return withCurrent(withBaseLink(eelumeTable1(), "link5"), Vec3(0.3, -0.1, 0.05)); }},
      {"Tree", [] { return branchedTree(); }},
  };
}

class DynamicsNoAlloc : public ::testing::TestWithParam<RobotCase> {
 protected:
  DynamicsNoAlloc() : model_(GetParam().make()), ws_(model_) {}
  RobotModel model_;
  DynamicsWorkspace ws_;
};

TEST_P(DynamicsNoAlloc, CountingWorks) {
  AIAUV_SKIP_IF_ASAN();
  const Counts c = countAllocations([] {
    int* volatile p = new int(3);
    delete p;
    Eigen::VectorXd v(50);
    v.setZero();
    void* volatile sink = v.data();
    (void)sink;
  });
  EXPECT_EQ(c.news, 1);
  if (countsMalloc()) {
    EXPECT_GE(c.mallocs, 2);
  }
}

TEST_P(DynamicsNoAlloc, ForwardDynamicsAndActuationMatrix) {
  AIAUV_SKIP_IF_ASAN();
  std::mt19937 rng(41u);
  const PlantState state = randomState(model_, rng);
  const VecX tau = randomVector(rng, model_.numVelocities(), 10.0);
  VecX zeta_dot(model_.numVelocities());
  auto hot = [&] {
    forwardDynamics(model_, ws_, state, tau, zeta_dot);
    computeActuationMatrix(model_, ws_);
  };
  hot();  // warm-up
  const Counts c = countAllocations(hot);
  EXPECT_EQ(c.news, 0) << "operator new calls";
  EXPECT_EQ(c.mallocs, 0) << "malloc/calloc/realloc calls";
}

TEST_P(DynamicsNoAlloc, OtherStagesOfTheHotPath) {
  AIAUV_SKIP_IF_ASAN();
  std::mt19937 rng(42u);
  const PlantState state = randomState(model_, rng);
  const int nv = model_.numVelocities();
  const VecX tau = randomVector(rng, nv, 10.0);
  const VecX zeta_dot_in = randomVector(rng, nv, 1.0);
  VecX out(nv);
  VecX x(packedStateSize(model_)), x_dot(packedStateSize(model_));
  packState(state, x);
  PlantState scratch = PlantState::zero(model_);
  const VecX u_command = randomVector(rng, model_.numInputs(), 200.0);
  VecX u_saturated(model_.numInputs());

  struct Stage {
    const char* name;
    std::function<void()> run;
  };
  const std::vector<Stage> stages = {
      {"updateKinematics", [&] { updateKinematics(model_, ws_, state.config); }},
      {"updateVelocities", [&] { updateVelocities(model_, ws_, state.zeta); }},
      {"computeMassMatrix", [&] { computeMassMatrix(model_, ws_); }},
      {"computeNonlinearForce", [&] { computeNonlinearForce(model_, ws_); }},
      {"computeBias/Drag/RestoringForce",
       [&] {
         computeBiasForce(model_, ws_);
         computeDragForce(model_, ws_);
         computeRestoringForce(model_, ws_);
       }},
      {"inverseDynamics", [&] { inverseDynamics(model_, ws_, zeta_dot_in, out); }},
      {"plantStateDerivative", [&] { plantStateDerivative(model_, ws_, scratch, x, tau, x_dot); }},
      // Plain assignment of a same-size state copies into the existing storage (the closed
      // loop's and the controllers' copies of the measured state rely on it).
      {"PlantState assignment", [&] { scratch = state; }},
      {"Configuration assignment", [&] { scratch.config = state.config; }},
      {"saturateInputs", [&] { saturateInputs(model_, u_command, u_saturated); }},
  };
  for (const Stage& s : stages) {
    s.run();  // warm-up
    const Counts c = countAllocations(s.run);
    EXPECT_EQ(c.news, 0) << s.name << ": operator new calls";
    EXPECT_EQ(c.mallocs, 0) << s.name << ": malloc calls";
  }
}

INSTANTIATE_TEST_SUITE_P(Dynamics, DynamicsNoAlloc, ::testing::ValuesIn(allocationCases()),
                         RobotCaseName());

}  // namespace
}  // namespace aiauv::test
