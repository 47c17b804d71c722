#pragma once
// The `inflated` baseline (docs/baselines.md): the plain HOCBF of every
// barrier made conservative by the error bound eps, h_infl(x) = h(x) - c.
// The shift c is the smallest constant (or a safe one) such that
// h_infl(x_hat) >= 0 implies h(x) >= 0 for every true state x within eps of
// the estimate x_hat on the error components (2-norm):
//   circle       c = (D + eps)^2 - D^2         exact: the circle of radius D + eps
//   ellipse      c = (1 + eps / min(a, b))^2 - 1
//                                             the ellipse scaled by 1 + eps/min(a, b);
//                                             exact along the short axis, conservative
//                                             along the long one
//   half_plane   c = eps ||n restricted to the error components||   exact
//   state_bound  c = eps if the bounded state is an error component, else 0   exact
//   acc_headway  c = eps if z is an error component (h is z minus a function of v)
//                refused when v is one: h's slope in v grows with v, so no
//                constant shift covers the whole state space
// (c = eps L, L the Lipschitz constant of h over the error components, for
// the barriers that are linear in them; the circle's and ellipse's exact
// forms are what eps L would only approximate.) A barrier none of whose
// states the error touches is not shifted.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "hocbf/barrier/barrier_kinds.hpp"

namespace hocbf::filter {

struct Inflation {
  double shift = 0.0;       ///< c
  std::string unavailable;  ///< why no shift exists (empty: it does)
};

inline Inflation barrier_inflation(const barrier::AnyBarrier& b, double eps,
                                   const std::vector<int>& error_components) {
  const auto erroneous = [&](int i) {
    return std::find(error_components.begin(), error_components.end(), i) != error_components.end();
  };
  Inflation out;
  if (const auto* c = b.get_if<barrier::CircleBarrier>()) {
    if (erroneous(c->ix) || erroneous(c->iy)) out.shift = eps * (2.0 * c->radius + eps);
  } else if (const auto* e = b.get_if<barrier::EllipseBarrier>()) {
    if (erroneous(e->ix) || erroneous(e->iy)) {
      const double r = eps / std::min(e->semi_axes.x(), e->semi_axes.y());
      out.shift = r * (2.0 + r);
    }
  } else if (const auto* p = b.get_if<barrier::HalfPlaneBarrier>()) {
    const double nx = erroneous(p->ix) ? p->normal.x() : 0.0;
    const double ny = erroneous(p->iy) ? p->normal.y() : 0.0;
    out.shift = eps * std::hypot(nx, ny);
  } else if (const auto* s = b.get_if<barrier::StateBoundBarrier>()) {
    if (erroneous(s->component)) out.shift = eps;
  } else if (const auto* a = b.get_if<barrier::AccHeadwayBarrier>()) {
    if (erroneous(a->iv) && eps > 0.0) {
      out.unavailable =
          "`inflated` cannot shift the acc_headway barrier for an error on the speed v: its "
          "slope in v, -T + (lead_speed - v) / (cd g), has no bound over the state space, so no "
          "constant shift covers every speed";
    } else if (erroneous(a->iz)) {
      out.shift = eps;
    }
  } else {
    out.unavailable = std::string("`inflated` has no inflation rule for the ") + b.type() +
                      " barrier (filter/inflated_barrier.hpp)";
  }
  return out;
}

}  // namespace hocbf::filter
