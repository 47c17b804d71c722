#pragma once
// What components may ask of a system struct beyond f and g (system.hpp).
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

template <class Sys>
inline constexpr bool kPlanar = Sys::kPositionX >= 0 && Sys::kPositionY >= 0;

}  // namespace hocbf::model
