// The SLSQP filter against the KKT conditions and an independent solver
// (reference_projection.hpp) on thousands of random estimates and u_perf.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "../support/unicycle_filter.hpp"
#include "hocbf/filter/barrier_safety_filter.hpp"
#include "hocbf/filter/filter_problem.hpp"
#include "hocbf/systems/system_registry.hpp"
#include "reference_projection.hpp"

namespace hf = hocbf::filter;
namespace cfg = hocbf::config;
using hocbf::Input;
using hocbf::State;

namespace {

cfg::Scenario scenario(cfg::FilterType type, double eps, int obstacles) {
  cfg::Scenario s;
  s.filter.type = type;
  s.filter.epsilon = eps;
  s.filter.class_k.penalty = {1.5};
  s.obstacles = {cfg::Obstacle{{10.0, 12.0}, 2.0}};
  if (obstacles > 1) s.obstacles.push_back(cfg::Obstacle{{14.0, 9.0}, 1.5});
  return s;
}

/// Smallest residual of u* - u_perf = sum of nonnegative multiples of the
/// active constraints' normals (margins: +grad, lower bounds: +e, upper: -e).
double kkt_residual(const std::vector<Eigen::Vector2d>& cols, const Eigen::Vector2d& b) {
  double best = b.norm();  // the empty combination
  const int n = static_cast<int>(cols.size());
  for (int mask = 1; mask < (1 << n); ++mask) {
    std::vector<int> idx;
    for (int i = 0; i < n; ++i)
      if (mask & (1 << i)) idx.push_back(i);
    if (idx.size() > 2) continue;  // in 2-D two normals suffice (Caratheodory)
    Eigen::MatrixXd A(2, idx.size());
    for (size_t k = 0; k < idx.size(); ++k) A.col(k) = cols[idx[k]];
    const Eigen::VectorXd lambda = A.colPivHouseholderQr().solve(b);
    if ((lambda.array() < -1e-9).any()) continue;
    best = std::min(best, (A * lambda - b).norm());
  }
  return best;
}

struct Counts {
  int total = 0, active = 0, infeasible = 0, ambiguous = 0;
};

Counts check_against_reference(const cfg::Scenario& s, int trials, unsigned seed) {
  Counts counts;
  const auto filter_owner = hocbf::testing::unicycle_filter(s);
  hocbf::testing::UnicycleFilter& filter = *filter_owner;
  const auto problem_owner = hocbf::testing::unicycle_problem(s);
  hocbf::testing::UnicycleProblem& problem = *problem_owner;
  const double eps = problem.filter_epsilon();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> px(4.0, 18.0), py(5.0, 19.0), v(-2.0, 12.0),
      th(-M_PI, M_PI), ua(-8.0, 8.0), uw(-2.0, 2.0);
  std::vector<hf::BarrierCondition> conds(static_cast<size_t>(problem.barrier_count()));
  for (int trial = 0; trial < trials; ++trial) {
    const State x(px(rng), py(rng), v(rng), th(rng));
    const Input up(ua(rng), uw(rng));
    if (trial % 3 == 0) filter.reset();  // cold and warm starts both
    const hf::FilterResult& r = filter.filter(x, up);
    EXPECT_TRUE(r.u.allFinite());
    EXPECT_TRUE((r.u.array() >= s.input_bounds.lo.array()).all());
    EXPECT_TRUE((r.u.array() <= s.input_bounds.hi.array()).all());
    problem.conditions(x, eps, conds.data());
    const hocbf::testing::ReferenceProjection ref(conds, eps, s.input_bounds.lo, s.input_bounds.hi);
    const auto rr = ref.solve(up);
    ++counts.total;
    using V = hocbf::testing::ReferenceResult::Verdict;
    if (rr.verdict == V::kAmbiguous) {
      ++counts.ambiguous;
      continue;
    }
    if (rr.verdict == V::kInfeasible) {
      ++counts.infeasible;
      EXPECT_EQ(r.status, hf::FilterStatus::kInfeasible) << "trial " << trial;
      // least violation: no grid point does better than the fallback
      double mm = 1e300;
      for (double m : r.margins) mm = std::min(mm, m);
      EXPECT_GE(mm, rr.grid_max_min_margin - 1e-6 * (1 + std::abs(mm))) << "trial " << trial;
      continue;
    }
    EXPECT_EQ(r.status, hf::FilterStatus::kSolved) << "trial " << trial;
    if (r.status != hf::FilterStatus::kSolved) continue;
    for (double m : r.margins) EXPECT_GE(m, -1e-8);
    const Input clipped = up.cwiseMax(s.input_bounds.lo).cwiseMin(s.input_bounds.hi);
    if ((r.u - clipped).norm() > 1e-9) ++counts.active;
    EXPECT_LE((r.u - rr.u).norm(), 1e-6)
        << "trial " << trial << " slsqp " << r.u.transpose() << " ref " << rr.u.transpose();
    // KKT: stationarity with nonnegative multipliers on the active set
    std::vector<Eigen::Vector2d> cols;
    for (size_t i = 0; i < conds.size(); ++i) {
      if (r.margins[i] <= 1e-7) cols.push_back(hf::condition_margin_gradient(conds[i], eps, r.u));
    }
    for (int a = 0; a < 2; ++a) {
      if (r.u(a) <= s.input_bounds.lo(a) + 1e-12) cols.push_back(Eigen::Vector2d::Unit(a));
      if (r.u(a) >= s.input_bounds.hi(a) - 1e-12) cols.push_back(-Eigen::Vector2d::Unit(a));
    }
    const double res = kkt_residual(cols, r.u - up);
    EXPECT_LE(res, 1e-6 * (1 + (r.u - up).norm())) << "trial " << trial;
  }
  std::cout << "  " << counts.total << " cases: " << counts.active << " active, "
            << counts.infeasible << " infeasible, " << counts.ambiguous << " ambiguous\n";
  return counts;
}

}  // namespace

TEST(FilterCorrectness, HocbfAgreesWithReferenceAndKkt) {
  const Counts c = check_against_reference(scenario(cfg::FilterType::kHocbf, 0.0, 1), 2000, 1);
  EXPECT_GT(c.active, c.total / 10) << "too few active constraints to test anything";
  EXPECT_LT(c.ambiguous, c.total / 50);
}

TEST(FilterCorrectness, HoMrCbfAgreesWithReferenceAndKkt) {
  const Counts c = check_against_reference(scenario(cfg::FilterType::kHoMrCbf, 1.0, 1), 2000, 2);
  EXPECT_GT(c.active, c.total / 10);
  EXPECT_GT(c.infeasible, 0) << "the infeasible path was not exercised";
  EXPECT_LT(c.ambiguous, c.total / 50);
}

TEST(FilterCorrectness, HoMrCbfTwoObstaclesAgreesWithReferenceAndKkt) {
  const Counts c = check_against_reference(scenario(cfg::FilterType::kHoMrCbf, 0.5, 2), 2000, 3);
  EXPECT_GT(c.active, c.total / 10);
  EXPECT_LT(c.ambiguous, c.total / 50);
}
