#pragma once
// One output file while it is written. It is created exclusively
// (O_CREAT | O_EXCL | O_NOFOLLOW): never an existing file, never through a
// planted symbolic link. Writes are buffered (a row per control step costs a
// copy into the buffer, no allocation), and every error names the OS reason.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "hocbf/errors.hpp"
#include "hocbf/io/fnv1a.hpp"
#include "hocbf/io/os_error.hpp"  // os_reason, used by every writer of outputs

namespace hocbf::io {

/// An output that cannot be written (a RuntimeFailure: exit 1). Its own type
/// so that a sweep tells it from a run's failure: it stops the sweep.
class WriteFailure : public RuntimeFailure {
 public:
  using RuntimeFailure::RuntimeFailure;
};

class OutputFile {
 public:
  /// Creates PATH, which must not exist yet (mode 0666 less the umask).
  /// WriteFailure naming PATH and the OS reason otherwise (EEXIST included).
  static OutputFile create(const std::string& path);

  OutputFile(OutputFile&& other) noexcept;
  OutputFile& operator=(OutputFile&& other) noexcept;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();  ///< closes without reporting errors (call close() to know)

  void write(std::string_view bytes);
  /// Flushes the buffer and asks the OS to put the data on disk (fdatasync).
  void sync();
  /// Flushes and closes; WriteFailure on any error (a full disk shows here at the latest).
  void close();

  const std::string& path() const { return path_; }
  /// FNV-1a of every byte written so far.
  const Fnv1a& hash() const { return hash_; }

 private:
  OutputFile(int fd, std::string path);
  void flush();
  [[noreturn]] void fail(const char* what, int errnum) const;

  int fd_ = -1;
  std::string path_;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
  Fnv1a hash_;
};

}  // namespace hocbf::io
