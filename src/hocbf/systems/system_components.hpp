#pragma once
// make_entry<Sys>(): the registry entry of one system struct, with every
// component instantiated for it. Included by system_registry.cpp only.
#include <memory>
#include <stdexcept>
#include <string>

#include "hocbf/control/clf_qp_controller.hpp"
#include "hocbf/control/go_to_goal_controller.hpp"
#include "hocbf/control/mpc_controller.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/filter/barrier_safety_filter.hpp"
#include "hocbf/filter/filter_types.hpp"
#include "hocbf/filter/system_filter_problem.hpp"
#include "hocbf/filter/validate_filter.hpp"
#include "hocbf/model/system_traits.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace hocbf::systems {

/// The typed system a scenario holds (std::invalid_argument if it is another).
template <class Sys>
const Sys& typed_system(const config::Scenario& s) {
  const auto* m = dynamic_cast<const model::SystemModel<Sys>*>(s.system.get());
  if (m == nullptr) {
    throw std::invalid_argument(std::string("the scenario's system is not ") + Sys::kType);
  }
  return m->typed();
}

template <class Sys>
SystemEntry make_entry(std::string summary) {
  SystemEntry e;
  e.type = Sys::kType;
  e.summary = std::move(summary);
  e.states = Sys::state_info();
  e.inputs = Sys::input_info();
  e.parameters = Sys::parameter_info();
  e.has_go_to_goal = control::kHasGoToGoalLaw<Sys>;
  e.has_speed = model::kHasSpeed<Sys>;

  e.make_model = [](const std::vector<double>& p) -> std::shared_ptr<const model::System> {
    return std::make_shared<const model::SystemModel<Sys>>(p);
  };
  e.make_filter_problem = [](const config::Scenario& s) -> std::unique_ptr<filter::FilterProblem> {
    return std::make_unique<filter::SystemFilterProblem<Sys>>(
        typed_system<Sys>(s), scenario_barriers(s), s.filter, s.input_bounds, s.initial_state);
  };
  e.make_safety_filter = [](const config::Scenario& s) -> std::unique_ptr<filter::SafetyFilter> {
    if (!filter::filter_type_info(s.filter.type).barriers) {
      return std::make_unique<filter::PassThroughFilter>(s.input_bounds);
    }
    return std::make_unique<filter::BarrierSafetyFilterT<Sys>>(
        typed_system<Sys>(s), scenario_barriers(s), s.filter, s.input_bounds, s.initial_state,
        s.simulation.control_period);
  };
  e.make_controller =
      [](const config::Scenario& s) -> std::unique_ptr<control::PerformanceController> {
    const Sys& sys = typed_system<Sys>(s);
    const control::ControllerSettings& c = s.controller;
    switch (c.type) {
      case control::ControllerType::kGoToGoal:
        if constexpr (control::kHasGoToGoalLaw<Sys>) {
          return std::make_unique<control::GoToGoalControllerT<Sys>>(sys, c, s.input_bounds,
                                                                     c.approach_distance);
        } else {
          throw InputError(std::string("controller.type: go_to_goal has no law for model ") +
                           Sys::kType);
        }
      case control::ControllerType::kClfQp:
        if constexpr (model::kHasSpeed<Sys>) {
          return std::make_unique<control::ClfQpControllerT<Sys>>(sys, c, s.input_bounds);
        } else {
          throw InputError(std::string("controller.type: clf_qp needs a speed, and model ") +
                           Sys::kType + " has none");
        }
      case control::ControllerType::kMpc:
        break;
    }
    return std::make_unique<control::MpcControllerT<Sys>>(sys, c, s.input_bounds,
                                                          c.approach_distance);
  };
  e.validate_filter = [](const config::Scenario& s, Diagnostics& d) {
    filter::validate_filter<Sys>(typed_system<Sys>(s), named_barriers(s), s.filter, s.input_bounds,
                                 s.initial_state, d);
  };
  e.relative_degree = [](const config::Scenario& s, int i) {
    const auto barriers = scenario_barriers(s);
    return filter::SystemFilterProblem<Sys>::relative_degree_of(
        typed_system<Sys>(s), barriers.at(static_cast<std::size_t>(i)),
        barrier::ClassK(s.filter.class_k), s.initial_state);
  };
  return e;
}

}  // namespace hocbf::systems
