#pragma once
// What components may ask of a system struct beyond f and g (system.hpp).
// A compiled system declares its planar position and its speed at compile
// time (kPositionX, kPositionY, speed<S>()); an expression system
// (expression_system.hpp) at run time, from its definition. Components ask
// through position_x(sys), planar(sys) and has_speed(sys), which read
// either: for a compiled system they are constants, so its code is the same.
#include <type_traits>
#include <utility>

namespace hocbf::model {

/// True when Sys has `template <class S> S speed(const StateT<S>&) const`.
template <class Sys, class = void>
struct HasSpeed : std::false_type {};
template <class Sys>
struct HasSpeed<Sys, std::void_t<decltype(std::declval<const Sys&>().template speed<double>(
                         std::declval<const typename Sys::template StateT<double>&>()))>>
    : std::true_type {};

template <class Sys>
inline constexpr bool kHasSpeed = HasSpeed<Sys>::value;

/// True when Sys says at run time which states are its position and whether
/// it has a speed (`int position_x() const`, `bool has_speed() const`).
template <class Sys, class = void>
struct HasRuntimeShape : std::false_type {};
template <class Sys>
struct HasRuntimeShape<Sys, std::void_t<decltype(std::declval<const Sys&>().position_x()),
                                        decltype(std::declval<const Sys&>().has_speed())>>
    : std::true_type {};

/// May Sys have a planar position (for a compiled system: does it).
template <class Sys>
inline constexpr bool kPlanar = HasRuntimeShape<Sys>::value ||
                                (Sys::kPositionX >= 0 && Sys::kPositionY >= 0);

template <class Sys>
constexpr int position_x(const Sys& sys) {
  if constexpr (HasRuntimeShape<Sys>::value) {
    return sys.position_x();
  } else {
    (void)sys;
    return Sys::kPositionX;
  }
}
template <class Sys>
constexpr int position_y(const Sys& sys) {
  if constexpr (HasRuntimeShape<Sys>::value) {
    return sys.position_y();
  } else {
    (void)sys;
    return Sys::kPositionY;
  }
}
/// Does this system have a planar position.
template <class Sys>
constexpr bool planar(const Sys& sys) {
  return position_x(sys) >= 0 && position_y(sys) >= 0;
}
/// Does this system have a speed (the MPC's speed term, clf_qp).
template <class Sys>
constexpr bool has_speed(const Sys& sys) {
  if constexpr (HasRuntimeShape<Sys>::value) {
    return sys.has_speed();
  } else {
    (void)sys;
    return kHasSpeed<Sys>;
  }
}

}  // namespace hocbf::model
