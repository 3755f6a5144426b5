// The hot path does not allocate once a workspace exists (workspace.hpp). Global operator new
// and delete are replaced in this file (for the whole test binary) to count calls; on glibc,
// malloc/calloc/realloc are interposed as well, since Eigen's dynamic matrices allocate with
// std::malloc directly, not through operator new. Counting is off except around the calls.
#include <atomic>
#include <cstdlib>
#include <functional>
#include <new>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"
#include "support/test_robots.hpp"

namespace {

std::atomic<bool> g_counting{false};
std::atomic<long> g_new_calls{0};
std::atomic<long> g_malloc_calls{0};

void countNew() {
  if (g_counting.load(std::memory_order_relaxed))
    g_new_calls.fetch_add(1, std::memory_order_relaxed);
}

void* allocateOrThrow(std::size_t n) {
  countNew();
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}

void* allocateAlignedOrThrow(std::size_t n, std::align_val_t al) {
  countNew();
  const auto a = static_cast<std::size_t>(al);
  const std::size_t size = ((n == 0 ? 1 : n) + a - 1) / a * a;
  if (void* p = std::aligned_alloc(a, size)) return p;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t n) {
  return allocateOrThrow(n);
}
void* operator new[](std::size_t n) {
  return allocateOrThrow(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return allocateOrThrow(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return allocateOrThrow(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t n, std::align_val_t al) {
  return allocateAlignedOrThrow(n, al);
}
void* operator new[](std::size_t n, std::align_val_t al) {
  return allocateAlignedOrThrow(n, al);
}
void* operator new(std::size_t n, std::align_val_t al, const std::nothrow_t&) noexcept {
  try {
    return allocateAlignedOrThrow(n, al);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, std::align_val_t al, const std::nothrow_t&) noexcept {
  try {
    return allocateAlignedOrThrow(n, al);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define AIAUV_TEST_COUNTS_MALLOC 1
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);

void* malloc(std::size_t size) noexcept {
  if (g_counting.load(std::memory_order_relaxed))
    g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  if (g_counting.load(std::memory_order_relaxed))
    g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* ptr, std::size_t size) noexcept {
  if (g_counting.load(std::memory_order_relaxed))
    g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(ptr, size);
}
}
#else
#define AIAUV_TEST_COUNTS_MALLOC 0
#endif

namespace aiauv::test {
namespace {

struct Counts {
  long news = 0, mallocs = 0;
};

template <class F>
Counts countAllocations(F&& f) {
  g_new_calls = 0;
  g_malloc_calls = 0;
  g_counting = true;
  f();
  g_counting = false;
  return {g_new_calls.load(), g_malloc_calls.load()};
}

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
  const Counts c = countAllocations([] {
    int* volatile p = new int(3);
    delete p;
    Eigen::VectorXd v(50);
    v.setZero();
    void* volatile sink = v.data();
    (void)sink;
  });
  EXPECT_EQ(c.news, 1);
  if (AIAUV_TEST_COUNTS_MALLOC) {
    EXPECT_GE(c.mallocs, 2);
  }
}

TEST_P(DynamicsNoAlloc, ForwardDynamicsAndActuationMatrix) {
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
  std::mt19937 rng(42u);
  const PlantState state = randomState(model_, rng);
  const int nv = model_.numVelocities();
  const VecX tau = randomVector(rng, nv, 10.0);
  const VecX zeta_dot_in = randomVector(rng, nv, 1.0);
  VecX out(nv);
  VecX x(packedStateSize(model_)), x_dot(packedStateSize(model_));
  packState(state, x);
  PlantState scratch = PlantState::zero(model_);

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
