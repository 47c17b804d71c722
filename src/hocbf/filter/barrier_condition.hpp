#pragma once
// One barrier's (robust) HOCBF condition at an estimate, reduced to numbers:
//   margin(u) = F + G u - eps (l_sum + l_g ||u||_2)
// (DESIGN.md section 1, HO-MR-CBF-OP). eps = 0 gives the plain HOCBF / CBF.
// The margin is concave in u (linear minus a norm), so the set where every
// margin is >= 0 is convex and the filter problem has one minimiser.
#include <cmath>

#include "hocbf/types.hpp"

namespace hocbf::filter {

struct BarrierCondition {
  double F = 0.0;           ///< Lf^m h + O(h) + alpha_m(psi_{m-1}) at x_hat
  Input G = Input::Zero();  ///< Lg Lf^{m-1} h at x_hat
  double l_sum = 0.0;       ///< L_sum for the eps the condition was built for
  double l_g = 0.0;         ///< L[Lg Lf^{m-1} h] for that eps
};

/// margin(u); >= 0 means the condition holds at u.
inline double condition_margin(const BarrierCondition& c, double eps, const Input& u) {
  return c.F + c.G.dot(u) - eps * (c.l_sum + c.l_g * u.norm());
}

/// d margin / du. ||u|| is not differentiable at 0; there the subgradient 0 of
/// the norm is used, so the gradient is G and never NaN.
inline Input condition_margin_gradient(const BarrierCondition& c, double eps, const Input& u) {
  const double r = u.norm();
  if (r == 0.0 || eps * c.l_g == 0.0) return c.G;
  return c.G - (eps * c.l_g / r) * u;
}

}  // namespace hocbf::filter
