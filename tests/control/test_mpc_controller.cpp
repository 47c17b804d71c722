// MpcController: inputs in the box, warm start, fallback on a failed or
// limited solve, heading-wrap invariance, algorithm selection.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "closed_loop.hpp"
#include "hocbf/config/scenario.hpp"
#include "hocbf/control/goal_approach.hpp"
#include "hocbf/control/mpc_controller.hpp"
#include "hocbf/errors.hpp"
#include "recommended_weights.hpp"

namespace hocbf::control {
namespace {

bool in_box(const Input& u, const config::InputBounds& b) {
  return (u.array() >= b.lo.array()).all() && (u.array() <= b.hi.array()).all();
}

TEST(MpcController, InputsStayInAnAsymmetricBox) {
  config::Scenario scenario = testing::paper_scenario();
  scenario.input_bounds.lo = Input(-1.0, -0.2);
  scenario.input_bounds.hi = Input(0.5, 0.3);
  MpcController mpc(scenario.controller, scenario.input_bounds, kDefaultApproachDistance);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(-10.0, 30.0), vel(-2.0, 8.0), ang(-7.0, 7.0);
  bool some_bound_active = false;
  for (int i = 0; i < 50; ++i) {
    const State x(pos(rng), pos(rng), vel(rng), ang(rng));
    const ControllerOutput out = mpc.compute(0.05 * i, x);
    EXPECT_TRUE(in_box(out.u, scenario.input_bounds)) << out.u.transpose();
    for (std::size_t k = 0; k < mpc.plan().size(); ++k) {
      EXPECT_GE(mpc.plan()[k], scenario.input_bounds.lo(k % 2));
      EXPECT_LE(mpc.plan()[k], scenario.input_bounds.hi(k % 2));
    }
    some_bound_active |= (out.u - scenario.input_bounds.lo).cwiseAbs().minCoeff() < 1e-9 ||
                         (out.u - scenario.input_bounds.hi).cwiseAbs().minCoeff() < 1e-9;
  }
  EXPECT_TRUE(some_bound_active) << "the test should push the input against the box";
}

TEST(MpcController, SolvesAndWarmStarts) {
  const config::Scenario scenario = testing::paper_scenario();
  MpcController mpc(scenario.controller, scenario.input_bounds, kDefaultApproachDistance);
  State x(0.0, 0.0, 2.0, M_PI / 4);
  ControllerOutput first = mpc.compute(0.0, x);
  EXPECT_EQ(first.status, ControllerStatus::kSolved);
  EXPECT_FALSE(mpc.last_summary().warm_started);
  const int cold = mpc.last_summary().evaluations;
  x = testing::exact_flow(x, first.u, 0.05);
  ControllerOutput second = mpc.compute(0.05, x);
  EXPECT_EQ(second.status, ControllerStatus::kSolved);
  EXPECT_TRUE(mpc.last_summary().warm_started);
  EXPECT_LE(mpc.last_summary().evaluations, cold);
  EXPECT_DOUBLE_EQ(mpc.plan_start_time(), 0.05);
  mpc.reset();
  EXPECT_FALSE(mpc.has_plan());
  mpc.compute(0.0, x);
  EXPECT_FALSE(mpc.last_summary().warm_started);
}

TEST(MpcController, FallsBackToThePreviousPlanShifted) {
  const config::Scenario scenario = testing::paper_scenario();
  MpcController mpc(scenario.controller, scenario.input_bounds, kDefaultApproachDistance);
  // Start turning hard so the plan's inputs differ from step to step.
  ASSERT_EQ(mpc.compute(1.0, State(0.0, 0.0, 1.0, -M_PI / 2)).status, ControllerStatus::kSolved);
  const std::vector<double> plan = mpc.plan();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const State broken(nan, 0.0, 1.0, 0.0);  // a solve on it cannot succeed
  // 0.05 s later the plan's first input still holds; 0.1 s later the second.
  ControllerOutput out = mpc.compute(1.05, broken);
  EXPECT_EQ(out.status, ControllerStatus::kFallback);
  EXPECT_TRUE(mpc.last_summary().fallback);
  EXPECT_DOUBLE_EQ(out.u(0), plan[0]);
  EXPECT_DOUBLE_EQ(out.u(1), plan[1]);
  out = mpc.compute(1.15, broken);
  EXPECT_EQ(out.status, ControllerStatus::kFallback);
  EXPECT_DOUBLE_EQ(out.u(0), plan[2]);
  EXPECT_DOUBLE_EQ(out.u(1), plan[3]);
  // Past the plan's end its last input is held.
  out = mpc.compute(100.0, broken);
  EXPECT_DOUBLE_EQ(out.u(0), plan[plan.size() - 2]);
  EXPECT_DOUBLE_EQ(out.u(1), plan[plan.size() - 1]);
  // The plan is unchanged by the fallbacks, and a good estimate solves again.
  EXPECT_EQ(mpc.plan(), plan);
  EXPECT_EQ(mpc.compute(100.05, State(0.0, 0.0, 1.0, 0.0)).status, ControllerStatus::kSolved);
}

TEST(MpcController, IterationLimitGivesFallbackInsideTheBox) {
  config::Scenario scenario = testing::paper_scenario();
  scenario.controller.algorithm = "LD_SLSQP";
  scenario.controller.max_iterations = 1;      // every solve hits the limit
  scenario.input_bounds.lo = Input(0.5, 0.1);  // zero is outside the box
  scenario.input_bounds.hi = Input(2.0, 0.4);
  MpcController mpc(scenario.controller, scenario.input_bounds, kDefaultApproachDistance);
  const auto samples = testing::run_closed_loop(mpc, State(0.0, 0.0, 2.0, M_PI / 4), 1.0);
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
    EXPECT_EQ(samples[i].status, ControllerStatus::kFallback);
    EXPECT_TRUE(in_box(samples[i].u, scenario.input_bounds)) << samples[i].u.transpose();
  }
  EXPECT_EQ(mpc.last_summary().nlopt_result, 5 /* NLOPT_MAXEVAL_REACHED */);
  EXPECT_FALSE(mpc.has_plan());
}

// box_ddp's cap counts sweeps, and one Newton sweep can converge a warm
// solve; facing away from the goal at rest, no solve converges in one.
TEST(MpcController, BoxDdpSweepLimitGivesFallbackInsideTheBox) {
  config::Scenario scenario = testing::paper_scenario();
  ASSERT_EQ(scenario.controller.algorithm, "box_ddp");
  scenario.controller.max_iterations = 1;
  scenario.input_bounds.lo = Input(-0.5, -0.1);
  scenario.input_bounds.hi = Input(2.0, 0.4);
  MpcController mpc(scenario.controller, scenario.input_bounds, kDefaultApproachDistance);
  const auto samples = testing::run_closed_loop(mpc, State(0.0, 0.0, 0.0, M_PI + M_PI / 4), 1.0);
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
    EXPECT_EQ(samples[i].status, ControllerStatus::kFallback) << "step " << i;
    EXPECT_TRUE(in_box(samples[i].u, scenario.input_bounds)) << samples[i].u.transpose();
  }
  EXPECT_TRUE(mpc.last_summary().box_ddp);
  EXPECT_EQ(mpc.last_summary().ddp_status, BoxDdpStatus::kMaxIterations);
  EXPECT_EQ(mpc.last_summary().iterations, 1);
  EXPECT_FALSE(mpc.has_plan());
}

TEST(MpcController, BoxDdpTimeLimitGivesFallback) {
  config::Scenario scenario = testing::paper_scenario();
  scenario.controller.max_time = 1e-9;
  MpcController mpc(scenario.controller, scenario.input_bounds, kDefaultApproachDistance);
  const ControllerOutput out = mpc.compute(0.0, State(0.0, 0.0, 0.0, 0.0));
  EXPECT_EQ(out.status, ControllerStatus::kFallback);
  EXPECT_TRUE(in_box(out.u, scenario.input_bounds));
  EXPECT_EQ(mpc.last_summary().ddp_status, BoxDdpStatus::kMaxTime);
}

TEST(MpcController, TimeLimitGivesFallback) {
  config::Scenario scenario = testing::paper_scenario();
  scenario.controller.algorithm = "LD_SLSQP";
  scenario.controller.max_time = 1e-9;
  scenario.controller.horizon = 80;
  MpcController mpc(scenario.controller, scenario.input_bounds, kDefaultApproachDistance);
  const ControllerOutput out = mpc.compute(0.0, State(0.0, 0.0, 0.0, 0.0));
  EXPECT_EQ(out.status, ControllerStatus::kFallback);
  EXPECT_TRUE(in_box(out.u, scenario.input_bounds));
  EXPECT_EQ(mpc.last_summary().nlopt_result, 6 /* NLOPT_MAXTIME_REACHED */);
}

TEST(MpcController, HeadingWrapDoesNotChangeTheInput) {
  const config::Scenario scenario = testing::paper_scenario();
  MpcController a(scenario.controller, scenario.input_bounds, kDefaultApproachDistance);
  MpcController b(scenario.controller, scenario.input_bounds, kDefaultApproachDistance);
  for (const double theta : {0.0, 2.0, -2.5, 3.1}) {
    const ControllerOutput ua = a.compute(0.0, State(5.0, 3.0, 1.0, theta));
    const ControllerOutput ub = b.compute(0.0, State(5.0, 3.0, 1.0, theta - 4.0 * M_PI));
    EXPECT_LT((ua.u - ub.u).norm(), 1e-6) << "theta " << theta;
    a.reset();
    b.reset();
  }
}

class MpcAlgorithms : public ::testing::TestWithParam<const char*> {};

TEST_P(MpcAlgorithms, ReachTheGoal) {
  config::Scenario scenario = testing::paper_scenario();
  scenario.controller.algorithm = GetParam();
  scenario.controller.max_iterations = 500;
  MpcController mpc(scenario.controller, scenario.input_bounds, kDefaultApproachDistance);
  const auto samples = testing::run_closed_loop(mpc, State(0.0, 0.0, 2.0, M_PI / 4), 25.0);
  EXPECT_LT((samples.back().x.head<2>() - scenario.controller.goal).norm(), 0.5);
  for (const auto& s : samples) EXPECT_TRUE(in_box(s.u, scenario.input_bounds));
}

INSTANTIATE_TEST_SUITE_P(Gradient, MpcAlgorithms,
                         ::testing::Values("box_ddp", "LD_SLSQP", "LD_MMA", "LD_CCSAQ",
                                           "LD_LBFGS"));

TEST(MpcController, RejectsAnUnsupportedAlgorithm) {
  config::Scenario scenario = testing::paper_scenario();
  scenario.controller.algorithm = "LN_COBYLA";
  EXPECT_THROW(MpcController(scenario.controller, scenario.input_bounds, kDefaultApproachDistance),
               InputError);
  scenario.controller.algorithm = "LD_SLSQP";
  scenario.controller.horizon = -3;
  EXPECT_THROW(MpcController(scenario.controller, scenario.input_bounds, kDefaultApproachDistance),
               InputError);
  // The constructor holds a horizon to the reader's rule, 1..1000, not only >= 1.
  scenario.controller.horizon = 1001;
  try {
    MpcController(scenario.controller, scenario.input_bounds, kDefaultApproachDistance);
    ADD_FAILURE() << "a horizon of 1001 was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "controller.horizon: 1001 (an integer in [1, 1000])");
  }
  scenario.controller.horizon = 1000;
  scenario.controller.algorithm = "box_ddp";
  EXPECT_NO_THROW(
      MpcController(scenario.controller, scenario.input_bounds, kDefaultApproachDistance));
}

}  // namespace
}  // namespace hocbf::control
