#pragma once
// Which state components a system's dynamics f(x) + g(x) u do not read,
// used to skip work whose result is known exactly: box_ddp's curvature of
// the RK4 step along such a component is exactly 0, because the step
// Jacobians are the same doubles at every value of it (the component only
// enters x+ through the identity term of x + ...); and rk4_step's k3 is k2
// when k1 and k2 agree on every component that is read (rk4.hpp). Every
// shipped system leaves its position unread (the unicycle, the Dubins car
// and the double integrator their planar position, acc its follower
// position p and the gap z); tests/control/test_unread_states.cpp checks
// each claim bit for bit.
// The claims are the systems' own (each model struct declares
// dynamics_ignore_state(i) and mpc_cost_ignore_state(i) when it has them); a
// system that declares none reads every component (nothing is skipped).
#include <array>
#include <type_traits>

namespace hocbf::control {

namespace detail {
template <class Sys, class = void>
struct DeclaresDynamicsIgnore : std::false_type {};
template <class Sys>
struct DeclaresDynamicsIgnore<Sys, std::void_t<decltype(Sys::dynamics_ignore_state(0))>>
    : std::true_type {};
template <class Sys, class = void>
struct DeclaresCostIgnore : std::false_type {};
template <class Sys>
struct DeclaresCostIgnore<Sys, std::void_t<decltype(Sys::mpc_cost_ignore_state(0))>>
    : std::true_type {};
}  // namespace detail

/// True when the dynamics of Sys never read state component i.
template <class Sys>
constexpr bool dynamics_ignore_state(int i) {
  if constexpr (detail::DeclaresDynamicsIgnore<Sys>::value) {
    return Sys::dynamics_ignore_state(i);
  } else {
    (void)i;
    return false;
  }
}

/// True when the MPC's stage and terminal costs (mpc_problem.hpp) never read
/// state component i: they read the planar position and what speed() reads.
/// box_ddp's cost Hessians are taken by AD over the read components only
/// (MpcProblemT::state_cost_rate_hessian); test_unread_states.cpp checks each
/// claim bit for bit.
template <class Sys>
constexpr bool mpc_cost_ignore_state(int i) {
  if constexpr (detail::DeclaresCostIgnore<Sys>::value) {
    return Sys::mpc_cost_ignore_state(i);
  } else {
    (void)i;
    return false;
  }
}

/// How many state components of Sys a predicate such as
/// dynamics_ignore_state<Sys> leaves read.
template <class Sys, bool (*kIgnore)(int)>
constexpr int read_count() {
  int n = 0;
  for (int i = 0; i < Sys::kStateDim; ++i) n += kIgnore(i) ? 0 : 1;
  return n;
}

/// For each state component, its index among the read ones (0, 1, ... in
/// order), or -1 when the predicate says it is not read.
template <class Sys, bool (*kIgnore)(int)>
constexpr std::array<int, Sys::kStateDim> read_slots() {
  std::array<int, Sys::kStateDim> slot{};
  int next = 0;
  for (int i = 0; i < Sys::kStateDim; ++i) slot[i] = kIgnore(i) ? -1 : next++;
  return slot;
}

}  // namespace hocbf::control
