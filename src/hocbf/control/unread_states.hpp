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

}  // namespace hocbf::control
