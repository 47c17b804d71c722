#pragma once
// The two kinds of failure the command line distinguishes (README, exit codes):
// bad input exits 2, a failure while running exits 1.
#include <stdexcept>
#include <string>

namespace hocbf {

/// Bad input: command line, scenario, states file. Exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A failure while running: integrator, solver, I/O. Exit code 1.
class RuntimeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hocbf
