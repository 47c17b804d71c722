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
