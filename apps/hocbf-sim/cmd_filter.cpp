// hocbf-sim filter SCENARIO --states IN.csv -o OUT.csv: the scenario's safety
// filter alone, row by row, for checking it against other tools.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "hocbf/filter/safety_filter.hpp"
#include "hocbf/io/atomic_output.hpp"
#include "hocbf/io/filter_states.hpp"
#include "hocbf/io/number_format.hpp"
#include "hocbf/sim/scenario_loading.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace hocbf::app {
namespace {
struct FilterArgs {
  std::string scenario;
  std::string states;
  std::string output;
  std::vector<std::string> sets;
  bool sequential = false;
};
}  // namespace

void register_filter(CLI::App& app, Action& action) {
  auto args = std::make_shared<FilterArgs>();
  CLI::App* cmd = app.add_subcommand(
      "filter",
      "Evaluate the scenario's safety filter at given estimates, row by row. IN.csv has a column "
      "<state>_hat for every state and u_perf_<input> for every input of the scenario's model "
      "(unicycle: x_hat,y_hat,v_hat,theta_hat,u_perf_a,u_perf_omega); OUT.csv repeats them and "
      "adds u_<input> for every input and feasible.");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  cmd->add_option("--states", args->states, "Input CSV of estimates and performance inputs")
      ->required();
  cmd->add_option("-o,--output", args->output, "Output CSV file")
      ->check(non_empty_output())
      ->required();
  cmd->add_option("--set", args->sets, "Override a scenario key, KEY.PATH=VALUE (repeatable)")
      ->allow_extra_args(false)
      ->take_all();
  cmd->add_flag("--warm-start", args->sequential,
                "Warm-start each row from the previous row's solution, as in a run (default: "
                "every row solved cold, so rows are independent)");
  cmd->callback([args, &action] {
    action = [args] {
      const sim::LoadedScenario loaded = sim::load_scenario(args->scenario, args->sets);
      print_warnings(loaded.warnings);
      if (!loaded.scenario.moving_barrier_key.empty()) {
        // The states file has no time column: a moving obstacle's h(x, t)
        // cannot be evaluated from it.
        throw InputError(loaded.scenario.moving_barrier_location + ": " +
                         loaded.scenario.moving_barrier_key +
                         ": the filter command reads states without a time, and this barrier "
                         "depends on time (for filter: obstacles without velocity, h without t)");
      }
      const model::System& sys = loaded.scenario.system_model();
      io::FilterStateNames names;
      for (const auto& s : sys.states()) names.states.push_back(s.name);
      for (const auto& u : sys.inputs()) names.inputs.push_back(u.name);
      const std::vector<io::FilterStateRow> rows = io::read_filter_states(args->states, names);
      const int m = sys.input_dim();

      auto safety_filter = systems::make_safety_filter(loaded.scenario);
      std::string out;
      for (const auto& c : io::filter_state_columns(names)) out += c + ",";
      for (const auto& u : names.inputs) out += "u_" + u + ",";
      out += "feasible\n";
      for (const auto& row : rows) {
        if (!args->sequential) safety_filter->reset();
        const filter::FilterResult& r = safety_filter->filter(row.x_hat, row.u_perf);
        for (int i = 0; i < row.x_hat.size(); ++i) out += io::format_number(row.x_hat(i)) + ",";
        for (int j = 0; j < m; ++j) out += io::format_number(row.u_perf(j)) + ",";
        for (int j = 0; j < m; ++j) out += io::format_number(r.u(j)) + ",";
        out += r.status == filter::FilterStatus::kSolved ? "1\n" : "0\n";
      }
      io::write_file_atomically(args->output, out);
      return 0;
    };
  });
}

}  // namespace hocbf::app
