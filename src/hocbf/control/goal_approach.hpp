#pragma once
// How the robot approaches the goal, shared by both performance controllers:
// the reference speed tapers from speed_ref far away to zero at the goal, so
// the robot arrives at rest instead of overshooting and hunting around it.
//
// Both functions take the squared distance d2 and are smooth everywhere
// (including d2 = 0, where |p - g| is not differentiable), and templated on
// the scalar so the MPC differentiates them by automatic differentiation.
#include <cmath>

namespace hocbf::control {

/// Distance from the goal (m) within which the reference speed tapers to zero
/// and the MPC's goal cost turns from linear to quadratic. A scenario key is
/// requested (controller.approach_distance); until then this constant is used.
inline constexpr double kDefaultApproachDistance = 2.0;

/// Smoothing length (m) of the distance used by the taper: below it the
/// distance behaves like d^2 / (2 eta), which keeps the taper differentiable
/// at the goal. Small against any sensible goal tolerance.
inline constexpr double kDistanceSmoothing = 0.05;

/// Reference speed (m/s) at squared distance d2 (m^2) from the goal:
/// speed_ref * tanh(s / approach_distance), s the smoothed distance. Near the
/// goal it is ~ speed_ref * d / approach_distance: an exponential approach with
/// time constant approach_distance / speed_ref (1 s by default), which needs a
/// deceleration of at most speed_ref^2 / approach_distance (2 m/s^2 by default).
template <class S>
S reference_speed(const S& d2, double speed_ref, double approach_distance) {
  using std::sqrt;
  using std::tanh;
  constexpr double eta = kDistanceSmoothing;
  const S s = sqrt(d2 + eta * eta) - eta;
  return speed_ref * tanh(s / approach_distance);
}

/// Pseudo-Huber goal penalty 2 delta (sqrt(d2 + delta^2) - delta): equal to d2
/// near the goal (so the weight keeps its 1/m^2 meaning there) and growing like
/// 2 delta d far away, so a distant goal does not swamp the speed reference
/// (a plain d2 would make the robot race far beyond speed_ref).
template <class S>
S goal_penalty(const S& d2, double delta) {
  using std::sqrt;
  return 2.0 * delta * (sqrt(d2 + delta * delta) - delta);
}

}  // namespace hocbf::control
