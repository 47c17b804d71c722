#pragma once
// make_entry<Sys>(): the registry entry of one system struct, with every
// component instantiated for it. Included by system_registry.cpp only.
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "hocbf/control/clf_qp_controller.hpp"
#include "hocbf/control/go_to_goal_controller.hpp"
#include "hocbf/control/mpc_controller.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/filter/barrier_safety_filter.hpp"
#include "hocbf/filter/filter_types.hpp"
#include "hocbf/filter/system_filter_problem.hpp"
#include "hocbf/filter/validate_filter.hpp"
#include "hocbf/model/expression_system.hpp"
#include "hocbf/model/expression_system_model.hpp"
#include "hocbf/model/system_traits.hpp"
#include "hocbf/systems/padded_components.hpp"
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

/// Whether Sys is an expression system's padded struct (made from a
/// definition, model/expression_system.hpp) rather than a compiled one.
template <class Sys>
inline constexpr bool kFromDefinition =
    std::is_constructible_v<Sys, std::shared_ptr<const model::ExpressionSystemDefinition>>;

/// The struct the components of the scenario's system are built on: a
/// compiled system's own (by reference), or an expression system's padded
/// struct made from its definition (by value: it shares the definition).
template <class Sys>
decltype(auto) scenario_system(const config::Scenario& s) {
  if constexpr (kFromDefinition<Sys>) {
    const auto* m = dynamic_cast<const model::ExpressionSystemModel*>(s.system.get());
    if (m == nullptr) throw std::invalid_argument("the scenario's system is not an expression");
    return Sys(m->shared_definition());
  } else {
    return typed_system<Sys>(s);
  }
}

/// A state of the scenario as the components of Sys take it (with the
/// padding of an expression system, systems/padded_components.hpp).
template <class Sys>
StateVector component_state(const StateVector& x) {
  if constexpr (kFromDefinition<Sys>) {
    return padded_state(x, Sys::kStateDim);
  } else {
    return x;
  }
}

/// A component of Sys as the simulator uses it: in the scenario's own states.
template <class Sys, class Component>
std::unique_ptr<Component> in_scenario_states(const config::Scenario& s,
                                              std::unique_ptr<Component> c) {
  if constexpr (kFromDefinition<Sys>) {
    const int n = s.system_model().state_dim();
    if (n == Sys::kStateDim) return c;
    if constexpr (std::is_same_v<Component, filter::FilterProblem>) {
      return std::make_unique<PaddedFilterProblem>(std::move(c), n);
    } else if constexpr (std::is_same_v<Component, filter::SafetyFilter>) {
      return std::make_unique<PaddedSafetyFilter>(std::move(c), Sys::kStateDim);
    } else {
      return std::make_unique<PaddedController>(std::move(c), Sys::kStateDim);
    }
  } else {
    (void)s;
    return c;
  }
}

/// The entry of Sys with every component: a compiled system's (with its
/// names and make_model), or the components of the expression systems of
/// one capacity and input count (whose names and model are each scenario's:
/// make_expression_system).
template <class Sys>
SystemEntry make_entry(std::string summary) {
  SystemEntry e;
  e.type = Sys::kType;
  e.summary = std::move(summary);
  e.has_go_to_goal = control::kHasGoToGoalLaw<Sys>;
  if constexpr (!kFromDefinition<Sys>) {
    e.states = Sys::state_info();
    e.inputs = Sys::input_info();
    e.parameters = Sys::parameter_info();
    e.make_model = [](const std::vector<double>& p) -> std::shared_ptr<const model::System> {
      return std::make_shared<const model::SystemModel<Sys>>(p);
    };
  }
  e.make_filter_problem = [](const config::Scenario& s) -> std::unique_ptr<filter::FilterProblem> {
    std::unique_ptr<filter::FilterProblem> p = std::make_unique<filter::SystemFilterProblem<Sys>>(
        scenario_system<Sys>(s), scenario_barriers(s), s.filter, s.input_bounds,
        component_state<Sys>(s.initial_state));
    return in_scenario_states<Sys>(s, std::move(p));
  };
  e.make_safety_filter = [](const config::Scenario& s) -> std::unique_ptr<filter::SafetyFilter> {
    if (!filter::filter_type_info(s.filter.type).barriers) {
      return std::make_unique<filter::PassThroughFilter>(s.input_bounds);
    }
    std::unique_ptr<filter::SafetyFilter> f = std::make_unique<filter::BarrierSafetyFilterT<Sys>>(
        scenario_system<Sys>(s), scenario_barriers(s), s.filter, s.input_bounds,
        component_state<Sys>(s.initial_state), s.simulation.control_period);
    return in_scenario_states<Sys>(s, std::move(f));
  };
  e.make_controller =
      [](const config::Scenario& s) -> std::unique_ptr<control::PerformanceController> {
    decltype(auto) sys = scenario_system<Sys>(s);
    const control::ControllerSettings& c = s.controller;
    std::unique_ptr<control::PerformanceController> out;
    switch (c.type) {
      case control::ControllerType::kGoToGoal:
        if constexpr (control::kHasGoToGoalLaw<Sys>) {
          out = std::make_unique<control::GoToGoalControllerT<Sys>>(sys, c, s.input_bounds,
                                                                    c.approach_distance);
          break;
        } else {
          throw InputError(std::string("controller.type: go_to_goal has no law for model ") +
                           Sys::kType);
        }
      case control::ControllerType::kClfQp:
        if constexpr (model::kHasSpeed<Sys>) {
          out = std::make_unique<control::ClfQpControllerT<Sys>>(sys, c, s.input_bounds);
          break;
        } else {
          throw InputError(std::string("controller.type: clf_qp needs a speed, and model ") +
                           Sys::kType + " has none");
        }
      case control::ControllerType::kMpc:
        out = std::make_unique<control::MpcControllerT<Sys>>(sys, c, s.input_bounds,
                                                             c.approach_distance);
        break;
    }
    return in_scenario_states<Sys>(s, std::move(out));
  };
  e.validate_filter = [](const config::Scenario& s, Diagnostics& d) {
    filter::validate_filter<Sys>(scenario_system<Sys>(s), named_barriers(s), s.filter,
                                 s.input_bounds, component_state<Sys>(s.initial_state), d);
  };
  e.relative_degree = [](const config::Scenario& s, int i) {
    const auto barriers = scenario_barriers(s);
    return filter::SystemFilterProblem<Sys>::relative_degree_of(
        scenario_system<Sys>(s), barriers.at(static_cast<std::size_t>(i)),
        barrier::ClassK(s.filter.class_k), component_state<Sys>(s.initial_state));
  };
  return e;
}

}  // namespace hocbf::systems
