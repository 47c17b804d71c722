// advance() and SensingModel::measure() run every control period and must not
// touch the heap (docs/architecture.md, "Conventions"; like Drake's LimitMalloc). This program
// replaces malloc/calloc/realloc with counting versions that forward to glibc,
// which catches CVODE's C allocations as well as operator new. It is its own
// executable so the interposition cannot affect other tests. Under
// AddressSanitizer (scripts/test.sh --sanitize) the interposition is left out,
// since ASan replaces malloc itself, and every test skips saying so.
#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <cstdlib>

#include "../support/unicycle_fixtures.hpp"
#include "hocbf/sensing/sensing_model.hpp"
#include "hocbf/sim/cvode_integrator.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

#ifdef HOCBF_UNDER_SANITIZER
#define HOCBF_SKIP_IF_SANITIZED()                                                          \
  GTEST_SKIP() << "counts heap allocations by interposing malloc, which AddressSanitizer " \
                  "replaces itself; runs in the normal suite (scripts/test.sh)"
#else
#define HOCBF_SKIP_IF_SANITIZED() static_cast<void>(0)
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);

void* malloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* ptr, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(ptr, size);
}
}
#endif

namespace hocbf {
namespace {

long allocations() { return g_allocations.load(std::memory_order_relaxed); }

TEST(NoAllocation, TheCounterSeesAllocations) {
  HOCBF_SKIP_IF_SANITIZED();
  // Through a volatile pointer so the compiler cannot elide the pair.
  void* (*volatile allocate)(std::size_t) = std::malloc;
  const long before = allocations();
  void* p = allocate(64);
  std::free(p);
  EXPECT_EQ(allocations(), before + 1);
  // operator new forwards to malloc in libstdc++, so it is counted too.
  void* (*volatile allocate_new)(std::size_t) = &::operator new;
  const long before_new = allocations();
  void* q = allocate_new(64);
  EXPECT_EQ(allocations(), before_new + 1);
  ::operator delete(q);
}

TEST(NoAllocation, AdvanceWithRootsDoesNotAllocate) {
  HOCBF_SKIP_IF_SANITIZED();
  // A course that passes near, into and out of several obstacles so that both
  // kinds of root return happen inside the measured loop.
  std::vector<config::Obstacle> obstacles{config::Obstacle{{3.0, 0.5}, 1.0},
                                          config::Obstacle{{6.0, -2.5}, 2.0},
                                          config::Obstacle{{9.0, 1.0}, 0.5}};
  sim::CvodeIntegrator integ(config::SimulationConfig{}, hocbf::testing::unicycle(),
                             hocbf::testing::circles(obstacles));
  State x(0.0, 0.0, 2.0, 0.0);
  const Input u(0.1, 0.02);
  const double dt = 0.05;
  integ.advance(0.0, dt, x, u);  // warm-up outside the count
  const long before = allocations();
  bool entered = false;
  double min_distance = 1e9;
  for (int k = 1; k < 150; ++k) {
    const auto& r = integ.advance(k * dt, (k + 1) * dt, x, u);
    x = r.x_end;
    entered = entered || r.entered;
    min_distance = std::min(min_distance, r.min_distance);
  }
  EXPECT_EQ(allocations(), before);
  EXPECT_TRUE(entered) << "the course should enter an obstacle";
  EXPECT_LT(min_distance, 0.0);
}

TEST(NoAllocation, MeasureDoesNotAllocate) {
  HOCBF_SKIP_IF_SANITIZED();
  for (auto type : {config::SensingErrorType::kNone, config::SensingErrorType::kConstantBias,
                    config::SensingErrorType::kRandomBias, config::SensingErrorType::kUniformBall,
                    config::SensingErrorType::kWorstCase}) {
    config::Scenario s;
    s.sensing.type = type;
    s.sensing.magnitude = 0.5;
    auto model = hocbf::systems::make_sensing_model(s);
    const long before = allocations();
    State sum = State::Zero();
    for (int k = 0; k < 1000; ++k) sum += model->measure(State(0.01 * k, 0.0, 1.0, 0.0));
    EXPECT_EQ(allocations(), before) << "sensing type " << static_cast<int>(type);
    EXPECT_TRUE(sum.allFinite());
  }
}

}  // namespace
}  // namespace hocbf
