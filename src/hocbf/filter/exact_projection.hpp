#pragma once
// The exact active-set solve of the filter's projection for two inputs
// (filter.solver: exact; docs/filters.md, "The exact solver"):
//   u* = argmin |u - p|^2  s.t.  margin_i(u) = G_i u + c_i - k_i |u| >= 0,  lo <= u <= hi
// with c_i = F_i - eps l_sum_i, k_i = eps l_g_i >= 0. The problem is convex,
// so u* is the candidate of least objective among the feasible stationary
// points of every active set, and these are enumerated:
//   one margin           the projection of p onto {margin_i >= 0} (a conic
//                        with its focus at 0: the norm term is a second-order
//                        cone constraint), solved through its dual: the
//                        minimiser of the Lagrangian for a multiplier l is the
//                        soft threshold of p + l G_i, and margin_i there is
//                        nondecreasing in l, so its root is bracketed and found
//                        by safeguarded Newton to rounding; a closed form for k = 0
//   one margin, one bound  the roots of a quadratic on that edge of the box
//   two margins          the crossings of two conics with a common focus: in
//                        polar form w . e(theta) = d, two angles in closed form
//   two bounds           the corners; and u = 0, where a cone has its kink
// A single-margin projection that is feasible is the answer at once (it
// solves a relaxation). No candidate feasible means the conditions exclude
// each other in the box: proven infeasible. Allocates nothing.
#include "hocbf/filter/barrier_condition.hpp"

namespace hocbf::filter {

/// The largest input dimension the exact solver covers (the shipped systems
/// have one or two inputs; one input is exact in every solver).
inline constexpr int kExactMaxInputDim = 2;

struct ExactProjectionResult {
  bool feasible = false;            ///< some input in the box satisfies every margin
  InputT<2> u = InputT<2>::Zero();  ///< u* when feasible
  int candidates = 0;               ///< candidates evaluated (for tests and benchmarks)
};

/// u* for `count` conditions, or feasible = false when none exists (every
/// margin >= -1e-12 times the scale of its terms counts as satisfied).
ExactProjectionResult exact_projection(const BarrierConditionT<2>* conditions, int count,
                                       double eps, const InputT<2>& u_perf, const InputT<2>& lo,
                                       const InputT<2>& hi);

}  // namespace hocbf::filter
