#include "hocbf/sweep/sweep_journal.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "hocbf/errors.hpp"
#include "hocbf/interrupt.hpp"
#include "hocbf/io/hidden_entries.hpp"

namespace hocbf::sweep {
namespace fs = std::filesystem;
using io::os_reason;

namespace {

constexpr int kSyncRows = 64;
constexpr double kSyncSeconds = 1.0;

[[noreturn]] void fail(const std::string& what, int errnum) {
  throw RuntimeFailure(what + ": " + os_reason(errnum));
}

void sync_path(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);  // best effort: some file systems do not sync directories
  ::close(fd);
}

bool is_regular_file(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

void write_all(int fd, const std::string& bytes, const std::string& path) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("cannot write " + path, errno);
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

std::string SweepJournal::Identity::line() const {
  return "# hocbf-sim sweep journal 1: fingerprint " + fingerprint + ", shard " +
         std::to_string(shard) + "/" + std::to_string(shards) + ", runs " + std::to_string(begin) +
         ".." + std::to_string(end) + ", keep_trajectories " +
         (keep_trajectories ? "true" : "false") + "\n";
}

std::string SweepJournal::folder_of(const std::string& directory) {
  return directory + "/sweep.partial";
}

std::string SweepJournal::run_folder_name(int run) {
  char name[32];
  std::snprintf(name, sizeof name, "run-%06d", run);
  return name;
}

SweepJournal::SweepJournal(const std::string& directory, Identity identity, bool resume)
    : folder_(folder_of(directory)),
      identity_(std::move(identity)),
      offsets_(static_cast<std::size_t>(identity_.end - identity_.begin), -1),
      failed_(static_cast<std::size_t>(identity_.end - identity_.begin), false),
      last_sync_(std::chrono::steady_clock::now()) {
  const std::string journal = folder_ + "/journal.csv";
  struct stat st {};
  if (::lstat(folder_.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) {
      throw InputError(folder_ + ": not a folder (a symbolic link or a file; never followed)");
    }
    if (!resume) {
      throw InputError(folder_ +
                       ": holds the finished runs of an interrupted sweep; continue it with "
                       "--resume, or remove the folder to start over");
    }
    if (::lstat(journal.c_str(), &st) == 0) {
      open_existing(journal);
      return;
    }
  } else if (::mkdir(folder_.c_str(), 0777) != 0) {
    fail("cannot create " + folder_, errno);
  }
  create_new(journal);
}

SweepJournal::~SweepJournal() {
  if (fd_ < 0) return;
  try {
    sync();
  } catch (...) {
    // Destructors do not throw; what was written stays (only not forced to disk).
  }
  ::close(fd_);
}

void SweepJournal::create_new(const std::string& journal) {
  fd_ =
      ::open(journal.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_APPEND | O_CLOEXEC, 0666);
  if (fd_ < 0) fail("cannot create " + journal, errno);
  const std::string first = identity_.line();
  write_all(fd_, first, journal);
  size_ = static_cast<std::int64_t>(first.size());
  if (::fdatasync(fd_) != 0) fail("cannot sync " + journal, errno);
  sync_path(folder_);
}

void SweepJournal::open_existing(const std::string& journal) {
  fd_ = ::open(journal.c_str(), O_RDWR | O_NOFOLLOW | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) fail("cannot open " + journal, errno);
  // Reads it line by line; the last line may be cut short by a kill.
  std::string pending;
  std::int64_t line_start = 0, whole = 0;
  long line_number = 0;
  char buf[1 << 16];
  bool first = true;
  const auto take = [&](const std::string& line, std::int64_t at) {
    ++line_number;
    if (first) {
      first = false;
      if (line + "\n" != identity_.line()) {
        throw InputError(journal + ":1:1: (journal): belongs to another sweep or shard ('" + line +
                         "'; this is '" + identity_.line().substr(0, identity_.line().size() - 1) +
                         "'); remove " + folder_ + " to start over, or write elsewhere with -o");
      }
      return;
    }
    const auto comma = line.find(',');
    long run = -1;
    try {
      std::size_t used = 0;
      run = std::stol(line.substr(0, comma), &used);
      if (used != comma) run = -1;
    } catch (const std::exception&) {
      run = -1;
    }
    if (run < identity_.begin || run >= identity_.end) {
      throw InputError(journal + ":" + std::to_string(line_number) +
                       ":1: run: not a run of this shard (runs " + std::to_string(identity_.begin) +
                       ".." + std::to_string(identity_.end - 1) +
                       "); the journal is damaged: " + "remove " + folder_ + " to start over");
    }
    const bool failed = line.empty() || line.back() != ',';  // an ok row's error cell is empty
    const std::size_t slot = static_cast<std::size_t>(run - identity_.begin);
    // A kept run counts only with both of its files (a kill may have come
    // between its row and its folder reaching the disk).
    if (identity_.keep_trajectories && !failed) {
      const std::string dir = folder_ + "/runs/" + run_folder_name(static_cast<int>(run));
      if (!is_regular_file(dir + "/trajectory.csv") || !is_regular_file(dir + "/summary.yaml")) {
        return;
      }
    }
    offsets_[slot] = at;  // a later row of the same run replaces an earlier one
    failed_[slot] = failed;
  };
  while (true) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("cannot read " + journal, errno);
    if (n == 0) break;
    for (ssize_t i = 0; i < n; ++i) {
      if (buf[i] != '\n') {
        pending += buf[i];
        continue;
      }
      take(pending, line_start);
      whole += static_cast<std::int64_t>(pending.size()) + 1;
      line_start = whole;
      pending.clear();
    }
  }
  if (first) {
    throw InputError(journal + ":1:1: (journal): empty or cut short; remove " + folder_ +
                     " to start over");
  }
  if (!pending.empty() && ::ftruncate(fd_, whole) != 0) fail("cannot truncate " + journal, errno);
  size_ = whole;
  // Folders of runs that were in flight when the sweep stopped (the writer
  // lock is ours, so no live process is writing them).
  const std::string runs = folder_ + "/runs";
  std::error_code ec;
  for (fs::directory_iterator it(runs, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(".run-", 0) == 0) {
      std::error_code ignored;
      fs::remove_all(it->path(), ignored);
    }
  }
}

int SweepJournal::finished_count() const {
  int n = 0;
  for (auto o : offsets_) n += o >= 0 ? 1 : 0;
  return n;
}

int SweepJournal::failed_count() const {
  int n = 0;
  for (std::size_t i = 0; i < offsets_.size(); ++i) n += offsets_[i] >= 0 && failed_[i] ? 1 : 0;
  return n;
}

std::string SweepJournal::make_run_folder(int run) const {
  const std::string runs = folder_ + "/runs";
  if (::mkdir(runs.c_str(), 0777) != 0 && errno != EEXIST) fail("cannot create " + runs, errno);
  struct stat st {};
  if (::lstat(runs.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    throw RuntimeFailure(runs + ": not a folder (a symbolic link or a file; never followed)");
  }
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string path = runs + "/." + run_folder_name(run) + ".tmp-" + io::unique_suffix();
    if (::mkdir(path.c_str(), 0777) == 0) return path;
    if (errno != EEXIST) fail("cannot create " + path, errno);
  }
  fail("cannot create a folder for run " + std::to_string(run) + " in " + runs +
           " (100 random names taken)",
       EEXIST);
}

void SweepJournal::record(int run, const std::string& row, bool failed, const std::string& folder) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!folder.empty()) {
    const std::string target = folder_ + "/runs/" + run_folder_name(run);
    std::error_code ignored;
    fs::remove_all(target, ignored);  // of an earlier attempt whose row never made it
    if (::rename(folder.c_str(), target.c_str()) != 0) {
      fail("cannot rename " + folder + " to " + target, errno);
    }
  }
  write_all(fd_, row, folder_ + "/journal.csv");
  const std::size_t slot = static_cast<std::size_t>(run - identity_.begin);
  offsets_[slot] = size_;
  failed_[slot] = failed;
  size_ += static_cast<std::int64_t>(row.size());
  ++unsynced_;
  const auto now = std::chrono::steady_clock::now();
  if (unsynced_ >= kSyncRows ||
      std::chrono::duration<double>(now - last_sync_).count() >= kSyncSeconds) {
    sync_locked();
  }
}

void SweepJournal::sync() {
  std::lock_guard<std::mutex> lock(mutex_);
  sync_locked();
}

void SweepJournal::sync_locked() {
  if (identity_.keep_trajectories) sync_path(folder_ + "/runs");  // the renamed run folders
  if (::fdatasync(fd_) != 0) fail("cannot sync " + folder_ + "/journal.csv", errno);
  unsynced_ = 0;
  last_sync_ = std::chrono::steady_clock::now();
}

void SweepJournal::write_rows(io::OutputFile& out) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string row;
  char buf[4096];
  for (std::size_t i = 0; i < offsets_.size(); ++i) {
    if ((i & 0xffff) == 0 && stop_requested()) {
      throw Interrupted("sweep abandoned while writing sweep.csv (every row is kept in " + folder_ +
                        ")");
    }
    if (offsets_[i] < 0) {
      throw RuntimeFailure("run " + std::to_string(identity_.begin + static_cast<int>(i)) +
                           " is not in " + folder_ + "/journal.csv");
    }
    row.clear();
    for (std::int64_t at = offsets_[i];;) {
      const ssize_t n = ::pread(fd_, buf, sizeof buf, at);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) fail("cannot read " + folder_ + "/journal.csv", errno);
      if (n == 0) throw RuntimeFailure(folder_ + "/journal.csv: cut short at a row");
      const std::string_view chunk(buf, static_cast<std::size_t>(n));
      const auto eol = chunk.find('\n');
      if (eol != std::string_view::npos) {
        row.append(chunk.substr(0, eol + 1));
        break;
      }
      row.append(chunk);
      at += n;
    }
    out.write(row);
  }
}

void SweepJournal::move_runs(const std::string& destination) {
  const std::string runs = folder_ + "/runs";
  struct stat st {};
  if (::lstat(runs.c_str(), &st) != 0) return;
  if (::rename(runs.c_str(), destination.c_str()) != 0) {
    fail("cannot rename " + runs + " to " + destination, errno);
  }
}

void SweepJournal::remove() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::error_code ignored;
  fs::remove_all(folder_, ignored);
}

}  // namespace hocbf::sweep
