// The replaced global operator new of the test_filter program
// (switchable_counting_new.hpp). Left out under AddressSanitizer, which owns
// operator new (tests/support/counting_new.hpp); the counting test skips there.
#include "switchable_counting_new.hpp"

#include <cstdlib>
#include <new>

namespace hocbf::testing {
std::atomic<bool> g_counting_new{false};
std::atomic<long> g_new_calls{0};
}  // namespace hocbf::testing

#ifndef HOCBF_UNDER_SANITIZER
void* operator new(std::size_t n) {
  if (hocbf::testing::g_counting_new.load()) ++hocbf::testing::g_new_calls;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
// Not inlined: in the program's single translation unit (the unity build)
// GCC would pair the inlined free with the allocations of the library's
// operator new and warn (-Wmismatched-new-delete), although these two
// replacements are consistent (tests/support/counting_new.hpp).
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif
