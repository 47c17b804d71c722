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
      "Evaluate the scenario's safety filter at given estimates, row by row. IN.csv has the "
      "columns x_hat,y_hat,v_hat,theta_hat,u_perf_a,u_perf_omega; OUT.csv repeats them and adds "
      "u_a,u_omega,feasible.");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  cmd->add_option("--states", args->states, "Input CSV of estimates and performance inputs")
      ->required();
  cmd->add_option("-o,--output", args->output, "Output CSV file")->required();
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
      const std::vector<io::FilterStateRow> rows = io::read_filter_states(args->states);
      auto safety_filter = filter::make_safety_filter(loaded.scenario);
      std::string out;
      for (const auto& c : io::filter_state_columns()) out += c + ",";
      out += "u_a,u_omega,feasible\n";
      for (const auto& row : rows) {
        if (!args->sequential) safety_filter->reset();
        const filter::FilterResult& r = safety_filter->filter(row.x_hat, row.u_perf);
        for (int i = 0; i < 4; ++i) out += io::format_number(row.x_hat(i)) + ",";
        for (int i = 0; i < 2; ++i) out += io::format_number(row.u_perf(i)) + ",";
        out += io::format_number(r.u(0)) + "," + io::format_number(r.u(1)) + "," +
               (r.status == filter::FilterStatus::kSolved ? "1" : "0") + "\n";
      }
      io::write_file_atomically(args->output, out);
      return 0;
    };
  });
}

}  // namespace hocbf::app
