#pragma once
// The filter checks that need the math, for system Sys: the filter type
// applies to every barrier's relative degree, penalty list lengths match it,
// analytic Lipschitz constants exist for every pair, and the start lies in
// every S_i (an error unless filter.allow_unsafe_start, then a warning).
// Errors name the key path. The rules on single settings (ranges) are
// FilterSettings' own (filter_settings_check.hpp) and run first.
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "hocbf/barrier/barrier_kinds.hpp"
#include "hocbf/diagnostics.hpp"
#include "hocbf/filter/filter_settings.hpp"
#include "hocbf/filter/filter_settings_check.hpp"
#include "hocbf/filter/inflated_barrier.hpp"
#include "hocbf/filter/named_barrier.hpp"
#include "hocbf/filter/system_filter_problem.hpp"
#include "hocbf/model/input_bounds.hpp"
#include "hocbf/robust/analytic_lipschitz.hpp"

namespace hocbf::filter {

namespace detail {
inline std::string num(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}
inline std::string kind_words(const barrier::AnyBarrier& b) {
  return std::string("the ") + b.type() + " barrier";
}
// Why the chain of a barrier overflowed near the start: the numbers it is made
// of, the largest first (h grows like the squared distance, psi_k like the
// penalties times that).
inline std::string overflow_reason(const NamedBarrier& nb, const StateVector& x0,
                                   const FilterSettings& f) {
  double penalty = 0.0;
  for (double p : f.class_k.penalty) penalty = std::max(penalty, p);
  std::string what;
  if (const auto* c = nb.barrier.get_if<barrier::CircleBarrier>()) {
    const double distance = std::hypot(x0(c->ix) - c->center.x(), x0(c->iy) - c->center.y());
    what = "the barrier's derivatives overflow (not finite) near the initial state: the start is " +
           num(distance) + " m from the centre [" + num(c->center.x()) + ", " + num(c->center.y()) +
           "], radius " + num(c->radius);
  } else {
    // Any other barrier (an expression's h, or any barrier on an expression
    // system) may also leave a function's domain at a probe state: log or
    // sqrt of a negative, a division by 0. That is not an overflow.
    double largest = 0.0;
    for (int i = 0; i < x0.size(); ++i) largest = std::max(largest, std::abs(x0(i)));
    what =
        "the barrier's derivatives are not finite near the initial state (an overflow, or h or f "
        "outside a function's domain there: log or sqrt of a negative, a division by 0): the "
        "largest start component is " +
        num(largest);
  }
  return what + ", largest penalty " + num(penalty) + "; the relative degree cannot be judged";
}
}  // namespace detail

template <class Sys>
void validate_filter(const Sys& sys, const std::vector<NamedBarrier>& barriers,
                     const FilterSettings& f, const model::InputBounds& bounds,
                     const StateVector& x0_in, Diagnostics& d) {
  const FilterTypeInfo& info = filter_type_info(f.type);
  if (!info.barriers) return;
  const std::string type = info.name;
  const bool robust = info.robust;
  const bool first_order = info.first_order;
  if (!check_filter_settings(f, Sys::kStateDim, Sys::kInputDim, d))
    return;  // the chain needs valid settings

  using Problem = SystemFilterProblem<Sys>;
  const barrier::ClassK k(f.class_k);
  const typename Problem::StateFixed x0 = x0_in;
  std::vector<barrier::AnyBarrier> plain;
  for (const NamedBarrier& nb : barriers) {
    // inflated runs its chain on h - c (SystemFilterProblem), so that chain
    // is the one checked here: a shift c that overflows (eps (2 D + eps) for
    // a circle of radius D is inf from eps ~ 1.3e154) or a chain of h - c
    // that does is refused at filter.epsilon, and every eps accepted builds.
    if (info.inflates) {
      const Inflation inflation = barrier_inflation(nb.barrier, f.epsilon, f.error_components);
      if (inflation.unavailable.empty()) {
        const bool finite_shift = std::isfinite(inflation.shift);
        if (!finite_shift ||
            Problem::relative_degree_of(sys, nb.barrier.shifted(inflation.shift), k, x0)
                .not_finite) {
          d.error("filter.epsilon",
                  "eps = " + detail::num(f.epsilon) + " inflates " +
                      detail::kind_words(nb.barrier) + " of " + nb.path +
                      " by c = " + detail::num(inflation.shift) +
                      (finite_shift ? ", and the chain of h - c overflows near the initial state"
                                    : ", not a finite double"),
                  "with `inflated`, an eps whose shift c (docs/baselines.md) and the chain of h - "
                  "c are finite doubles");
          return;
        }
      }
    }
    const barrier::RelativeDegree found = Problem::relative_degree_of(sys, nb.barrier, k, x0);
    const int m = found.degree;
    if (found.not_finite) {
      d.error(nb.path, detail::overflow_reason(nb, x0_in, f),
              "positions, sizes and penalties small enough for h and its derivatives to be "
              "finite doubles");
      return;
    }
    if (m == 0) {
      d.error(nb.path,
              "the input never reaches this barrier (Lg Lf^k h = 0 for every k < " +
                  std::to_string(Problem::Chain::kMaxDegree) + ")",
              "a barrier of relative degree 1 to " + std::to_string(Problem::Chain::kMaxDegree));
      return;
    }
    if (first_order && m != 1) {
      d.error("filter.type",
              "`" + type + "` needs relative degree 1, but " + detail::kind_words(nb.barrier) +
                  " of " + nb.path + " has relative degree " + std::to_string(m) + " with model " +
                  Sys::kType + ": Lg h is identically 0 (no input moves it " + "directly)",
              info.instead);
      return;
    }
    const size_t n_pen = f.class_k.penalty.size();
    if (n_pen != 1 && n_pen != static_cast<size_t>(m)) {
      d.error("filter.class_k.penalty",
              std::to_string(n_pen) + " penalties for relative degree " + std::to_string(m),
              "1 (every order) or " + std::to_string(m) + " (one per order)");
      return;
    }
    if (robust && f.lipschitz.mode == robust::LipschitzMode::kAnalytic) {
      const std::string why =
          robust::analytic_unavailable<Sys>(nb.barrier, f.class_k.type, f.error_components, m);
      if (!why.empty()) {
        d.error("filter.lipschitz.mode", why + " (" + nb.path + ")",
                "lipschitz.mode sampled or manual");
        return;
      }
    }
    if (info.inflates) {
      const std::string why =
          barrier_inflation(nb.barrier, f.epsilon, f.error_components).unavailable;
      if (!why.empty()) {
        d.error("filter.type", why + " (" + nb.path + ")",
                "filter.error_components without that state, or another filter.type");
        return;
      }
    }
    plain.push_back(nb.barrier);
  }

  // The guarantee needs the start inside every S_k = {psi_k >= 0}, k < m; for
  // the robust filters, for every state the true one can be: psi_k(x0) -
  // eps L[psi_k] >= 0 with L[psi_k] the local Lipschitz constant over the
  // eps-ball (analytic mode: exact bounds; otherwise the sampled estimate).
  const Problem problem(sys, plain, f, bounds, x0_in);
  const double eps = problem.filter_epsilon();
  for (int i = 0; i < problem.barrier_count(); ++i) {
    const auto t = problem.terms(i, x0_in, 0.0);
    const auto lpsi = robust && eps > 0.0 ? problem.psi_lipschitz(i, x0_in, eps)
                                          : std::array<double, barrier::kMaxRelativeDegree>{};
    for (int kk = 0; kk < t.relative_degree; ++kk) {
      const double worst = t.psi[kk] - eps * lpsi[kk];
      if (!std::isfinite(worst)) {
        // Never print a NaN as if it were a value: say what overflowed.
        const std::string psi_k = "psi_" + std::to_string(kk);
        const std::string what = std::isfinite(t.psi[kk])
                                     ? "the Lipschitz bound of " + psi_k + " over the eps-ball"
                                     : psi_k + "(x0)";
        d.error("initial_state",
                what + " of " + barriers[static_cast<size_t>(i)].label +
                    " overflows (not finite): the numbers are too large for doubles",
                "a scenario whose barrier values are finite doubles");
        return;
      }
      if (worst >= 0.0) continue;
      std::string what = "the start is outside S_" + std::to_string(kk) + " of " +
                         barriers[static_cast<size_t>(i)].label + ": psi_" + std::to_string(kk) +
                         "(x0) = " + detail::num(t.psi[kk]);
      if (robust && eps > 0.0) {
        what += ", and psi_" + std::to_string(kk) + "(x0) - eps L[psi_" + std::to_string(kk) +
                "] = " + detail::num(worst) + " (a state within eps = " + detail::num(eps) +
                " of x0 may be)";
      }
      if (f.allow_unsafe_start) {
        d.warning("initial_state", what + "; the safety guarantee does not hold");
      } else {
        d.error("initial_state", what,
                "psi_k(x0) >= 0 for every k < m (or filter.allow_unsafe_start: true)");
      }
    }
  }
}

}  // namespace hocbf::filter
