#pragma once
// An elliptical obstacle on a planar system's position:
//   h(x) = (q_1 / a)^2 + (q_2 / b)^2 - 1,   q = R(-angle) (p - c),
// safe when h >= 0 (outside). h is dimensionless; a = b = D gives the
// circle's h divided by D^2.
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "hocbf/barrier/accurate_value.hpp"
#include "hocbf/barrier/barrier_fields.hpp"
#include "hocbf/model/system.hpp"
#include "hocbf/types.hpp"

namespace hocbf::barrier {

struct EllipseBarrier {
  static constexpr const char* kType = "ellipse";
  Vec2 center{0.0, 0.0};
  Vec2 semi_axes{1.0, 1.0};  ///< a along the rotated first axis, b along the second
  double angle = 0.0;        ///< rad, of the first axis from +x
  int ix = 0;
  int iy = 1;

  template <class S, class X>
  S value(const X& x) const {
    const double c = std::cos(angle), s = std::sin(angle);
    const S dx = x(ix) - S(center.x());
    const S dy = x(iy) - S(center.y());
    const S q1 = (S(c) * dx + S(s) * dy) / S(semi_axes.x());
    const S q2 = (S(-s) * dx + S(c) * dy) / S(semi_axes.y());
    return q1 * q1 + q2 * q2 - S(1.0);
  }

  /// Distance to the boundary along the ray from the centre, |p - c| (1 -
  /// 1/sqrt(h + 1)) (m): exact for a circle, never below the true distance
  /// for an ellipse; negative inside. Written as r h / (s (1 + s)), s =
  /// sqrt(1 + h), with the accurate h (accurate_value.hpp), so that it has
  /// the sign of the h the outputs and the collision events use (0 only on
  /// the boundary) instead of rounding 1 + h to 1 near it.
  double distance(const double* x) const {
    const double h = accurate_value(*this, x);
    const double r = std::hypot(x[ix] - center.x(), x[iy] - center.y());
    if (!(h > -1.0)) return -std::min(semi_axes.x(), semi_axes.y());  // the centre
    const double s = std::sqrt(1.0 + h);
    return r * h / (s * (1.0 + s));
  }

  static std::vector<FieldInfo> fields() {
    return {{"center", FieldType::kVector2, "m", model::ParameterRule::kAny, true, {}, "[xo, yo]"},
            {"semi_axes",
             FieldType::kVector2,
             "m",
             model::ParameterRule::kPositive,
             true,
             {},
             "[a, b], both > 0"},
            {"angle",
             FieldType::kNumber,
             "rad",
             model::ParameterRule::kAny,
             false,
             {0.0},
             "of the first axis from +x"}};
  }
  static std::optional<BuildError> make(const FieldValues& v, const model::System& sys,
                                        EllipseBarrier& out) {
    if (!sys.planar()) {
      return BuildError{"type",
                        std::string("an ellipse needs a planar system, and ") + sys.type() +
                            " has no position in the plane",
                        "a barrier kind that the system's states support"};
    }
    const auto& c = v.vector("center");
    const auto& ab = v.vector("semi_axes");
    out.center = Vec2(c[0], c[1]);
    out.semi_axes = Vec2(ab[0], ab[1]);
    out.angle = v.number("angle");
    out.ix = sys.position_x();
    out.iy = sys.position_y();
    return std::nullopt;
  }
};

}  // namespace hocbf::barrier
