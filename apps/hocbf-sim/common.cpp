#include <filesystem>
#include <iostream>

#include "commands.hpp"

namespace hocbf::app {

CLI::Validator non_empty_output() {
  return CLI::Validator(
      [](const std::string& path) {
        return path.empty() ? std::string("an empty path (a folder or file name)") : std::string();
      },
      "", "non-empty");
}

std::string default_output_dir(const std::string& scenario) {
  return (std::filesystem::path("out") / std::filesystem::path(scenario).stem()).string();
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "warning: " << w << '\n';
}

}  // namespace hocbf::app
