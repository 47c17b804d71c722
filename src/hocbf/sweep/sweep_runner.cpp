#include "hocbf/sweep/sweep_runner.hpp"

#include <atomic>
#include <mutex>
#include <thread>

#include "hocbf/io/run_output.hpp"

namespace hocbf::sweep {

std::vector<RunOutcome> run_sweep(const SweepPlan& plan, int begin, int end, int threads,
                                  const ProgressCallback& progress) {
  const int count = std::max(0, end - begin);
  std::vector<RunOutcome> outcomes(static_cast<std::size_t>(count));
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::mutex progress_mutex;

  const auto worker = [&] {
    while (true) {
      const int slot = next.fetch_add(1);
      if (slot >= count) return;
      const PlannedRun& run =
          plan.runs[static_cast<std::size_t>(begin) + static_cast<std::size_t>(slot)];
      RunOutcome& outcome = outcomes[static_cast<std::size_t>(slot)];
      outcome.index = run.index;
      try {
        sim::ClosedLoop loop(run.scenario);
        const sim::RunResult result = loop.run();
        outcome.summary = result.summary;
        if (plan.sweep.keep_trajectories) outcome.trajectory_csv = io::trajectory_csv(result, run.scenario.system_model());
        outcome.ok = true;
      } catch (const std::exception& e) {
        outcome.ok = false;
        outcome.error = e.what();
      }
      const int finished = done.fetch_add(1) + 1;
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(finished, count);
      }
    }
  };

  const int n = std::max(1, std::min(threads, count));
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(n - 1));
  for (int i = 1; i < n; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return outcomes;
}

}  // namespace hocbf::sweep
