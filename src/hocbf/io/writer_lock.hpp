#pragma once
// One writer at a time for an output folder: an exclusive flock(2) on a lock
// file beside the folder (PARENT/.NAME.hocbf-lock; beside, not inside,
// because the folder itself is replaced when the command commits). The file
// holds the writer's pid so that a refused second writer can name it. The
// kernel drops the lock when its process dies, so a killed writer never
// blocks the next one; the file is removed when the lock is released.
#include <string>

namespace hocbf::io {

class WriterLock {
 public:
  /// Takes the lock at PATH without waiting. RuntimeFailure if another
  /// process holds it ("another hocbf-sim (pid N) is writing FOLDER"), if
  /// PATH is a symbolic link or not a plain file of ours (never followed or
  /// truncated), or on an I/O error (with the OS reason).
  WriterLock(std::string path, const std::string& folder);
  ~WriterLock();  ///< removes the lock file and releases the lock
  WriterLock(const WriterLock&) = delete;
  WriterLock& operator=(const WriterLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace hocbf::io
