#include "hocbf/systems/system_registry.hpp"

#include <iterator>
#include <stdexcept>
#include <string>

#include "hocbf/control/controller_types.hpp"
#include "hocbf/control/mpc_algorithm.hpp"
#include "hocbf/model/adaptive_cruise.hpp"
#include "hocbf/model/double_integrator.hpp"
#include "hocbf/model/dubins_car.hpp"
#include "hocbf/model/expression_system_model.hpp"
#include "hocbf/model/unicycle.hpp"
#include "hocbf/systems/expression_entries.hpp"
#include "hocbf/systems/system_components.hpp"

namespace hocbf::systems {

const std::vector<SystemEntry>& system_entries() {
  // The registration lines: one a system.
  static const std::vector<SystemEntry> entries = {
      make_entry<model::Unicycle>("the paper's wheeled robot (eq. 17), x = [x, y, v, theta], "
                                  "u = [a, omega]"),
      make_entry<model::DoubleIntegrator>(
          "a point mass in the plane, x = [x, y, vx, vy], u = [ax, ay]"),
      make_entry<model::DubinsCar>(
          "the constant-speed kinematic unicycle, x = [x, y, theta], u = [omega]"),
      make_entry<model::AdaptiveCruise>(
          "adaptive cruise control (Ames et al. 2014), x = [p, v, z], u = [F]"),
  };
  return entries;
}

const std::vector<SystemEntry>& expression_system_entries() {
  // By capacity, then inputs (find_expression_system).
  static const std::vector<SystemEntry> entries = {
      expression_entry<4, 1>(),  expression_entry<4, 2>(),  expression_entry<4, 3>(),
      expression_entry<4, 4>(),  expression_entry<8, 1>(),  expression_entry<8, 2>(),
      expression_entry<8, 3>(),  expression_entry<8, 4>(),  expression_entry<12, 1>(),
      expression_entry<12, 2>(), expression_entry<12, 3>(), expression_entry<12, 4>(),
  };
  static_assert(kMaxInputDim == 4 && std::size(model::kExpressionStateCapacities) == 3 &&
                    model::kExpressionStateCapacities[0] == 4 &&
                    model::kExpressionStateCapacities[1] == 8 &&
                    model::kExpressionStateCapacities[2] == 12,
                "one expression_entry<NX, NU> per capacity and input count");
  return entries;
}

const SystemEntry* find_system(const std::string& type) {
  for (const auto& e : system_entries()) {
    if (e.type == type) return &e;
  }
  return nullptr;
}

const SystemEntry* find_expression_system(int states, int inputs) {
  const int capacity = model::expression_state_capacity(states);
  if (capacity == 0 || inputs < 1 || inputs > kMaxInputDim) return nullptr;
  std::size_t c = 0;
  while (model::kExpressionStateCapacities[c] != capacity) ++c;
  return &expression_system_entries()[c * kMaxInputDim + static_cast<std::size_t>(inputs - 1)];
}

std::shared_ptr<const model::System> make_expression_system(
    std::shared_ptr<const model::ExpressionSystemDefinition> definition) {
  if (find_expression_system(definition->state_dim(), definition->input_dim()) == nullptr) {
    throw std::invalid_argument("an expression system of " +
                                std::to_string(definition->state_dim()) + " states and " +
                                std::to_string(definition->input_dim()) + " inputs");
  }
  return std::make_shared<const model::ExpressionSystemModel>(std::move(definition));
}

const SystemEntry& entry_for(const config::Scenario& scenario) {
  if (scenario.model == kExpressionSystemType) {
    const model::System& sys = scenario.system_model();
    const SystemEntry* e = find_expression_system(sys.state_dim(), sys.input_dim());
    if (e == nullptr) throw std::invalid_argument("no expression system of these dimensions");
    return *e;
  }
  const SystemEntry* e = find_system(scenario.model);
  if (e == nullptr) throw std::invalid_argument("no registered system '" + scenario.model + "'");
  return *e;
}

std::vector<filter::NamedBarrier> named_barriers(const config::Scenario& s) {
  std::vector<filter::NamedBarrier> out;
  const model::System& sys = s.system_model();
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const auto& o = s.obstacles[i];
    barrier::CircleBarrier circle(o.center, o.radius, sys.position_x(), sys.position_y());
    circle.velocity = o.velocity;
    out.push_back({circle, "obstacles." + std::to_string(i), "obstacle " + std::to_string(i)});
  }
  for (std::size_t i = 0; i < s.barriers.size(); ++i) {
    barrier::AnyBarrier b;
    if (auto error = barrier::make_barrier(s.barriers[i], sys, b)) {
      throw std::invalid_argument("barriers." + std::to_string(i) + "." + error->field + ": " +
                                  error->what);
    }
    out.push_back({b, "barriers." + std::to_string(i),
                   "barrier " + std::to_string(i) + " (" + s.barriers[i].type + ")"});
  }
  return out;
}

std::vector<barrier::AnyBarrier> scenario_barriers(const config::Scenario& s) {
  std::vector<barrier::AnyBarrier> out;
  for (auto& nb : named_barriers(s)) out.push_back(std::move(nb.barrier));
  return out;
}

std::unique_ptr<filter::FilterProblem> make_filter_problem(const config::Scenario& s) {
  return entry_for(s).make_filter_problem(s);
}
std::unique_ptr<filter::SafetyFilter> make_safety_filter(const config::Scenario& s) {
  return entry_for(s).make_safety_filter(s);
}
std::unique_ptr<control::PerformanceController> make_performance_controller(
    const config::Scenario& s) {
  return entry_for(s).make_controller(s);
}
std::unique_ptr<sensing::SensingModel> make_sensing_model(const config::Scenario& s) {
  return sensing::make_sensing_model(s.sensing, scenario_barriers(s));
}
void validate_filter(const config::Scenario& s, Diagnostics& d) {
  entry_for(s).validate_filter(s, d);
}
barrier::RelativeDegree barrier_relative_degree(const config::Scenario& s, int i) {
  return entry_for(s).relative_degree(s, i);
}

void validate_controller(const config::Scenario& s, Diagnostics& d) {
  const SystemEntry& e = entry_for(s);
  control::validate_controller(s.controller, s.system_model(), d);
  const control::ControllerTypeInfo& info = control::controller_type_info(s.controller.type);
  const auto supported = [&](const control::ControllerTypeInfo& t) {
    return (!t.needs_goal_law || e.has_go_to_goal) &&
           (!t.needs_speed || s.system_model().has_speed());
  };
  if (!supported(info)) {
    std::string others;
    for (const auto& t : control::controller_types()) {
      if (supported(t)) others += (others.empty() ? "" : ", ") + std::string(t.name);
    }
    d.error("controller.type",
            std::string(info.name) +
                (info.needs_goal_law ? " needs a go-to-goal law" : " tracks a speed") +
                ", and model " + e.type + " has none",
            "one of " + others);
  }
}

}  // namespace hocbf::systems
