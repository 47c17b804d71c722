#pragma once
// The global operator new of the test_filter program, counted while
// g_counting_new is set (the safety filter's no-allocation test). The
// replacement lives in its own source file, switchable_counting_new.cpp, so
// that the compiler cannot inline its free() into a caller's new expression
// (gcc's -Wmismatched-new-delete would take that for a mismatch).
#include <atomic>

namespace hocbf::testing {
extern std::atomic<bool> g_counting_new;
extern std::atomic<long> g_new_calls;
}  // namespace hocbf::testing
