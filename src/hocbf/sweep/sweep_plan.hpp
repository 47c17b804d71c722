#pragma once
// A sweep file (README, "Sweeps and studies") expanded into its runs: the cartesian
// product of the grid's value lists, each point replicated `seeds` times.
// Run r is grid point r / seeds, replicate r % seeds (the last grid key varies
// fastest). Every run's seed comes from the sweep seed and the run index only,
// never from scheduling, so any -j and any shard split give the same runs.
//
// Planning validates each distinct grid point once, not each run: a run
// differs from the other replicates of its point only in sensing.seed, and no
// check reads that value (it is any integer >= 0, and run seeds are < 2^63;
// when the grid has a sensing.seed key, its values are distinct points).
// Runs are expanded lazily: run r's scenario is built when it is asked for
// (by a worker, when it takes the run), so a plan holds no per-run memory.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <memory>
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
  int seeds = 1;               ///< replicates of each grid point
  std::string seeds_location;  ///< FILE:LINE:COL of `seeds` (of the file when absent)
  std::uint64_t seed = 0;      ///< master seed
  bool keep_trajectories = false;
};

struct PlannedRun {
  int index = 0;
  std::vector<std::string> values;  ///< one per grid key, YAML text
  std::uint64_t seed = 0;           ///< the run's sensing.seed
  config::Scenario scenario;        ///< validated
};

/// The runs of a sweep, expanded on demand.
class RunList {
 public:
  struct Expansion;

  std::size_t size() const { return size_; }
  /// Run INDEX with its validated scenario (parsed, overridden and checked
  /// now: about 0.2 ms). InputError if its scenario is bad.
  PlannedRun operator[](std::size_t index) const;
  /// The same as (*this)[index], faster when SAME_POINT (may be null) is a
  /// run of the same grid point: then only the seed differs (see above), so
  /// the run is SAME_POINT with its index and seed replaced (microseconds).
  PlannedRun at(std::size_t index, const PlannedRun* same_point) const;
  /// The grid values of run INDEX, one per grid key (cheap).
  std::vector<std::string> values(std::size_t index) const;

  class iterator {
   public:
    using iterator_category = std::input_iterator_tag;
    using value_type = PlannedRun;
    using difference_type = std::ptrdiff_t;
    using pointer = void;
    using reference = PlannedRun;
    iterator(const RunList* list, std::size_t i) : list_(list), i_(i) {}
    PlannedRun operator*() const { return (*list_)[i_]; }
    iterator& operator++() {
      ++i_;
      return *this;
    }
    bool operator==(const iterator& other) const { return i_ == other.i_; }
    bool operator!=(const iterator& other) const { return i_ != other.i_; }

   private:
    const RunList* list_;
    std::size_t i_;
  };
  iterator begin() const { return {this, 0}; }
  iterator end() const { return {this, size_}; }

 private:
  friend struct SweepPlanner;
  std::shared_ptr<const Expansion> expansion_;
  std::size_t size_ = 0;
};

struct SweepPlan {
  SweepFile sweep;
  RunList runs;
  std::size_t points = 1;   ///< distinct grid points (runs = points x seeds)
  std::string fingerprint;  ///< identifies the sweep (for merging shards)
};

/// A sweep has at most this many runs (grid points x seeds).
constexpr std::size_t kMaxSweepRuns = 10000000;

struct PlanOptions {
  int threads = 1;  ///< grid points are checked on this many threads
  /// Called with (points checked, points) from one thread at a time.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

/// Reads and checks a sweep file; InputError with one line a problem.
SweepFile read_sweep_file(const std::string& file);
/// Checks TEXT as if it were the sweep file FILE (read_sweep_file's parser).
SweepFile parse_sweep_file(const std::string& text, const std::string& file);

/// The seed of run INDEX of a sweep with master seed MASTER (splitmix64).
std::uint64_t run_seed(std::uint64_t master, int index);

/// Checks the size (InputError naming the grid key or `seeds` where it
/// passes 10^7 runs) and validates every distinct grid point up front;
/// InputError (naming the sweep file's key, or the base file's) for the first
/// bad point in run order, whatever the thread count. Interrupted when a stop
/// is requested (checked per point).
SweepPlan plan_sweep(const SweepFile& sweep, const PlanOptions& options = {});

/// [begin, end) of the runs in shard I of N (0 <= I < N), contiguous slices.
std::pair<int, int> shard_range(int total, int shard, int shards);

}  // namespace hocbf::sweep
