// hocbf-sim validate SCENARIO [--set KEY=VALUE]...: prints nothing but problems.
#include <memory>

#include "commands.hpp"
#include "hocbf/sim/scenario_loading.hpp"

namespace hocbf::app {
namespace {
struct ValidateArgs {
  std::string scenario;
  std::vector<std::string> sets;
};
}  // namespace

void register_validate(CLI::App& app, Action& action) {
  auto args = std::make_shared<ValidateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "validate", "Check a scenario and exit: prints nothing but problems (exit 2 if any).");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  cmd->add_option("--set", args->sets, "Override a scenario key, KEY.PATH=VALUE (repeatable)")
      ->allow_extra_args(false)
      ->take_all();
  cmd->callback([args, &action] {
    action = [args] {
      print_warnings(sim::load_scenario(args->scenario, args->sets).warnings);
      return 0;
    };
  });
}

}  // namespace hocbf::app
