#pragma once
// One number format for every output file, so outputs are reproducible bytes
// and round-trip to double (17 significant digits would be exact; 12 keep the
// files readable while staying far below every tolerance the tests use).
#include <cmath>
#include <cstdio>
#include <string>

namespace hocbf::io {

inline std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.12g", v == 0.0 ? 0.0 : v);  // no "-0"
  return buffer;
}

/// The same for YAML, where infinity is spelled .inf.
inline std::string format_yaml_number(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  return format_number(v);
}

}  // namespace hocbf::io
