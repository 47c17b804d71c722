#pragma once
// A wall: the half-plane n . p >= offset of a planar system's position is
// safe. The normal is normalised when built, so h(x) = n . p - offset is the
// signed distance to the wall in m.
#include <cmath>
#include <optional>
#include <vector>

#include "hocbf/barrier/accurate_value.hpp"
#include "hocbf/barrier/barrier_fields.hpp"
#include "hocbf/model/system.hpp"
#include "hocbf/types.hpp"

namespace hocbf::barrier {

struct HalfPlaneBarrier {
  static constexpr const char* kType = "half_plane";
  Vec2 normal{1.0, 0.0};  ///< unit, pointing into the safe side
  double offset = 0.0;    ///< m
  int ix = 0;
  int iy = 1;

  template <class S, class X>
  S value(const X& x) const {
    return S(normal.x()) * x(ix) + S(normal.y()) * x(iy) - S(offset);
  }

  /// h itself (m), evaluated accurately (accurate_value.hpp): the same
  /// number, and so the same sign, as the outputs' and the events' h.
  double distance(const double* x) const { return accurate_value(*this, x); }

  static std::vector<FieldInfo> fields() {
    return {{"normal",
             FieldType::kVector2,
             "",
             model::ParameterRule::kAny,
             true,
             {},
             "[nx, ny], not zero, pointing into the safe side (normalised)"},
            {"offset",
             FieldType::kNumber,
             "m",
             model::ParameterRule::kAny,
             true,
             {},
             "the wall is n . p = offset with n normalised"}};
  }
  static std::optional<BuildError> make(const FieldValues& v, const model::System& sys,
                                        HalfPlaneBarrier& out) {
    if (!sys.planar()) {
      return BuildError{"type",
                        std::string("a half-plane needs a planar system, and ") + sys.type() +
                            " has no position in the plane",
                        "a barrier kind that the system's states support"};
    }
    const auto& n = v.vector("normal");
    const double norm = std::hypot(n[0], n[1]);
    if (!(norm > 0.0) || !std::isfinite(norm)) {
      return BuildError{"normal", "the normal [0, 0] has no direction", "a non-zero [nx, ny]"};
    }
    out.normal = Vec2(n[0] / norm, n[1] / norm);
    out.offset = v.number("offset");
    out.ix = sys.position_x();
    out.iy = sys.position_y();
    return std::nullopt;
  }
};

}  // namespace hocbf::barrier
