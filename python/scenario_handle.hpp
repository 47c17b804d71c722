#pragma once
// hocbf.Scenario's C++ side, shared by the bindings that take a scenario.
#include <memory>
#include <string>
#include <vector>

#include "constructed_only.hpp"
#include "hocbf/sim/scenario_loading.hpp"

namespace hocbf::python {

/// A validated scenario (hocbf.Scenario): what load_scenario returned, with
/// the file and overrides it came from. Immutable, so one object may feed a
/// run, a filter and a bound map at the same time.
struct ScenarioHandle {
  std::string file;
  std::vector<std::string> overrides;  ///< KEY=VALUE, as --set takes them
  sim::LoadedScenario loaded;
};
using Scenario = std::shared_ptr<const ScenarioHandle>;

}  // namespace hocbf::python

// Scenario.__new__(Scenario) is no scenario: TypeError wherever it is used.
HOCBF_PYTHON_CONSTRUCTED_ONLY_SHARED(hocbf::python::ScenarioHandle,
                                     "hocbf.load_scenario(path, overrides)");
