#pragma once
// Every barrier kind, behind one value type. Adding a kind: write its struct
// (value<S>(x), distance(x), fields(), make(), and for an h that depends on
// time value<S>(x, t), time_varying(), value_at(x, t), distance(x, t); see
// circle_barrier.hpp) and add
// it to BarrierKinds below. value<S>() is also evaluated with S =
// DoubleDouble (accurate_value.hpp: +, -, *, /, sqrt, abs exactly; the other
// functions of the expression engine in double), which gives the
// accurate h that tells a touch from a collision; a kind that needs other
// functions writes its own value_at(const double*). The reader, the validation, the filter, the
// integrator's collision events and the outputs then know it.
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "hocbf/barrier/acc_headway_barrier.hpp"
#include "hocbf/barrier/accurate_value.hpp"
#include "hocbf/barrier/barrier_fields.hpp"
#include "hocbf/barrier/circle_barrier.hpp"
#include "hocbf/barrier/ellipse_barrier.hpp"
#include "hocbf/barrier/expression_barrier.hpp"
#include "hocbf/barrier/half_plane_barrier.hpp"
#include "hocbf/barrier/raw_state.hpp"
#include "hocbf/barrier/state_bound_barrier.hpp"
#include "hocbf/barrier/time_dependence.hpp"
#include "hocbf/model/system.hpp"

namespace hocbf::barrier {

template <class... Kinds>
struct KindList {
  using Variant = std::variant<Kinds...>;
};

/// The registered kinds (the registration line).
using BarrierKinds = KindList<CircleBarrier, EllipseBarrier, HalfPlaneBarrier, StateBoundBarrier,
                              AccHeadwayBarrier, ExpressionBarrier>;

namespace detail {
template <class K, class = void>
struct HasValueAt : std::false_type {};
template <class K>
struct HasValueAt<
    K, std::void_t<decltype(std::declval<const K&>().value_at(std::declval<const double*>()))>>
    : std::true_type {};
// The optional members of a kind whose h depends on time (circle_barrier.hpp).
template <class K, class = void>
struct HasTimeVarying : std::false_type {};
template <class K>
struct HasTimeVarying<K, std::void_t<decltype(std::declval<const K&>().time_varying())>>
    : std::true_type {};
template <class K, class = void>
struct HasTimedValueAt : std::false_type {};
template <class K>
struct HasTimedValueAt<
    K, std::void_t<decltype(std::declval<const K&>().value_at(std::declval<const double*>(), 0.0))>>
    : std::true_type {};
template <class K, class = void>
struct HasTimedDistance : std::false_type {};
template <class K>
struct HasTimedDistance<
    K, std::void_t<decltype(std::declval<const K&>().distance(std::declval<const double*>(), 0.0))>>
    : std::true_type {};
}  // namespace detail

/// One barrier of any kind; a barrier for DerivativeChain like each kind.
class AnyBarrier {
 public:
  AnyBarrier() = default;
  template <class Kind, class = std::enable_if_t<!std::is_same_v<std::decay_t<Kind>, AnyBarrier>>>
  AnyBarrier(Kind kind) : kind_(std::move(kind)) {}  // NOLINT: every kind converts

  /// h at t = 0 (a static barrier's h at every time); the library evaluates
  /// value(x, t).
  template <class S, class X>
  S value(const X& x) const {
    const S v = std::visit([&](const auto& b) { return b.template value<S>(x); }, kind_);
    if (shift_ == 0.0) return v;
    return v - S(shift_);
  }
  /// h(x, t): the kind's value(x, t) when its h depends on time, else value(x).
  template <class S, class X>
  S value(const X& x, const S& t) const {
    const S v = std::visit([&](const auto& b) { return barrier_value<S>(b, x, t); }, kind_);
    if (shift_ == 0.0) return v;
    return v - S(shift_);
  }
  /// h depends on time (a moving obstacle): the chain then carries dh/dt.
  bool time_varying() const {
    return std::visit(
        [](const auto& b) {
          if constexpr (detail::HasTimeVarying<std::decay_t<decltype(b)>>::value) {
            return b.time_varying();
          } else {
            return false;
          }
        },
        kind_);
  }
  /// This barrier minus a constant: h(x) - shift, the barrier the `inflated`
  /// filter runs its HOCBF on (filter/inflated_barrier.hpp). value() and
  /// value_at() subtract it; distance() and get_if() stay the kind's own.
  AnyBarrier shifted(double shift) const {
    AnyBarrier out = *this;
    out.shift_ = shift;
    return out;
  }
  double shift() const { return shift_; }
  /// h at a plain array of state values at time t, accurate (no cancellation
  /// error, exactly 0 only on the boundary; what the outputs, the summaries
  /// and the integrator's collision events need to tell a touch from an
  /// entry): the kind's value_at(x, t) or value_at(x) when it has one, else
  /// its value() evaluated in double-double and rounded once
  /// (accurate_value.hpp; such kinds do not depend on time).
  double value_at(const double* x, double t) const {
    const double v = std::visit(
        [&](const auto& b) -> double {
          using K = std::decay_t<decltype(b)>;
          if constexpr (detail::HasTimedValueAt<K>::value) {
            return b.value_at(x, t);
          } else if constexpr (detail::HasValueAt<K>::value) {
            return b.value_at(x);
          } else {
            return accurate_value(b, x);
          }
        },
        kind_);
    return v - shift_;  // exactly v when there is no shift
  }
  /// The kind's distance to its boundary at time t (see each kind; negative
  /// when unsafe).
  double distance(const double* x, double t) const {
    return std::visit(
        [&](const auto& b) {
          if constexpr (detail::HasTimedDistance<std::decay_t<decltype(b)>>::value) {
            return b.distance(x, t);
          } else {
            return b.distance(x);
          }
        },
        kind_);
  }
  const char* type() const {
    return std::visit([](const auto& b) { return std::decay_t<decltype(b)>::kType; }, kind_);
  }
  template <class Kind>
  const Kind* get_if() const {
    return std::get_if<Kind>(&kind_);
  }

 private:
  typename BarrierKinds::Variant kind_;
  double shift_ = 0.0;
};

/// A kind's name and fields (for the reader and the README).
struct KindInfo {
  std::string type;
  std::vector<FieldInfo> fields;
};

namespace detail {
template <class... Kinds>
std::vector<KindInfo> kind_infos(KindList<Kinds...>) {
  return {KindInfo{Kinds::kType, Kinds::fields()}...};
}
template <class Kind, class... Rest>
std::optional<BuildError> make_kind(const BarrierSpec& spec, const model::System& sys,
                                    AnyBarrier& out, bool& known) {
  if (spec.type == Kind::kType) {
    known = true;
    Kind k;
    if (auto error = Kind::make(spec.values, sys, k)) return error;
    out = AnyBarrier(std::move(k));
    return std::nullopt;
  }
  if constexpr (sizeof...(Rest) > 0) {
    return make_kind<Rest...>(spec, sys, out, known);
  } else {
    return std::nullopt;
  }
}
template <class... Kinds>
std::optional<BuildError> make_any(KindList<Kinds...>, const BarrierSpec& spec,
                                   const model::System& sys, AnyBarrier& out, bool& known) {
  return make_kind<Kinds...>(spec, sys, out, known);
}
}  // namespace detail

inline const std::vector<KindInfo>& barrier_kinds() {
  static const std::vector<KindInfo> kinds = detail::kind_infos(BarrierKinds{});
  return kinds;
}

inline const KindInfo* find_barrier_kind(const std::string& type) {
  for (const auto& k : barrier_kinds()) {
    if (k.type == type) return &k;
  }
  return nullptr;
}

/// Builds SPEC (its values read as its kind's fields() say) for SYS.
inline std::optional<BuildError> make_barrier(const BarrierSpec& spec, const model::System& sys,
                                              AnyBarrier& out) {
  bool known = false;
  auto error = detail::make_any(BarrierKinds{}, spec, sys, out, known);
  if (!known) {
    std::string all;
    for (const auto& k : barrier_kinds()) all += (all.empty() ? "" : ", ") + k.type;
    return BuildError{"type", "unknown barrier kind '" + spec.type + "'", "one of: " + all};
  }
  return error;
}

}  // namespace hocbf::barrier
