#pragma once
// sweep.csv (DESIGN.md section 4): run, one column per swept key, seed, the
// summary's metrics (not its timing, which is measured and so not
// reproducible), and error. And the merge of shard outputs.
#include <string>
#include <vector>

#include "hocbf/sweep/sweep_plan.hpp"
#include "hocbf/sweep/sweep_runner.hpp"

namespace hocbf::sweep {

std::string sweep_header(const SweepFile& sweep);
/// One CSV row (with newline) for OUTCOME of PLAN.
std::string sweep_row(const SweepPlan& plan, const RunOutcome& outcome);

/// shard.yaml beside a shard's sweep.csv: which slice of which sweep it holds.
std::string shard_manifest(const SweepPlan& plan, int shard, int shards, int begin, int end);

/// Combines the shard directories DIRS (each with sweep.csv and shard.yaml)
/// into the sweep.csv of the whole sweep. InputError if they are not the
/// complete, non-overlapping shards of one sweep.
std::string merge_shards(const std::vector<std::string>& dirs);

}  // namespace hocbf::sweep
