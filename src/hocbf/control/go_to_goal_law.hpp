#pragma once
// Simple feedback laws toward the goal, one per system that has one
// (controller.type go_to_goal, and the MPC's cold start): the tapered
// reference speed of goal_approach.hpp, tracked with gain k_speed, and for
// the heading-steered robots a turn toward the goal with gain k_heading.
// A system without a law (kHasGoToGoalLaw false) cannot use go_to_goal; the
// MPC then cold-starts from the input nearest zero in the box.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "hocbf/control/controller_settings.hpp"
#include "hocbf/control/goal_approach.hpp"
#include "hocbf/model/adaptive_cruise.hpp"
#include "hocbf/model/double_integrator.hpp"
#include "hocbf/model/dubins_car.hpp"
#include "hocbf/model/input_bounds.hpp"
#include "hocbf/model/unicycle.hpp"

namespace hocbf::control {

template <class Sys>
inline constexpr bool kHasGoToGoalLaw =
    std::is_same_v<Sys, model::Unicycle> || std::is_same_v<Sys, model::DoubleIntegrator> ||
    std::is_same_v<Sys, model::DubinsCar> || std::is_same_v<Sys, model::AdaptiveCruise>;

/// The unicycle's law at x, clipped to the box: speed toward the tapered
/// reference, heading toward the goal (turn on the spot when facing away).
Input go_to_goal_input(const ControllerSettings& config, const model::InputBounds& bounds,
                       double approach_distance, const Eigen::Ref<const State>& x);

/// The law of system Sys at x, clipped to [lo, hi].
template <class Sys>
typename Sys::template InputT<double> go_to_goal_law(
    const Sys& sys, const ControllerSettings& c, const typename Sys::template InputT<double>& lo,
    const typename Sys::template InputT<double>& hi, double approach_distance,
    const typename Sys::template StateT<double>& x) {
  using InputFixed = typename Sys::template InputT<double>;
  InputFixed u = InputFixed::Zero();
  if constexpr (std::is_same_v<Sys, model::Unicycle>) {
    model::InputBounds b;
    b.lo = lo;
    b.hi = hi;
    return go_to_goal_input(c, b, approach_distance, x);
  } else if constexpr (std::is_same_v<Sys, model::DoubleIntegrator>) {
    // Velocity toward the goal at the tapered reference speed, tracked by
    // acceleration with gain k_speed.
    const Vec2 to_goal = c.goal - x.template head<2>();
    const double d = to_goal.norm();
    const double v_ref = reference_speed(to_goal.squaredNorm(), c.speed_ref, approach_distance);
    const Vec2 v_des = d > 0.0 ? Vec2(v_ref * to_goal / d) : Vec2::Zero();
    u = c.k_speed * (v_des - x.template tail<2>());
  } else if constexpr (std::is_same_v<Sys, model::DubinsCar>) {
    const Vec2 to_goal = c.goal - x.template head<2>();
    const double heading_error =
        std::remainder(std::atan2(to_goal.y(), to_goal.x()) - x(2), 2.0 * M_PI);
    u(0) = c.k_heading * heading_error;
  } else if constexpr (std::is_same_v<Sys, model::AdaptiveCruise>) {
    // Hold the speed against the resistance, plus k_speed (m) times the speed error.
    u(0) = sys.rolling_resistance(x(1)) + sys.mass * c.k_speed * (c.speed_ref - x(1));
  }
  (void)sys;
  return u.cwiseMax(lo).cwiseMin(hi);
}

}  // namespace hocbf::control
