// The MPC's prediction model against the exact flow of the unicycle, and its
// AD Jacobians against finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "exact_unicycle.hpp"
#include "hocbf/control/rk4.hpp"

namespace hocbf::control {
namespace {

State rollout(State x, const Input& u, double t, int steps) {
  for (int k = 0; k < steps; ++k) x = rk4_step<double>(x, u, t / steps);
  return x;
}

TEST(Rk4, MatchesClosedFormForConstantInputs) {
  const State x0(1.0, -2.0, 1.5, 0.3);
  for (const Input& u :
       {Input(0.0, 0.0), Input(2.0, 0.0), Input(-1.0, 1.0), Input(5.0, -1.0), Input(0.5, 0.5)}) {
    // A 2 s horizon of 0.1 s steps, the default MPC grid.
    const State exact = testing::exact_flow(x0, u, 2.0);
    const State rk4 = rollout(x0, u, 2.0, 20);
    EXPECT_LT((rk4 - exact).norm(), 1e-4) << "u = " << u.transpose();
    // v and theta are linear in t: RK4 is exact for them.
    EXPECT_NEAR(rk4(2), exact(2), 1e-12);
    EXPECT_NEAR(rk4(3), exact(3), 1e-12);
  }
}

TEST(Rk4, IsFourthOrder) {
  const State x0(0.0, 0.0, 2.0, 0.7);
  const Input u(3.0, 1.0);
  const State exact = testing::exact_flow(x0, u, 2.0);
  const double e1 = (rollout(x0, u, 2.0, 10) - exact).norm();
  const double e2 = (rollout(x0, u, 2.0, 20) - exact).norm();
  // Halving the step divides a fourth-order method's error by ~16.
  EXPECT_GT(e1 / e2, 12.0);
  EXPECT_LT(e1 / e2, 20.0);
}

TEST(Rk4, ClosedFormSmallOmegaBranchIsContinuous) {
  // The test reference itself: both branches agree where they meet.
  const State x0(0.0, 1.0, 2.0, 0.4);
  const State a = testing::exact_flow(x0, Input(1.0, 1.0001e-4), 1.0);
  const State b = testing::exact_flow(x0, Input(1.0, 0.9999e-4), 1.0);
  EXPECT_LT((a - b).norm(), 1e-6);
}

TEST(Rk4, JacobiansMatchFiniteDifferences) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-20.0, 20.0), vel(-3.0, 6.0), ang(-7.0, 7.0),
      acc(-5.0, 5.0), rate(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const State x(pos(rng), pos(rng), vel(rng), ang(rng));
    const Input u(acc(rng), rate(rng));
    const double dt = 0.1;
    StepStateJacobian a;
    StepInputJacobian b;
    const State next = rk4_step_jacobian(x, u, dt, a, b);
    EXPECT_LT((next - rk4_step<double>(x, u, dt)).norm(), 1e-14);
    const double h = 1e-6;
    for (int i = 0; i < kStateDim; ++i) {
      State e = State::Zero();
      e(i) = h;
      const State fd = (rk4_step<double>(x + e, u, dt) - rk4_step<double>(x - e, u, dt)) / (2 * h);
      EXPECT_LT((fd - a.col(i)).norm(), 1e-7) << "column " << i;
    }
    for (int j = 0; j < kInputDim; ++j) {
      Input e = Input::Zero();
      e(j) = h;
      const State fd = (rk4_step<double>(x, u + e, dt) - rk4_step<double>(x, u - e, dt)) / (2 * h);
      EXPECT_LT((fd - b.col(j)).norm(), 1e-7) << "column " << j;
    }
  }
}

}  // namespace
}  // namespace hocbf::control
