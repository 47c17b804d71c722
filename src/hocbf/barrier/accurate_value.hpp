#pragma once
// A barrier's value h(x) at a plain array, evaluated in double-double
// arithmetic (about 106 bits) and rounded once: what every kind without a
// hand-written value_at() gives to the outputs, the summaries and the
// integrator's collision events (AnyBarrier::value_at).
//
// Why: a touch (a path tangent to the boundary) is not a collision, and the
// integrator judges entry by the sign of h and of its derivatives where h is
// exactly 0. Evaluated in double, h = q1^2 + q2^2 - 1 of an ellipse (or any
// sum whose terms cancel at the boundary) rounds to exactly 0 over a whole
// stretch of a tangent path, where dh/dt is not 0 yet: the stretch before the
// touch point was counted as "on the boundary moving in" (issue 22, A22).
// In double-double h has no cancellation error left at the size of the
// terms: it is the value for the given state to about 1e-32 of their size,
// so it is exactly 0 only on the boundary (like circle_barrier_value, the
// circle's hand-written form) and its sign is the sign of the exact value
// for the computed state. The kinds' templated value<S>() is reused as it
// is: no kind writes its formula twice.
#include <cmath>

#include "hocbf/barrier/raw_state.hpp"

namespace hocbf::barrier {

namespace detail {
/// a + b = s + err exactly (Knuth's TwoSum).
inline double dd_two_sum(double a, double b, double& err) {
  const double s = a + b;
  const double bb = s - a;
  err = (a - (s - bb)) + (b - bb);
  return s;
}
/// a + b = s + err exactly, for |a| >= |b| (Dekker's FastTwoSum).
inline double dd_quick_two_sum(double a, double b, double& err) {
  const double s = a + b;
  err = b - (s - a);
  return s;
}
}  // namespace detail

/// An unevaluated sum hi + lo with |lo| <= ulp(hi) / 2: the scalar a kind's
/// value<S>() is evaluated with for accurate_value(). The operations are the
/// classical ones (Dekker, Knuth; error-free products by fma), each with a
/// relative error of a few 2^-104.
struct DoubleDouble {
  double hi = 0.0;
  double lo = 0.0;

  DoubleDouble() = default;
  DoubleDouble(double v) : hi(v) {}  // NOLINT: a double converts exactly
  DoubleDouble(double h, double l) : hi(h), lo(l) {}

  /// The nearest double (hi + lo rounded once).
  double value() const { return hi + lo; }

  friend DoubleDouble operator-(const DoubleDouble& a) { return {-a.hi, -a.lo}; }
  friend DoubleDouble operator+(const DoubleDouble& a, const DoubleDouble& b) {
    double e1 = 0.0, e2 = 0.0;
    const double s = detail::dd_two_sum(a.hi, b.hi, e1);
    const double t = detail::dd_two_sum(a.lo, b.lo, e2);
    e1 += t;
    double e3 = 0.0;
    const double s2 = detail::dd_quick_two_sum(s, e1, e3);
    e3 += e2;
    double tail = 0.0;  // not lo/hi: those are the members' names (-Wshadow)
    const double head = detail::dd_quick_two_sum(s2, e3, tail);
    return {head, tail};
  }
  friend DoubleDouble operator-(const DoubleDouble& a, const DoubleDouble& b) { return a + (-b); }
  friend DoubleDouble operator*(const DoubleDouble& a, const DoubleDouble& b) {
    const double p = a.hi * b.hi;
    double e = std::fma(a.hi, b.hi, -p);  // p + e = a.hi b.hi exactly
    e += a.hi * b.lo + a.lo * b.hi;
    double tail = 0.0;
    const double head = detail::dd_quick_two_sum(p, e, tail);
    return {head, tail};
  }
  friend DoubleDouble operator/(const DoubleDouble& a, const DoubleDouble& b) {
    const double q1 = a.hi / b.hi;
    const DoubleDouble r = a - DoubleDouble(q1) * b;
    const double q2 = r.hi / b.hi;
    const DoubleDouble r2 = r - DoubleDouble(q2) * b;
    const double q3 = r2.hi / b.hi;
    double tail = 0.0;
    const double head = detail::dd_quick_two_sum(q1, q2, tail);
    return DoubleDouble(head, tail) + DoubleDouble(q3);
  }
  DoubleDouble& operator+=(const DoubleDouble& b) { return *this = *this + b; }
  DoubleDouble& operator-=(const DoubleDouble& b) { return *this = *this - b; }
  DoubleDouble& operator*=(const DoubleDouble& b) { return *this = *this * b; }
  DoubleDouble& operator/=(const DoubleDouble& b) { return *this = *this / b; }
  friend bool operator<(const DoubleDouble& a, const DoubleDouble& b) {
    return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo);
  }
  friend bool operator>(const DoubleDouble& a, const DoubleDouble& b) { return b < a; }
};

/// sqrt to double-double accuracy (one Newton step from the double root).
inline DoubleDouble sqrt(const DoubleDouble& a) {
  if (!(a.hi > 0.0)) return DoubleDouble(std::sqrt(a.hi));
  const double s = std::sqrt(a.hi);
  const DoubleDouble r = a - DoubleDouble(s) * DoubleDouble(s);
  return DoubleDouble(s) + DoubleDouble(r.hi / (2.0 * s));
}
inline DoubleDouble abs(const DoubleDouble& a) { return a.hi < 0.0 ? -a : a; }

/// a^k for a k that does not vary (the expression engine's fixed exponent):
/// a small integer k by repeated multiplication in double-double (x^2 of an
/// expression barrier stays as accurate as the circle's dx * dx), any other
/// k in double.
inline DoubleDouble pow(const DoubleDouble& a, double k) {
  if (k == std::floor(k) && std::fabs(k) <= 64.0) {
    DoubleDouble out(1.0), base = a;
    for (long n = static_cast<long>(std::fabs(k)); n > 0; n >>= 1) {
      if (n & 1) out = out * base;
      if (n > 1) base = base * base;
    }
    return k < 0.0 ? DoubleDouble(1.0) / out : out;
  }
  return DoubleDouble(std::pow(a.value(), k));
}
/// hypot as the double-double root of a^2 + b^2 (no cancellation to guard
/// against: the terms are non-negative).
inline DoubleDouble hypot(const DoubleDouble& a, const DoubleDouble& b) {
  return sqrt(a * a + b * b);
}
inline double value_of(const DoubleDouble& a) { return a.value(); }

// The transcendental functions in double, on the rounded value: what lets
// the expression barrier (expression_barrier.hpp) evaluate any expression in
// double-double. Only +, -, *, /, sqrt, abs, hypot and integer powers keep
// the double-double accuracy; an h through these is as accurate as double.
#define HOCBF_DD_UNARY(fn) \
  inline DoubleDouble fn(const DoubleDouble& a) { return DoubleDouble(std::fn(a.value())); }
HOCBF_DD_UNARY(sin)
HOCBF_DD_UNARY(cos)
HOCBF_DD_UNARY(tan)
HOCBF_DD_UNARY(asin)
HOCBF_DD_UNARY(acos)
HOCBF_DD_UNARY(atan)
HOCBF_DD_UNARY(sinh)
HOCBF_DD_UNARY(cosh)
HOCBF_DD_UNARY(tanh)
HOCBF_DD_UNARY(exp)
HOCBF_DD_UNARY(log)
#undef HOCBF_DD_UNARY
inline DoubleDouble pow(const DoubleDouble& a, const DoubleDouble& b) {
  return DoubleDouble(std::pow(a.value(), b.value()));
}
inline DoubleDouble atan2(const DoubleDouble& a, const DoubleDouble& b) {
  return DoubleDouble(std::atan2(a.value(), b.value()));
}

/// A state held as a plain array, read as exact double-double values.
struct DoubleDoubleState {
  const double* p;
  DoubleDouble operator()(int i) const { return DoubleDouble(p[i]); }
};

/// KIND's h at the plain array X, from its value<S>() in double-double,
/// rounded once. A non-finite result (an overflow of the terms) falls back to
/// the double evaluation, whose inf or NaN the callers report.
template <class Kind>
double accurate_value(const Kind& kind, const double* x) {
  const double v = kind.template value<DoubleDouble>(DoubleDoubleState{x}).value();
  if (std::isfinite(v)) return v;
  return kind.template value<double>(RawState{x});
}

}  // namespace hocbf::barrier
