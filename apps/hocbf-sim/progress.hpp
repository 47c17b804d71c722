#pragma once
// Progress of a long command on stderr: a bar redrawn in place when stderr is
// a terminal, plain lines every 10% (or 30 s) when it is not (logs, Slurm).
#include <chrono>
#include <string>

namespace hocbf::app {

class Progress {
 public:
  /// WHAT names the work ("sweep"), NOUN what a count is ("done"). Nothing is
  /// shown before SILENT_SECONDS have passed (short phases stay quiet).
  Progress(std::string what, long total, std::string noun = "done", double silent_seconds = 0.0);
  void update(long done);
  void finish();

 private:
  std::string what_;
  long total_;
  std::string noun_;
  double silent_seconds_;
  bool terminal_;
  bool shown_ = false;
  long last_decile_ = -1;
  std::chrono::steady_clock::time_point start_, last_line_;
};

}  // namespace hocbf::app
