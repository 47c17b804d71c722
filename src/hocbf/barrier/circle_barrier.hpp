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

#include "hocbf/barrier/barrier_fields.hpp"
#include "hocbf/model/system.hpp"
#include "hocbf/types.hpp"

namespace hocbf::barrier {

struct CircleBarrier {
  static constexpr const char* kType = "circle";
  Vec2 center{0.0, 0.0};
  double radius = 1.0;
  int ix = 0;  ///< state index of the position's x
  int iy = 1;  ///< state index of the position's y

  CircleBarrier() = default;
  CircleBarrier(const Vec2& c, double r, int x_index = 0, int y_index = 1)
      : center(c), radius(r), ix(x_index), iy(y_index) {}

  template <class S, class X>
  S value(const X& x) const {
    const S dx = x(ix) - S(center.x());
    const S dy = x(iy) - S(center.y());
    return dx * dx + dy * dy - S(radius * radius);
  }

  /// |p - c| - D (m), negative inside.
  double distance(const double* x) const {
    const double dx = x[ix] - center.x();
    const double dy = x[iy] - center.y();
    return std::sqrt(dx * dx + dy * dy) - radius;
  }

  static std::vector<FieldInfo> fields() {
    return {{"center", FieldType::kVector2, "m", model::ParameterRule::kAny, true, {}, "[xo, yo]"},
            {"radius", FieldType::kNumber, "m", model::ParameterRule::kPositive, true, {}, "D"}};
  }
  static std::optional<BuildError> make(const FieldValues& v, const model::System& sys,
                                        CircleBarrier& out) {
    if (!sys.planar()) {
      return BuildError{"type", std::string("a circle needs a planar system, and ") + sys.type() +
                                    " has no position in the plane",
                        "a barrier kind that the system's states support"};
    }
    const auto& c = v.vector("center");
    out = CircleBarrier(Vec2(c[0], c[1]), v.number("radius"), sys.position_x(), sys.position_y());
    return std::nullopt;
  }
};

}  // namespace hocbf::barrier
