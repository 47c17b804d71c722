#pragma once
// Problems found in a scenario, each tied to the dotted key path it concerns.
// The reader knows where every key sits in its file and turns a path into
// FILE:LINE:COL when the problems are printed, so checks that run after
// reading (filter applicability, safe start) still point at the right line.
#include <string>
#include <vector>

namespace hocbf {

struct Diagnostic {
  std::string path;      ///< dotted key path, e.g. "obstacles.0.radius"
  std::string what;      ///< what is wrong
  std::string expected;  ///< what was expected (may be empty)
};

class Diagnostics {
 public:
  void error(std::string path, std::string what, std::string expected = {}) {
    errors_.push_back({std::move(path), std::move(what), std::move(expected)});
  }
  void warning(std::string path, std::string what, std::string expected = {}) {
    warnings_.push_back({std::move(path), std::move(what), std::move(expected)});
  }
  bool ok() const { return errors_.empty(); }
  const std::vector<Diagnostic>& errors() const { return errors_; }
  const std::vector<Diagnostic>& warnings() const { return warnings_; }

 private:
  std::vector<Diagnostic> errors_;
  std::vector<Diagnostic> warnings_;
};

}  // namespace hocbf
