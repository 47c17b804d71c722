#pragma once
// A double together with a bound on its rounding error: Uncertain{v, e} says
// the exact result of the computation that gave v lies in [v - e, v + e]
// (running error analysis, first order plus the quadratic terms of products).
// The relative-degree test evaluates Lg psi_i on it: a value that is not
// larger than its own error bound cannot be told apart from 0, whatever the
// scale of the numbers (penalties of 1e12, positions of 1e100), while a term
// that is structurally zero comes out as exactly 0 with bound 0.
//
// Library functions (sin, cos, exp, sqrt, pow) are taken to be within one ulp.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

namespace hocbf::math {

struct Uncertain {
  double v = 0.0;  ///< the computed value
  double e = 0.0;  ///< bound on |v - exact|

  Uncertain() = default;
  /// An exact constant (what the model, barrier and class-K are given).
  Uncertain(double value) : v(value) {}  // NOLINT: implicit by design
  Uncertain(double value, double error) : v(value), e(error) {}

  /// Unit roundoff: one rounding moves a result by at most u |result|.
  static constexpr double kU = std::numeric_limits<double>::epsilon() / 2.0;

  bool finite() const { return std::isfinite(v) && std::isfinite(e); }
  /// |v| > e: the exact value is not 0.
  bool surely_nonzero() const { return std::abs(v) > e; }

  Uncertain& operator+=(const Uncertain& b) { return *this = *this + b; }
  Uncertain& operator-=(const Uncertain& b) { return *this = *this - b; }
  Uncertain& operator*=(const Uncertain& b) { return *this = *this * b; }
  Uncertain& operator/=(const Uncertain& b) { return *this = *this / b; }

  friend Uncertain operator+(const Uncertain& a, const Uncertain& b) {
    const double r = a.v + b.v;
    return {r, a.e + b.e + kU * std::abs(r)};
  }
  friend Uncertain operator-(const Uncertain& a, const Uncertain& b) {
    const double r = a.v - b.v;
    return {r, a.e + b.e + kU * std::abs(r)};
  }
  friend Uncertain operator-(const Uncertain& a) { return {-a.v, a.e}; }
  friend Uncertain operator+(const Uncertain& a) { return a; }
  friend Uncertain operator*(const Uncertain& a, const Uncertain& b) {
    const double r = a.v * b.v;
    return {r, std::abs(a.v) * b.e + std::abs(b.v) * a.e + a.e * b.e + kU * std::abs(r)};
  }
  friend Uncertain operator/(const Uncertain& a, const Uncertain& b) {
    const double r = a.v / b.v;
    const double margin = std::abs(b.v) - b.e;  // |exact b| >= margin
    const double error =
        margin > 0.0 ? (a.e + std::abs(r) * b.e) / margin : std::numeric_limits<double>::infinity();
    return {r, error + kU * std::abs(r)};
  }
  // Comparisons look at the value only (branches pick a piece, as for Dual).
  friend bool operator<(const Uncertain& a, const Uncertain& b) { return a.v < b.v; }
  friend bool operator>(const Uncertain& a, const Uncertain& b) { return a.v > b.v; }
  friend bool operator<=(const Uncertain& a, const Uncertain& b) { return a.v <= b.v; }
  friend bool operator>=(const Uncertain& a, const Uncertain& b) { return a.v >= b.v; }
  friend bool operator==(const Uncertain& a, const Uncertain& b) { return a.v == b.v; }
  friend bool operator!=(const Uncertain& a, const Uncertain& b) { return a.v != b.v; }

  // sin and cos are 1-Lipschitz.
  friend Uncertain sin(const Uncertain& a) {
    const double r = std::sin(a.v);
    return {r, a.e + 2.0 * kU * std::abs(r)};
  }
  friend Uncertain cos(const Uncertain& a) {
    const double r = std::cos(a.v);
    return {r, a.e + 2.0 * kU * std::abs(r)};
  }
  friend Uncertain exp(const Uncertain& a) {
    const double r = std::exp(a.v);
    return {r, r * std::expm1(a.e) + 2.0 * kU * r};
  }
  // sqrt over [v - e, v + e] (clipped at 0) moves at most to its ends.
  friend Uncertain sqrt(const Uncertain& a) {
    const double r = std::sqrt(a.v);
    const double up = std::sqrt(a.v + a.e) - r;
    const double down = r - std::sqrt(std::max(0.0, a.v - a.e));
    return {r, std::max(up, down) + 2.0 * kU * r};
  }
  friend Uncertain abs(const Uncertain& a) { return {std::abs(a.v), a.e}; }
};

/// sign(s)|s|^k and |s|^k (k >= 0) on the interval [v - e, v + e]: each is
/// monotone on either side of 0, so the farthest value is at an end or at 0.
namespace detail {
template <class F>
Uncertain over_interval(const Uncertain& s, F f) {
  const double r = f(s.v);
  double e = std::max(std::abs(f(s.v + s.e) - r), std::abs(f(s.v - s.e) - r));
  if (s.v - s.e < 0.0 && s.v + s.e > 0.0) e = std::max(e, std::abs(f(0.0) - r));
  return {r, e + 2.0 * Uncertain::kU * std::abs(r)};
}
}  // namespace detail

inline Uncertain signed_power(const Uncertain& s, double k) {
  return detail::over_interval(
      s, [k](double x) { return x == 0.0 ? 0.0 : std::copysign(std::pow(std::abs(x), k), x); });
}
inline Uncertain abs_power(const Uncertain& s, double k) {
  if (k == 0.0) return Uncertain(1.0);
  return detail::over_interval(s, [k](double x) { return std::pow(std::abs(x), k); });
}

// The rest of the expression engine's functions (expression/evaluator.hpp:
// an expression barrier's relative degree is judged on Uncertain like every
// kind's). Each is monotone on either side of 0 (cosh, x^2: a minimum at 0),
// so over_interval bounds it; the two-argument ones by the corners of the box
// and its crossings of the axes. A pole or a domain edge inside the interval
// gives an infinite or NaN bound, i.e. "cannot be judged".
#define HOCBF_UNCERTAIN_UNARY(fn)                                         \
  inline Uncertain fn(const Uncertain& a) {                               \
    return detail::over_interval(a, [](double x) { return std::fn(x); }); \
  }
HOCBF_UNCERTAIN_UNARY(tan)
HOCBF_UNCERTAIN_UNARY(asin)
HOCBF_UNCERTAIN_UNARY(acos)
HOCBF_UNCERTAIN_UNARY(atan)
HOCBF_UNCERTAIN_UNARY(sinh)
HOCBF_UNCERTAIN_UNARY(cosh)
HOCBF_UNCERTAIN_UNARY(tanh)
HOCBF_UNCERTAIN_UNARY(log)
#undef HOCBF_UNCERTAIN_UNARY
inline Uncertain pow(const Uncertain& a, double k) {
  if (k == 0.0) return Uncertain(1.0);
  return detail::over_interval(a, [k](double x) { return std::pow(x, k); });
}
namespace detail {
template <class F>
Uncertain over_box(const Uncertain& a, const Uncertain& b, F f) {
  const double r = f(a.v, b.v);
  double e = 0.0;
  const double as[3] = {a.v - a.e, a.v + a.e, 0.0};
  const double bs[3] = {b.v - b.e, b.v + b.e, 0.0};
  const int na = (a.v - a.e < 0.0 && a.v + a.e > 0.0) ? 3 : 2;
  const int nb = (b.v - b.e < 0.0 && b.v + b.e > 0.0) ? 3 : 2;
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j) {
      const double d = std::abs(f(as[i], bs[j]) - r);
      e = std::isnan(d) ? d : std::max(e, d);
    }
  return {r, e + 2.0 * Uncertain::kU * std::abs(r)};
}
}  // namespace detail
inline Uncertain pow(const Uncertain& a, const Uncertain& b) {
  return detail::over_box(a, b, [](double x, double y) { return std::pow(x, y); });
}
inline Uncertain atan2(const Uncertain& a, const Uncertain& b) {
  return detail::over_box(a, b, [](double y, double x) { return std::atan2(y, x); });
}
inline Uncertain hypot(const Uncertain& a, const Uncertain& b) {
  return detail::over_box(a, b, [](double x, double y) { return std::hypot(x, y); });
}
inline double value_of(const Uncertain& a) { return a.v; }

}  // namespace hocbf::math

// The barrier chain's historical names.
namespace hocbf::barrier {
using math::abs_power;
using math::signed_power;
using math::Uncertain;
}  // namespace hocbf::barrier

namespace Eigen {
// Lets Eigen's fixed-size matrices hold Uncertain (and duals of it).
template <>
struct NumTraits<hocbf::math::Uncertain> : NumTraits<double> {
  using Real = hocbf::math::Uncertain;
  using NonInteger = hocbf::math::Uncertain;
  using Nested = hocbf::math::Uncertain;
  using Literal = hocbf::math::Uncertain;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2 * NumTraits<double>::ReadCost,
    AddCost = 2 * NumTraits<double>::AddCost,
    MulCost = 4 * NumTraits<double>::MulCost
  };
  static inline Real epsilon() { return Real(NumTraits<double>::epsilon()); }
  static inline Real dummy_precision() { return Real(NumTraits<double>::dummy_precision()); }
  static inline int digits10() { return NumTraits<double>::digits10(); }
};
}  // namespace Eigen
