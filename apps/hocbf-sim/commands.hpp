#pragma once
// One function a subcommand: each registers its options on the CLI11 app and
// returns the action to run once parsing succeeded. Actions throw
// hocbf::InputError (exit 2) or hocbf::RuntimeFailure (exit 1); main maps them.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace hocbf::app {

using Action = std::function<int()>;

void register_run(CLI::App& app, Action& action);
void register_validate(CLI::App& app, Action& action);
void register_filter(CLI::App& app, Action& action);
void register_bound_map(CLI::App& app, Action& action);
void register_sweep(CLI::App& app, Action& action);
void register_merge(CLI::App& app, Action& action);

/// The check of every -o: an empty path is refused (exit 2) rather than read
/// as "not given", which would write the default folder instead.
CLI::Validator non_empty_output();
/// "out/<stem of SCENARIO>": where a command writes when -o is not given.
std::string default_output_dir(const std::string& scenario);
/// Prints the loader's warnings to stderr, one a line.
void print_warnings(const std::vector<std::string>& warnings);

}  // namespace hocbf::app
