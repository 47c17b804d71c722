#pragma once
// Test helper: the unicycle's exact flow under a constant input (a, omega),
// integrating v(t) cos(theta0 + omega t) in closed form. It is the reference
// the RK4 model is checked against and the plant of the closed-loop tests.
#include <cmath>

#include "hocbf/types.hpp"

namespace hocbf::control::testing {

inline State exact_flow(const State& x0, const Input& u, double t) {
  const double v0 = x0(2), th0 = x0(3), a = u(0), w = u(1);
  State x;
  x(2) = v0 + a * t;
  x(3) = th0 + w * t;
  if (std::abs(w) > 1e-4) {
    const double th = x(3);
    x(0) = x0(0) + ((v0 + a * t) * std::sin(th) - v0 * std::sin(th0)) / w +
           a * (std::cos(th) - std::cos(th0)) / (w * w);
    x(1) = x0(1) + (-(v0 + a * t) * std::cos(th) + v0 * std::cos(th0)) / w +
           a * (std::sin(th) - std::sin(th0)) / (w * w);
  } else {
    // Small omega: the formula above cancels badly; expand to second order in
    // omega instead (error O(omega^3 t^4), far below 1e-12 here).
    const double c = std::cos(th0), s = std::sin(th0);
    // integral of (v0 + a s) (cos th0 - w s sin th0 - w^2 s^2 cos th0 / 2) ds, likewise for sin
    const double i0 = v0 * t + a * t * t / 2.0;                        // int (v0 + a s)
    const double i1 = v0 * t * t / 2.0 + a * t * t * t / 3.0;          // int (v0 + a s) s
    const double i2 = v0 * t * t * t / 3.0 + a * t * t * t * t / 4.0;  // int (v0 + a s) s^2
    x(0) = x0(0) + c * i0 - w * s * i1 - w * w * c * i2 / 2.0;
    x(1) = x0(1) + s * i0 + w * c * i1 - w * w * s * i2 / 2.0;
  }
  return x;
}

}  // namespace hocbf::control::testing
