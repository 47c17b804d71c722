// LD_PRELOAD shim for the thread-start tests: pthread_create fails with
// EAGAIN (what Linux returns when a process or memory limit refuses a
// thread) from its N-th call on (HOCBF_TEST_FAIL_THREAD_FROM=N), so a test
// can refuse the k-th thread of a command deterministically, as `ulimit -v`
// or a full process table would at an unknown k. Without the variable, or
// with N < 1, every call goes through. The variable is read at every call
// and the calls are counted from the last change of its value, so a Python
// test can set it just before the call it means (numpy's BLAS threads, say,
// started before, do not count).
#include <dlfcn.h>
#include <pthread.h>

#include <cerrno>
#include <cstdlib>
#include <mutex>

namespace {

std::mutex g_mutex;
int g_from = 0;   // the variable's value at the last call
int g_calls = 0;  // calls since it took that value

// True when this call is to fail.
bool refuse() {
  const char* text = std::getenv("HOCBF_TEST_FAIL_THREAD_FROM");
  const int from = text ? std::atoi(text) : 0;
  std::lock_guard<std::mutex> lock(g_mutex);
  if (from != g_from) {
    g_from = from;
    g_calls = 0;
  }
  ++g_calls;
  return from >= 1 && g_calls >= from;
}

}  // namespace

extern "C" int pthread_create(pthread_t* thread, const pthread_attr_t* attr, void* (*start)(void*),
                              void* arg) {
  using Create = int (*)(pthread_t*, const pthread_attr_t*, void* (*)(void*), void*);
  static const auto real = reinterpret_cast<Create>(dlsym(RTLD_NEXT, "pthread_create"));
  if (refuse()) return EAGAIN;
  return real(thread, attr, start, arg);
}
