#pragma once
// sweep.csv (README, "Sweeps and studies"): run, one column per swept key, seed, the
// summary's metrics (not its timing, which is measured and so not
// reproducible), and error. And the merge of shard outputs.
#include <string>
#include <vector>

#include "hocbf/sweep/sweep_plan.hpp"
#include "hocbf/sweep/sweep_runner.hpp"

namespace hocbf::sweep {

std::string sweep_header(const SweepFile& sweep);
/// One CSV row (with newline) for OUTCOME of RUN.
std::string sweep_row(const PlannedRun& run, const RunOutcome& outcome);

/// shard.yaml beside a shard's sweep.csv: which slice of which sweep it
/// holds, and the FNV-1a of that sweep.csv (CSV_HASH, 16 hex digits), so that
/// merge can tell the shard's own rows from another file put in their place.
std::string shard_manifest(const SweepPlan& plan, int shard, int shards, int begin, int end,
                           const std::string& csv_hash);

/// Combines the shard directories DIRS (each with sweep.csv and shard.yaml)
/// into the sweep.csv of the whole sweep. InputError if they are not the
/// complete, non-overlapping shards of one sweep: same fingerprint, each
/// sweep.csv with the rows of the runs its shard.yaml declares (the `run`
/// column is checked row by row) and the content hash it records.
std::string merge_shards(const std::vector<std::string>& dirs);

/// InputError unless OUTPUT is none of the shard folders DIRS. Folders are
/// compared by identity (device and inode, as std::filesystem::equivalent
/// does), so `./s0`, `s0/` and a symbolic link to s0 are s0: writing the
/// merge there would replace that shard's sweep.csv and delete its runs/.
void check_merge_output(const std::vector<std::string>& dirs, const std::string& output);

}  // namespace hocbf::sweep
