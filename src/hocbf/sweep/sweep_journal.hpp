#pragma once
// The durable record of a sweep's finished runs, DIR/sweep.partial/, so that
// an interrupted sweep (signal, failure, SIGKILL, power loss) loses no
// finished run and `sweep --resume` reruns only the missing ones:
//   journal.csv   a first line naming the sweep (fingerprint) and the shard,
//                 then the sweep.csv row of each finished run, appended in the
//                 order the runs finish; synced to disk (fdatasync) at least
//                 every 64 rows or every second, and when the sweep stops
//   runs/         with keep_trajectories, run-NNNNNN/{trajectory.csv,
//                 summary.yaml} of each finished run (written into a hidden
//                 .run-NNNNNN.tmp-<pid>-<random>/ and renamed when complete)
// A row cut short by a kill is dropped (and the file truncated to the last
// whole row). When the sweep completes, sweep.csv is written from the journal
// in run order, so it is byte for byte the file of an uninterrupted sweep;
// the journal goes away with the old output folder when the new one is
// committed. Memory: one file offset (8 bytes) per run of the shard.
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "hocbf/io/output_file.hpp"

namespace hocbf::sweep {

class SweepJournal {
 public:
  /// Which sweep and shard a journal belongs to; its first line.
  struct Identity {
    std::string fingerprint;
    int shard = 0, shards = 1;
    int begin = 0, end = 0;
    bool keep_trajectories = false;
    std::string line() const;
  };

  /// The journal folder of an output folder: DIRECTORY/sweep.partial.
  static std::string folder_of(const std::string& directory);

  /// Opens the journal in DIRECTORY (which must exist). With RESUME, an
  /// existing journal of the same sweep and shard is continued (InputError
  /// if it belongs to another); without, an existing journal is refused
  /// (InputError: continue it with --resume, or remove it) and a new one is
  /// created. Never follows a symbolic link.
  SweepJournal(const std::string& directory, Identity identity, bool resume);
  ~SweepJournal();  ///< syncs what was recorded
  SweepJournal(const SweepJournal&) = delete;
  SweepJournal& operator=(const SweepJournal&) = delete;

  const std::string& folder() const { return folder_; }
  bool finished(int run) const {
    return offsets_[static_cast<std::size_t>(run - identity_.begin)] >= 0;
  }
  int finished_count() const;
  int failed_count() const;

  /// A fresh hidden folder for the files of kept run RUN (thread-safe).
  std::string make_run_folder(int run) const;
  /// Records run RUN's sweep.csv ROW (with newline; FAILED when its error
  /// cell is set). FOLDER (from make_run_folder, or empty) becomes
  /// runs/run-NNNNNN first. Thread-safe.
  void record(int run, const std::string& row, bool failed, const std::string& folder);
  /// Puts everything recorded on disk.
  void sync();

  /// Appends the rows of every run of the shard, in run order, to OUT.
  /// RuntimeFailure if a run is not finished.
  void write_rows(io::OutputFile& out) const;
  /// Moves runs/ (if any) to DESTINATION, which must not exist.
  void move_runs(const std::string& destination);
  /// Removes the journal folder (when no run finished).
  void remove();

  /// sweep.partial/runs/run-NNNNNN relative to the journal folder's runs/.
  static std::string run_folder_name(int run);

 private:
  void open_existing(const std::string& journal);
  void create_new(const std::string& journal);
  void sync_locked();

  std::string folder_;
  Identity identity_;
  int fd_ = -1;
  std::int64_t size_ = 0;              // bytes in journal.csv
  std::vector<std::int64_t> offsets_;  // of each run's row, -1 when not finished
  std::vector<bool> failed_;           // per run of the shard
  int unsynced_ = 0;
  std::chrono::steady_clock::time_point last_sync_;
  mutable std::mutex mutex_;
};

}  // namespace hocbf::sweep
