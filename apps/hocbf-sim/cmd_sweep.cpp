// hocbf-sim sweep SWEEP.yaml [-o DIR] [-j N] [--shard I/N] [--resume]
// hocbf-sim merge DIR... -o DIR
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <system_error>

#include "commands.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/interrupt.hpp"
#include "hocbf/io/output_folder.hpp"
#include "hocbf/io/run_output.hpp"
#include "hocbf/printable_text.hpp"
#include "hocbf/sweep/sweep_journal.hpp"
#include "hocbf/sweep/sweep_plan.hpp"
#include "hocbf/sweep/sweep_runner.hpp"
#include "hocbf/sweep/sweep_table.hpp"
#include "hocbf/worker_threads.hpp"
#include "progress.hpp"
#include "stop_on_signals.hpp"

namespace hocbf::app {
namespace {
struct SweepArgs {
  std::string sweep;
  std::string output;
  int threads = 0;
  std::string shard;
  bool resume = false;
  bool quiet = false;
};

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string output;
};

// The names a sweep (or a merge) writes in its output folder.
const std::vector<std::string> kSweepOutputs = {"sweep.csv", "shard.yaml", "runs", "sweep.partial"};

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
    throw InputError("--shard: '" + printable(shortened(text)) +
                     "' is not I/N (e.g. 0/4: the first of 4 slices)");
  }
  if (shards < 1 || shard < 0 || shard >= shards) {
    throw InputError("--shard: '" + printable(shortened(text)) +
                     "' out of range (I/N with 0 <= I < N)");
  }
}

// A kept run's files while it runs: trajectory.csv streamed into a fresh
// hidden folder of the journal, summary.yaml when it is done. The folder is
// removed unless released to the journal.
class KeptRun : public sim::StepSink {
 public:
  KeptRun(std::string folder, const config::Scenario& scenario)
      : folder_(std::move(folder)),
        trajectory_(io::OutputFile::create(folder_ + "/trajectory.csv")),
        writer_(trajectory_, scenario.system_model(), io::trajectory_columns(scenario)) {}
  ~KeptRun() override {
    if (!folder_.empty()) {
      std::error_code ignored;
      std::filesystem::remove_all(folder_, ignored);
    }
  }
  void begin(int steps) override { writer_.begin(steps); }
  void on_step(const sim::StepRecord& row) override { writer_.on_step(row); }

  /// Completes the files (on disk) and hands the folder over.
  std::string finish(const std::string& summary) {
    trajectory_.sync();
    trajectory_.close();
    io::OutputFile file = io::OutputFile::create(folder_ + "/summary.yaml");
    file.write(summary);
    file.sync();
    file.close();
    return std::exchange(folder_, std::string());
  }

 private:
  std::string folder_;
  io::OutputFile trajectory_;
  io::TrajectoryWriter writer_;
};

// Each finished run goes to the journal at once (its row, and its files when
// the sweep keeps trajectories); the runs the journal has are skipped.
class JournalObserver : public sweep::RunObserver {
 public:
  JournalObserver(sweep::SweepJournal& journal, bool keep, Progress* progress)
      : journal_(journal), keep_(keep), progress_(progress) {}

  bool pending(int index) const override { return !journal_.finished(index); }

  std::unique_ptr<sim::StepSink> open(const sweep::PlannedRun& run) override {
    if (!keep_) return nullptr;
    return std::make_unique<KeptRun>(journal_.make_run_folder(run.index), run.scenario);
  }

  void finished(const sweep::PlannedRun& run, const sweep::RunOutcome& outcome,
                std::unique_ptr<sim::StepSink> sink) override {
    std::string folder;
    // A failed run keeps no files (its sink's destructor removes them).
    if (sink && outcome.ok) {
      folder = static_cast<KeptRun&>(*sink).finish(io::summary_yaml(outcome.summary, run.scenario));
    }
    journal_.record(run.index, sweep::sweep_row(run, outcome), !outcome.ok, folder);
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    if (progress_) progress_->update(done_);
  }

 private:
  sweep::SweepJournal& journal_;
  bool keep_;
  Progress* progress_;
  std::mutex mutex_;
  long done_ = 0;
};
}  // namespace

void register_sweep(CLI::App& app, Action& action) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Many runs: the cartesian product of a sweep file's grid, times its seeds. Writes "
      "DIR/sweep.csv (one row a run, in run order whatever -j or --shard) and DIR/shard.yaml "
      "(and DIR/runs/ with keep_trajectories), replaced as a unit when the sweep is done. Every "
      "grid point is validated before any run starts. Finished runs are recorded in "
      "DIR/sweep.partial/ as they finish: after SIGINT / SIGTERM (exit 130 / 143), a failure "
      "or a kill, --resume reruns only the missing runs. Exits 1 if a run failed (its row holds "
      "the error).");
  cmd->add_option("sweep", args->sweep,
                  "Sweep YAML file (base, grid, set, seeds, seed, keep_trajectories)")
      ->required();
  cmd->add_option("-o,--output", args->output,
                  "Output directory (default out/<sweep name>); another hocbf-sim writing it at "
                  "the same time is refused")
      ->check(non_empty_output());
  cmd->add_option("-j,--jobs", args->threads, "Threads (default: the number of cores)")
      ->check(CLI::Range(1, kMaxWorkerThreads));
  cmd->add_option("--shard", args->shard,
                  "Run only slice I of N (0 <= I < N, contiguous slices), for job arrays; "
                  "combine the shard directories with `hocbf-sim merge`");
  cmd->add_flag("--resume", args->resume,
                "Continue the interrupted sweep (same sweep file, --shard and -o) whose finished "
                "runs DIR/sweep.partial/ holds: only the missing runs run, and sweep.csv is byte "
                "for byte the uninterrupted sweep's (without a journal: the whole sweep)");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress or summary on stderr/stdout");
  cmd->callback([args, &action] {
    action = [args] {
      const StopOnSignals stop_on_signals;
      int shard = 0, shards = 1;
      if (!args->shard.empty()) parse_shard(args->shard, shard, shards);
      const sweep::SweepFile file = sweep::read_sweep_file(args->sweep);
      int threads = args->threads > 0 ? args->threads : default_worker_threads();
      if (threads < 1) threads = 1;
      const std::string dir = args->output.empty() ? default_output_dir(args->sweep) : args->output;
      io::OutputFolder out(dir, kSweepOutputs);

      // Planning: each distinct grid point validated once, on every thread.
      std::optional<Progress> planning;
      sweep::PlanOptions plan_options;
      plan_options.threads = threads;
      if (!args->quiet) {
        plan_options.progress = [&](std::size_t done, std::size_t total) {
          if (!planning)
            planning.emplace("sweep: planning", static_cast<long>(total), "grid points checked",
                             1.0);
          planning->update(static_cast<long>(done));
        };
      }
      sweep::SweepPlan plan;
      try {
        plan = sweep::plan_sweep(file, plan_options);
      } catch (const Interrupted& e) {
        throw Interrupted(std::string(e.what()) + "; nothing written");
      }
      if (planning) planning->finish();
      const auto [begin, end] =
          sweep::shard_range(static_cast<int>(plan.runs.size()), shard, shards);

      out.ensure_directory();
      sweep::SweepJournal journal(
          dir, {plan.fingerprint, shard, shards, begin, end, file.keep_trajectories}, args->resume);
      const int resumed = journal.finished_count();
      if (args->resume && !args->quiet) {
        std::cerr << "sweep: resuming " << journal.folder() << ": " << resumed << " of "
                  << end - begin << " runs already done\n";
      }

      const auto start = std::chrono::steady_clock::now();
      Progress progress("sweep", end - begin - resumed);
      JournalObserver observer(journal, file.keep_trajectories, args->quiet ? nullptr : &progress);
      int ran = 0;
      try {
        ran = sweep::run_sweep(plan, begin, end, threads, observer);
      } catch (const Interrupted& e) {
        if (!args->quiet) progress.finish();
        journal.sync();
        const int kept = journal.finished_count();
        if (kept == 0) {
          journal.remove();
          throw Interrupted(std::string(e.what()) + "; nothing written");
        }
        throw Interrupted(std::string(e.what()) + "; the " + std::to_string(kept) +
                          " finished runs are kept in " + journal.folder() +
                          " (continue with: hocbf-sim sweep " + args->sweep + " -o " + dir +
                          (args->shard.empty() ? "" : " --shard " + args->shard) + " --resume)");
      }
      if (!args->quiet) progress.finish();
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

      // sweep.csv in run order from the journal, then everything in place at once.
      io::OutputFile csv = out.create("sweep.csv");
      csv.write(sweep::sweep_header(file) + "\n");
      journal.write_rows(csv);
      csv.close();
      out.write("shard.yaml",
                sweep::shard_manifest(plan, shard, shards, begin, end, csv.hash().hex()));
      if (stop_requested()) {
        throw Interrupted("sweep abandoned after its last run, before " + dir +
                          " was replaced; every finished run is kept in " + journal.folder() +
                          " (continue with --resume)");
      }
      if (file.keep_trajectories) journal.move_runs(out.staged("runs"));
      const int failed = journal.failed_count();
      out.commit();
      const int rows = end - begin;
      if (!args->quiet) {
        std::cout << "wrote " << dir << "/sweep.csv (" << rows << " runs";
        if (resumed > 0) std::cout << ", " << resumed << " of them resumed";
        if (shards > 1) std::cout << ", shard " << shard << "/" << shards;
        std::cout << ", " << threads << " threads, " << wall << " s, "
                  << (wall > 0 ? ran / wall : 0.0) << " runs/s)\n";
      }
      if (failed > 0) {
        std::cerr << "hocbf-sim: failure: " << failed << " of " << rows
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
      "Combine the shard directories of one sweep into the sweep.csv the whole sweep gives. "
      "Refused (exit 2) unless they are the complete, non-overlapping shards of one sweep and "
      "each sweep.csv holds exactly the runs (run column) and content (hash) its shard.yaml "
      "records.");
  cmd->add_option("dirs", args->dirs, "Shard output directories (each with sweep.csv, shard.yaml)")
      ->required();
  cmd->add_option("-o,--output", args->output, "Output directory")
      ->check(non_empty_output())
      ->required();
  cmd->callback([args, &action] {
    action = [args] {
      sweep::check_merge_output(args->dirs, args->output);
      const std::string merged = sweep::merge_shards(args->dirs);
      io::OutputFolder out(args->output, kSweepOutputs);
      out.write("sweep.csv", merged);
      out.commit();
      return 0;
    };
  });
}

}  // namespace hocbf::app
