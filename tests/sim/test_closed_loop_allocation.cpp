// The per-step loop of ClosedLoop::run does not allocate (Drake's LimitMalloc
// idea): the global operator new is counted over whole runs, and a run of
// 400 steps must make exactly as many C++ allocations as a run of 40 (its
// output is reserved up front; the components allocate nothing per step).
// NLopt's and CVODE's own C allocations are not C++ allocations.
#include <gtest/gtest.h>

#include "../support/counting_new.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sim/scenario_loading.hpp"

namespace hocbf::sim {
namespace {

long allocations_of_run(const std::vector<std::string>& sets,
                        const char* scenario = "configs/paper/fig2_homrcbf.yaml") {
  const std::string file = std::string(HOCBF_SOURCE_DIR) + "/" + scenario;
  ClosedLoop loop(load_scenario(file, sets).scenario);
  const long before = hocbf::testing::g_allocations.load();
  const RunResult result = loop.run();
  const long used = hocbf::testing::g_allocations.load() - before;
  EXPECT_GT(result.trajectory.size(), 0u);
  return used;
}

TEST(ClosedLoopAllocation, DoesNotGrowWithTheNumberOfSteps) {
  HOCBF_SKIP_IF_SANITIZED();
  for (const char* filter : {"hocbf", "ho-mr-cbf"}) {
    for (const char* sensing :
         {"{type: constant_bias, bias: {x: 0, y: -1}}", "{type: uniform_ball, magnitude: 1}"}) {
      const std::vector<std::string> common = {std::string("filter.type=") + filter,
                                               std::string("sensing.error=") + sensing};
      auto short_run = common, long_run = common;
      short_run.push_back("simulation.duration=2");
      long_run.push_back("simulation.duration=20");
      EXPECT_EQ(allocations_of_run(short_run), allocations_of_run(long_run))
          << filter << ", " << sensing;
    }
  }
}

// The estimators (docs/estimation.md): EKF and UKF, range-bearing and
// heading measurements on alternate steps, the attacker, eps from the covariance.
TEST(ClosedLoopAllocation, EstimatorsDoNotAllocatePerStep) {
  HOCBF_SKIP_IF_SANITIZED();
  for (const char* scenario :
       {"configs/examples/estimation_attack.yaml", "configs/examples/estimation_landmarks.yaml"}) {
    for (const char* estimator : {"ekf", "ukf"}) {
      const std::vector<std::string> common = {std::string("estimator.type=") + estimator};
      auto short_run = common, long_run = common;
      short_run.push_back("simulation.duration=2");
      long_run.push_back("simulation.duration=12");
      EXPECT_EQ(allocations_of_run(short_run, scenario), allocations_of_run(long_run, scenario))
          << scenario << ", " << estimator;
    }
  }
}

}  // namespace
}  // namespace hocbf::sim
