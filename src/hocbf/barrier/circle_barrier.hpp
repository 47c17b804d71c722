#pragma once
// The circular obstacle of eq. 18: h(x) = (x - xo)^2 + (y - yo)^2 - D^2, safe
// when h >= 0, on a planar system's position components. With the unicycle
// its relative degree is 2.
//
// A barrier kind (the concept DerivativeChain relies on) is a copyable object
// with
//   template <class S, class X> S value(const X& x) const;
// where X is a state vector of scalar S; h is written once for every scalar.
// barrier_kinds.hpp lists the kinds and what each one needs to be built.
#include <cmath>
#include <optional>
#include <vector>

#include "hocbf/barrier/accurate_value.hpp"  // detail::dd_two_sum
#include "hocbf/barrier/barrier_fields.hpp"
#include "hocbf/model/system.hpp"
#include "hocbf/types.hpp"

namespace hocbf::barrier {

/// h = dx^2 + dy^2 - radius^2 for the offset (dx, dy) from the centre,
/// accurate to about one rounding of the result (no cancellation): near the
/// boundary the naive formula loses every digit (on a line tangent to the
/// circle, dx^2 + dy^2 rounds to D^2 and h is exactly 0 over a whole stretch),
/// which made CVODE's root finding stop with "root found at and very near t"
/// and could give a distance of -4e-16 where h = 0. This is the exactly
/// rounded value for the given dx, dy, D (error-free products by fma,
/// error-free sums), exactly 0 only on the boundary.
inline double circle_barrier_value(double dx, double dy, double radius) {
  const double xx = dx * dx;
  const double yy = dy * dy;
  const double rr = radius * radius;
  const double xx_err = std::fma(dx, dx, -xx);  // xx + xx_err = dx^2 exactly
  const double yy_err = std::fma(dy, dy, -yy);
  const double rr_err = std::fma(radius, radius, -rr);
  double sum_err = 0.0, diff_err = 0.0;
  const double sum = detail::dd_two_sum(xx, yy, sum_err);
  const double diff = detail::dd_two_sum(sum, -rr, diff_err);
  return diff + (((sum_err + diff_err) + (xx_err + yy_err)) - rr_err);
}

/// |(dx, dy)| - radius, with the sign of circle_barrier_value (h = dist (|d| + D)).
inline double circle_boundary_distance(double dx, double dy, double radius) {
  const double norm = std::hypot(dx, dy);
  const double h = circle_barrier_value(dx, dy, radius);
  return std::isfinite(h) ? h / (norm + radius) : norm - radius;
}

struct CircleBarrier {
  static constexpr const char* kType = "circle";
  Vec2 center{0.0, 0.0};  ///< the centre at t = 0
  double radius = 1.0;
  Vec2 velocity{0.0, 0.0};  ///< of the centre (m/s): c(t) = center + velocity t
  int ix = 0;               ///< state index of the position's x
  int iy = 1;               ///< state index of the position's y

  CircleBarrier() = default;
  CircleBarrier(const Vec2& c, double r, int x_index = 0, int y_index = 1)
      : center(c), radius(r), ix(x_index), iy(y_index) {}

  /// The centre moves (velocity not [0, 0]).
  bool time_varying() const { return velocity.x() != 0.0 || velocity.y() != 0.0; }

  /// h with the centre at t = 0 (for a static circle, h at every time).
  template <class S, class X>
  S value(const X& x) const {
    const S dx = x(ix) - S(center.x());
    const S dy = x(iy) - S(center.y());
    return dx * dx + dy * dy - S(radius * radius);
  }

  /// h(x, t) = |p - c(t)|^2 - D^2: the chain differentiates it in x and t. A
  /// static circle takes value(x), the same operations as before time came
  /// in, so its results stay bit for bit what they were.
  template <class S, class X>
  S value(const X& x, const S& t) const {
    if (!time_varying()) return value<S>(x);
    const S dx = x(ix) - (S(center.x()) + S(velocity.x()) * t);
    const S dy = x(iy) - (S(center.y()) + S(velocity.y()) * t);
    return dx * dx + dy * dy - S(radius * radius);
  }

  /// The centre at time t.
  Vec2 center_at(double t) const { return time_varying() ? Vec2(center + velocity * t) : center; }

  /// h at a plain array, without cancellation (circle_barrier_value): the
  /// outputs, the summaries and the integrator's root functions use it; the
  /// filter's chain differentiates value().
  double value_at(const double* x) const {
    return circle_barrier_value(x[ix] - center.x(), x[iy] - center.y(), radius);
  }
  /// The same at time t (the offset from c(t) is rounded once, then exact).
  double value_at(const double* x, double t) const {
    const Vec2 c = center_at(t);
    return circle_barrier_value(x[ix] - c.x(), x[iy] - c.y(), radius);
  }

  /// |p - c| - D (m), negative inside, with the sign of value_at.
  double distance(const double* x) const {
    return circle_boundary_distance(x[ix] - center.x(), x[iy] - center.y(), radius);
  }
  /// |p - c(t)| - D (m).
  double distance(const double* x, double t) const {
    const Vec2 c = center_at(t);
    return circle_boundary_distance(x[ix] - c.x(), x[iy] - c.y(), radius);
  }

  static std::vector<FieldInfo> fields() {
    return {{"center", FieldType::kVector2, "m", model::ParameterRule::kAny, true, {}, "[xo, yo]"},
            {"radius", FieldType::kNumber, "m", model::ParameterRule::kPositive, true, {}, "D"},
            {"velocity",
             FieldType::kVector2,
             "m/s",
             model::ParameterRule::kAny,
             false,
             {0.0, 0.0},
             "[vx, vy] of the centre: c(t) = center + velocity t"}};
  }
  static std::optional<BuildError> make(const FieldValues& v, const model::System& sys,
                                        CircleBarrier& out) {
    if (!sys.planar()) {
      return BuildError{"type",
                        std::string("a circle needs a planar system, and ") + sys.type() +
                            " has no position in the plane",
                        "a barrier kind that the system's states support"};
    }
    const auto& c = v.vector("center");
    out = CircleBarrier(Vec2(c[0], c[1]), v.number("radius"), sys.position_x(), sys.position_y());
    const auto& w = v.vector("velocity");
    out.velocity = Vec2(w[0], w[1]);
    return std::nullopt;
  }
};

}  // namespace hocbf::barrier
