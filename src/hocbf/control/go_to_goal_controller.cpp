#include "hocbf/control/go_to_goal_controller.hpp"

#include <cmath>

#include "hocbf/control/goal_approach.hpp"

namespace hocbf::control {

GoToGoalController::GoToGoalController(const config::ControllerConfig& config,
                                       const config::InputBounds& bounds, double approach_distance)
    : config_(config), bounds_(bounds), approach_distance_(approach_distance) {}

ControllerOutput GoToGoalController::compute(double /*t*/, const Eigen::Ref<const State>& x_hat) {
  ControllerOutput out;
  const Vec2 to_goal = config_.goal - x_hat.head<2>();
  const double v_ref =
      reference_speed(to_goal.squaredNorm(), config_.speed_ref, approach_distance_);
  // Heading error wrapped to (-pi, pi]: the law must not care how theta wraps.
  const double heading_error =
      std::remainder(std::atan2(to_goal.y(), to_goal.x()) - x_hat(3), 2.0 * M_PI);
  // Drive only when roughly facing the goal (turn on the spot otherwise), and
  // turn less as the reference speed tapers, so the heading does not flip
  // about as the robot settles on the goal.
  const double v_des = v_ref * std::max(0.0, std::cos(heading_error));
  const double turn_scale = config_.speed_ref > 0.0 ? v_ref / config_.speed_ref : 0.0;
  out.u(0) = config_.k_speed * (v_des - x_hat(2));
  out.u(1) = config_.k_heading * turn_scale * heading_error;
  out.u = out.u.cwiseMax(bounds_.lo).cwiseMin(bounds_.hi);
  if (!out.u.allFinite()) {
    out.u = Input::Zero().cwiseMax(bounds_.lo).cwiseMin(bounds_.hi);
    out.status = ControllerStatus::kFallback;
  }
  return out;
}

}  // namespace hocbf::control
