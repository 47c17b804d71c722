// The MPC cost's exact gradient (adjoint sweep) against central finite
// differences, and the cost's structure.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "hocbf/control/goal_approach.hpp"
#include "hocbf/control/mpc_problem.hpp"

namespace hocbf::control {
namespace {

MpcCostParameters parameters() {
  MpcCostParameters p;
  p.goal = Vec2(20.0, 20.0);
  p.speed_ref = 2.0;
  p.approach_distance = 2.0;
  // Every weight non-zero and distinct, so every term's gradient is exercised.
  p.weights.goal = 0.7;
  p.weights.speed = 1.3;
  p.weights.effort[0] = 0.11;
  p.weights.effort[1] = 0.23;
  p.weights.rate[0] = 0.31;
  p.weights.rate[1] = 0.47;
  p.weights.terminal = 2.9;
  return p;
}

TEST(MpcProblem, GradientMatchesFiniteDifferences) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> pos(-5.0, 25.0), vel(-1.0, 4.0), ang(-10.0, 10.0),
      acc(-5.0, 5.0), rate(-1.0, 1.0);
  for (const int horizon : {1, 5, 20}) {
    MpcProblem problem(horizon, 0.1, parameters());
    const int n = problem.num_variables();
    std::vector<double> u(n), grad(n), scratch(n);
    for (int trial = 0; trial < 10; ++trial) {
      // Include states right at the goal, where the taper and penalty are
      // smoothed (the distance itself is not differentiable there).
      const State x0 =
          trial == 0 ? State(20.0, 20.0, 0.0, 1.0) : State(pos(rng), pos(rng), vel(rng), ang(rng));
      problem.set_initial_state(x0);
      problem.set_previous_input(Input(acc(rng), rate(rng)));
      for (int k = 0; k < n; k += 2) {
        u[k] = acc(rng);
        u[k + 1] = rate(rng);
      }
      const double cost = problem.evaluate(u.data(), grad.data());
      EXPECT_NEAR(cost, problem.evaluate(u.data(), nullptr), 1e-9 * std::abs(cost));
      double scale = 0.0;
      for (double g : grad) scale = std::max(scale, std::abs(g));
      for (int i = 0; i < n; ++i) {
        scratch = u;
        const double h = 1e-6;
        scratch[i] = u[i] + h;
        const double up = problem.evaluate(scratch.data(), nullptr);
        scratch[i] = u[i] - h;
        const double down = problem.evaluate(scratch.data(), nullptr);
        const double fd = (up - down) / (2 * h);
        EXPECT_NEAR(grad[i], fd, 1e-6 * std::max(1.0, scale))
            << "horizon " << horizon << " trial " << trial << " variable " << i;
      }
    }
  }
}

TEST(MpcProblem, CostIsInvariantUnderHeadingWraps) {
  MpcProblem problem(10, 0.1, parameters());
  std::vector<double> u(problem.num_variables(), 0.3), g1(u.size()), g2(u.size());
  problem.set_initial_state(State(3.0, 4.0, 1.0, 0.5));
  const double c1 = problem.evaluate(u.data(), g1.data());
  problem.set_initial_state(State(3.0, 4.0, 1.0, 0.5 + 6.0 * M_PI));
  const double c2 = problem.evaluate(u.data(), g2.data());
  EXPECT_NEAR(c1, c2, 1e-9 * c1);
  for (std::size_t i = 0; i < u.size(); ++i) EXPECT_NEAR(g1[i], g2[i], 1e-8);
}

TEST(MpcProblem, RestingAtTheGoalCostsNothing) {
  MpcProblem problem(10, 0.1, parameters());
  std::vector<double> u(problem.num_variables(), 0.0), grad(u.size());
  problem.set_initial_state(State(20.0, 20.0, 0.0, 2.0));
  problem.set_previous_input(Input::Zero());
  EXPECT_NEAR(problem.evaluate(u.data(), grad.data()), 0.0, 1e-12);
  for (double g : grad) EXPECT_NEAR(g, 0.0, 1e-12);
}

TEST(GoalApproach, TapersSmoothlyToZero) {
  EXPECT_NEAR(reference_speed(0.0, 2.0, 2.0), 0.0, 1e-15);
  EXPECT_NEAR(reference_speed(1e4, 2.0, 2.0), 2.0, 1e-12);
  double previous = 0.0;
  for (double d = 0.01; d < 30.0; d *= 1.3) {
    const double v = reference_speed(d * d, 2.0, 2.0);
    EXPECT_GT(v, previous);
    EXPECT_LE(v, 2.0);
    previous = v;
  }
  // Near the goal the penalty is the squared distance, far away it grows linearly.
  EXPECT_NEAR(goal_penalty(0.01, 2.0), 0.01, 1e-5);
  EXPECT_NEAR(goal_penalty(1e6, 2.0) / goal_penalty(4e6, 2.0), 0.5, 1e-2);
}

}  // namespace
}  // namespace hocbf::control
