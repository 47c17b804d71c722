// hocbf-sim filter SCENARIO --states IN.csv -o OUT.csv: the scenario's safety
// filter alone, row by row, for checking it against other tools.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "hocbf/filter/safety_filter.hpp"
#include "hocbf/io/atomic_output.hpp"
#include "hocbf/io/csv_table.hpp"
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

// <state>_hat for every state, then u_perf_<input> for every input.
std::vector<std::string> input_columns(const model::System& sys) {
  std::vector<std::string> out;
  for (const auto& s : sys.states()) out.push_back(s.name + "_hat");
  for (const auto& u : sys.inputs()) out.push_back("u_perf_" + u.name);
  return out;
}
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
      const model::System& sys = loaded.scenario.system_model();
      const std::vector<std::string> columns = input_columns(sys);
      const io::CsvTable table = io::read_csv(args->states);
      io::require_columns(table, columns, args->states);
      std::vector<int> index;
      for (const auto& c : columns) index.push_back(table.column(c));
      const int n = sys.state_dim(), m = sys.input_dim();

      auto safety_filter = systems::make_safety_filter(loaded.scenario);
      std::string out;
      for (const auto& c : columns) out += c + ",";
      for (const auto& u : sys.inputs()) out += "u_" + u.name + ",";
      out += "feasible\n";
      StateVector x_hat(n);
      InputVector u_perf(m);
      for (const auto& row : table.rows) {
        for (int i = 0; i < n; ++i) x_hat(i) = row[static_cast<std::size_t>(index[i])];
        for (int j = 0; j < m; ++j) u_perf(j) = row[static_cast<std::size_t>(index[n + j])];
        if (!args->sequential) safety_filter->reset();
        const filter::FilterResult& r = safety_filter->filter(x_hat, u_perf);
        for (int i : index) out += io::format_number(row[static_cast<std::size_t>(i)]) + ",";
        for (int j = 0; j < m; ++j) out += io::format_number(r.u(j)) + ",";
        out += r.status == filter::FilterStatus::kSolved ? "1\n" : "0\n";
      }
      io::write_file_atomically(args->output, out);
      return 0;
    };
  });
}

}  // namespace hocbf::app
