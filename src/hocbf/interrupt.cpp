#include "hocbf/interrupt.hpp"

#include <atomic>

namespace hocbf {
namespace {
// Lock-free, so storing to it from a signal handler is async-signal-safe.
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);
}  // namespace

void request_stop(int signal) noexcept { g_stop_signal.store(signal, std::memory_order_relaxed); }
int stop_signal() noexcept { return g_stop_signal.load(std::memory_order_relaxed); }
void clear_stop() noexcept { g_stop_signal.store(0, std::memory_order_relaxed); }

}  // namespace hocbf
