// Update is the real-time path (controllers/controller.h): no registered controller allocates in
// it, and the counter that proves it sees every way of reaching the heap.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <memory>
#include <new>
#include <random>
#include <string>
#include <utility>

#include "controllers/registry.h"
#include "model/nominal_model.h"
#include "scene/scene.h"
#include "sim/episode.h"
#include "sim/run_scenario.h"
#include "support/allocation_counter.h"
#include "support/twin.h"

namespace mmbench {
namespace {

// keeps the compiler from eliding an allocation whose result is unused
void Keep(const void* p) { asm volatile("" : : "r"(p) : "memory"); }

template <class F>
long AllocationsOf(F f) {
  const long before = testing::HeapAllocations();
  f();
  return testing::HeapAllocations() - before;
}

// released at once, but only after the compiler has had to make it
void Release(void* p) {
  Keep(p);
  std::free(p);
}
template <class T>
T* Kept(T* p) {
  Keep(p);
  return p;
}

TEST(AllocationCounterTest, SeesEveryHeapAllocation) {
  struct alignas(128) Wide {
    double x[16];
  };
  const std::pair<const char*, std::function<void()>> forms[] = {
      {"malloc", [] { Release(std::malloc(64)); }},
      {"calloc", [] { Release(std::calloc(8, 8)); }},
      {"realloc", [] { Release(std::realloc(nullptr, 64)); }},
      {"aligned_alloc", [] { Release(std::aligned_alloc(64, 256)); }},
      {"posix_memalign",
       [] {
         void* p = nullptr;
         ASSERT_EQ(posix_memalign(&p, 64, 256), 0);
         Release(p);
       }},
      {"new", [] { delete Kept(new double(1.0)); }},
      {"new[]", [] { delete[] Kept(new double[16]); }},
      {"aligned new", [] { delete Kept(new Wide); }},
      {"nothrow new[]", [] { delete[] Kept(new (std::nothrow) double[16]); }},
      {"Eigen::VectorXd", [] { Keep(Eigen::VectorXd::Zero(6).eval().data()); }},
  };
  for (const auto& [name, allocate] : forms) EXPECT_GE(AllocationsOf(allocate), 1) << name;
  // growing a block in place or moving it is an allocation too
  void* p = std::malloc(8);
  Keep(p);
  EXPECT_GE(AllocationsOf([&] { p = std::realloc(p, 1 << 16); }), 1) << "realloc of a block";
  Release(p);
  EXPECT_EQ(AllocationsOf([] { Keep(Eigen::Matrix<double, 6, 1>::Zero().eval().data()); }), 0)
      << "a fixed-size Eigen vector lives on the stack";
}

TEST(ControllerUpdateTest, NoRegisteredControllerAllocates) {
  const Scenario s = testing::DefaultScenario();
  const Scene scene(s);
  const NominalModel nominal = MakeNominalModel(s);
  const ControllerContext context = MakeControllerContext(scene, nominal, s);
  ASSERT_FALSE(ControllerIds().empty());
  for (const std::string& id : ControllerIds()) {
    std::unique_ptr<Controller> controller = MakeController(id, s);
    controller->Configure(context);
    MeasuredState state;
    state.Resize(6);
    state.q = context.q_initial;
    controller->Reset(state);
    // in motion/force mode on y, so that every branch of the task controllers runs
    TaskReference reference;
    reference.p << 0.2, 0.43, 0.8;
    reference.K_f(1) = 5.0;
    reference.f(1) = 5.0;
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(6);
    std::mt19937_64 rng(3);
    std::normal_distribution<double> noise(0.0, 0.1);
    double sum = 0.0;
    long allocations = 0;
    for (int k = 0; k < 1000; ++k) {
      for (int i = 0; i < 6; ++i) {
        state.q(i) = context.q_initial(i) + noise(rng);
        state.qd(i) = noise(rng);
        state.base.V_IB(i) = noise(rng);
        state.F_S(i) = 10.0 * noise(rng);
      }
      state.t = 0.008 * k;
      allocations += AllocationsOf([&] { controller->Update(state, reference, tau); });
      sum += tau.sum();
    }
    EXPECT_EQ(allocations, 0) << id;
    EXPECT_TRUE(std::isfinite(sum)) << id;
    EXPECT_NE(sum, 0.0) << id << ": Update computed nothing";
  }
}

}  // namespace
}  // namespace mmbench
