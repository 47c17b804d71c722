#pragma once
// Exact answers for one input (NU = 1: the adaptive cruise control's force,
// the Dubins car's turn rate). margin(u) = a + G u - k |u| with
// a = F - eps l_sum, k = eps l_g >= 0 is concave and piecewise linear (slope
// G - k for u > 0, G + k for u < 0), so
//   - its superlevel set {u : margin(u) >= 0} is an interval, in closed form;
//   - the projection of u_perf onto the box intersected with every such
//     interval is a clamp;
//   - the smallest margin is concave piecewise linear too, so its maximum over
//     the box is at a breakpoint: lo, hi, 0, or where two pieces cross.
// No iterative method: the answers are exact up to the rounding of one
// division each.
#include "hocbf/filter/barrier_condition.hpp"

namespace hocbf::filter {

/// [lo, hi], either end possibly infinite; empty when lo > hi.
struct ScalarInterval {
  double lo = 0.0;
  double hi = 0.0;
  bool empty() const { return lo > hi; }
};

/// {u in R : condition_margin(c, eps, u) >= 0} (requires eps l_g >= 0).
ScalarInterval superlevel_interval(const BarrierConditionT<1>& c, double eps);

/// The box [lo, hi] intersected with every condition's superlevel interval.
ScalarInterval feasible_interval(const BarrierConditionT<1>* conditions, int count, double eps,
                                 double lo, double hi);

/// argmax over [lo, hi] of the smallest margin (the least-violation input),
/// by enumeration of the breakpoints: lo, hi, 0 (if inside), and every
/// crossing of two conditions' pieces on the same side of 0 inside the box.
/// The first best candidate in that order wins (with no conditions: lo).
double maximize_min_margin_exact(const BarrierConditionT<1>* conditions, int count, double eps,
                                 double lo, double hi);

}  // namespace hocbf::filter
