// Fuzz target: the scenario reader with --set overrides, the path every
// command takes (sim::load_scenario without the file system): the input is a
// scenario document, optionally followed by a line "#--set" and then one
// KEY.PATH=VALUE override a line, as `--set` would pass them.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fuzz_check.hpp"
#include "hocbf/config/yaml_document.hpp"
#include "hocbf/sim/scenario_loading.hpp"

namespace {

constexpr const char* kFile = "fuzz.yaml";
const std::vector<std::string> kLocations = {kFile, "--set"};

void split_input(const std::string& input, std::string& document,
                 std::vector<std::string>& overrides) {
  const std::string marker = "#--set\n";
  std::size_t at = input.compare(0, marker.size(), marker) == 0 ? 0 : input.find("\n" + marker);
  if (at == std::string::npos) {
    document = input;
    return;
  }
  if (at != 0) ++at;  // keep the newline that ends the document's last line
  document = input.substr(0, at);
  std::size_t start = at + marker.size();
  while (start < input.size()) {
    const std::size_t end = input.find('\n', start);
    overrides.push_back(input.substr(start, end == std::string::npos ? end : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hocbf;
  std::string document;
  std::vector<std::string> overrides;
  split_input(std::string(reinterpret_cast<const char*>(data), size), document, overrides);

  // Reading the document: a syntax problem is one line.
  std::optional<config::YamlDocument> parsed;
  fuzz::expect_input_errors_only(
      [&] { parsed.emplace(config::YamlDocument::from_string(document, kFile)); },
      [&](const std::string& message) { fuzz::check_message(message, kLocations, 1); });
  if (!parsed) return 0;

  // Overrides and validation: one line a diagnostic.
  config::Diagnostics diagnostics;
  fuzz::expect_input_errors_only(
      [&] {
        for (const auto& o : overrides) parsed->apply_override(o, diagnostics);
        const sim::LoadedScenario loaded = sim::validate_document(*parsed, diagnostics);
        if (!diagnostics.ok()) fuzz::fail("validated although a problem was found", "");
        for (const auto& w : loaded.warnings) fuzz::check_message(w, kLocations, 1);
      },
      [&](const std::string& message) {
        if (diagnostics.ok()) fuzz::fail("an InputError without a diagnostic", message);
        fuzz::check_message(message, kLocations, diagnostics.errors().size());
      });
  return 0;
}
