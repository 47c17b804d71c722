#include "hocbf/analysis/error_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hocbf::analysis {
namespace {

bool inside_some_obstacle(const filter::FilterProblem& problem, const StateVector& x) {
  for (int i = 0; i < problem.barrier_count(); ++i) {
    if (problem.barrier_value(i, x) < 0.0) return true;
  }
  return false;
}

// Halvings after which any bracket of doubles has closed (the widest, DBL_MAX,
// reaches the smallest subnormal after about 2098): a cap that cannot bind
// before the bracket stops shrinking, so it changes no result.
constexpr int kMaxHalvings = 2200;

/// Largest eps in [0, eps_max] with holds(eps), for a predicate that is true
/// up to some point and false after it. Stops when the bracket is at most
/// s.tolerance wide, or when it cannot shrink any more (lo and hi adjacent
/// doubles: the midpoint rounds to an end), so a tolerance below the spacing
/// of doubles ends too (the reader refuses such tolerances up front).
template <class Pred>
double bisect(Pred holds, const BisectionSettings& s) {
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

}  // namespace

double eps_prop2_barrier(const filter::FilterProblem& problem, int i, const StateVector& x,
                         const BisectionSettings& settings) {
  const auto c = problem.condition(i, x);
  const double g_norm = c.G.norm();
  const double r_max = problem.input_bounds().hi.norm();
  const double r_min = problem.input_bounds().lo.norm();
  auto bound = [&](double eps) {
    const auto l = problem.lipschitz(i, x, eps);
    auto A = [&](double r) {
      const double num = r * g_norm + c.F;
      const double den = 2.0 * (l.l_sum + r * l.l_g);
      if (den <= 0.0) return num > 0.0 ? std::numeric_limits<double>::infinity() : -1.0;
      return num / den;
    };
    return std::max(A(r_max), A(r_min));
  };
  // eps < bound(eps); bound is nonincreasing in eps (the constants grow with it)
  return bisect([&](double eps) { return eps < bound(eps); }, settings);
}

std::optional<double> eps_prop2(const filter::FilterProblem& problem, const StateVector& x,
                                const BisectionSettings& settings) {
  if (inside_some_obstacle(problem, x)) return std::nullopt;
  double out = settings.eps_max;
  for (int i = 0; i < problem.barrier_count(); ++i) {
    out = std::min(out, eps_prop2_barrier(problem, i, x, settings));
  }
  return out;
}

std::optional<double> eps_feasible(filter::FilterProblem& problem, const StateVector& x,
                                   const BisectionSettings& settings) {
  if (inside_some_obstacle(problem, x)) return std::nullopt;
  return bisect([&](double eps) { return problem.feasibility(x, eps).feasible; }, settings);
}

}  // namespace hocbf::analysis
