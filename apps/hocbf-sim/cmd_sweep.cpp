// hocbf-sim sweep SWEEP.yaml [-o DIR] [-j N] [--shard I/N]
// hocbf-sim merge DIR... -o DIR
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "commands.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/io/atomic_output.hpp"
#include "hocbf/io/run_output.hpp"
#include "hocbf/printable_text.hpp"
#include "hocbf/sweep/sweep_plan.hpp"
#include "hocbf/sweep/sweep_runner.hpp"
#include "hocbf/sweep/sweep_table.hpp"
#include "progress.hpp"

namespace hocbf::app {
namespace {
struct SweepArgs {
  std::string sweep;
  std::string output;
  int threads = 0;
  std::string shard;
  bool quiet = false;
};

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string output;
};

// "I/N" with 0 <= I < N.
void parse_shard(const std::string& text, int& shard, int& shards) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    std::size_t used = 0;
    shard = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("");
    shards = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw InputError("--shard: '" + printable(text) +
                     "' is not I/N (e.g. 0/4: the first of 4 slices)");
  }
  if (shards < 1 || shard < 0 || shard >= shards) {
    throw InputError("--shard: '" + printable(text) + "' out of range (I/N with 0 <= I < N)");
  }
}

char run_dir_name[32];
const char* run_dir(int index) {
  std::snprintf(run_dir_name, sizeof run_dir_name, "runs/run-%06d/", index);
  return run_dir_name;
}
}  // namespace

void register_sweep(CLI::App& app, Action& action) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Many runs: the cartesian product of a sweep file's grid, times its seeds. Writes "
      "DIR/sweep.csv (one row a run, in run order whatever -j or --shard) and DIR/shard.yaml. "
      "Every run is validated before any starts. Exits 1 if a run failed (its row holds the "
      "error).");
  cmd->add_option("sweep", args->sweep,
                  "Sweep YAML file (base, grid, set, seeds, seed, keep_trajectories)")
      ->required();
  cmd->add_option("-o,--output", args->output, "Output directory (default out/<sweep name>)");
  cmd->add_option("-j,--jobs", args->threads, "Threads (default: the number of cores)")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--shard", args->shard,
                  "Run only slice I of N (0 <= I < N, contiguous slices), for job arrays; "
                  "combine the shard directories with `hocbf-sim merge`");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress or summary on stderr/stdout");
  cmd->callback([args, &action] {
    action = [args] {
      int shard = 0, shards = 1;
      if (!args->shard.empty()) parse_shard(args->shard, shard, shards);
      const sweep::SweepFile file = sweep::read_sweep_file(args->sweep);
      const sweep::SweepPlan plan = sweep::plan_sweep(file);
      const auto [begin, end] =
          sweep::shard_range(static_cast<int>(plan.runs.size()), shard, shards);
      int threads =
          args->threads > 0 ? args->threads : static_cast<int>(std::thread::hardware_concurrency());
      if (threads < 1) threads = 1;

      const auto start = std::chrono::steady_clock::now();
      Progress progress("sweep", end - begin);
      const auto outcomes = sweep::run_sweep(
          plan, begin, end, threads,
          args->quiet ? sweep::ProgressCallback{}
                      : sweep::ProgressCallback([&](int done, int) { progress.update(done); }));
      if (!args->quiet) progress.finish();
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

      const std::string dir = args->output.empty() ? default_output_dir(args->sweep) : args->output;
      io::AtomicOutput out(dir);
      std::string csv = sweep::sweep_header(file) + "\n";
      int failed = 0;
      for (const auto& o : outcomes) {
        csv += sweep::sweep_row(plan, o);
        if (!o.ok) ++failed;
        if (o.ok && file.keep_trajectories) {
          out.add(std::string(run_dir(o.index)) + "trajectory.csv", o.trajectory_csv);
          out.add(
              std::string(run_dir(o.index)) + "summary.yaml",
              io::summary_yaml(o.summary, plan.runs[static_cast<std::size_t>(o.index)].scenario));
        }
      }
      out.add("sweep.csv", csv);
      out.add("shard.yaml", sweep::shard_manifest(plan, shard, shards, begin, end));
      out.commit();
      if (!args->quiet) {
        std::cout << "wrote " << dir << "/sweep.csv (" << outcomes.size() << " runs";
        if (shards > 1) std::cout << ", shard " << shard << "/" << shards;
        std::cout << ", " << threads << " threads, " << wall << " s, "
                  << (wall > 0 ? outcomes.size() / wall : 0.0) << " runs/s)\n";
      }
      if (failed > 0) {
        std::cerr << "hocbf-sim: failure: " << failed << " of " << outcomes.size()
                  << " runs failed (their rows in sweep.csv hold the error)\n";
        return 1;
      }
      return 0;
    };
  });
}

void register_merge(CLI::App& app, Action& action) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "Combine the shard directories of one sweep into the sweep.csv the whole sweep gives.");
  cmd->add_option("dirs", args->dirs, "Shard output directories (each with sweep.csv, shard.yaml)")
      ->required();
  cmd->add_option("-o,--output", args->output, "Output directory")->required();
  cmd->callback([args, &action] {
    action = [args] {
      const std::string merged = sweep::merge_shards(args->dirs);
      io::AtomicOutput out(args->output);
      out.add("sweep.csv", merged);
      out.commit();
      return 0;
    };
  });
}

}  // namespace hocbf::app
