// The factory of performance_controller.hpp: scenario.controller.type selects
// the controller.
#include "hocbf/control/go_to_goal_controller.hpp"
#include "hocbf/control/goal_approach.hpp"
#include "hocbf/control/mpc_controller.hpp"
#include "hocbf/control/performance_controller.hpp"

namespace hocbf::control {

std::unique_ptr<PerformanceController> make_performance_controller(
    const config::Scenario& scenario) {
  const config::ControllerConfig& c = scenario.controller;
  switch (c.type) {
    case config::ControllerType::kGoToGoal:
      return std::make_unique<GoToGoalController>(c, scenario.input_bounds, c.approach_distance);
    case config::ControllerType::kMpc:
      break;
  }
  return std::make_unique<MpcController>(c, scenario.input_bounds, c.approach_distance);
}

}  // namespace hocbf::control
