#pragma once
// Work spread over threads, with a thread that cannot start reported as a
// failure instead of ending the process. std::thread's constructor throws
// std::system_error when the system refuses a thread (a process or memory
// limit: each thread's stack is address space); a std::vector<std::thread>
// unwound with its started threads still joinable calls std::terminate.
#include <functional>

namespace hocbf {

/// The most threads one command or binding call starts (`-j`, `jobs=`,
/// `threads=`; README, docs/python.md). The work is split over at most this
/// many; the count actually started is also at most the number of work items.
inline constexpr int kMaxWorkerThreads = 4096;

/// The default thread count: the cores the system reports (1 when it reports
/// none), at most kMaxWorkerThreads.
int default_worker_threads();

/// Runs work(w) for every w in [0, count), w = 0 on the calling thread and
/// each other on a thread of its own, and returns when every call has
/// returned. Every thread is started before any call begins, so when the
/// system cannot start one, no call runs: the threads already started are
/// released and joined, and RuntimeFailure says
/// "cannot start thread N of COUNT: REASON" (N counts from 1, the calling
/// thread being thread 1). An exception that leaves a call is rethrown here
/// after every call has returned (the lowest w's, when several do).
/// count < 1 is taken as 1.
void run_on_threads(int count, const std::function<void(int)>& work);

}  // namespace hocbf
