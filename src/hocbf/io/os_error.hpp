#pragma once
// The operating system's reason for a failed call, for messages that say why
// a file could not be read or written ("Permission denied", "No space left on
// device") instead of only that it could not.
#include <cstring>
#include <string>

namespace hocbf::io {

/// The text of ERRNUM (an errno value), thread-safe; "unknown reason" for 0.
inline std::string os_reason(int errnum) {
  if (errnum == 0) return "unknown reason";
  char buffer[256];
  // The GNU strerror_r returns the message (maybe not in BUFFER).
  return ::strerror_r(errnum, buffer, sizeof buffer);
}

}  // namespace hocbf::io
