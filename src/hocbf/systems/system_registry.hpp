#pragma once
// The registry of systems: a model.type names an entry, and the entry builds
// every component of a scenario for that system (the components are
// templated on the system struct and instantiated here, once per system).
// Adding a system: write its struct (model/system.hpp describes it) and add
// one line to system_registry.cpp. docs/extending.md walks through it.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hocbf/barrier/barrier_kinds.hpp"
#include "hocbf/barrier/derivative_chain.hpp"
#include "hocbf/config/scenario.hpp"
#include "hocbf/control/performance_controller.hpp"
#include "hocbf/diagnostics.hpp"
#include "hocbf/filter/filter_problem.hpp"
#include "hocbf/filter/named_barrier.hpp"
#include "hocbf/filter/safety_filter.hpp"
#include "hocbf/model/expression_system.hpp"
#include "hocbf/model/system.hpp"
#include "hocbf/sensing/sensing_model.hpp"

namespace hocbf::systems {

struct SystemEntry {
  std::string type;     ///< model.type
  std::string summary;  ///< one line for --help and the README
  std::vector<model::VariableInfo> states, inputs;
  std::vector<model::ParameterInfo> parameters;
  /// Whether the system has a go-to-goal law (controller go_to_goal). Whether
  /// it has a speed (clf_qp) the built model says (model::System::has_speed).
  bool has_go_to_goal = false;

  /// A compiled system from its parameters (null for the expression systems:
  /// make_expression_system).
  std::function<std::shared_ptr<const model::System>(const std::vector<double>& parameters)>
      make_model;
  std::function<std::unique_ptr<filter::FilterProblem>(const config::Scenario&)>
      make_filter_problem;
  std::function<std::unique_ptr<filter::SafetyFilter>(const config::Scenario&)> make_safety_filter;
  std::function<std::unique_ptr<control::PerformanceController>(const config::Scenario&)>
      make_controller;
  /// The filter checks that need the math (filter/validate_filter.hpp).
  std::function<void(const config::Scenario&, Diagnostics&)> validate_filter;
  /// The relative degree of the scenario's barrier i (degree 0 when none is found).
  std::function<barrier::RelativeDegree(const config::Scenario&, int)> relative_degree;
};

/// Every registered compiled system, in registration order.
const std::vector<SystemEntry>& system_entries();
/// The compiled system's entry for TYPE, or null.
const SystemEntry* find_system(const std::string& type);
/// The model.type of expression systems (model/expression_system.hpp).
inline constexpr const char* kExpressionSystemType = model::kExpressionType;
/// The entry whose components run an expression system of STATES states
/// and INPUTS inputs (null outside 1..kMaxStateDim, 1..kMaxInputDim).
const SystemEntry* find_expression_system(int states, int inputs);
/// An expression system built from its definition.
std::shared_ptr<const model::System> make_expression_system(
    std::shared_ptr<const model::ExpressionSystemDefinition> definition);
/// The entry of the scenario's model.type (std::invalid_argument if none).
const SystemEntry& entry_for(const config::Scenario& scenario);

/// The scenario's barriers, built for its system: the obstacles (circles)
/// first, then `barriers` in order. Every spec must be valid for the system
/// (the reader checks that); std::invalid_argument otherwise.
std::vector<barrier::AnyBarrier> scenario_barriers(const config::Scenario& scenario);
/// The same with their key paths and labels, for messages.
std::vector<filter::NamedBarrier> named_barriers(const config::Scenario& scenario);

/// Components of a scenario, by its system.
std::unique_ptr<filter::FilterProblem> make_filter_problem(const config::Scenario& scenario);
std::unique_ptr<filter::SafetyFilter> make_safety_filter(const config::Scenario& scenario);
std::unique_ptr<control::PerformanceController> make_performance_controller(
    const config::Scenario& scenario);

std::unique_ptr<sensing::SensingModel> make_sensing_model(const config::Scenario& scenario);

/// The filter checks that need the math, and the controller checks.
void validate_filter(const config::Scenario& scenario, Diagnostics& diagnostics);
void validate_controller(const config::Scenario& scenario, Diagnostics& diagnostics);

/// The relative degree of the scenario's barrier i with its system.
barrier::RelativeDegree barrier_relative_degree(const config::Scenario& scenario, int barrier);

}  // namespace hocbf::systems
