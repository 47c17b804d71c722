#pragma once
// Counts every C++ heap allocation of the program (Drake's LimitMalloc idea)
// by replacing the global operator new. Include it in exactly one source file
// of a test program, which then has to be a program of its own.
//
// Under AddressSanitizer (scripts/test.sh --sanitize) the replacement is left
// out: ASan owns operator new and malloc, and a second definition would
// bypass its bookkeeping. Each test that counts starts with
// HOCBF_SKIP_IF_SANITIZED(), which skips it with that reason.
#include <atomic>
#include <cstdlib>
#include <new>

namespace hocbf::testing {
inline std::atomic<long> g_allocations{0};
}  // namespace hocbf::testing

#ifdef HOCBF_UNDER_SANITIZER
#define HOCBF_SKIP_IF_SANITIZED()                                                     \
  GTEST_SKIP() << "counts heap allocations by replacing operator new or malloc, "     \
                  "which AddressSanitizer replaces itself; runs in the normal suite " \
                  "(scripts/test.sh)"
#else
#define HOCBF_SKIP_IF_SANITIZED() static_cast<void>(0)

void* operator new(std::size_t size) {
  ++hocbf::testing::g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// Not inlined: GCC 12 otherwise sees free() of a pointer from operator new
// at the inlined call sites and warns (-Wmismatched-new-delete), although the
// pair is consistent (both are these replacements, on malloc and free).
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif
