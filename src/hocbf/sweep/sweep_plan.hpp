#pragma once
// A sweep file (DESIGN.md section 3) expanded into its runs: the cartesian
// product of the grid's value lists, each point replicated `seeds` times.
// Run r is grid point r / seeds, replicate r % seeds (the last grid key varies
// fastest). Every run's seed comes from the sweep seed and the run index only,
// never from scheduling, so any -j and any shard split give the same runs.
#include <cstdint>
#include <string>
#include <vector>

#include "hocbf/config/scenario.hpp"

namespace hocbf::sweep {

struct GridKey {
  std::string path;                 ///< dotted scenario key
  std::vector<std::string> values;  ///< each value as YAML text (flow style)
  std::string location;             ///< FILE:LINE:COL of the key in the sweep file
};

struct SweepFile {
  std::string file;  ///< the sweep file
  std::string base;  ///< base scenario path (resolved against the sweep file's folder)
  std::vector<std::string> fixed;  ///< `set:` overrides applied to every run, KEY=VALUE
  std::vector<std::string> fixed_locations;
  std::vector<GridKey> grid;
  int seeds = 1;           ///< replicates of each grid point
  std::uint64_t seed = 0;  ///< master seed
  bool keep_trajectories = false;
};

struct PlannedRun {
  int index = 0;
  std::vector<std::string> values;  ///< one per grid key, YAML text
  std::uint64_t seed = 0;           ///< the run's sensing.seed
  config::Scenario scenario;        ///< validated
};

struct SweepPlan {
  SweepFile sweep;
  std::vector<PlannedRun> runs;
  std::string fingerprint;  ///< identifies the sweep (for merging shards)
};

/// Reads and checks a sweep file; InputError with one line a problem.
SweepFile read_sweep_file(const std::string& file);
/// Checks TEXT as if it were the sweep file FILE (read_sweep_file's parser).
SweepFile parse_sweep_file(const std::string& text, const std::string& file);

/// The seed of run INDEX of a sweep with master seed MASTER (splitmix64).
std::uint64_t run_seed(std::uint64_t master, int index);

/// Expands and validates every run up front; InputError (naming the sweep
/// file's key, or the base file's) if any run's scenario is bad.
SweepPlan plan_sweep(const SweepFile& sweep);

/// [begin, end) of the runs in shard I of N (0 <= I < N), contiguous slices.
std::pair<int, int> shard_range(int total, int shard, int shards);

}  // namespace hocbf::sweep
