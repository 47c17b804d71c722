#pragma once
// The registry of performance controllers (controller.type): an enum value
// and one line in controller_types() say a type's name and what it needs of a
// system; the reader and the validation read it from there, and the system
// registry (systems/system_components.hpp) builds it for each system.
#include <stdexcept>
#include <string>
#include <vector>

namespace hocbf::control {

/// The types, in the registry's order.
enum class ControllerType { kMpc, kGoToGoal, kClfQp };

struct ControllerTypeInfo {
  ControllerType type;
  const char* name;     ///< controller.type
  bool needs_speed;     ///< the system must have a speed (model::kHasSpeed)
  bool needs_goal_law;  ///< the system must have a go-to-goal law (go_to_goal_law.hpp)
  const char* summary;  ///< one line for the README
};

inline const std::vector<ControllerTypeInfo>& controller_types() {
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

inline const ControllerTypeInfo& controller_type_info(ControllerType type) {
  for (const auto& t : controller_types()) {
    if (t.type == type) return t;
  }
  throw std::logic_error("controller type without a registry entry");
}

}  // namespace hocbf::control
