#include "hocbf/io/output_folder.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "hocbf/errors.hpp"
#include "hocbf/io/hidden_entries.hpp"
#include "hocbf/io/writer_lock.hpp"

namespace hocbf::io {
namespace fs = std::filesystem;

namespace {

bool lstat_of(const std::string& path, struct stat& st) { return ::lstat(path.c_str(), &st) == 0; }

[[noreturn]] void fail(const std::string& what, int errnum) {
  throw RuntimeFailure(what + ": " + os_reason(errnum));
}

void make_directory(const std::string& path, mode_t mode) {
  if (::mkdir(path.c_str(), mode) != 0 && errno != EEXIST) {
    fail("cannot create directory " + path, errno);
  }
  struct stat st {};
  if (!lstat_of(path, st) || !S_ISDIR(st.st_mode)) {
    throw RuntimeFailure("cannot create directory " + path +
                         ": something else (a file or a symbolic link) has that name");
  }
}

// The file-system operations that may not support RENAME_EXCHANGE or
// RENAME_NOREPLACE (NFS, some FUSE file systems) say so with these.
bool unsupported(int errnum) { return errnum == EINVAL || errnum == ENOSYS || errnum == ENOTSUP; }

void sync_directory(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);  // best effort: some file systems do not sync directories
  ::close(fd);
}

// A copy of the file or symbolic link FROM at TO (which must not exist),
// when a hard link is not possible; never follows a link.
void copy_entry(const std::string& from, const std::string& to, const struct stat& st) {
  if (S_ISLNK(st.st_mode)) {
    std::vector<char> target(static_cast<std::size_t>(st.st_size) + 2);
    const ssize_t n = ::readlink(from.c_str(), target.data(), target.size() - 1);
    if (n < 0) fail("cannot read the link " + from, errno);
    target[static_cast<std::size_t>(n)] = '\0';
    if (::symlink(target.data(), to.c_str()) != 0) fail("cannot create " + to, errno);
    return;
  }
  const int in = ::open(from.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (in < 0) fail("cannot read " + from, errno);
  try {
    OutputFile out = OutputFile::create(to);
    char buf[64 * 1024];
    while (true) {
      const ssize_t n = ::read(in, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) fail("cannot read " + from, errno);
      if (n == 0) break;
      out.write(std::string_view(buf, static_cast<std::size_t>(n)));
    }
    out.close();
  } catch (...) {
    ::close(in);
    throw;
  }
  ::close(in);
}

}  // namespace

OutputFolder::OutputFolder(const std::string& directory, std::vector<std::string> owned)
    : directory_(directory), owned_(std::move(owned)) {
  while (directory_.size() > 1 && directory_.back() == '/') directory_.pop_back();
  const fs::path path(directory_);
  name_ = path.filename().string();
  if (name_.empty() || name_ == "." || name_ == ".." || directory_ == "/") {
    throw InputError("-o " + directory +
                     ": name a folder (not '.', '..' or '/'): the output folder is replaced as "
                     "a whole when the command succeeds");
  }
  parent_ = path.parent_path().string();
  if (parent_.empty()) parent_ = ".";
  process_umask();  // read once, before any worker thread creates files
  try {
    // The parents that do not exist yet, outermost first.
    std::vector<std::string> missing;
    for (fs::path p = parent_; !p.empty() && p != p.root_path(); p = p.parent_path()) {
      struct stat st {};
      if (lstat_of(p.string(), st)) break;
      missing.push_back(p.string());
    }
    std::reverse(missing.begin(), missing.end());
    for (const auto& p : missing) {
      make_directory(p, 0777);
      created_parents_.push_back(p);
    }
    lock_ = std::make_unique<WriterLock>(parent_ + "/." + name_ + ".hocbf-lock", directory_);
    // Under the lock no live writer of DIR has a staging folder; those of
    // dead processes (SIGKILL, power loss) go.
    remove_stale_entries(parent_, "." + name_ + ".hocbf-staging-");
    remove_stale_entries(parent_, "." + name_ + ".hocbf-old-");
    struct stat st {};
    if (lstat_of(directory_, st)) {
      if (S_ISLNK(st.st_mode)) {
        throw InputError("-o " + directory_ +
                         ": a symbolic link; outputs are never written through a link (name the "
                         "folder itself)");
      }
      if (!S_ISDIR(st.st_mode))
        throw InputError("-o " + directory_ + ": exists and is not a folder");
      carry_over_foreign_entries(false);
    }
  } catch (...) {
    lock_.reset();
    for (auto p = created_parents_.rbegin(); p != created_parents_.rend(); ++p) ::rmdir(p->c_str());
    throw;
  }
}

OutputFolder::~OutputFolder() {
  if (!committed_ && !staging_.empty()) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
  if (!committed_ && created_directory_) ::rmdir(directory_.c_str());  // only if empty
  lock_.reset();
  if (!committed_) {
    for (auto p = created_parents_.rbegin(); p != created_parents_.rend(); ++p) ::rmdir(p->c_str());
  }
}

void OutputFolder::ensure_directory() {
  struct stat st {};
  if (lstat_of(directory_, st)) return;  // checked by the constructor
  make_directory(directory_, 0777);
  created_directory_ = true;
}

void OutputFolder::make_staging() {
  if (!staging_.empty()) return;
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string path = parent_ + "/." + name_ + ".hocbf-staging-" + unique_suffix();
    if (::mkdir(path.c_str(), 0700) == 0) {
      staging_ = path;
      return;
    }
    if (errno != EEXIST) fail("cannot create the staging folder " + path, errno);
  }
  fail("cannot create a staging folder beside " + directory_ + " (100 random names taken)", EEXIST);
}

std::string OutputFolder::staged(const std::string& relative) {
  make_staging();
  const fs::path rel(relative);
  std::string at = staging_;
  for (const auto& part : rel.parent_path()) {
    at += "/" + part.string();
    make_directory(at, 0777);
  }
  return staging_ + "/" + relative;
}

OutputFile OutputFolder::create(const std::string& relative) {
  return OutputFile::create(staged(relative));
}

void OutputFolder::write(const std::string& relative, const std::string& contents) {
  OutputFile file = create(relative);
  file.write(contents);
  file.close();
}

// The entries of DIR this command does not write. Before running (AT_COMMIT
// false) a folder among them is refused up front; at commit the files and
// links among them are hard linked into the staging folder so that they stay.
void OutputFolder::carry_over_foreign_entries(bool at_commit) {
  std::error_code ec;
  for (fs::directory_iterator it(directory_, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (std::find(owned_.begin(), owned_.end(), name) != owned_.end()) continue;
    const std::string from = directory_ + "/" + name;
    struct stat st {};
    if (!lstat_of(from, st)) continue;  // removed meanwhile
    if (S_ISDIR(st.st_mode)) {
      const std::string what = "-o " + directory_ + ": holds the folder '" + name +
                               "', which this command does not write; the output folder is "
                               "replaced as a whole, so it may hold only files besides the "
                               "command's outputs (move it, or write elsewhere with -o)";
      if (at_commit) throw RuntimeFailure(what + "; nothing was replaced");
      throw InputError(what);
    }
    if (!at_commit) continue;
    const std::string to = staging_ + "/" + name;
    if (::linkat(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), 0) == 0) continue;
    if (S_ISREG(st.st_mode) || S_ISLNK(st.st_mode)) {
      copy_entry(from, to, st);
      continue;
    }
    fail("cannot keep " + from + " in the new output folder", errno);
  }
  if (ec) fail("cannot list " + directory_, ec.value());
}

void OutputFolder::commit() {
  make_staging();
  struct stat st {};
  bool exists = lstat_of(directory_, st);
  if (exists && !S_ISDIR(st.st_mode)) {
    throw RuntimeFailure(directory_ + ": no longer a folder; nothing was replaced");
  }
  if (exists) carry_over_foreign_entries(true);
  const mode_t mode = exists ? (st.st_mode & 07777) : (0777 & ~process_umask());
  if (::chmod(staging_.c_str(), mode) != 0) fail("cannot set the mode of " + staging_, errno);

  std::string old;  // where the replaced folder is, to be removed
  if (!exists) {
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, directory_.c_str(), RENAME_NOREPLACE) !=
        0) {
      const int e = errno;
      if (!unsupported(e)) fail("cannot rename " + staging_ + " to " + directory_, e);
      if (::rename(staging_.c_str(), directory_.c_str()) != 0) {
        fail("cannot rename " + staging_ + " to " + directory_, errno);
      }
    }
  } else if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, directory_.c_str(),
                         RENAME_EXCHANGE) == 0) {
    old = staging_;  // the exchange left the old folder at the staging name
  } else {
    const int e = errno;
    if (!unsupported(e)) fail("cannot exchange " + staging_ + " with " + directory_, e);
    // No atomic exchange here (e.g. NFS): two renames. Between them DIR is
    // absent for a moment, never a mix of two outputs.
    old = parent_ + "/." + name_ + ".hocbf-old-" + unique_suffix();
    if (::rename(directory_.c_str(), old.c_str()) != 0) {
      fail("cannot rename " + directory_ + " to " + old, errno);
    }
    if (::rename(staging_.c_str(), directory_.c_str()) != 0) {
      const int e2 = errno;
      ::rename(old.c_str(), directory_.c_str());
      fail("cannot rename " + staging_ + " to " + directory_, e2);
    }
  }
  committed_ = true;
  staging_.clear();
  sync_directory(parent_);
  if (!old.empty()) {
    std::error_code ignored;
    fs::remove_all(old, ignored);  // if this is cut short, the next writer removes the rest
  }
}

}  // namespace hocbf::io
