#pragma once
// Runs a piece of a test that must not hang (a regression of a parser loop,
// say): if FN has not returned after SECONDS, the test program ends at once
// with a failure, instead of blocking the suite until ctest's timeout.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <string>
#include <thread>

namespace hocbf::testing {

template <class Fn>
void within_seconds(int seconds, const std::string& what, Fn&& fn) {
  std::promise<void> done;
  std::future<void> finished = done.get_future();
  std::thread watchdog([&finished, seconds, what] {
    if (finished.wait_for(std::chrono::seconds(seconds)) == std::future_status::timeout) {
      std::fprintf(stderr, "FAILED: %s did not return within %d s (a hang)\n", what.c_str(),
                   seconds);
      std::fflush(stderr);
      std::_Exit(1);
    }
  });
  try {
    fn();
  } catch (...) {
    done.set_value();
    watchdog.join();
    throw;
  }
  done.set_value();
  watchdog.join();
}

}  // namespace hocbf::testing
