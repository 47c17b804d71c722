#include "hocbf/analysis/error_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "hocbf/filter/margin_geometry.hpp"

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

/// One evaluation of a search: whether the predicate holds at eps, and the
/// continuous quantity it thresholds (holds <=> value >= 0, or > 0), which
/// guides Brent's method.
struct Probe {
  bool holds = false;
  double value = 0.0;
};

/// Largest eps in [0, eps_max] with holds(eps), for a predicate that is true
/// up to some point and false after it: the bisection of [0, eps_max]. Stops
/// when the bracket is at most s.tolerance wide, or when it cannot shrink any
/// more (lo and hi adjacent doubles: the midpoint rounds to an end), so a
/// tolerance below the spacing of doubles ends too (the reader refuses such
/// tolerances up front). `known(mid)` may decide a midpoint without
/// evaluating it (1 holds, 0 fails, -1 unknown).
template <class Eval, class Known>
double bisect(Eval eval, Known known, double first_lo, double first_hi,
              const BisectionSettings& s) {
  double lo = first_lo, hi = first_hi;
  for (int i = 0; i < kMaxHalvings && hi - lo > s.tolerance; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    const int k = known(mid);
    (k == 1 || (k < 0 && eval(mid).holds) ? lo : hi) = mid;
  }
  return lo;
}

// Brent's method (Brent 1973, "zeroin"; as in Numerical Recipes' zbrent) on
// the probes' values over [a, b] with holds(a), !holds(b), narrowing the
// bracket [best feasible, least infeasible] until it is below `width` or the
// iterations run out. The iterates stay inside the bracket, so every probe
// moves one of its ends (by monotonicity of the predicate).
template <class Eval>
void brent_bracket(Eval eval, double& a, double fa, double& b, double fb, double width) {
  constexpr int kMaxIterations = 60;
  double lo = a, hi = b;  // holds at lo, fails at hi
  double c = a, fc = fa, d = b - a, e = d;
  for (int it = 0; it < kMaxIterations && hi - lo > width; ++it) {
    if ((fb > 0.0 && fc > 0.0) || (fb < 0.0 && fc < 0.0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol1 = 2.0 * std::numeric_limits<double>::epsilon() * std::abs(b) + 0.25 * width;
    const double xm = 0.5 * (c - b);
    if (std::abs(xm) <= tol1 || fb == 0.0) break;
    if (std::abs(e) >= tol1 && std::abs(fa) > std::abs(fb)) {
      const double s = fb / fa;
      double p, q;
      if (a == c) {
        p = 2.0 * xm * s;
        q = 1.0 - s;
      } else {
        const double qq = fa / fc, r = fb / fc;
        p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
        q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) q = -q;
      p = std::abs(p);
      if (2.0 * p < std::min(3.0 * xm * q - std::abs(tol1 * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = xm;
        e = d;
      }
    } else {
      d = xm;
      e = d;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol1 ? d : std::copysign(tol1, xm);
    if (!(b > lo && b < hi)) b = 0.5 * (lo + hi);  // keep inside the known bracket
    const Probe pb = eval(b);
    fb = std::isfinite(pb.value) ? pb.value : (pb.holds ? 1.0 : -1.0);
    (pb.holds ? lo : hi) = b;
    if (pb.holds && !(fb > 0.0)) fb = 0.0;  // the sign class the predicate says
    if (!pb.holds && !(fb < 0.0)) fb = -std::numeric_limits<double>::min();
  }
  a = lo;
  b = hi;
}

/// The same double as the bisection for a monotone predicate, with the
/// search settings.search asks for.
template <class Eval>
double threshold(Eval eval, const BisectionSettings& s) {
  const Probe p0 = eval(0.0);
  if (!p0.holds) return 0.0;
  const Probe pmax = eval(s.eps_max);
  if (pmax.holds) return s.eps_max;
  if (s.search == ThresholdSearch::kBisection) {
    return bisect(
        eval, [](double) { return -1; }, 0.0, s.eps_max, s);
  }
  // Brent to a bracket narrower than the bisection's last one, then the
  // bisection replayed with the bracket deciding the midpoints outside it.
  const auto sign_value = [](const Probe& p) {
    const double v = std::isfinite(p.value) ? p.value : (p.holds ? 1.0 : -1.0);
    if (p.holds) return v > 0.0 ? v : 0.0;
    return v < 0.0 ? v : -std::numeric_limits<double>::min();
  };
  double width = s.eps_max;
  while (width > s.tolerance && width > 0.0) width *= 0.5;
  double lo = 0.0, hi = s.eps_max;
  brent_bracket(eval, lo, sign_value(p0), hi, sign_value(pmax), 0.5 * width);
  const auto known = [&](double mid) { return mid <= lo ? 1 : (mid >= hi ? 0 : -1); };
  return bisect(eval, known, 0.0, s.eps_max, s);
}

}  // namespace

double eps_prop2_barrier(const filter::FilterProblem& problem, int i, const StateVector& x,
                         const BisectionSettings& settings) {
  const auto c = problem.condition(i, x);
  const double g_norm = c.G.norm();
  const double r_max = problem.input_bounds().hi.norm();
  const double r_min = problem.input_bounds().lo.norm();
  // The constants' eps-independent terms once for all probes, where the mode allows.
  const std::optional<robust::LipschitzInEps> in_eps = problem.lipschitz_in_eps(i, x);
  auto bound = [&](double eps) {
    const auto l = in_eps ? in_eps->at(eps) : problem.lipschitz(i, x, eps);
    auto A = [&](double r) {
      const double num = r * g_norm + c.F;
      const double den = 2.0 * (l.l_sum + r * l.l_g);
      if (den <= 0.0) return num > 0.0 ? std::numeric_limits<double>::infinity() : -1.0;
      return num / den;
    };
    return std::max(A(r_max), A(r_min));
  };
  // eps < bound(eps); bound is nonincreasing in eps (the constants grow with it)
  return threshold(
      [&](double eps) {
        const double b = bound(eps);
        return Probe{eps < b, b - eps};
      },
      settings);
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
  // The problem keeps the eps-independent terms of x between the probes.
  return threshold(
      [&](double eps) {
        const filter::Feasibility f = problem.feasibility(x, eps);
        return Probe{f.feasible, f.max_min_margin + filter::kFeasibilityTolerance};
      },
      settings);
}

}  // namespace hocbf::analysis
