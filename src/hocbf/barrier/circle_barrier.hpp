#pragma once
// The circular obstacle of eq. 18: h(x) = (x - xo)^2 + (y - yo)^2 - D^2, safe
// when h >= 0. It reads the position components only, so with the unicycle its
// relative degree is 2.
//
// A barrier (the concept DerivativeChain relies on) is a copyable object with
//   template <class S, class X> S value(const X& x) const;
// where X is a state vector of scalar S; h is written once for every scalar.
#include "hocbf/config/scenario.hpp"
#include "hocbf/types.hpp"

namespace hocbf::barrier {

struct CircleBarrier {
  Vec2 center{0.0, 0.0};
  double radius = 1.0;

  CircleBarrier() = default;
  CircleBarrier(const Vec2& c, double r) : center(c), radius(r) {}
  explicit CircleBarrier(const config::Obstacle& o) : center(o.center), radius(o.radius) {}

  template <class S, class X>
  S value(const X& x) const {
    const S dx = x(0) - S(center.x());
    const S dy = x(1) - S(center.y());
    return dx * dx + dy * dy - S(radius * radius);
  }
};

}  // namespace hocbf::barrier
