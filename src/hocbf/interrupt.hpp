#pragma once
// A request to stop long work (SIGINT, SIGTERM), and the exception that
// carries it out of the loops. The command line's signal handler only calls
// request_stop(), which is async-signal-safe (a store to a lock-free atomic);
// the loops poll stop_requested() (a run per step, a sweep per run and per
// planned grid point, the bound map per row of cells) and throw Interrupted,
// so that normal unwinding removes every temporary file.
#include <stdexcept>
#include <string>

namespace hocbf {

/// Records that SIGNAL asked the program to stop. Async-signal-safe.
void request_stop(int signal) noexcept;
/// The signal that asked to stop, or 0 when none did.
int stop_signal() noexcept;
inline bool stop_requested() noexcept { return stop_signal() != 0; }
/// Forgets a request (for tests; a process starts without one).
void clear_stop() noexcept;

/// Long work abandoned on request; what() says what was abandoned, e.g.
/// "run abandoned at step 123 of 400". The command line exits 128 + signal.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hocbf
