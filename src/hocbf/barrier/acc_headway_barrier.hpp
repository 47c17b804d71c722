#pragma once
// The adaptive cruise control's headway barrier (Ames et al., CDC 2014, the
// "force-based" candidate):
//   h(x) = z - T v - (v0 - v)^2 / (2 cd g),
// the gap must exceed the time headway T at the follower's speed plus the
// distance needed to brake down to the lead car's speed v0 at cd g. Relative
// degree 1 with model acc (the force reaches v, which h depends on). v0 and g
// are the model's lead_speed and gravity, so the two cannot disagree.
#include <optional>
#include <vector>

#include "hocbf/barrier/accurate_value.hpp"
#include "hocbf/barrier/barrier_fields.hpp"
#include "hocbf/model/system.hpp"

namespace hocbf::barrier {

struct AccHeadwayBarrier {
  static constexpr const char* kType = "acc_headway";
  double time_headway = 1.8;  ///< T, s
  double cd = 0.3;            ///< braking deceleration as a fraction of g
  double lead_speed = 14.0;   ///< v0, m/s (from the model)
  double gravity = 9.81;      ///< g, m/s^2 (from the model)
  int iv = 1;                 ///< index of the follower speed v
  int iz = 2;                 ///< index of the gap z

  template <class S, class X>
  S value(const X& x) const {
    const S dv = S(lead_speed) - x(iv);
    return x(iz) - S(time_headway) * x(iv) - dv * dv / S(2.0 * cd * gravity);
  }

  /// h itself (m): the gap beyond the required one, evaluated accurately
  /// (accurate_value.hpp) like the outputs' and the events' h.
  double distance(const double* x) const { return accurate_value(*this, x); }

  static std::vector<FieldInfo> fields() {
    return {{"time_headway",
             FieldType::kNumber,
             "s",
             model::ParameterRule::kNonNegative,
             false,
             {1.8},
             "T"},
            {"cd",
             FieldType::kNumber,
             "",
             model::ParameterRule::kPositive,
             false,
             {0.3},
             "braking deceleration as a fraction of g"}};
  }
  static std::optional<BuildError> make(const FieldValues& v, const model::System& sys,
                                        AccHeadwayBarrier& out) {
    const int iv = sys.state_index("v"), iz = sys.state_index("z");
    bool has_params = true;
    for (const char* p : {"lead_speed", "gravity"}) {
      bool found = false;
      for (const auto& info : sys.parameter_info()) found = found || info.name == p;
      has_params = has_params && found;
    }
    if (iv < 0 || iz < 0 || !has_params) {
      return BuildError{"type",
                        std::string("acc_headway needs states v and z and parameters lead_speed "
                                    "and gravity, and ") +
                            sys.type() + " lacks them",
                        "model.type acc"};
    }
    out.time_headway = v.number("time_headway");
    out.cd = v.number("cd");
    out.lead_speed = sys.parameter("lead_speed");
    out.gravity = sys.parameter("gravity");
    out.iv = iv;
    out.iz = iz;
    return std::nullopt;
  }
};

}  // namespace hocbf::barrier
