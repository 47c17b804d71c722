#pragma once
// Writes a command's output files so that a failed command leaves nothing
// partial: every file goes to a temporary name beside its target, and only
// when all are written are they renamed into place.
#include <string>
#include <vector>

namespace hocbf::io {

class AtomicOutput {
 public:
  /// DIRECTORY is created (with parents) when commit() runs.
  explicit AtomicOutput(std::string directory);
  ~AtomicOutput();  ///< removes any temporary file not committed
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  /// Queues NAME (a path relative to the directory; parents are created) with CONTENTS.
  void add(const std::string& name, std::string contents);
  /// Writes every file to a temporary name, then renames them all. Throws
  /// RuntimeFailure (and removes what it wrote) on any I/O error.
  void commit();

 private:
  std::string directory_;
  std::vector<std::pair<std::string, std::string>> files_;
  std::vector<std::string> temporaries_;
};

/// Writes one file atomically (temporary name + rename), creating parents.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace hocbf::io
