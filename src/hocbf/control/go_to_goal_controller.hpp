#pragma once
// A simple feedback performance controller (controller.type: go_to_goal):
// speed toward the tapered reference speed, heading toward the goal. A cheap
// baseline beside the MPC, and a controller with no solver to fail.
#include <Eigen/Core>

#include "hocbf/config/scenario.hpp"
#include "hocbf/control/performance_controller.hpp"

namespace hocbf::control {

/// The go-to-goal feedback law at x, clipped to the box. Also the MPC's cold
/// start: its rollout over the horizon is a sensible first plan.
Input go_to_goal_input(const config::ControllerConfig& config, const config::InputBounds& bounds,
                       double approach_distance, const Eigen::Ref<const State>& x);

class GoToGoalController final : public PerformanceController {
 public:
  GoToGoalController(const config::ControllerConfig& config, const config::InputBounds& bounds,
                     double approach_distance);
  ControllerOutput compute(double t, const Eigen::Ref<const State>& x_hat) override;
  void reset() override {}

 private:
  config::ControllerConfig config_;
  config::InputBounds bounds_;
  double approach_distance_;
};

}  // namespace hocbf::control
