#include "hocbf/sweep/sweep_runner.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "hocbf/interrupt.hpp"

namespace hocbf::sweep {
namespace {
struct DiscardRows : sim::StepSink {
  void on_step(const sim::StepRecord&) override {}
};
}  // namespace

int run_sweep(const SweepPlan& plan, int begin, int end, int threads, RunObserver& observer) {
  std::atomic<int> next{begin};
  std::atomic<int> done{0};
  std::atomic<bool> stop{false};
  std::mutex failure_mutex;
  std::exception_ptr failure;  // from the observer: stops the sweep
  int pending = 0;
  for (int i = begin; i < end; ++i) pending += observer.pending(i) ? 1 : 0;

  const auto worker = [&] {
    while (!stop.load() && !stop_requested()) {
      const int index = next.fetch_add(1);
      if (index >= end) return;
      if (!observer.pending(index)) continue;
      try {
        PlannedRun run;
        RunOutcome outcome;
        outcome.index = index;
        std::unique_ptr<sim::StepSink> sink;
        try {
          run = plan.runs[static_cast<std::size_t>(index)];
          sink = observer.open(run);
          sim::ClosedLoop loop(run.scenario);
          DiscardRows discard;  // without a sink only the summary is wanted
          outcome.summary = loop.run(sink ? *sink : discard);
          outcome.ok = true;
        } catch (const Interrupted&) {
          return;  // abandoned: this run is not finished
        } catch (const std::exception& e) {
          if (stop_requested()) return;
          outcome.ok = false;
          outcome.error = e.what();
          if (run.values.empty()) run.values = plan.runs.values(static_cast<std::size_t>(index));
          run.index = index;
        }
        observer.finished(run, outcome, std::move(sink));
        done.fetch_add(1);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        stop = true;
        return;
      }
    }
  };

  const int n = std::max(1, std::min(threads, pending));
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(n - 1));
  for (int i = 1; i < n; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (stop_requested()) {
    throw Interrupted("sweep abandoned after " + std::to_string(done.load()) + " of " +
                      std::to_string(pending) + " runs");
  }
  return done.load();
}

}  // namespace hocbf::sweep
