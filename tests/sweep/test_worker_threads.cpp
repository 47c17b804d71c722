// hocbf::run_on_threads (src/hocbf/worker_threads.hpp), which the sweep, its
// planning, the bound map and the Python module's batch use. A refused
// thread start is tested where it matters, in the commands and the module
// (tests/cli/test_cli_threads.cpp, tests/python/test_threads.py), through a
// shim that makes pthread_create fail.
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "hocbf/worker_threads.hpp"

using hocbf::run_on_threads;

TEST(WorkerThreads, EveryIndexRunsOnceAndTheFirstOnTheCallingThread) {
  for (int count : {-3, 0, 1, 2, 7}) {
    const int n = count < 1 ? 1 : count;
    std::vector<std::atomic<int>> calls(static_cast<std::size_t>(n));
    std::mutex mutex;
    std::set<std::thread::id> ids;
    std::thread::id first;
    run_on_threads(count, [&](int w) {
      calls[static_cast<std::size_t>(w)].fetch_add(1);
      std::lock_guard<std::mutex> lock(mutex);
      ids.insert(std::this_thread::get_id());
      if (w == 0) first = std::this_thread::get_id();
    });
    for (int w = 0; w < n; ++w) EXPECT_EQ(calls[static_cast<std::size_t>(w)].load(), 1) << count;
    EXPECT_EQ(first, std::this_thread::get_id()) << count;
    EXPECT_EQ(ids.size(), static_cast<std::size_t>(n)) << count;
  }
}

TEST(WorkerThreads, AnExceptionIsRethrownAfterEveryCallReturnedTheLowestIndexFirst) {
  std::atomic<int> finished{0};
  try {
    run_on_threads(5, [&](int w) {
      if (w == 3) throw std::runtime_error("three");
      if (w == 1) throw std::logic_error("one");
      finished.fetch_add(1);
    });
    FAIL() << "no exception";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "one");
  }
  EXPECT_EQ(finished.load(), 3);
  EXPECT_THROW(run_on_threads(1, [](int) { throw std::runtime_error("on the caller"); }),
               std::runtime_error);
}

TEST(WorkerThreads, TheDefaultCountIsWithinTheLimit) {
  EXPECT_GE(hocbf::default_worker_threads(), 1);
  EXPECT_LE(hocbf::default_worker_threads(), hocbf::kMaxWorkerThreads);
}
