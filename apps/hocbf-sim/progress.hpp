#pragma once
// Progress of a long command on stderr: a bar redrawn in place when stderr is
// a terminal, plain lines every 10% (or 30 s) when it is not (logs, Slurm).
#include <chrono>
#include <string>

namespace hocbf::app {

class Progress {
 public:
  Progress(std::string what, int total);
  void update(int done);
  void finish();

 private:
  std::string what_;
  int total_;
  bool terminal_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_, last_line_;
};

}  // namespace hocbf::app
