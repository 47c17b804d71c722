// The error bounds (src/hocbf/analysis): Proposition 2 against its formula,
// the fixed-point property, and eps_feasible against the feasibility check on
// either side of it and against a grid search over the box.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../support/unicycle_filter.hpp"
#include "hocbf/analysis/error_bounds.hpp"
#include "hocbf/filter/filter_problem.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace ha = hocbf::analysis;
namespace hf = hocbf::filter;
namespace cfg = hocbf::config;
using hocbf::Input;
using hocbf::State;

namespace {

cfg::Scenario scenario(cfg::LipschitzMode mode) {
  cfg::Scenario s;
  s.filter.type = cfg::FilterType::kHoMrCbf;
  s.filter.epsilon = 1.0;
  s.filter.lipschitz.mode = mode;
  s.filter.lipschitz.l_sum = 20.0;
  s.filter.lipschitz.l_g = 20.0;
  return s;
}

const ha::BisectionSettings kSettings{10.0, 1e-7};

}  // namespace

TEST(ErrorBounds, Prop2WithManualConstantsIsTheFormula) {
  const cfg::Scenario s = scenario(cfg::LipschitzMode::kManual);
  const auto p_owner = hocbf::systems::make_filter_problem(s);
  hocbf::filter::FilterProblem& p = *p_owner;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> px(0, 20), py(2, 22), th(-3, 3);
  int positive = 0;
  for (int k = 0; k < 300; ++k) {
    const State x(px(rng), py(rng), 10.0, th(rng));
    const auto got = ha::eps_prop2(p, x, kSettings);
    const auto c = p.condition(0, x);
    if (p.barrier_value(0, x) < 0) {
      EXPECT_FALSE(got.has_value());
      continue;
    }
    ASSERT_TRUE(got.has_value());
    auto A = [&](double r) { return (r * c.G.norm() + c.F) / (2 * (20.0 + r * 20.0)); };
    const double expected =
        std::clamp(std::max(A(s.input_bounds.hi.norm()), A(s.input_bounds.lo.norm())), 0.0, 10.0);
    EXPECT_NEAR(*got, expected, 2e-7);
    positive += expected > 0;
  }
  EXPECT_GT(positive, 30);
}

TEST(ErrorBounds, Prop2IsAFixedPointWithAnalyticConstants) {
  const cfg::Scenario s = scenario(cfg::LipschitzMode::kAnalytic);
  const auto p_owner = hocbf::systems::make_filter_problem(s);
  hocbf::filter::FilterProblem& p = *p_owner;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> px(0, 20), py(2, 22), th(-3, 3);
  int interior = 0;
  for (int k = 0; k < 300; ++k) {
    const State x(px(rng), py(rng), 10.0, th(rng));
    const auto e = ha::eps_prop2(p, x, kSettings);
    if (!e || *e <= 0.0 || *e >= 10.0) continue;
    ++interior;
    auto bound = [&](double eps) {
      const auto c = p.condition(0, x);
      const auto l = p.lipschitz(0, x, eps);
      auto A = [&](double r) { return (r * c.G.norm() + c.F) / (2 * (l.l_sum + r * l.l_g)); };
      return std::max(A(s.input_bounds.hi.norm()), A(s.input_bounds.lo.norm()));
    };
    EXPECT_LT(*e, bound(*e) + 1e-9);
    EXPECT_GE(*e + 2e-7, bound(*e + 2e-7));
  }
  EXPECT_GT(interior, 30);
}

TEST(ErrorBounds, EpsFeasibleSeparatesFeasibleFromInfeasible) {
  const cfg::Scenario s = scenario(cfg::LipschitzMode::kAnalytic);
  const auto p_owner = hocbf::systems::make_filter_problem(s);
  hocbf::filter::FilterProblem& p = *p_owner;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> px(0, 20), py(2, 22), th(-3, 3);
  int interior = 0, inside = 0;
  for (int k = 0; k < 300; ++k) {
    const State x(px(rng), py(rng), 10.0, th(rng));
    const auto e = ha::eps_feasible(p, x, kSettings);
    if (!e) {
      ++inside;
      EXPECT_LT(p.barrier_value(0, x), 0.0);
      continue;
    }
    if (*e <= 0.0 || *e >= 10.0) continue;
    ++interior;
    EXPECT_TRUE(p.feasibility(x, *e).feasible);
    const double above = *e + 1e-6;
    EXPECT_FALSE(p.feasibility(x, above).feasible);
    // independent check above the bound: no grid point of the box is feasible
    std::vector<hf::BarrierCondition> c(1);
    hocbf::testing::unicycle_problem(s)->conditions(x, above, c.data());
    double best = -1e300;
    for (int i = 0; i <= 100; ++i)
      for (int j = 0; j <= 100; ++j)
        best =
            std::max(best, hf::condition_margin(c[0], above, Input(-5 + 0.1 * i, -1 + 0.02 * j)));
    EXPECT_LT(best, 1e-6);
  }
  EXPECT_GT(interior, 30);
  EXPECT_GT(inside, 0);
}
