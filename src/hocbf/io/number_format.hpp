#pragma once
// One number format for every output file, so outputs are reproducible bytes
// and round-trip to double (17 significant digits would be exact; 12 keep the
// files readable while staying far below every tolerance the tests use).
#include <cmath>
#include <cstdio>
#include <string>

namespace hocbf::io {

/// Room for any number format_number_to writes, with its terminating zero.
constexpr int kNumberBuffer = 32;

/// Writes V into OUT (kNumberBuffer chars) without allocating; returns its length.
inline int format_number_to(char* out, double v) {
  if (std::isnan(v)) return std::snprintf(out, kNumberBuffer, "nan");
  if (std::isinf(v)) return std::snprintf(out, kNumberBuffer, v > 0 ? "inf" : "-inf");
  return std::snprintf(out, kNumberBuffer, "%.12g", v == 0.0 ? 0.0 : v);  // no "-0"
}

inline std::string format_number(double v) {
  char buffer[kNumberBuffer];
  return std::string(buffer, static_cast<std::size_t>(format_number_to(buffer, v)));
}

/// The same for YAML, where infinity is spelled .inf.
inline std::string format_yaml_number(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  return format_number(v);
}

}  // namespace hocbf::io
