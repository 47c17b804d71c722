#pragma once
// A forward-mode dual number a + b e (e^2 = 0), nestable: Dual<Dual<double>>
// carries mixed second derivatives. The barrier chain uses one tangent per
// level (a directional derivative along f, or along a column of g), so the
// nesting depth equals the number of Lie derivatives taken.
//
// Operators are hidden friends so that a plain double (or any lower-level
// scalar) converts implicitly on either side, and so that ADL finds sin/cos/...
// for every nesting level.
#include <Eigen/Core>
#include <cmath>
#include <type_traits>

// The operations are a handful of instructions; inlined into the chain's
// nested expressions they cost that, called out of line (which GCC chose at
// -O3 for the deeper nestings) they cost copies of both operands too.
#if defined(__GNUC__)
#define HOCBF_DUAL_INLINE __attribute__((always_inline)) inline
#else
#define HOCBF_DUAL_INLINE inline
#endif

namespace hocbf::math {

template <class T>
struct Dual {
  T v{};  ///< value
  T d{};  ///< derivative along the seeded direction

  Dual() = default;
  Dual(const T& value, const T& derivative) : v(value), d(derivative) {}
  /// A constant: any scalar convertible to T (double, int, a lower-level Dual).
  template <class U, class = std::enable_if_t<std::is_convertible_v<U, T>>>
  Dual(const U& c) : v(static_cast<T>(c)), d(T(0)) {}  // NOLINT: implicit by design

  HOCBF_DUAL_INLINE Dual& operator+=(const Dual& b) { return *this = *this + b; }
  HOCBF_DUAL_INLINE Dual& operator-=(const Dual& b) { return *this = *this - b; }
  HOCBF_DUAL_INLINE Dual& operator*=(const Dual& b) { return *this = *this * b; }
  HOCBF_DUAL_INLINE Dual& operator/=(const Dual& b) { return *this = *this / b; }

  HOCBF_DUAL_INLINE friend Dual operator+(const Dual& a, const Dual& b) {
    return {a.v + b.v, a.d + b.d};
  }
  HOCBF_DUAL_INLINE friend Dual operator-(const Dual& a, const Dual& b) {
    return {a.v - b.v, a.d - b.d};
  }
  HOCBF_DUAL_INLINE friend Dual operator-(const Dual& a) { return {-a.v, -a.d}; }
  HOCBF_DUAL_INLINE friend Dual operator+(const Dual& a) { return a; }
  HOCBF_DUAL_INLINE friend Dual operator*(const Dual& a, const Dual& b) {
    return {a.v * b.v, a.d * b.v + a.v * b.d};
  }
  HOCBF_DUAL_INLINE friend Dual operator/(const Dual& a, const Dual& b) {
    const T inv = T(1) / b.v;
    return {a.v * inv, (a.d - a.v * inv * b.d) * inv};
  }
  // Comparisons look at the value only (branches in h or alpha pick a piece).
  HOCBF_DUAL_INLINE friend bool operator<(const Dual& a, const Dual& b) { return a.v < b.v; }
  HOCBF_DUAL_INLINE friend bool operator>(const Dual& a, const Dual& b) { return a.v > b.v; }
  HOCBF_DUAL_INLINE friend bool operator<=(const Dual& a, const Dual& b) { return a.v <= b.v; }
  HOCBF_DUAL_INLINE friend bool operator>=(const Dual& a, const Dual& b) { return a.v >= b.v; }
  HOCBF_DUAL_INLINE friend bool operator==(const Dual& a, const Dual& b) { return a.v == b.v; }
  HOCBF_DUAL_INLINE friend bool operator!=(const Dual& a, const Dual& b) { return a.v != b.v; }

  HOCBF_DUAL_INLINE friend Dual sin(const Dual& a) {
    using std::cos;
    using std::sin;
    return {sin(a.v), cos(a.v) * a.d};
  }
  HOCBF_DUAL_INLINE friend Dual cos(const Dual& a) {
    using std::cos;
    using std::sin;
    return {cos(a.v), -sin(a.v) * a.d};
  }
  HOCBF_DUAL_INLINE friend Dual exp(const Dual& a) {
    using std::exp;
    const T e = exp(a.v);
    return {e, e * a.d};
  }
  HOCBF_DUAL_INLINE friend Dual sqrt(const Dual& a) {
    using std::sqrt;
    const T s = sqrt(a.v);
    return {s, a.d / (T(2) * s)};
  }
  // The rest of the elementary functions (the expression evaluator,
  // expression/, calls them for every scalar). Each derivative is written as
  // one factor times a.d so that MultiDual (multi_dual.hpp) can compute the
  // factor once and give the same double per tangent.
  HOCBF_DUAL_INLINE friend Dual tan(const Dual& a) {
    using std::tan;
    const T t = tan(a.v);
    return {t, (T(1) + t * t) * a.d};
  }
  HOCBF_DUAL_INLINE friend Dual asin(const Dual& a) {
    using std::asin;
    using std::sqrt;
    return {asin(a.v), a.d / sqrt(T(1) - a.v * a.v)};
  }
  HOCBF_DUAL_INLINE friend Dual acos(const Dual& a) {
    using std::acos;
    using std::sqrt;
    return {acos(a.v), -a.d / sqrt(T(1) - a.v * a.v)};
  }
  HOCBF_DUAL_INLINE friend Dual atan(const Dual& a) {
    using std::atan;
    return {atan(a.v), a.d / (T(1) + a.v * a.v)};
  }
  /// atan2(y, x), the angle of the point (x, y).
  HOCBF_DUAL_INLINE friend Dual atan2(const Dual& y, const Dual& x) {
    using std::atan2;
    return {atan2(y.v, x.v), (x.v * y.d - y.v * x.d) / (x.v * x.v + y.v * y.v)};
  }
  HOCBF_DUAL_INLINE friend Dual sinh(const Dual& a) {
    using std::cosh;
    using std::sinh;
    return {sinh(a.v), cosh(a.v) * a.d};
  }
  HOCBF_DUAL_INLINE friend Dual cosh(const Dual& a) {
    using std::cosh;
    using std::sinh;
    return {cosh(a.v), sinh(a.v) * a.d};
  }
  HOCBF_DUAL_INLINE friend Dual tanh(const Dual& a) {
    using std::tanh;
    const T t = tanh(a.v);
    return {t, (T(1) - t * t) * a.d};
  }
  HOCBF_DUAL_INLINE friend Dual log(const Dual& a) {
    using std::log;
    return {log(a.v), a.d / a.v};
  }
  /// a^k for a constant exponent: defined for a < 0 too (integer k), where
  /// the general a^b's derivative in b (log a) is not.
  HOCBF_DUAL_INLINE friend Dual pow(const Dual& a, double k) {
    using std::pow;
    if (k == 0.0) return Dual(T(1));  // k a^(k-1) would be 0 * inf at a = 0
    return {pow(a.v, k), T(k) * pow(a.v, k - 1.0) * a.d};
  }
  /// a^b with both varying: b a^(b-1) a' + a^b log(a) b' (a > 0).
  HOCBF_DUAL_INLINE friend Dual pow(const Dual& a, const Dual& b) {
    using std::log;
    using std::pow;
    const T p = pow(a.v, b.v);
    return {p, b.v * pow(a.v, b.v - T(1)) * a.d + p * log(a.v) * b.d};
  }
  /// sqrt(a^2 + b^2) without overflow; its derivative is undefined at (0, 0).
  HOCBF_DUAL_INLINE friend Dual hypot(const Dual& a, const Dual& b) {
    using std::hypot;
    const T h = hypot(a.v, b.v);
    return {h, (a.v * a.d + b.v * b.d) / h};
  }
  /// |a|, with the derivative sign(a) a' (0 at a = 0: a valid subgradient).
  HOCBF_DUAL_INLINE friend Dual abs(const Dual& a) {
    if (a.v > T(0)) return a;
    if (a.v < T(0)) return -a;
    return {a.v, T(0)};
  }
};

/// The value at the bottom of any nesting (for printing and tests).
inline double value_of(double x) { return x; }
template <class T>
double value_of(const Dual<T>& x) {
  return value_of(x.v);
}

/// sign(s) |s|^k, the power class-K function without the penalty. Defined as 0
/// at s = 0 for every k so that no 0 * inf appears in nested derivatives.
inline double signed_power(double s, double k) {
  if (s == 0.0) return 0.0;
  return std::copysign(std::pow(std::abs(s), k), s);
}
/// |s|^k (k >= 0).
inline double abs_power(double s, double k) { return k == 0.0 ? 1.0 : std::pow(std::abs(s), k); }

template <class T>
Dual<T> abs_power(const Dual<T>& s, double k);

template <class T>
Dual<T> signed_power(const Dual<T>& s, double k) {
  // d/ds sign(s)|s|^k = k |s|^(k-1)
  return {signed_power(s.v, k), T(k) * abs_power(s.v, k - 1.0) * s.d};
}
template <class T>
Dual<T> abs_power(const Dual<T>& s, double k) {
  if (k == 0.0) return Dual<T>(T(1));
  // d/ds |s|^k = k sign(s)|s|^(k-1)
  return {abs_power(s.v, k), T(k) * signed_power(s.v, k - 1.0) * s.d};
}

}  // namespace hocbf::math

// The barrier chain's historical names.
namespace hocbf::barrier {
using math::abs_power;
using math::Dual;
using math::signed_power;
using math::value_of;
}  // namespace hocbf::barrier

namespace Eigen {
// Lets Eigen's fixed-size matrices hold dual numbers (products, sums).
template <class T>
struct NumTraits<hocbf::math::Dual<T>> : NumTraits<T> {
  using Real = hocbf::math::Dual<T>;
  using NonInteger = hocbf::math::Dual<T>;
  using Nested = hocbf::math::Dual<T>;
  using Literal = hocbf::math::Dual<T>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2 * NumTraits<T>::ReadCost,
    AddCost = 2 * NumTraits<T>::AddCost,
    MulCost = 3 * NumTraits<T>::MulCost + NumTraits<T>::AddCost
  };
  static inline Real epsilon() { return Real(NumTraits<T>::epsilon()); }
  static inline Real dummy_precision() { return Real(NumTraits<T>::dummy_precision()); }
  static inline int digits10() { return NumTraits<T>::digits10(); }
};
}  // namespace Eigen
