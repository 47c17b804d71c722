#pragma once
// Upper bounds on the measurement error for which the HO-MR-CBF filter problem
// stays feasible at a state (docs/math.md section 6; bound_map.csv in the README),
// built on filter::FilterProblem:
//   eps_prop2     Proposition 2 as the paper states it (can be optimistic: it
//                 assumes a control of norm r along Lg Lf^{m-1} h)
//   eps_feasible  the exact bound: the largest eps for which some input in the
//                 box satisfies every barrier's condition
// Both use the Lipschitz constants for the eps in question (the scenario's
// filter.lipschitz.mode), so both are fixed points of a search over eps. The
// answer is defined by a bisection of [0, eps_max] (the largest end of its
// last feasible bracket); the default search reaches the same answer with far
// fewer evaluations: Brent's method on the continuous quantity behind the
// predicate (the largest smallest margin, or bound(eps) - eps) brackets the
// threshold, and the bisection is then replayed, evaluating only the midpoints
// the bracket does not decide. For a predicate that holds up to a threshold
// and fails after it, the two give the same double.
#include <optional>

#include "hocbf/filter/filter_problem.hpp"
#include "hocbf/types.hpp"

namespace hocbf::analysis {

/// How the threshold is searched for: kBrent (the default) or the plain
/// bisection it reproduces (kept as the reference).
enum class ThresholdSearch { kBrent, kBisection };

struct BisectionSettings {
  double eps_max = 10.0;  ///< m, upper end of the search (returned when still feasible there)
  /// m, the bracket width at which bisection stops (it also stops when the
  /// bracket is two adjacent doubles, so any tolerance, even 0, ends)
  double tolerance = 1e-6;
  ThresholdSearch search = ThresholdSearch::kBrent;
};

/// Proposition 2 for barrier i at the true state x: the largest eps with
/// eps < max(A(|u_max|), A(|u_min|)), A(r) = (r |G| + F) / (2 (L_sum(eps) + r L_g(eps))).
/// 0 when no eps >= 0 satisfies it, settings.eps_max when all up to it do.
double eps_prop2_barrier(const filter::FilterProblem& problem, int i, const StateVector& x,
                         const BisectionSettings& settings);

/// The scenario-level Proposition 2 bound: the smallest over the barriers
/// (each barrier's condition must be feasible). Empty when x is inside an
/// obstacle (some h < 0).
std::optional<double> eps_prop2(const filter::FilterProblem& problem, const StateVector& x,
                                const BisectionSettings& settings);

/// The largest eps (to settings.tolerance, at most settings.eps_max) for which
/// the filter problem at estimate x, with the constants for that eps, has a
/// solution in the input box. 0 when it has none even at eps = 0. Empty when x
/// is inside an obstacle.
std::optional<double> eps_feasible(filter::FilterProblem& problem, const StateVector& x,
                                   const BisectionSettings& settings);

}  // namespace hocbf::analysis
