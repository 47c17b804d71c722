#include "hocbf/io/hidden_entries.hpp"

#include <signal.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <random>
#include <system_error>

namespace hocbf::io {
namespace fs = std::filesystem;

std::string unique_suffix() {
  std::uint64_t bits = 0;
  if (::getrandom(&bits, sizeof bits, 0) != static_cast<ssize_t>(sizeof bits)) {
    std::random_device device;  // getrandom(2) missing: the C++ library's source
    bits = (static_cast<std::uint64_t>(device()) << 32) ^ device();
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, "%ld-%016llx", static_cast<long>(::getpid()),
                static_cast<unsigned long long>(bits));
  return buf;
}

void remove_stale_entries(const fs::path& folder, const std::string& prefix) {
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const auto dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos) continue;
    long pid = 0;
    try {
      std::size_t used = 0;
      pid = std::stol(rest.substr(0, dash), &used);
      if (used != dash || pid <= 0) continue;
    } catch (const std::exception&) {
      continue;
    }
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive (or not ours)
    std::error_code ignored;
    fs::remove_all(it->path(), ignored);  // a symbolic link is removed, not followed
  }
}

unsigned process_umask() {
  static const unsigned mask = [] {
    const mode_t m = ::umask(0);
    ::umask(m);
    return static_cast<unsigned>(m);
  }();
  return mask;
}

}  // namespace hocbf::io
