#pragma once
// Problems found in a scenario, each tied to the dotted key path it concerns.
// The reader knows where every key sits in its file and turns a path into
// FILE:LINE:COL when the problems are printed, so checks that run after
// reading (filter applicability, safe start) still point at the right line.
#include <cstddef>
#include <string>
#include <vector>

namespace hocbf {

/// The most problems (errors, and separately warnings) one check reports
/// (README, "Command line"); past them a last line says how many more were
/// found. A file of 10^6 unknown keys then costs 21 lines, not 10^6 lines of
/// text held in memory and printed.
inline constexpr std::size_t kMaxReportedProblems = 20;

struct Diagnostic {
  std::string path;      ///< dotted key path, e.g. "obstacles.0.radius"
  std::string what;      ///< what is wrong
  std::string expected;  ///< what was expected (may be empty)
};

class Diagnostics {
 public:
  void error(std::string path, std::string what, std::string expected = {}) {
    add(errors_, more_errors_, std::move(path), std::move(what), std::move(expected));
  }
  void warning(std::string path, std::string what, std::string expected = {}) {
    add(warnings_, more_warnings_, std::move(path), std::move(what), std::move(expected));
  }
  bool ok() const { return errors_.empty(); }
  /// The first kMaxReportedProblems errors and, when there were more, one
  /// last entry (path "(document)") that counts the others: one entry a line.
  const std::vector<Diagnostic>& errors() const { return errors_; }
  const std::vector<Diagnostic>& warnings() const { return warnings_; }
  /// True when a further error would only be counted (not kept, not
  /// printed): a caller may then skip the work of locating it.
  bool errors_capped() const { return errors_.size() >= kMaxReportedProblems; }

 private:
  static void add(std::vector<Diagnostic>& list, std::size_t& more, std::string path,
                  std::string what, std::string expected) {
    if (list.size() < kMaxReportedProblems) {
      list.push_back({std::move(path), std::move(what), std::move(expected)});
      return;
    }
    ++more;
    Diagnostic summary{
        "(document)",
        "... " + std::to_string(more) + " more problem" + (more == 1 ? "" : "s") + " not shown",
        "at most " + std::to_string(kMaxReportedProblems) + " are reported"};
    if (more == 1) {
      list.push_back(std::move(summary));
    } else {
      list.back() = std::move(summary);
    }
  }

  std::vector<Diagnostic> errors_;
  std::vector<Diagnostic> warnings_;
  std::size_t more_errors_ = 0;
  std::size_t more_warnings_ = 0;
};

}  // namespace hocbf
