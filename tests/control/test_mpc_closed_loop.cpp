// Closed-loop behaviour of the MPC with no obstacle and no filter: it reaches
// the goal and settles there without oscillating, inputs always in the box.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>

#include "closed_loop.hpp"
#include "hocbf/config/scenario.hpp"
#include "hocbf/control/goal_approach.hpp"
#include "hocbf/control/mpc_controller.hpp"
#include "recommended_weights.hpp"

namespace hocbf::control {
namespace {

struct LoopCase {
  const char* name;
  State start;
};
// Names the case in test output instead of dumping its bytes.
void PrintTo(const LoopCase& c, std::ostream* os) { *os << c.name; }

class MpcClosedLoop : public ::testing::TestWithParam<LoopCase> {};

TEST_P(MpcClosedLoop, ReachesAndSettlesAtTheGoal) {
  const config::Scenario scenario = testing::paper_scenario();
  MpcController mpc(scenario.controller, scenario.input_bounds, kDefaultApproachDistance);
  const auto samples = testing::run_closed_loop(mpc, GetParam().start, 40.0);
  const Vec2 goal = scenario.controller.goal;
  const auto distance = [&](const testing::LoopSample& s) { return (s.x.head<2>() - goal).norm(); };

  int fallbacks = 0;
  for (const auto& s : samples) {
    ASSERT_TRUE(s.x.allFinite());
    ASSERT_TRUE((s.u.array() >= scenario.input_bounds.lo.array()).all()) << "t = " << s.t;
    ASSERT_TRUE((s.u.array() <= scenario.input_bounds.hi.array()).all()) << "t = " << s.t;
    if (s.status == ControllerStatus::kFallback) ++fallbacks;
  }
  EXPECT_LE(fallbacks, static_cast<int>(samples.size()) / 100) << "fallback steps";

  // Reaches the goal tolerance ...
  std::size_t reached = samples.size();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (distance(samples[i]) < 0.5) {
      reached = i;
      break;
    }
  }
  ASSERT_LT(reached, samples.size()) << "never came within 0.5 m";
  EXPECT_LT(samples[reached].t, 25.0);
  // ... and, once there, stays: no overshoot back out, the distance keeps
  // shrinking (allowing millimetre wobble), the heading does not flip and the
  // speed decays to rest without changing sign back and forth.
  double best = distance(samples[reached]);
  int speed_sign_changes = 0;
  for (std::size_t i = reached; i < samples.size(); ++i) {
    const double d = distance(samples[i]);
    EXPECT_LT(d, 0.5) << "left the goal region at t = " << samples[i].t;
    EXPECT_LT(d, best + 5e-3) << "moved away from the goal at t = " << samples[i].t;
    best = std::min(best, d);
    EXPECT_LT(std::abs(samples[i].x(3) - samples[reached].x(3)), M_PI / 4)
        << "heading swung at t = " << samples[i].t;
    if (i > reached && std::abs(samples[i].x(2)) > 1e-3 &&
        std::signbit(samples[i].x(2)) != std::signbit(samples[i - 1].x(2))) {
      ++speed_sign_changes;
    }
  }
  EXPECT_LE(speed_sign_changes, 1);
  const auto& last = samples.back();
  EXPECT_LT(distance(last), 0.1);
  EXPECT_LT(std::abs(last.x(2)), 0.05) << "still moving at the end";
  // At rest, the MPC asks for almost nothing.
  EXPECT_LT(samples[samples.size() - 2].u.norm(), 0.05);
}

INSTANTIATE_TEST_SUITE_P(
    Starts, MpcClosedLoop,
    ::testing::Values(LoopCase{"paper", State(0.0, 0.0, 2.0, M_PI / 4)},
                      LoopCase{"at_rest", State(0.0, 0.0, 0.0, M_PI / 4)},
                      LoopCase{"facing_away", State(2.0, 0.0, 0.0, -3.0 * M_PI / 4)},
                      LoopCase{"wrapped_heading", State(0.0, 5.0, 1.0, 4.0 * M_PI)},
                      LoopCase{"fast_side_on", State(25.0, 5.0, 4.0, M_PI)}),
    [](const ::testing::TestParamInfo<LoopCase>& param_info) {
      return std::string(param_info.param.name);
    });

TEST(MpcClosedLoop, CruisesNearTheReferenceSpeed) {
  const config::Scenario scenario = testing::paper_scenario();
  MpcController mpc(scenario.controller, scenario.input_bounds, kDefaultApproachDistance);
  const auto samples = testing::run_closed_loop(mpc, State(0.0, 0.0, 2.0, M_PI / 4), 6.0);
  // Far from the goal (more than 10 m away) the speed stays near speed_ref.
  for (const auto& s : samples) {
    if ((s.x.head<2>() - scenario.controller.goal).norm() > 10.0) {
      EXPECT_NEAR(s.x(2), scenario.controller.speed_ref, 0.5) << "t = " << s.t;
    }
  }
}

TEST(MpcClosedLoop, IgnoresTheObstacle) {
  // Safety-agnostic on purpose: from the paper's start the MPC drives straight
  // through the paper's obstacle (centre 1.41 m off the straight line to the goal).
  const config::Scenario scenario = testing::paper_scenario();
  ASSERT_EQ(scenario.obstacles.size(), 1u);
  const config::Obstacle& obstacle = scenario.obstacles.front();
  MpcController mpc(scenario.controller, scenario.input_bounds, kDefaultApproachDistance);
  const auto samples = testing::run_closed_loop(mpc, scenario.initial_state, 15.0);
  double closest = 1e9;
  for (const auto& s : samples)
    closest = std::min(closest, (s.x.head<2>() - obstacle.center).norm());
  EXPECT_LT(closest, obstacle.radius - 0.5);
}

}  // namespace
}  // namespace hocbf::control
