#pragma once
// The one strict reader from YAML to config::Scenario. Unknown keys, wrong
// types, NaN/inf and values outside their domain are errors naming the key
// path; only the structural checks live here (the filter's math-dependent
// checks are filter::validate_filter, run by load_scenario in scenario_loading.hpp).
#include "hocbf/config/diagnostics.hpp"
#include "hocbf/config/scenario.hpp"
#include "hocbf/config/yaml_document.hpp"

namespace hocbf::config {

/// Reads DOCUMENT into a Scenario with defaults for absent keys. Problems go
/// to DIAGNOSTICS; the returned scenario is meaningful only when it stays ok().
Scenario read_scenario(YamlDocument& document, Diagnostics& diagnostics);

/// Scenario key names of the enums, as they appear in files and outputs.
const char* to_string(FilterType type);
const char* to_string(SensingErrorType type);
const char* to_string(ControllerType type);

}  // namespace hocbf::config
