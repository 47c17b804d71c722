// Box DDP (box_ddp.hpp) on the MPC problem of every system with an MPC:
// the result meets the first-order optimality conditions of the box-
// constrained problem by the exact adjoint gradient (MpcProblemT::evaluate,
// itself tested against finite differences), reports its own cost, stays in
// the box, and reports limits and non-finite data by status.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "hocbf/control/box_ddp.hpp"
#include "hocbf/model/double_integrator.hpp"
#include "hocbf/model/dubins_car.hpp"
#include "hocbf/model/unicycle.hpp"
#include "recommended_weights.hpp"

namespace hocbf::control {
namespace {

template <class Sys>
struct DdpCase {
  using State = typename Sys::template StateT<double>;
  using Input = typename Sys::template InputT<double>;
  Sys sys;
  Input lo, hi;
  MpcCostParameters cost;
};

DdpCase<model::Unicycle> unicycle() {
  DdpCase<model::Unicycle> s;
  s.lo = Input(-3.0, -1.0);  // a tighter box than the paper's: bounds bind more often
  s.hi = Input(1.0, 1.0);
  s.cost.weights = testing::recommended_weights();
  return s;
}
DdpCase<model::DoubleIntegrator> double_integrator() {
  DdpCase<model::DoubleIntegrator> s;
  s.lo = Eigen::Vector2d(-1.0, -1.0);
  s.hi = Eigen::Vector2d(1.0, 1.0);
  s.cost.weights.effort = {0.05, 0.05};
  s.cost.weights.rate = {0.1, 0.1};
  return s;
}
DdpCase<model::DubinsCar> dubins_car() {
  DdpCase<model::DubinsCar> s{model::DubinsCar(std::vector<double>{1.0}), {}, {}, {}};
  s.lo = Eigen::Matrix<double, 1, 1>(-1.0);
  s.hi = Eigen::Matrix<double, 1, 1>(1.0);
  s.cost.weights.effort = {0.1};
  s.cost.weights.rate = {0.5};
  return s;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

// Projected gradient: zero on free variables, pointing into the box at a bound.
template <class Sys>
double kkt_violation(MpcProblemT<Sys>& problem, const std::vector<double>& u,
                     const DdpCase<Sys>& s) {
  constexpr int kU = Sys::kInputDim;
  std::vector<double> g(u.size());
  problem.evaluate(u.data(), g.data());
  double worst = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const int j = static_cast<int>(i % kU);
    double v = std::abs(g[i]);
    if (u[i] <= s.lo(j)) v = std::max(0.0, -g[i]);  // at the lower bound: g >= 0
    if (u[i] >= s.hi(j)) v = std::max(0.0, g[i]);   // at the upper bound: g <= 0
    worst = std::max(worst, v);
  }
  return worst;
}

// A random start in the plane (-5..25 m) with the other components in
// -2..2 and a random plan inside the box: far from the optimum, so that the
// solves take several sweeps.
template <class Sys>
struct ColdStart {
  typename DdpCase<Sys>::State x;
  std::vector<double> u;
};

template <class Sys>
ColdStart<Sys> random_cold_start(const DdpCase<Sys>& s, int horizon, std::mt19937& rng) {
  constexpr int kN = Sys::kStateDim;
  constexpr int kU = Sys::kInputDim;
  std::uniform_real_distribution<double> pos(-5.0, 25.0), other(-2.0, 2.0), unit(0.0, 1.0);
  ColdStart<Sys> start;
  for (int i = 0; i < kN; ++i) start.x(i) = other(rng);
  start.x(Sys::kPositionX) = pos(rng);
  start.x(Sys::kPositionY) = pos(rng);
  start.u.resize(static_cast<std::size_t>(kU * horizon));
  for (std::size_t i = 0; i < start.u.size(); ++i) {
    const int j = static_cast<int>(i % kU);
    start.u[i] = s.lo(j) + unit(rng) * (s.hi(j) - s.lo(j));
  }
  return start;
}

template <class Sys>
void check_optimality(const DdpCase<Sys>& s, unsigned seed) {
  constexpr int kU = Sys::kInputDim;
  const int horizon = 20;
  MpcProblemT<Sys> problem(s.sys, horizon, 0.1, s.cost);
  BoxDdpT<Sys> ddp(horizon);
  BoxDdpSettings settings;
  settings.tolerance = 1e-13;
  settings.max_iterations = 500;
  settings.max_time = 60.0;
  std::mt19937 rng(seed);
  int at_bound = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const ColdStart<Sys> start = random_cold_start(s, horizon, rng);
    std::vector<double> u = start.u;
    problem.set_initial_state(start.x);
    problem.set_previous_input(DdpCase<Sys>::Input::Zero());
    const BoxDdpResult r = ddp.solve(problem, s.lo, s.hi, u.data(), settings);
    ASSERT_EQ(r.status, BoxDdpStatus::kConverged)
        << "trial " << trial << " " << to_string(r.status);
    EXPECT_DOUBLE_EQ(r.cost, problem.evaluate(u.data(), nullptr));
    EXPECT_LT(kkt_violation(problem, u, s), 1e-5 * (1.0 + std::abs(r.cost))) << "trial " << trial;
    for (std::size_t i = 0; i < u.size(); ++i) {
      const int j = static_cast<int>(i % kU);
      ASSERT_GE(u[i], s.lo(j));
      ASSERT_LE(u[i], s.hi(j));
      at_bound += u[i] == s.lo(j) || u[i] == s.hi(j);
    }
  }
  EXPECT_GT(at_bound, 0) << "some inputs should end at a bound";
}

TEST(BoxDdp, UnicycleSolutionsMeetTheKktConditions) { check_optimality(unicycle(), 1); }
TEST(BoxDdp, DoubleIntegratorSolutionsMeetTheKktConditions) {
  check_optimality(double_integrator(), 2);
}
TEST(BoxDdp, DubinsCarSolutionsMeetTheKktConditions) { check_optimality(dubins_car(), 3); }

// The full step of a full-DDP sweep rolled out with its Jacobians (the
// default) against computing them again in the next sweep: the same plan,
// cost, sweeps and rollouts, bit for bit, from cold starts that need the
// full-DDP regime (the counter shows the reuse happened).
template <class Sys>
void check_full_step_jacobians(const DdpCase<Sys>& s, unsigned seed) {
  const int horizon = 20;
  MpcProblemT<Sys> problem(s.sys, horizon, 0.1, s.cost);
  BoxDdpT<Sys> ddp(horizon);
  BoxDdpSettings with, without;
  with.max_time = without.max_time = 60.0;
  without.full_step_jacobians = false;
  std::mt19937 rng(seed);
  int reused = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const ColdStart<Sys> start = random_cold_start(s, horizon, rng);
    std::vector<double> u = start.u;
    std::vector<double> u2 = u;
    problem.set_initial_state(start.x);
    problem.set_previous_input(DdpCase<Sys>::Input::Zero());
    const BoxDdpResult a = ddp.solve(problem, s.lo, s.hi, u.data(), with);
    const BoxDdpResult b = ddp.solve(problem, s.lo, s.hi, u2.data(), without);
    EXPECT_EQ(b.full_steps_with_jacobians, 0);
    reused += a.full_steps_with_jacobians;
    ASSERT_EQ(a.status, b.status) << "trial " << trial;
    ASSERT_EQ(a.iterations, b.iterations) << "trial " << trial;
    ASSERT_EQ(a.rollouts, b.rollouts) << "trial " << trial;
    ASSERT_TRUE(same_bits(a.cost, b.cost)) << "trial " << trial;
    ASSERT_TRUE(same_bits(a.regularisation, b.regularisation)) << "trial " << trial;
    for (std::size_t i = 0; i < u.size(); ++i) {
      ASSERT_TRUE(same_bits(u[i], u2[i])) << "trial " << trial << " variable " << i;
    }
  }
  EXPECT_GT(reused, 0) << "no solve reached the full-DDP regime";
}

TEST(BoxDdp, FullStepJacobiansChangeNoBit) {
  check_full_step_jacobians(unicycle(), 7);
  check_full_step_jacobians(double_integrator(), 8);
  check_full_step_jacobians(dubins_car(), 9);
}

TEST(BoxDdp, ReportsLimitsAndNonFiniteData) {
  const DdpCase<model::Unicycle> s = unicycle();
  MpcProblemT<model::Unicycle> problem(s.sys, 20, 0.1, s.cost);
  BoxDdpT<model::Unicycle> ddp(20);
  BoxDdpSettings settings;
  settings.max_iterations = 1;
  std::vector<double> u(40, 0.0);
  problem.set_initial_state(State(0.0, 0.0, 0.0, M_PI));  // facing away: needs many sweeps
  BoxDdpResult r = ddp.solve(problem, s.lo, s.hi, u.data(), settings);
  EXPECT_EQ(r.status, BoxDdpStatus::kMaxIterations);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_DOUBLE_EQ(r.cost, problem.evaluate(u.data(), nullptr));

  settings.max_iterations = 200;
  problem.set_initial_state(State(0.0, std::numeric_limits<double>::quiet_NaN(), 1.0, 0.0));
  std::fill(u.begin(), u.end(), 0.0);
  r = ddp.solve(problem, s.lo, s.hi, u.data(), settings);
  EXPECT_EQ(r.status, BoxDdpStatus::kNonFinite);
  for (const double v : u) EXPECT_EQ(v, 0.0) << "the plan is left as it was";
}

// The feedback solve of one input, written out (detail::llt_solve), against
// Eigen's LLT, bit for bit: positive, zero and negative pivots, scaled rows.
TEST(BoxDdp, OneInputFeedbackSolveIsEigensLltBitForBit) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> r(-3.0, 3.0);
  using H = Eigen::Matrix<double, 1, 1>;
  using R = Eigen::Matrix<double, 1, 4>;
  for (int trial = 0; trial < 100000; ++trial) {
    H h;
    h(0, 0) = trial % 97 == 0 ? -std::abs(r(rng)) : std::exp(3.0 * r(rng));
    if (trial % 1001 == 0) h(0, 0) = 0.0;
    R rhs;
    for (int j = 0; j < 4; ++j) rhs(j) = r(rng) * std::exp(5.0 * r(rng));
    const R eigen = Eigen::LLT<H>(h).solve(rhs);
    const R ours = detail::llt_solve(h, rhs);
    for (int j = 0; j < 4; ++j) {
      ASSERT_TRUE(same_bits(eigen(j), ours(j)) || (std::isnan(eigen(j)) && std::isnan(ours(j))))
          << "h " << h(0, 0) << " rhs " << rhs(j);
    }
  }
}

}  // namespace
}  // namespace hocbf::control
