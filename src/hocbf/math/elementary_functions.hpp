#pragma once
// The elementary functions of the expression language (expression/parser.hpp)
// for every scalar the components differentiate with: double, math::Dual and
// math::MultiDual (their own friends, found by argument-dependent lookup),
// and Eigen's AutoDiffScalar, plain or nested, which the MPC uses for a
// system's Jacobians and Hessians. Eigen's own functions for AutoDiffScalar
// do not nest for abs and pow (they multiply the inner scalar by an int or
// call std::pow on it) and it has no atan or hypot, so the AutoDiffScalar
// overloads here are written once with the chain rule, recursing on the
// value's own type: the same derivatives as math::Dual's (dual.hpp).
#include <Eigen/Core>
#include <cmath>
#include <type_traits>
#include <unsupported/Eigen/AutoDiff>

#include "hocbf/math/dual.hpp"
#include "hocbf/math/multi_dual.hpp"

namespace hocbf::math::elementary {

// The generic forms: std's for double, the scalar's friends otherwise.
#define HOCBF_ELEMENTARY_UNARY(NAME) \
  template <class S>                 \
  S NAME(const S& a) {               \
    using std::NAME;                 \
    return NAME(a);                  \
  }                                  \
  template <class D>                 \
  Eigen::AutoDiffScalar<D> NAME(const Eigen::AutoDiffScalar<D>& a);
HOCBF_ELEMENTARY_UNARY(sin)
HOCBF_ELEMENTARY_UNARY(cos)
HOCBF_ELEMENTARY_UNARY(tan)
HOCBF_ELEMENTARY_UNARY(asin)
HOCBF_ELEMENTARY_UNARY(acos)
HOCBF_ELEMENTARY_UNARY(atan)
HOCBF_ELEMENTARY_UNARY(sinh)
HOCBF_ELEMENTARY_UNARY(cosh)
HOCBF_ELEMENTARY_UNARY(tanh)
HOCBF_ELEMENTARY_UNARY(exp)
HOCBF_ELEMENTARY_UNARY(log)
HOCBF_ELEMENTARY_UNARY(sqrt)
HOCBF_ELEMENTARY_UNARY(abs)
#undef HOCBF_ELEMENTARY_UNARY

/// sin(a) and cos(a) together, the same values as the two calls: a
/// joint program's fused step (expression/joint_program.hpp). For double the
/// compiler makes the pair one libm sincos; for a nested Dual the pair
/// recurses, so the whole nesting costs one sincos of the innermost double
/// instead of a sin and a cos at every level.
template <class S>
void sin_cos(const S& a, S& s, S& c);
template <class T>
void sin_cos(const Dual<T>& a, Dual<T>& s, Dual<T>& c);
template <int K>
void sin_cos(const MultiDual<K>& a, MultiDual<K>& s, MultiDual<K>& c);
template <class D>
void sin_cos(const Eigen::AutoDiffScalar<D>& a, Eigen::AutoDiffScalar<D>& s,
             Eigen::AutoDiffScalar<D>& c);
/// A Dual's sin or cos through the pair: every level needs both anyway.
template <class T>
Dual<T> sin(const Dual<T>& a);
template <class T>
Dual<T> cos(const Dual<T>& a);

#define HOCBF_ELEMENTARY_BINARY(NAME)                              \
  template <class S>                                               \
  S NAME(const S& a, const S& b) {                                 \
    using std::NAME;                                               \
    return NAME(a, b);                                             \
  }                                                                \
  template <class D>                                               \
  Eigen::AutoDiffScalar<D> NAME(const Eigen::AutoDiffScalar<D>& a, \
                                const Eigen::AutoDiffScalar<D>& b);
HOCBF_ELEMENTARY_BINARY(pow)
HOCBF_ELEMENTARY_BINARY(atan2)
HOCBF_ELEMENTARY_BINARY(hypot)
#undef HOCBF_ELEMENTARY_BINARY

/// a^k for a number k (its own name: pow(S, S) with S = double is the same call).
template <class S>
S pow_number(const S& a, double k) {
  using std::pow;
  return pow(a, k);
}
template <class D>
Eigen::AutoDiffScalar<D> pow_number(const Eigen::AutoDiffScalar<D>& a, double k);

/// The value at the bottom of any nesting.
template <class D>
double value_of(const Eigen::AutoDiffScalar<D>& a) {
  if constexpr (std::is_same_v<typename Eigen::AutoDiffScalar<D>::Real, double>) {
    return a.value();
  } else {
    return elementary::value_of(a.value());
  }
}

// The AutoDiffScalar forms: (f(v), v' f'(v)), f and f' of the value's type.
namespace detail {
template <class D>
Eigen::AutoDiffScalar<D> chain(const Eigen::AutoDiffScalar<D>& a,
                               const typename Eigen::AutoDiffScalar<D>::Real& value,
                               const typename Eigen::AutoDiffScalar<D>::Real& slope) {
  return Eigen::AutoDiffScalar<D>(value, a.derivatives() * slope);
}
}  // namespace detail

template <class D>
Eigen::AutoDiffScalar<D> sin(const Eigen::AutoDiffScalar<D>& a) {
  return detail::chain(a, elementary::sin(a.value()), elementary::cos(a.value()));
}
template <class D>
Eigen::AutoDiffScalar<D> cos(const Eigen::AutoDiffScalar<D>& a) {
  using Real = typename Eigen::AutoDiffScalar<D>::Real;
  return detail::chain(a, elementary::cos(a.value()), Real(-elementary::sin(a.value())));
}
template <class D>
Eigen::AutoDiffScalar<D> tan(const Eigen::AutoDiffScalar<D>& a) {
  using Real = typename Eigen::AutoDiffScalar<D>::Real;
  const Real c = elementary::cos(a.value());
  return detail::chain(a, elementary::tan(a.value()), Real(Real(1) / (c * c)));
}
template <class D>
Eigen::AutoDiffScalar<D> asin(const Eigen::AutoDiffScalar<D>& a) {
  using Real = typename Eigen::AutoDiffScalar<D>::Real;
  const Real& v = a.value();
  return detail::chain(a, elementary::asin(v),
                       Real(Real(1) / elementary::sqrt(Real(Real(1) - v * v))));
}
template <class D>
Eigen::AutoDiffScalar<D> acos(const Eigen::AutoDiffScalar<D>& a) {
  using Real = typename Eigen::AutoDiffScalar<D>::Real;
  const Real& v = a.value();
  return detail::chain(a, elementary::acos(v),
                       Real(Real(-1) / elementary::sqrt(Real(Real(1) - v * v))));
}
template <class D>
Eigen::AutoDiffScalar<D> atan(const Eigen::AutoDiffScalar<D>& a) {
  using Real = typename Eigen::AutoDiffScalar<D>::Real;
  const Real& v = a.value();
  return detail::chain(a, elementary::atan(v), Real(Real(1) / (Real(1) + v * v)));
}
template <class D>
Eigen::AutoDiffScalar<D> sinh(const Eigen::AutoDiffScalar<D>& a) {
  return detail::chain(a, elementary::sinh(a.value()), elementary::cosh(a.value()));
}
template <class D>
Eigen::AutoDiffScalar<D> cosh(const Eigen::AutoDiffScalar<D>& a) {
  return detail::chain(a, elementary::cosh(a.value()), elementary::sinh(a.value()));
}
template <class D>
Eigen::AutoDiffScalar<D> tanh(const Eigen::AutoDiffScalar<D>& a) {
  using Real = typename Eigen::AutoDiffScalar<D>::Real;
  const Real t = elementary::tanh(a.value());
  return detail::chain(a, t, Real(Real(1) - t * t));
}
template <class D>
Eigen::AutoDiffScalar<D> exp(const Eigen::AutoDiffScalar<D>& a) {
  using Real = typename Eigen::AutoDiffScalar<D>::Real;
  const Real e = elementary::exp(a.value());
  return detail::chain(a, e, e);
}
template <class D>
Eigen::AutoDiffScalar<D> log(const Eigen::AutoDiffScalar<D>& a) {
  using Real = typename Eigen::AutoDiffScalar<D>::Real;
  return detail::chain(a, elementary::log(a.value()), Real(Real(1) / a.value()));
}
template <class D>
Eigen::AutoDiffScalar<D> sqrt(const Eigen::AutoDiffScalar<D>& a) {
  using Real = typename Eigen::AutoDiffScalar<D>::Real;
  const Real r = elementary::sqrt(a.value());
  return detail::chain(a, r, Real(Real(0.5) / r));
}
/// |a|, with the derivative sign(a) a' (0 at a = 0: a valid subgradient, as Dual's).
template <class D>
Eigen::AutoDiffScalar<D> abs(const Eigen::AutoDiffScalar<D>& a) {
  using Real = typename Eigen::AutoDiffScalar<D>::Real;
  const double v = elementary::value_of(a);
  if (v > 0.0) return a;
  if (v < 0.0) return -a;
  return detail::chain(a, a.value(), Real(0.0));
}
template <class D>
Eigen::AutoDiffScalar<D> pow_number(const Eigen::AutoDiffScalar<D>& a, double k) {
  using Real = typename Eigen::AutoDiffScalar<D>::Real;
  return detail::chain(a, elementary::pow_number(a.value(), k),
                       Real(Real(k) * elementary::pow_number(a.value(), k - 1.0)));
}
/// a^b with both varying: b a^(b - 1) a' + a^b log(a) b'.
template <class D>
Eigen::AutoDiffScalar<D> pow(const Eigen::AutoDiffScalar<D>& a, const Eigen::AutoDiffScalar<D>& b) {
  using Real = typename Eigen::AutoDiffScalar<D>::Real;
  const Real p = elementary::pow(a.value(), b.value());
  const Real da = b.value() * elementary::pow(a.value(), Real(b.value() - Real(1)));
  const Real db = p * elementary::log(a.value());
  return Eigen::AutoDiffScalar<D>(p, a.derivatives() * da + b.derivatives() * db);
}
/// atan2(y, x), the angle of the point (x, y).
template <class D>
Eigen::AutoDiffScalar<D> atan2(const Eigen::AutoDiffScalar<D>& y,
                               const Eigen::AutoDiffScalar<D>& x) {
  using Real = typename Eigen::AutoDiffScalar<D>::Real;
  const Real r2 = x.value() * x.value() + y.value() * y.value();
  const Real dy = x.value() / r2;
  const Real dx = Real(-y.value()) / r2;
  return Eigen::AutoDiffScalar<D>(elementary::atan2(y.value(), x.value()),
                                  y.derivatives() * dy + x.derivatives() * dx);
}
template <class D>
Eigen::AutoDiffScalar<D> hypot(const Eigen::AutoDiffScalar<D>& a,
                               const Eigen::AutoDiffScalar<D>& b) {
  using Real = typename Eigen::AutoDiffScalar<D>::Real;
  const Real h = elementary::hypot(a.value(), b.value());
  const Real da = a.value() / h;
  const Real db = b.value() / h;
  return Eigen::AutoDiffScalar<D>(h, a.derivatives() * da + b.derivatives() * db);
}

template <class S>
void sin_cos(const S& a, S& s, S& c) {
  s = elementary::sin(a);
  c = elementary::cos(a);
}
template <class T>
void sin_cos(const Dual<T>& a, Dual<T>& s, Dual<T>& c) {
  // Dual's own sin and cos: {sin v, cos(v) d} and {cos v, -sin(v) d}.
  T sv, cv;
  elementary::sin_cos(a.v, sv, cv);
  s = Dual<T>(sv, cv * a.d);
  c = Dual<T>(cv, -sv * a.d);
}
template <int K>
void sin_cos(const MultiDual<K>& a, MultiDual<K>& s, MultiDual<K>& c) {
  // MultiDual's own sin and cos, tangent by tangent.
  const double sv = std::sin(a.v), cv = std::cos(a.v), ms = -sv;
  s = MultiDual<K>(sv);
  c = MultiDual<K>(cv);
  for (int k = 0; k < K; ++k) {
    s.d[k] = cv * a.d[k];
    c.d[k] = ms * a.d[k];
  }
}
template <class D>
void sin_cos(const Eigen::AutoDiffScalar<D>& a, Eigen::AutoDiffScalar<D>& s,
             Eigen::AutoDiffScalar<D>& c) {
  using Real = typename Eigen::AutoDiffScalar<D>::Real;
  Real sv, cv;
  elementary::sin_cos(a.value(), sv, cv);
  s = detail::chain(a, sv, cv);
  c = detail::chain(a, cv, Real(-sv));
}
template <class T>
Dual<T> sin(const Dual<T>& a) {
  Dual<T> s, c;
  elementary::sin_cos(a, s, c);
  return s;
}
template <class T>
Dual<T> cos(const Dual<T>& a) {
  Dual<T> s, c;
  elementary::sin_cos(a, s, c);
  return c;
}

}  // namespace hocbf::math::elementary
