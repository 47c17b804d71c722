#pragma once
// A forward-mode dual number with K tangents, a + sum_k b_k e_k (e_i e_j = 0):
// K directional derivatives of one function in one pass, the value part
// computed once instead of K times. The derivative chain's condition needs
// psi_{m-1} along f and along every column of g (1 + kU directions at the
// same state): with one Dual<double> per direction the value and every
// lower-level derivative was recomputed for each.
//
// Every operation computes each tangent with exactly the expression that
// Dual<double> (dual.hpp) uses for its one tangent, so tangent k is the same
// double as a Dual<double> seeded with direction k would give (IEEE
// arithmetic is deterministic, and each tangent depends only on the values
// and on its own tangents): switching between the two changes no bit
// (tests/barrier/test_multi_dual.cpp checks this on every system).
// It nests under Dual (Dual<MultiDual<K>>) like a double does.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <utility>

#include "hocbf/math/dual.hpp"

namespace hocbf::math {

#if defined(__GNUC__)
#define HOCBF_DUAL_LAMBDA __attribute__((always_inline))
#else
#define HOCBF_DUAL_LAMBDA
#endif

namespace detail {
// fn(0), fn(1), ..., fn(K - 1) as straight-line code: every tangent index is
// a constant, so GCC keeps a MultiDual in registers (with a loop over the
// std::array it built each result in memory and copied it with loads that
// straddle the stores: a store-forwarding stall per copy).
template <class Fn, int... k>
HOCBF_DUAL_INLINE void each_tangent(Fn&& fn, std::integer_sequence<int, k...>) {
  (fn(std::integral_constant<int, k>{}), ...);
}
}  // namespace detail

// Inlined as Dual's operations are (HOCBF_DUAL_INLINE, dual.hpp).
template <int K>
struct MultiDual {
  double v = 0.0;             ///< value
  std::array<double, K> d{};  ///< the derivatives along the K seeded directions

  MultiDual() = default;
  /// A constant (no tangent).
  MultiDual(double c) : v(c) {}  // NOLINT: implicit by design, as Dual's

  HOCBF_DUAL_INLINE MultiDual& operator+=(const MultiDual& b) { return *this = *this + b; }
  HOCBF_DUAL_INLINE MultiDual& operator-=(const MultiDual& b) { return *this = *this - b; }
  HOCBF_DUAL_INLINE MultiDual& operator*=(const MultiDual& b) { return *this = *this * b; }
  HOCBF_DUAL_INLINE MultiDual& operator/=(const MultiDual& b) { return *this = *this / b; }

  HOCBF_DUAL_INLINE friend MultiDual operator+(const MultiDual& a, const MultiDual& b) {
    MultiDual r(a.v + b.v);
    detail::each_tangent([&](auto k) HOCBF_DUAL_LAMBDA { r.d[k] = a.d[k] + b.d[k]; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  HOCBF_DUAL_INLINE friend MultiDual operator-(const MultiDual& a, const MultiDual& b) {
    MultiDual r(a.v - b.v);
    detail::each_tangent([&](auto k) HOCBF_DUAL_LAMBDA { r.d[k] = a.d[k] - b.d[k]; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  HOCBF_DUAL_INLINE friend MultiDual operator-(const MultiDual& a) {
    MultiDual r(-a.v);
    detail::each_tangent([&](auto k) HOCBF_DUAL_LAMBDA { r.d[k] = -a.d[k]; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  HOCBF_DUAL_INLINE friend MultiDual operator+(const MultiDual& a) { return a; }
  HOCBF_DUAL_INLINE friend MultiDual operator*(const MultiDual& a, const MultiDual& b) {
    MultiDual r(a.v * b.v);
    detail::each_tangent([&](auto k) HOCBF_DUAL_LAMBDA { r.d[k] = a.d[k] * b.v + a.v * b.d[k]; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  HOCBF_DUAL_INLINE friend MultiDual operator/(const MultiDual& a, const MultiDual& b) {
    const double inv = 1.0 / b.v;
    MultiDual r(a.v * inv);
    detail::each_tangent([&](auto k)
                             HOCBF_DUAL_LAMBDA { r.d[k] = (a.d[k] - a.v * inv * b.d[k]) * inv; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  HOCBF_DUAL_INLINE friend bool operator<(const MultiDual& a, const MultiDual& b) {
    return a.v < b.v;
  }
  HOCBF_DUAL_INLINE friend bool operator>(const MultiDual& a, const MultiDual& b) {
    return a.v > b.v;
  }
  HOCBF_DUAL_INLINE friend bool operator<=(const MultiDual& a, const MultiDual& b) {
    return a.v <= b.v;
  }
  HOCBF_DUAL_INLINE friend bool operator>=(const MultiDual& a, const MultiDual& b) {
    return a.v >= b.v;
  }
  HOCBF_DUAL_INLINE friend bool operator==(const MultiDual& a, const MultiDual& b) {
    return a.v == b.v;
  }
  HOCBF_DUAL_INLINE friend bool operator!=(const MultiDual& a, const MultiDual& b) {
    return a.v != b.v;
  }

  HOCBF_DUAL_INLINE friend MultiDual sin(const MultiDual& a) {
    const double c = std::cos(a.v);
    MultiDual r(std::sin(a.v));
    detail::each_tangent([&](auto k) HOCBF_DUAL_LAMBDA { r.d[k] = c * a.d[k]; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  HOCBF_DUAL_INLINE friend MultiDual cos(const MultiDual& a) {
    const double ms = -std::sin(a.v);
    MultiDual r(std::cos(a.v));
    detail::each_tangent([&](auto k) HOCBF_DUAL_LAMBDA { r.d[k] = ms * a.d[k]; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  HOCBF_DUAL_INLINE friend MultiDual exp(const MultiDual& a) {
    const double e = std::exp(a.v);
    MultiDual r(e);
    detail::each_tangent([&](auto k) HOCBF_DUAL_LAMBDA { r.d[k] = e * a.d[k]; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  HOCBF_DUAL_INLINE friend MultiDual sqrt(const MultiDual& a) {
    const double s = std::sqrt(a.v);
    MultiDual r(s);
    detail::each_tangent([&](auto k) HOCBF_DUAL_LAMBDA { r.d[k] = a.d[k] / (2.0 * s); },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  // The rest of the elementary functions, each tangent by Dual's expression
  // (dual.hpp) with the factor computed once.
  HOCBF_DUAL_INLINE friend MultiDual tan(const MultiDual& a) {
    const double t = std::tan(a.v);
    const double slope = 1.0 + t * t;
    MultiDual r(t);
    detail::each_tangent([&](auto k) HOCBF_DUAL_LAMBDA { r.d[k] = slope * a.d[k]; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  HOCBF_DUAL_INLINE friend MultiDual asin(const MultiDual& a) {
    const double root = std::sqrt(1.0 - a.v * a.v);
    MultiDual r(std::asin(a.v));
    detail::each_tangent([&](auto k) HOCBF_DUAL_LAMBDA { r.d[k] = a.d[k] / root; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  HOCBF_DUAL_INLINE friend MultiDual acos(const MultiDual& a) {
    const double root = std::sqrt(1.0 - a.v * a.v);
    MultiDual r(std::acos(a.v));
    detail::each_tangent([&](auto k) HOCBF_DUAL_LAMBDA { r.d[k] = -a.d[k] / root; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  HOCBF_DUAL_INLINE friend MultiDual atan(const MultiDual& a) {
    const double denominator = 1.0 + a.v * a.v;
    MultiDual r(std::atan(a.v));
    detail::each_tangent([&](auto k) HOCBF_DUAL_LAMBDA { r.d[k] = a.d[k] / denominator; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  HOCBF_DUAL_INLINE friend MultiDual sinh(const MultiDual& a) {
    const double slope = std::cosh(a.v);
    MultiDual r(std::sinh(a.v));
    detail::each_tangent([&](auto k) HOCBF_DUAL_LAMBDA { r.d[k] = slope * a.d[k]; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  HOCBF_DUAL_INLINE friend MultiDual cosh(const MultiDual& a) {
    const double slope = std::sinh(a.v);
    MultiDual r(std::cosh(a.v));
    detail::each_tangent([&](auto k) HOCBF_DUAL_LAMBDA { r.d[k] = slope * a.d[k]; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  HOCBF_DUAL_INLINE friend MultiDual tanh(const MultiDual& a) {
    const double t = std::tanh(a.v);
    const double slope = 1.0 - t * t;
    MultiDual r(t);
    detail::each_tangent([&](auto k) HOCBF_DUAL_LAMBDA { r.d[k] = slope * a.d[k]; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  HOCBF_DUAL_INLINE friend MultiDual log(const MultiDual& a) {
    MultiDual r(std::log(a.v));
    detail::each_tangent([&](auto k) HOCBF_DUAL_LAMBDA { r.d[k] = a.d[k] / a.v; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  HOCBF_DUAL_INLINE friend MultiDual atan2(const MultiDual& y, const MultiDual& x) {
    const double r2 = x.v * x.v + y.v * y.v;
    MultiDual r(std::atan2(y.v, x.v));
    detail::each_tangent([&](auto k)
                             HOCBF_DUAL_LAMBDA { r.d[k] = (x.v * y.d[k] - y.v * x.d[k]) / r2; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  /// a^k for a constant exponent (Dual's pow(Dual, double)).
  HOCBF_DUAL_INLINE friend MultiDual pow(const MultiDual& a, double k) {
    if (k == 0.0) return MultiDual(1.0);
    const double slope = k * std::pow(a.v, k - 1.0);
    MultiDual r(std::pow(a.v, k));
    detail::each_tangent([&](auto j) HOCBF_DUAL_LAMBDA { r.d[j] = slope * a.d[j]; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  /// a^b with both varying (a > 0), as Dual's.
  HOCBF_DUAL_INLINE friend MultiDual pow(const MultiDual& a, const MultiDual& b) {
    const double p = std::pow(a.v, b.v);
    const double slope_a = b.v * std::pow(a.v, b.v - 1.0);
    const double slope_b = p * std::log(a.v);
    MultiDual r(p);
    detail::each_tangent([&](auto k)
                             HOCBF_DUAL_LAMBDA { r.d[k] = slope_a * a.d[k] + slope_b * b.d[k]; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  HOCBF_DUAL_INLINE friend MultiDual hypot(const MultiDual& a, const MultiDual& b) {
    const double h = std::hypot(a.v, b.v);
    MultiDual r(h);
    detail::each_tangent([&](auto k)
                             HOCBF_DUAL_LAMBDA { r.d[k] = (a.v * a.d[k] + b.v * b.d[k]) / h; },
                         std::make_integer_sequence<int, K>{});
    return r;
  }
  /// |a|, with the derivatives sign(a) a' (0 at a = 0), as Dual's abs.
  HOCBF_DUAL_INLINE friend MultiDual abs(const MultiDual& a) {
    if (a.v > 0.0) return a;
    if (a.v < 0.0) return -a;
    return MultiDual(a.v);
  }
};

template <int K>
double value_of(const MultiDual<K>& x) {
  return x.v;
}

/// sign(s) |s|^k and |s|^k, as for Dual<double> (dual.hpp).
template <int K>
MultiDual<K> signed_power(const MultiDual<K>& s, double k) {
  const double slope = k * abs_power(s.v, k - 1.0);
  MultiDual<K> r(signed_power(s.v, k));
  detail::each_tangent([&](auto j) HOCBF_DUAL_LAMBDA { r.d[j] = slope * s.d[j]; },
                       std::make_integer_sequence<int, K>{});
  return r;
}
template <int K>
MultiDual<K> abs_power(const MultiDual<K>& s, double k) {
  if (k == 0.0) return MultiDual<K>(1.0);
  const double slope = k * signed_power(s.v, k - 1.0);
  MultiDual<K> r(abs_power(s.v, k));
  detail::each_tangent([&](auto j) HOCBF_DUAL_LAMBDA { r.d[j] = slope * s.d[j]; },
                       std::make_integer_sequence<int, K>{});
  return r;
}

}  // namespace hocbf::math

namespace Eigen {
// Lets Eigen's fixed-size matrices hold multi-tangent dual numbers.
template <int K>
struct NumTraits<hocbf::math::MultiDual<K>> : NumTraits<double> {
  using Real = hocbf::math::MultiDual<K>;
  using NonInteger = hocbf::math::MultiDual<K>;
  using Nested = hocbf::math::MultiDual<K>;
  using Literal = hocbf::math::MultiDual<K>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = (K + 1) * NumTraits<double>::ReadCost,
    AddCost = (K + 1) * NumTraits<double>::AddCost,
    MulCost = (2 * K + 1) * NumTraits<double>::MulCost + K * NumTraits<double>::AddCost
  };
  static inline Real epsilon() { return Real(NumTraits<double>::epsilon()); }
  static inline Real dummy_precision() { return Real(NumTraits<double>::dummy_precision()); }
  static inline int digits10() { return NumTraits<double>::digits10(); }
};
}  // namespace Eigen
