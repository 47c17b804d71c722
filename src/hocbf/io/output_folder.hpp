#pragma once
// A command's output folder (-o DIR), committed as a unit. Everything is
// written into a fresh hidden staging folder beside DIR
// (PARENT/.NAME.hocbf-staging-<pid>-<random>, created exclusively, mode 0700
// while it is written), and commit() puts it in DIR's place with one
// renameat2(RENAME_EXCHANGE): a reader sees the old folder or the new one,
// never a mix, and a failed, interrupted or killed command changes nothing.
// The command's own names in DIR (OWNED: e.g. trajectory.csv and
// summary.yaml for `run`) are replaced; any other file in DIR is kept (hard
// linked into the new folder). One writer at a time (WriterLock); staging
// folders of dead processes are removed when the next writer starts.
// docs/architecture.md "Outputs" has the whole protocol.
#include <memory>
#include <string>
#include <vector>

#include "hocbf/io/output_file.hpp"

namespace hocbf::io {

class WriterLock;

class OutputFolder {
 public:
  /// Prepares to write DIRECTORY, of which this command writes the entries
  /// named in OWNED. Creates DIRECTORY's parents, takes the writer lock
  /// beside it (RuntimeFailure naming the other writer's pid if it is held),
  /// removes stale staging folders of dead processes, and checks DIRECTORY:
  /// InputError if it is ".", a symbolic link, not a folder, or holds a
  /// folder not in OWNED (which replacing DIRECTORY would lose).
  OutputFolder(const std::string& directory, std::vector<std::string> owned);
  /// Without commit(): removes the staging folder, the lock, DIRECTORY if
  /// this object created it and it is empty, and the parents it created.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// DIRECTORY as given (no trailing slash).
  const std::string& directory() const { return directory_; }
  /// Makes DIRECTORY exist now, for state a command keeps inside it while it
  /// runs (the sweep journal). Removed again by the destructor if empty.
  void ensure_directory();

  /// The path of RELATIVE inside the staging folder (created on first use);
  /// the parents of RELATIVE are created.
  std::string staged(const std::string& relative);
  /// Creates RELATIVE in the staging folder (exclusive, never through a link).
  OutputFile create(const std::string& relative);
  /// Creates RELATIVE in the staging folder with CONTENTS.
  void write(const std::string& relative, const std::string& contents);

  /// Puts the staging folder in DIRECTORY's place in one step; the old
  /// folder is removed. RuntimeFailure (and nothing changed) on error.
  void commit();

 private:
  void make_staging();
  void carry_over_foreign_entries(bool at_commit);

  std::string directory_;
  std::string parent_;
  std::string name_;
  std::vector<std::string> owned_;
  std::vector<std::string> created_parents_;  // innermost last
  bool created_directory_ = false;
  std::string staging_;  // empty until first use
  bool committed_ = false;
  std::unique_ptr<WriterLock> lock_;
};

}  // namespace hocbf::io
