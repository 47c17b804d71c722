// No C++ heap allocation in MpcController::compute once constructed (Drake's
// LimitMalloc idea): the global operator new is counted. NLopt's own C
// allocations inside nlopt_optimize are outside this program's control.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "../support/counting_new.hpp"
#include "exact_unicycle.hpp"
#include "hocbf/config/scenario.hpp"
#include "hocbf/control/goal_approach.hpp"
#include "hocbf/control/mpc_controller.hpp"
#include "recommended_weights.hpp"

namespace hocbf::control {
namespace {

TEST(MpcAllocation, ComputeDoesNotAllocate) {
  HOCBF_SKIP_IF_SANITIZED();
  const config::Scenario scenario = testing::paper_scenario();
  MpcController mpc(scenario.controller, scenario.input_bounds, kDefaultApproachDistance);
  State x(0.0, 0.0, 2.0, M_PI / 4);
  const long before = hocbf::testing::g_allocations.load();
  for (int k = 0; k < 100; ++k) {
    const ControllerOutput out = mpc.compute(0.05 * k, x);
    x = testing::exact_flow(x, out.u, 0.05);
  }
  EXPECT_EQ(hocbf::testing::g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace hocbf::control
