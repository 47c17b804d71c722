#pragma once
// The operating system's reason for a failed call, for messages that say why
// a file could not be read or written ("Permission denied", "No space left on
// device") instead of only that it could not. The one helper every reader
// and writer of files uses.
#include <cstring>
#include <string>

namespace hocbf::io {

namespace os_error_detail {
// glibc's strerror_r is the GNU one (returns the text, maybe not in BUF)
// under _GNU_SOURCE, the XSI one (fills BUF, returns 0) otherwise; these
// overloads take either.
[[maybe_unused]] inline const char* reason_text(int result, const char* buf) {
  return result == 0 ? buf : "unknown reason";
}
[[maybe_unused]] inline const char* reason_text(const char* result, const char*) { return result; }
}  // namespace os_error_detail

/// The text of ERRNUM (an errno value), thread-safe; "unknown reason" for 0.
inline std::string os_reason(int errnum) {
  if (errnum == 0) return "unknown reason";
  char buffer[256] = {0};
  return os_error_detail::reason_text(::strerror_r(errnum, buffer, sizeof buffer), buffer);
}

}  // namespace hocbf::io
