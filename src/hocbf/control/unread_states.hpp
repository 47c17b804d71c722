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
// A system without an entry here reads every component (nothing is skipped).
#include <array>
#include <type_traits>

#include "hocbf/model/adaptive_cruise.hpp"
#include "hocbf/model/double_integrator.hpp"
#include "hocbf/model/dubins_car.hpp"
#include "hocbf/model/unicycle.hpp"

namespace hocbf::control {

/// True when the dynamics of Sys never read state component i.
template <class Sys>
constexpr bool dynamics_ignore_state(int i) {
  if constexpr (std::is_same_v<Sys, model::Unicycle> || std::is_same_v<Sys, model::DubinsCar> ||
                std::is_same_v<Sys, model::DoubleIntegrator>) {
    return i == Sys::kPositionX || i == Sys::kPositionY;
  } else if constexpr (std::is_same_v<Sys, model::AdaptiveCruise>) {
    return i == 0 || i == 2;  // p and z: f reads the follower speed v only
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
  if constexpr (std::is_same_v<Sys, model::Unicycle>) {
    return i == 3;  // theta: the cost reads x, y and the speed v
  } else if constexpr (std::is_same_v<Sys, model::DubinsCar>) {
    return i == 2;  // theta: the cost reads x, y
  } else if constexpr (std::is_same_v<Sys, model::AdaptiveCruise>) {
    return i == 0 || i == 2;  // p and z: the cost reads the speed v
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
