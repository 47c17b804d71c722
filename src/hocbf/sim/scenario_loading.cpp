#include "hocbf/sim/scenario_loading.hpp"

#include "hocbf/config/scenario_reader.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace hocbf::sim {

LoadedScenario validate_document(config::YamlDocument& document, config::Diagnostics& diagnostics) {
  LoadedScenario loaded;
  loaded.scenario = config::read_scenario(document, diagnostics);
  // The math-dependent checks only make sense on a structurally valid scenario.
  if (diagnostics.ok()) {
    systems::validate_controller(loaded.scenario, diagnostics);
    systems::validate_filter(loaded.scenario, diagnostics);
  }
  if (!diagnostics.ok()) throw InputError(config::format_errors(document, diagnostics));
  for (const auto& w : diagnostics.warnings()) loaded.warnings.push_back(document.format(w));
  return loaded;
}

namespace {

LoadedScenario apply_and_validate(config::YamlDocument document,
                                  const std::vector<std::string>& overrides) {
  config::Diagnostics diagnostics;
  for (const auto& o : overrides) document.apply_override(o, diagnostics);
  return validate_document(document, diagnostics);
}

}  // namespace

LoadedScenario load_scenario(const std::string& file, const std::vector<std::string>& overrides) {
  return apply_and_validate(config::YamlDocument::from_file(file), overrides);
}

LoadedScenario load_scenario_text(const std::string& text, const std::string& name,
                                  const std::vector<std::string>& overrides) {
  return apply_and_validate(config::YamlDocument::from_string(text, name), overrides);
}

}  // namespace hocbf::sim
