// hocbf-sim run SCENARIO [-o DIR] [--set KEY=VALUE]...
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "hocbf/io/atomic_output.hpp"
#include "hocbf/io/run_output.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sim/scenario_loading.hpp"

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
      "run", "One closed-loop run: writes DIR/trajectory.csv and DIR/summary.yaml.");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  cmd->add_option("-o,--output", args->output,
                  "Output directory (created if missing; default out/<scenario name>)");
  cmd->add_option("--set", args->sets,
                  "Override a scenario key, KEY.PATH=VALUE (VALUE read as YAML); repeatable, "
                  "e.g. --set filter.epsilon=1 --set obstacles.0.center=[5,6]")
      ->allow_extra_args(false)
      ->take_all();
  cmd->add_flag("-q,--quiet", args->quiet, "Print nothing on success");
  cmd->callback([args, &action] {
    action = [args] {
      const sim::LoadedScenario loaded = sim::load_scenario(args->scenario, args->sets);
      print_warnings(loaded.warnings);
      sim::ClosedLoop loop(loaded.scenario);
      const sim::RunResult result = loop.run();
      const std::string dir =
          args->output.empty() ? default_output_dir(args->scenario) : args->output;
      io::AtomicOutput out(dir);
      out.add("trajectory.csv", io::trajectory_csv(result, loaded.scenario.system_model()));
      out.add("summary.yaml", io::summary_yaml(result.summary, loaded.scenario));
      out.commit();
      if (!args->quiet) {
        const auto& s = result.summary;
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
