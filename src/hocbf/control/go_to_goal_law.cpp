#include "hocbf/control/go_to_goal_law.hpp"

#include <algorithm>
#include <cmath>

#include "hocbf/control/goal_approach.hpp"

namespace hocbf::control {

Input go_to_goal_input(const ControllerSettings& config, const model::InputBounds& bounds,
                       double approach_distance, const Eigen::Ref<const State>& x) {
  const Vec2 to_goal = config.goal - x.head<2>();
  const double v_ref = reference_speed(to_goal.squaredNorm(), config.speed_ref, approach_distance);
  // Heading error wrapped to (-pi, pi]: the law must not care how theta wraps.
  const double heading_error =
      std::remainder(std::atan2(to_goal.y(), to_goal.x()) - x(3), 2.0 * M_PI);
  // Drive only when roughly facing the goal (turn on the spot otherwise), and
  // turn less as the reference speed tapers, so the heading does not flip
  // about as the robot settles on the goal.
  const double v_des = v_ref * std::max(0.0, std::cos(heading_error));
  const double turn_scale = config.speed_ref > 0.0 ? v_ref / config.speed_ref : 0.0;
  const Input u(config.k_speed * (v_des - x(2)), config.k_heading * turn_scale * heading_error);
  return u.cwiseMax(bounds.lo).cwiseMin(bounds.hi);
}

}  // namespace hocbf::control
