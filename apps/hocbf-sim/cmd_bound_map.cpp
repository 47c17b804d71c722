// hocbf-sim bound-map SCENARIO [-o DIR] [--set ...] [-j N]: the error-bound
// map over the scenario's bound_map grid (Figs. 4 and 5 of the paper).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "hocbf/analysis/bound_map.hpp"
#include "hocbf/interrupt.hpp"
#include "hocbf/io/output_folder.hpp"
#include "hocbf/sim/scenario_loading.hpp"
#include "hocbf/worker_threads.hpp"
#include "stop_on_signals.hpp"

namespace hocbf::app {
namespace {
struct BoundMapArgs {
  std::string scenario;
  std::string output;
  std::vector<std::string> sets;
  int threads = 0;
  bool quiet = false;
};
}  // namespace

void register_bound_map(CLI::App& app, Action& action) {
  auto args = std::make_shared<BoundMapArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bound-map",
      "Error-bound map over the scenario's bound_map grid (two state components of the model "
      "as axes, the others held): DIR/bound_map.csv with the two axes' state names, then "
      "eps_prop2,eps_feasible (unicycle: x,y,eps_prop2,eps_feasible; Proposition 2 as the paper "
      "states it, and the exact largest eps for which the filter problem has a solution in the "
      "input box; both empty where a barrier is negative) and DIR/bound_map.yaml (setting and "
      "statistics), replaced as a unit when the map is done. SIGINT / SIGTERM abandon the map "
      "(exit 130 / 143), writing nothing.");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  cmd->add_option("-o,--output", args->output, "Output directory (default out/<scenario name>)")
      ->check(non_empty_output());
  cmd->add_option("--set", args->sets, "Override a scenario key, KEY.PATH=VALUE (repeatable)")
      ->allow_extra_args(false)
      ->take_all();
  cmd->add_option("-j,--jobs", args->threads, "Threads (default: the number of cores)")
      ->check(CLI::Range(1, kMaxWorkerThreads));
  cmd->add_flag("-q,--quiet", args->quiet, "Print nothing on success");
  cmd->callback([args, &action] {
    action = [args] {
      const StopOnSignals stop_on_signals;
      const sim::LoadedScenario loaded = sim::load_scenario(args->scenario, args->sets);
      print_warnings(loaded.warnings);
      if (!loaded.scenario.bound_map.configured) {
        throw InputError(args->scenario + ":1:1: bound_map: model " + loaded.scenario.model +
                         " has no default axes (two state keys with [min, max, count], the "
                         "others held at a number)");
      }
      int threads = args->threads > 0 ? args->threads : default_worker_threads();
      const std::string dir =
          args->output.empty() ? default_output_dir(args->scenario) : args->output;
      io::OutputFolder out(dir, {"bound_map.csv", "bound_map.yaml"});
      analysis::BoundMap map;
      try {
        map = analysis::compute_bound_map(loaded.scenario, std::max(1, threads));
      } catch (const Interrupted& e) {
        throw Interrupted(std::string(e.what()) + "; nothing written");
      }
      out.write("bound_map.csv", analysis::bound_map_csv(map, loaded.scenario));
      out.write("bound_map.yaml", analysis::bound_map_yaml(map, loaded.scenario));
      if (stop_requested()) {
        throw Interrupted("bound-map abandoned after its last cell, before " + dir +
                          " was replaced; nothing written");
      }
      out.commit();
      if (!args->quiet) {
        std::cout << "wrote " << dir << "/bound_map.csv and " << dir << "/bound_map.yaml ("
                  << map.cells.size() << " cells in " << map.wall_s << " s)\n";
      }
      return 0;
    };
  });
}

}  // namespace hocbf::app
