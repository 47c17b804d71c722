// Issue 11: the bound map with the eps-independent terms kept across the
// probes of a cell (F, G, and the analytic constants as functions of eps:
// robust::LipschitzInEps) and Brent's bracket gives the answers of the
// algorithm before the issue, on Fig. 4a's full 201 x 201 grid (and Fig. 5's,
// the high input limits): a plain bisection of [0, eps_max] in which every
// probe recomputed everything, written out here as it was
// (src/hocbf/analysis/error_bounds.cpp and SystemFilterProblem::feasibility
// at commit ff69763), with the analytic constants from the formulas of
// src/hocbf/robust/lipschitz.cpp as they were written out then (not through
// LipschitzInEps).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "hocbf/analysis/bound_map.hpp"
#include "hocbf/analysis/error_bounds.hpp"
#include "hocbf/barrier/barrier_kinds.hpp"
#include "hocbf/filter/condition_solver.hpp"
#include "hocbf/filter/system_filter_problem.hpp"
#include "hocbf/model/unicycle.hpp"
#include "hocbf/sim/scenario_loading.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace ha = hocbf::analysis;
namespace hf = hocbf::filter;

namespace {

using UnicycleProblem = hf::SystemFilterProblem<hocbf::model::Unicycle>;

// analytic_unicycle_circle before the issue, term for term.
hocbf::robust::LipschitzBounds old_unicycle_circle(const hocbf::State& x_hat,
                                                   const hocbf::Vec2& center, double p1, double p2,
                                                   double eps) {
  const double v = x_hat(2);
  const hocbf::Vec2 n(std::cos(x_hat(3)), std::sin(x_hat(3)));
  const hocbf::Vec2 d_hat = x_hat.head<2>() - center;
  hocbf::robust::LipschitzBounds out;
  const double l_lf2h = 0.0;
  const double l_lf_alpha1_h = 2.0 * p1 * std::abs(v);
  const double l_alpha2_psi1 = p2 * (2.0 * v * n + 2.0 * p1 * d_hat).norm() + 2.0 * p1 * p2 * eps;
  out.l_sum = l_lf2h + l_lf_alpha1_h + l_alpha2_psi1;
  out.l_g = 2.0 * std::max(1.0, std::abs(v));
  return out;
}

constexpr int kMaxHalvings = 2200;

template <class Holds>
double old_bisect(Holds holds, const ha::BisectionSettings& s) {
  if (!holds(0.0)) return 0.0;
  if (holds(s.eps_max)) return s.eps_max;
  double lo = 0.0, hi = s.eps_max;
  for (int i = 0; i < kMaxHalvings && hi - lo > s.tolerance; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (holds(mid) ? lo : hi) = mid;
  }
  return lo;
}

/// The pre-issue cell: Proposition 2 and the exact bound by bisection, every
/// probe from scratch. Circles only, analytic constants (Fig. 4a, 5).
struct OldCell {
  const hocbf::config::Scenario& s;
  const UnicycleProblem& problem;
  hf::ConditionSolverT<2> solver;
  std::vector<hf::BarrierConditionT<2>> scratch;

  OldCell(const hocbf::config::Scenario& sc, const UnicycleProblem& p)
      : s(sc),
        problem(p),
        solver(p.barrier_count(), p.lower(), p.upper(), sc.filter.tolerance,
               sc.filter.max_iterations),
        scratch(static_cast<size_t>(p.barrier_count())) {}

  hocbf::robust::LipschitzBounds constants(int i, const hocbf::State& x, double eps) const {
    const auto* c = problem.chain(i).barrier().get_if<hocbf::barrier::CircleBarrier>();
    const auto& k = problem.chain(i).class_k();
    return old_unicycle_circle(x, c->center, k.penalty(1), k.penalty(2), eps);
  }

  double prop2(const hocbf::State& x, const ha::BisectionSettings& st) const {
    double out = st.eps_max;
    for (int i = 0; i < problem.barrier_count(); ++i) {
      const auto c = problem.condition(i, x);
      const double g_norm = c.G.norm();
      const double r_max = problem.input_bounds().hi.norm();
      const double r_min = problem.input_bounds().lo.norm();
      auto bound = [&](double eps) {
        const auto l = constants(i, x, eps);
        auto A = [&](double r) {
          const double num = r * g_norm + c.F;
          const double den = 2.0 * (l.l_sum + r * l.l_g);
          if (den <= 0.0) return num > 0.0 ? std::numeric_limits<double>::infinity() : -1.0;
          return num / den;
        };
        return std::max(A(r_max), A(r_min));
      };
      out = std::min(out, old_bisect([&](double eps) { return eps < bound(eps); }, st));
    }
    return out;
  }

  double feasible(const hocbf::State& x, const ha::BisectionSettings& st) {
    return old_bisect(
        [&](double eps) {
          for (int i = 0; i < problem.barrier_count(); ++i) {
            const auto c = problem.chain(i).condition(x);
            auto& b = scratch[static_cast<size_t>(i)];
            b.F = c.F;
            b.G = c.G;
            const auto l = eps != 0.0 ? constants(i, x, eps) : hocbf::robust::LipschitzBounds{};
            b.l_sum = l.l_sum;
            b.l_g = l.l_g;
          }
          const auto run =
              solver.maximize_min_margin(scratch.data(), eps, hocbf::Input::Zero().eval());
          return run.min_margin >= -hf::kFeasibilityTolerance;
        },
        st);
  }
};

void compare_full_map(const std::string& file) {
  const auto s = hocbf::sim::load_scenario(file, {}).scenario;
  ASSERT_EQ(s.bound_map.axes[0].count, 201);
  ASSERT_EQ(s.bound_map.axes[1].count, 201);
  const auto owner = hocbf::systems::make_filter_problem(s);
  const auto& problem = dynamic_cast<const UnicycleProblem&>(*owner);
  OldCell old(s, problem);
  const ha::BisectionSettings settings{s.bound_map.eps_max, s.bound_map.eps_tolerance};
  const ha::BoundMap map = ha::compute_bound_map(s, 1);  // what `hocbf-sim bound-map` computes
  ASSERT_EQ(map.cells.size(), 201u * 201u);
  double worst = 0.0;
  int compared = 0, identical = 0;
  for (const ha::BoundCell& cell : map.cells) {
    hocbf::State x = s.bound_map.fixed.head<4>();
    x(s.bound_map.components[0]) = cell.x;
    x(s.bound_map.components[1]) = cell.y;
    bool inside = false;
    for (int i = 0; i < problem.barrier_count(); ++i) inside |= problem.barrier_value(i, x) < 0.0;
    ASSERT_EQ(cell.eps_prop2.has_value(), !inside);
    ASSERT_EQ(cell.eps_feasible.has_value(), !inside);
    if (inside) continue;
    const double p_old = old.prop2(x, settings), f_old = old.feasible(x, settings);
    EXPECT_LE(std::abs(*cell.eps_prop2 - p_old), 1e-9)
        << file << " at " << cell.x << ", " << cell.y << ": " << *cell.eps_prop2 << " vs " << p_old;
    EXPECT_LE(std::abs(*cell.eps_feasible - f_old), 1e-9)
        << file << " at " << cell.x << ", " << cell.y << ": " << *cell.eps_feasible << " vs "
        << f_old;
    worst =
        std::max({worst, std::abs(*cell.eps_prop2 - p_old), std::abs(*cell.eps_feasible - f_old)});
    identical += *cell.eps_prop2 == p_old && *cell.eps_feasible == f_old;
    ++compared;
  }
  std::cout << "  " << file.substr(file.rfind('/') + 1) << ": " << compared
            << " cells outside the obstacles, " << identical
            << " identical to the pre-issue algorithm, largest difference " << worst << "\n";
  EXPECT_GT(compared, 38000);
}

}  // namespace

TEST(BoundMapPreIssue, Fig4aFullMapEqualsTheOldAlgorithm) {
  compare_full_map(HOCBF_SOURCE_DIR "/configs/paper/fig4a_bound_map.yaml");
}

TEST(BoundMapPreIssue, Fig5FullMapEqualsTheOldAlgorithm) {
  compare_full_map(HOCBF_SOURCE_DIR "/configs/paper/fig5_bound_map_high_limits.yaml");
}
