#pragma once
// The typed filter and filter problem of the paper's unicycle, built from a
// scenario, for tests that look inside them.
#include <memory>

#include "hocbf/config/scenario.hpp"
#include "hocbf/filter/barrier_safety_filter.hpp"
#include "hocbf/filter/system_filter_problem.hpp"
#include "hocbf/model/unicycle.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace hocbf::testing {

using UnicycleFilter = filter::BarrierSafetyFilterT<model::Unicycle>;
using UnicycleProblem = filter::SystemFilterProblem<model::Unicycle>;

inline std::unique_ptr<UnicycleFilter> unicycle_filter(const config::Scenario& s) {
  return std::make_unique<UnicycleFilter>(model::Unicycle{}, systems::scenario_barriers(s),
                                          s.filter, s.input_bounds, s.initial_state,
                                          s.simulation.control_period);
}

inline std::unique_ptr<UnicycleProblem> unicycle_problem(const config::Scenario& s) {
  return std::make_unique<UnicycleProblem>(model::Unicycle{}, systems::scenario_barriers(s),
                                           s.filter, s.input_bounds, s.initial_state);
}

}  // namespace hocbf::testing
