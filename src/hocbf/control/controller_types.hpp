#pragma once
// The registry of performance controllers (controller.type): one line a type
// in controller_types.cpp says its name and what it needs of a system; the
// reader and the validation read it from there, and the system registry
// (systems/system_components.hpp) builds it for each system.
#include <string>
#include <vector>

#include "hocbf/control/controller_settings.hpp"

namespace hocbf::control {

struct ControllerTypeInfo {
  ControllerType type;
  const char* name;     ///< controller.type
  bool needs_speed;     ///< the system must have a speed (model::kHasSpeed)
  bool needs_goal_law;  ///< the system must have a go-to-goal law (go_to_goal_law.hpp)
  const char* summary;  ///< one line for the README
};

const std::vector<ControllerTypeInfo>& controller_types();
const ControllerTypeInfo& controller_type_info(ControllerType type);

}  // namespace hocbf::control
