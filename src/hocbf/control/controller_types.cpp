#include "hocbf/control/controller_types.hpp"

#include <stdexcept>

namespace hocbf::control {

const std::vector<ControllerTypeInfo>& controller_types() {
  // The registration lines: one a controller type.
  static const std::vector<ControllerTypeInfo> types = {
      {ControllerType::kMpc, "mpc", false, false,
       "nonlinear MPC on the estimate (docs/mpc.md), every system"},
      {ControllerType::kGoToGoal, "go_to_goal", false, true,
       "a feedback law toward the goal, for the systems that have one"},
      {ControllerType::kClfQp, "clf_qp", true, false,
       "the CLF-QP of Ames et al. on the speed, for systems with a speed"},
  };
  return types;
}

const ControllerTypeInfo& controller_type_info(ControllerType type) {
  for (const auto& t : controller_types()) {
    if (t.type == type) return t;
  }
  throw std::logic_error("controller type without a registry entry");
}

}  // namespace hocbf::control
