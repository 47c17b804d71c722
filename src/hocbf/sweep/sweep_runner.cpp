#include "hocbf/sweep/sweep_runner.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <vector>

#include "hocbf/interrupt.hpp"
#include "hocbf/io/output_file.hpp"
#include "hocbf/worker_threads.hpp"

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
    PlannedRun last;  // the worker's previous run: its grid point is often the next run's
    bool have_last = false;
    while (!stop.load() && !stop_requested()) {
      const int index = next.fetch_add(1);
      if (index >= end) return;
      if (!observer.pending(index)) continue;
      try {
        PlannedRun run;
        RunOutcome outcome;
        outcome.index = index;
        std::unique_ptr<sim::StepSink> sink;
        bool expanded = false;
        try {
          run = plan.runs.at(static_cast<std::size_t>(index), have_last ? &last : nullptr);
          last = run;
          have_last = expanded = true;
        } catch (const std::exception& e) {  // validated up front, so not expected
          outcome.error = e.what();
          run.index = index;
          run.values = plan.runs.values(static_cast<std::size_t>(index));
        }
        if (expanded) {
          // Outside the run's own failures: an output that cannot be written stops the sweep.
          sink = observer.open(run);
          try {
            sim::ClosedLoop loop(run.scenario);
            DiscardRows discard;  // without a sink only the summary is wanted
            outcome.summary = loop.run(sink ? *sink : discard);
            outcome.ok = true;
          } catch (const Interrupted&) {
            return;  // abandoned: this run is not finished
          } catch (const io::WriteFailure&) {
            throw;  // its kept trajectory cannot be written: not the run's failure
          } catch (const std::exception& e) {
            if (stop_requested()) return;
            outcome.error = e.what();
          }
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
  run_on_threads(n, [&](int) { worker(); });
  if (failure) std::rethrow_exception(failure);
  if (stop_requested()) {
    throw Interrupted("sweep abandoned after " + std::to_string(done.load()) + " of " +
                      std::to_string(pending) + " runs");
  }
  return done.load();
}

}  // namespace hocbf::sweep
