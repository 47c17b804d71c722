#pragma once
// Runs a slice of a planned sweep on a pool of threads. Workers take runs in
// index order, expand each one when they take it (RunList), and hand the
// outcome to a RunObserver as soon as it is done, so nothing of a sweep's
// results accumulates here; the observer decides where rows go (the sweep
// journal, then sweep.csv in run order: sweep_journal.hpp).
#include <functional>
#include <memory>
#include <string>

#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sweep/sweep_plan.hpp"

namespace hocbf::sweep {

struct RunOutcome {
  int index = 0;
  bool ok = false;
  std::string error;        ///< the failure's message when !ok
  sim::RunSummary summary;  ///< when ok
};

/// What the sweep does with each run; called from the worker threads.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  /// Whether run INDEX still has to run (a resumed sweep skips finished ones).
  virtual bool pending(int index) const { return index >= 0; }
  /// A sink for the rows of RUN (kept trajectories), or null; on the worker,
  /// before the run starts.
  virtual std::unique_ptr<sim::StepSink> open(const PlannedRun& run) {
    (void)run;
    return nullptr;
  }
  /// After RUN finished (OUTCOME, with the sink open() gave). Must be
  /// thread-safe; an exception stops the sweep and is rethrown by run_sweep.
  virtual void finished(const PlannedRun& run, const RunOutcome& outcome,
                        std::unique_ptr<sim::StepSink> sink) = 0;
};

/// Runs the pending runs of plan.runs[begin, end) on THREADS threads (>= 1).
/// A run that fails is recorded in its outcome and the others go on. When a
/// stop is requested (Interrupted), the runs in flight stop at their next
/// step, no new run starts, and run_sweep throws Interrupted ("sweep
/// abandoned after K of N runs": K finished in this call). Returns the number
/// of runs finished.
int run_sweep(const SweepPlan& plan, int begin, int end, int threads, RunObserver& observer);

}  // namespace hocbf::sweep
