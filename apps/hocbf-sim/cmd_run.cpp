// hocbf-sim run SCENARIO [-o DIR] [--set KEY=VALUE]...
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "hocbf/interrupt.hpp"
#include "hocbf/io/output_folder.hpp"
#include "hocbf/io/run_output.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sim/scenario_loading.hpp"
#include "stop_on_signals.hpp"

namespace hocbf::app {
namespace {
struct RunArgs {
  std::string scenario;
  std::string output;
  std::vector<std::string> sets;
  bool quiet = false;
};
}  // namespace

void register_run(CLI::App& app, Action& action) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "One closed-loop run of the scenario's model (any model.type): writes DIR/trajectory.csv "
      "(columns t, the model's states, <state>_hat, u_perf_<input>, u_<input>, h, h_hat, "
      "feasible, mpc_fallback; row by row as the run goes, into a hidden "
      "staging folder beside DIR) and DIR/summary.yaml; DIR is replaced as a unit when the run "
      "is done. SIGINT / SIGTERM abandon the run (exit 130 / 143), writing nothing.");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  cmd->add_option("-o,--output", args->output,
                  "Output directory (created if missing; default out/<scenario name>); another "
                  "hocbf-sim writing it at the same time is refused")
      ->check(non_empty_output());
  cmd->add_option("--set", args->sets,
                  "Override a scenario key, KEY.PATH=VALUE (VALUE read as YAML); repeatable, "
                  "e.g. --set filter.epsilon=1 --set obstacles.0.center=[5,6]")
      ->allow_extra_args(false)
      ->take_all();
  cmd->add_flag("-q,--quiet", args->quiet, "Print nothing on success");
  cmd->callback([args, &action] {
    action = [args] {
      const StopOnSignals stop_on_signals;
      const sim::LoadedScenario loaded = sim::load_scenario(args->scenario, args->sets);
      print_warnings(loaded.warnings);
      const std::string dir =
          args->output.empty() ? default_output_dir(args->scenario) : args->output;
      io::OutputFolder out(dir, {"trajectory.csv", "summary.yaml"});
      sim::ClosedLoop loop(loaded.scenario);
      io::OutputFile trajectory = out.create("trajectory.csv");
      io::TrajectoryWriter writer(trajectory, loaded.scenario.system_model(),
                                  io::trajectory_columns(loaded.scenario));
      sim::RunSummary s;
      try {
        s = loop.run(writer);
      } catch (const Interrupted& e) {
        throw Interrupted(std::string(e.what()) + "; nothing written");
      }
      trajectory.close();
      out.write("summary.yaml", io::summary_yaml(s, loaded.scenario));
      if (stop_requested()) {
        throw Interrupted("run abandoned after its last step, before " + dir +
                          " was replaced; nothing written");
      }
      out.commit();
      if (!args->quiet) {
        std::cout << "wrote " << dir << "/trajectory.csv and " << dir << "/summary.yaml ("
                  << s.steps << " steps, min_distance " << s.min_distance << " m, "
                  << (s.collided ? "COLLIDED" : "no collision") << ", " << s.infeasible_steps
                  << " infeasible steps)\n";
      }
      return 0;
    };
  });
}

}  // namespace hocbf::app
