#include "hocbf/worker_threads.hpp"

#include <condition_variable>
#include <exception>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "hocbf/errors.hpp"

namespace hocbf {

namespace {

// The started threads wait here until every thread has started (go) or one
// could not (give up), so that no work item is taken by a call that the
// failure would abandon half done.
class StartGate {
 public:
  void open(bool go) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      open_ = true;
      go_ = go;
    }
    changed_.notify_all();
  }
  bool wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return open_; });
    return go_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  bool open_ = false;
  bool go_ = false;
};

}  // namespace

int default_worker_threads() {
  const unsigned cores = std::thread::hardware_concurrency();
  if (cores == 0) return 1;
  return cores > static_cast<unsigned>(kMaxWorkerThreads) ? kMaxWorkerThreads
                                                          : static_cast<int>(cores);
}

void run_on_threads(int count, const std::function<void(int)>& work) {
  if (count <= 1) {
    work(0);
    return;
  }
  const auto n = static_cast<std::size_t>(count);
  std::vector<std::exception_ptr> failures(n);
  const auto call = [&](int w) {
    try {
      work(w);
    } catch (...) {
      failures[static_cast<std::size_t>(w)] = std::current_exception();
    }
  };
  StartGate gate;
  std::vector<std::thread> started;
  started.reserve(n - 1);
  std::string refusal;
  int refused = 0;
  for (int w = 1; w < count; ++w) {
    try {
      started.emplace_back([&gate, &call, w] {
        if (gate.wait()) call(w);
      });
    } catch (const std::system_error& e) {
      refusal = e.what();
      refused = w + 1;
      break;
    }
  }
  gate.open(refused == 0);
  if (refused == 0) call(0);
  for (auto& t : started) t.join();
  if (refused != 0) {
    throw RuntimeFailure("cannot start thread " + std::to_string(refused) + " of " +
                         std::to_string(count) + ": " + refusal);
  }
  for (auto& f : failures)
    if (f) std::rethrow_exception(f);
}

}  // namespace hocbf
