#pragma once
// A bound on one state component, such as a speed limit:
//   h(x) = max - x_i  (an upper bound)   or   h(x) = x_i - min  (a lower bound),
// in the unit of that state. One bound per barrier; write two entries for both.
#include <optional>
#include <string>
#include <vector>

#include "hocbf/barrier/barrier_fields.hpp"
#include "hocbf/model/system.hpp"

namespace hocbf::barrier {

struct StateBoundBarrier {
  static constexpr const char* kType = "state_bound";
  int component = 0;
  double bound = 0.0;
  bool upper = true;  ///< true: x_i <= bound is safe; false: x_i >= bound

  template <class S, class X>
  S value(const X& x) const {
    return upper ? S(bound) - x(component) : x(component) - S(bound);
  }

  double distance(const double* x) const {
    return upper ? bound - x[component] : x[component] - bound;
  }

  static std::vector<FieldInfo> fields() {
    return {{"state",
             FieldType::kStateName,
             "",
             model::ParameterRule::kAny,
             true,
             {},
             "the bounded state's name"},
            {"max",
             FieldType::kNumber,
             "(the state's)",
             model::ParameterRule::kAny,
             false,
             {},
             "upper bound: x_i <= max is safe"},
            {"min",
             FieldType::kNumber,
             "(the state's)",
             model::ParameterRule::kAny,
             false,
             {},
             "lower bound: x_i >= min is safe"}};
  }
  static std::optional<BuildError> make(const FieldValues& v, const model::System& sys,
                                        StateBoundBarrier& out) {
    const int i = sys.state_index(v.name("state"));
    if (i < 0) {
      std::string all;
      for (const auto& s : sys.states()) all += (all.empty() ? "" : ", ") + s.name;
      return BuildError{"state", "'" + v.name("state") + "' is not a state of " + sys.type(),
                        "one of: " + all};
    }
    const bool has_max = v.has("max"), has_min = v.has("min");
    if (has_max == has_min) {
      return BuildError{has_max ? "min" : "max",
                        has_max ? "both min and max given" : "neither min nor max given",
                        "exactly one of min, max (write two barriers for both)"};
    }
    out.component = i;
    out.upper = has_max;
    out.bound = v.number(has_max ? "max" : "min");
    return std::nullopt;
  }
};

}  // namespace hocbf::barrier
