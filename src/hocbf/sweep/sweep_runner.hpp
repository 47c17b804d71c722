#pragma once
// Runs a slice of a planned sweep on a pool of threads. Results are stored by
// run index, so their order never depends on scheduling.
#include <functional>
#include <string>
#include <vector>

#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sweep/sweep_plan.hpp"

namespace hocbf::sweep {

struct RunOutcome {
  int index = 0;
  bool ok = false;
  std::string error;           ///< the failure's message when !ok
  sim::RunSummary summary;     ///< when ok
  std::string trajectory_csv;  ///< when ok and the sweep keeps trajectories
};

/// Called after each finished run with (done, total) from one thread at a time.
using ProgressCallback = std::function<void(int done, int total)>;

/// Runs plan.runs[begin, end) on THREADS threads (>= 1). A failed run is
/// recorded in its outcome and the others go on.
std::vector<RunOutcome> run_sweep(const SweepPlan& plan, int begin, int end, int threads,
                                  const ProgressCallback& progress);

}  // namespace hocbf::sweep
