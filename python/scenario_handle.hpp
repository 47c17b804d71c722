#pragma once
// hocbf.Scenario's C++ side, shared by the bindings that take a scenario.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "constructed_only.hpp"
#include "hocbf/sim/scenario_loading.hpp"

namespace hocbf::python {

/// A validated scenario (hocbf.Scenario): what load_scenario returned, with
/// the file and overrides it came from. Immutable, so one object may feed a
/// run, a filter and a bound map at the same time.
struct ScenarioHandle {
  /// The file, or the name that stands for it (Scenario.from_yaml's name,
  /// "<dict>" for Scenario.from_dict).
  std::string file;
  /// The YAML text it was read from, for from_yaml and from_dict (none for a file).
  std::optional<std::string> text;
  std::vector<std::string> overrides;  ///< KEY=VALUE, as --set takes them
  sim::LoadedScenario loaded;
};
using Scenario = std::shared_ptr<const ScenarioHandle>;

}  // namespace hocbf::python

// Scenario.__new__(Scenario) is no scenario: TypeError wherever it is used.
HOCBF_PYTHON_CONSTRUCTED_ONLY_SHARED(
    hocbf::python::ScenarioHandle,
    "hocbf.load_scenario(path, overrides), hocbf.Scenario.from_dict or from_yaml");
