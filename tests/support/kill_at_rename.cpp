// LD_PRELOAD shim for the commit tests: kills the process with SIGKILL at
// its N-th rename (rename, renameat, renameat2), just before the call
// (HOCBF_TEST_KILL_WHEN=before, the default) or just after it (=after), so a
// test can stop a command at every step of its commit deterministically, as
// a kill or a power cut during slow renames would. Without
// HOCBF_TEST_KILL_AT_RENAME nothing happens.
#include <dlfcn.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>

namespace {

std::atomic<int> g_calls{0};

int kill_point() {
  const char* at = std::getenv("HOCBF_TEST_KILL_AT_RENAME");
  return at ? std::atoi(at) : 0;
}

bool kill_after() {
  const char* when = std::getenv("HOCBF_TEST_KILL_WHEN");
  return when && std::strcmp(when, "after") == 0;
}

template <typename Call>
int counted(Call call) {
  const int n = ++g_calls;
  if (n == kill_point() && !kill_after()) std::raise(SIGKILL);
  const int result = call();
  if (n == kill_point() && kill_after()) std::raise(SIGKILL);
  return result;
}

template <typename Fn>
Fn real(const char* name) {
  return reinterpret_cast<Fn>(dlsym(RTLD_NEXT, name));
}

}  // namespace

extern "C" {

int rename(const char* from, const char* to) {
  static const auto next = real<int (*)(const char*, const char*)>("rename");
  return counted([&] { return next(from, to); });
}

int renameat(int fd1, const char* from, int fd2, const char* to) {
  static const auto next = real<int (*)(int, const char*, int, const char*)>("renameat");
  return counted([&] { return next(fd1, from, fd2, to); });
}

int renameat2(int fd1, const char* from, int fd2, const char* to, unsigned flags) {
  static const auto next = real<int (*)(int, const char*, int, const char*, unsigned)>("renameat2");
  return counted([&] { return next(fd1, from, fd2, to, flags); });
}

}  // extern "C"
