#include "hocbf/io/writer_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <string>

#include "hocbf/errors.hpp"
#include "hocbf/io/output_file.hpp"

namespace hocbf::io {
namespace {
std::string read_small(int fd) {
  char buf[64] = {0};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string text(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}
}  // namespace

WriterLock::WriterLock(std::string path, const std::string& folder) : path_(std::move(path)) {
  // Retried when the file we locked was removed (or replaced) by the writer
  // that held it before us: a lock on a file no longer at PATH protects nothing.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) {
      const int e = errno;
      if (e == ELOOP) {
        throw RuntimeFailure("refusing the lock file " + path_ +
                             ": it is a symbolic link (links are never followed)");
      }
      throw RuntimeFailure("cannot create the lock file " + path_ + ": " + os_reason(e) +
                           " (the output folder is replaced as a whole, so the folder that "
                           "holds it must be writable)");
    }
    struct stat held {};
    if (::fstat(fd, &held) != 0 || !S_ISREG(held.st_mode) || held.st_nlink != 1 ||
        held.st_uid != ::geteuid()) {
      ::close(fd);
      throw RuntimeFailure("refusing the lock file " + path_ +
                           ": not a plain file of this user (a hard link or another's file)");
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      const std::string other = read_small(fd);
      ::close(fd);
      if (e == EWOULDBLOCK) {
        throw RuntimeFailure("another hocbf-sim" +
                             (other.empty() ? std::string() : " (pid " + other + ")") +
                             " is writing " + folder +
                             "; refused (wait for it to finish, or write elsewhere with -o)");
      }
      throw RuntimeFailure("cannot lock " + path_ + ": " + os_reason(e));
    }
    struct stat now {};
    if (::lstat(path_.c_str(), &now) != 0 || now.st_ino != held.st_ino ||
        now.st_dev != held.st_dev) {
      ::close(fd);  // the previous writer removed it as we took it: again
      continue;
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
      const int e = errno;
      ::close(fd);
      throw RuntimeFailure("cannot write the lock file " + path_ + ": " + os_reason(e));
    }
    fd_ = fd;
    return;
  }
  throw RuntimeFailure("cannot lock " + path_ + ": it keeps being replaced");
}

WriterLock::~WriterLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still holding the lock: see the retry above
  ::close(fd_);
}

}  // namespace hocbf::io
