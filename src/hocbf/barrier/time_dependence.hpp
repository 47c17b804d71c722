#pragma once
// How the chain and the collision events evaluate h(x, t) for any barrier: a
// kind whose h depends on time (a moving circle) has
//   template <class S, class X> S value(const X& x, const S& t) const;
// every other kind has value<S>(x) only, and its h does not depend on t. With
// t' = 1 the chain's derivative along f then picks up dh/dt (docs/math.md,
// "Time-varying barriers").
#include <type_traits>
#include <utility>

namespace hocbf::barrier {

namespace detail {
template <class K, class S, class X, class = void>
struct HasTimedValue : std::false_type {};
template <class K, class S, class X>
struct HasTimedValue<K, S, X,
                     std::void_t<decltype(std::declval<const K&>().template value<S>(
                         std::declval<const X&>(), std::declval<const S&>()))>> : std::true_type {};
}  // namespace detail

/// h(x, t) of any barrier (a kind, AnyBarrier, a test's own struct): its
/// value<S>(x, t) where it has one, else value<S>(x).
template <class S, class Barrier, class X>
S barrier_value(const Barrier& b, const X& x, const S& t) {
  if constexpr (detail::HasTimedValue<Barrier, S, X>::value) {
    return b.template value<S>(x, t);
  } else {
    (void)t;
    return b.template value<S>(x);
  }
}

}  // namespace hocbf::barrier
