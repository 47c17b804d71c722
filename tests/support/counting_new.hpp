#pragma once
// Counts every C++ heap allocation of the program (Drake's LimitMalloc idea)
// by replacing the global operator new. Include it in exactly one source file
// of a test program, which then has to be a program of its own.
#include <atomic>
#include <cstdlib>
#include <new>

namespace hocbf::testing {
inline std::atomic<long> g_allocations{0};
}  // namespace hocbf::testing

void* operator new(std::size_t size) {
  ++hocbf::testing::g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
