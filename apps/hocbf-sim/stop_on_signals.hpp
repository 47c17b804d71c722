#pragma once
// While a StopOnSignals lives, SIGINT and SIGTERM ask the running command to
// stop (hocbf::request_stop: the handler only stores the signal number), so
// it unwinds normally, removes its temporaries and exits 130 / 143 with a
// line saying what it abandoned. A second such signal ends the process at
// once (the default action): what that leaves behind, the next command
// writing the same folder removes.
#include <csignal>

namespace hocbf::app {

class StopOnSignals {
 public:
  StopOnSignals();
  ~StopOnSignals();  ///< restores the previous handlers
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

/// "SIGINT", "SIGTERM", or "signal N".
const char* signal_name(int signal);

}  // namespace hocbf::app
