#include "hocbf/io/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "hocbf/errors.hpp"

namespace hocbf::io {
namespace {
constexpr std::size_t kBufferSize = 64 * 1024;
}  // namespace

OutputFile OutputFile::create(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) {
    throw WriteFailure("cannot create " + path + ": " + os_reason(errno));
  }
  return OutputFile(fd, path);
}

OutputFile::OutputFile(int fd, std::string path)
    : fd_(fd), path_(std::move(path)), buffer_(kBufferSize) {}

OutputFile::OutputFile(OutputFile&& other) noexcept
    : fd_(other.fd_),
      path_(std::move(other.path_)),
      buffer_(std::move(other.buffer_)),
      used_(other.used_),
      hash_(other.hash_) {
  other.fd_ = -1;
  other.used_ = 0;
}

OutputFile& OutputFile::operator=(OutputFile&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    path_ = std::move(other.path_);
    buffer_ = std::move(other.buffer_);
    used_ = other.used_;
    hash_ = other.hash_;
    other.fd_ = -1;
    other.used_ = 0;
  }
  return *this;
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
}

void OutputFile::fail(const char* what, int errnum) const {
  throw WriteFailure(std::string("cannot ") + what + " " + path_ + ": " + os_reason(errnum));
}

void OutputFile::write(std::string_view bytes) {
  if (fd_ < 0) fail("write (closed)", EBADF);
  hash_.add(bytes);
  while (!bytes.empty()) {
    if (used_ == buffer_.size()) flush();
    const std::size_t n = std::min(bytes.size(), buffer_.size() - used_);
    std::memcpy(buffer_.data() + used_, bytes.data(), n);
    used_ += n;
    bytes.remove_prefix(n);
  }
}

void OutputFile::flush() {
  std::size_t done = 0;
  while (done < used_) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, used_ - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write", errno);
    }
    done += static_cast<std::size_t>(n);
  }
  used_ = 0;
}

void OutputFile::sync() {
  flush();
  if (::fdatasync(fd_) != 0) fail("sync", errno);
}

void OutputFile::close() {
  if (fd_ < 0) return;
  flush();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("close", errno);
}

}  // namespace hocbf::io
