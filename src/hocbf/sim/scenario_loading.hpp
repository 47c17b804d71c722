#pragma once
// From a scenario file and --set overrides to a fully validated Scenario:
// the strict reader, then the checks that need the math (filter
// applicability, safe start, controller algorithm). Every command that takes
// a scenario goes through here, so every command validates the same way.
#include <string>
#include <vector>

#include "hocbf/config/diagnostics.hpp"
#include "hocbf/config/scenario.hpp"
#include "hocbf/config/yaml_document.hpp"

namespace hocbf::sim {

struct LoadedScenario {
  config::Scenario scenario;
  std::vector<std::string> warnings;  ///< formatted, one a line
};

/// Validates DOCUMENT (overrides already applied; DIAGNOSTICS may already hold
/// their problems). Throws InputError whose message holds one formatted line
/// per problem.
LoadedScenario validate_document(config::YamlDocument& document, config::Diagnostics& diagnostics);

/// Reads FILE, applies OVERRIDES ("key.path=value"), validates.
LoadedScenario load_scenario(const std::string& file, const std::vector<std::string>& overrides);

/// The same for TEXT, a scenario's YAML held in memory (the Python module's
/// Scenario.from_yaml and from_dict), read as if it were the file NAME: NAME
/// stands for the file in every message ("NAME:LINE:COL: KEY.PATH: ...") and
/// in Scenario::source.
LoadedScenario load_scenario_text(const std::string& text, const std::string& name,
                                  const std::vector<std::string>& overrides);

}  // namespace hocbf::sim
