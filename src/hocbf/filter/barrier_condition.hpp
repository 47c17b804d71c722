#pragma once
// One barrier's (robust) HOCBF condition at an estimate, reduced to numbers:
//   margin(u) = F + G u - eps (l_sum + l_g ||u||_2)
// (docs/math.md, HO-MR-CBF-OP). eps = 0 gives the plain HOCBF / CBF.
// With eps >= 0 and l_g >= 0 (every Lipschitz constant is) the margin is
// concave in u (linear minus a norm), so the set where every margin is >= 0
// is convex and the filter problem has one minimiser.
//
// Templated on the input dimension NU (1 <= NU <= kMaxInputDim); the
// unicycle's conditions are BarrierCondition = BarrierConditionT<2>.
#include <Eigen/Core>
#include <cmath>

#include "hocbf/types.hpp"

namespace hocbf::filter {

/// An input of dimension NU.
template <int NU>
using InputT = Eigen::Matrix<double, NU, 1>;

template <int NU>
struct BarrierConditionT {
  static_assert(NU >= 1 && NU <= kMaxInputDim, "input dimension out of range");
  double F = 0.0;                     ///< Lf^m h + O(h) + alpha_m(psi_{m-1}) at x_hat
  InputT<NU> G = InputT<NU>::Zero();  ///< Lg Lf^{m-1} h at x_hat
  double l_sum = 0.0;                 ///< L_sum for the eps the condition was built for
  double l_g = 0.0;                   ///< L[Lg Lf^{m-1} h] for that eps
};

using BarrierCondition = BarrierConditionT<2>;

namespace detail {
/// Keeps NU deduced from the condition alone, so that u may be any Eigen
/// expression of the right size.
template <class T>
struct NonDeduced {
  using type = T;
};
}  // namespace detail

/// margin(u); >= 0 means the condition holds at u. (The one formula of the
/// margin: every solver path and every test evaluates it through this.)
template <int NU>
inline double condition_margin(const BarrierConditionT<NU>& c, double eps,
                               const typename detail::NonDeduced<InputT<NU>>::type& u) {
  if constexpr (NU == 1) {
    return c.F + c.G(0) * u(0) - eps * (c.l_sum + c.l_g * std::abs(u(0)));
  } else {
    return c.F + c.G.dot(u) - eps * (c.l_sum + c.l_g * u.norm());
  }
}

/// d margin / du. ||u|| is not differentiable at 0; there the subgradient 0 of
/// the norm is used, so the gradient is G and never NaN. (For NU = 1 away
/// from 0 it is G -+ eps l_g exactly.)
template <int NU>
inline InputT<NU> condition_margin_gradient(
    const BarrierConditionT<NU>& c, double eps,
    const typename detail::NonDeduced<InputT<NU>>::type& u) {
  if constexpr (NU == 1) {
    const double k = eps * c.l_g;
    if (u(0) == 0.0 || k == 0.0) return c.G;
    return InputT<1>(u(0) > 0.0 ? c.G(0) - k : c.G(0) + k);
  } else {
    const double r = u.norm();
    if (r == 0.0 || eps * c.l_g == 0.0) return c.G;
    return c.G - (eps * c.l_g / r) * u;
  }
}

}  // namespace hocbf::filter
