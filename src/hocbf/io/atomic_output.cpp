#include "hocbf/io/atomic_output.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "hocbf/errors.hpp"
#include "hocbf/io/os_error.hpp"

namespace hocbf::io {
namespace fs = std::filesystem;

namespace {
std::string temporary_name(const fs::path& target) {
  return (target.parent_path() /
          ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid())))
      .string();
}

void make_directories(const fs::path& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw RuntimeFailure("cannot create directory " + dir.string() + ": " + ec.message());
}

void write_whole(const std::string& path, const std::string& contents) {
  // The stream's open, write and close set errno when they fail.
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << contents;
  out.close();
  if (!out) throw RuntimeFailure("cannot write " + path + ": " + os_reason(errno));
}
}  // namespace

AtomicOutput::AtomicOutput(std::string directory) : directory_(std::move(directory)) {}

AtomicOutput::~AtomicOutput() {
  for (const auto& t : temporaries_) std::remove(t.c_str());
}

void AtomicOutput::add(const std::string& name, std::string contents) {
  files_.emplace_back(name, std::move(contents));
}

void AtomicOutput::commit() {
  make_directories(directory_);
  std::vector<std::string> targets;
  for (const auto& [name, contents] : files_) {
    const fs::path target = fs::path(directory_) / name;
    make_directories(target.parent_path());
    const std::string temporary = temporary_name(target);
    temporaries_.push_back(temporary);
    write_whole(temporary, contents);
    targets.push_back(target.string());
  }
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (std::rename(temporaries_[i].c_str(), targets[i].c_str()) != 0) {
      const int reason = errno;
      // Undo the renames already made so that nothing partial stays behind.
      for (std::size_t j = 0; j < i; ++j) std::remove(targets[j].c_str());
      throw RuntimeFailure("cannot rename " + temporaries_[i] + " to " + targets[i] + ": " +
                           os_reason(reason));
    }
  }
  temporaries_.clear();
  files_.clear();
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  const fs::path target(path);
  AtomicOutput out(target.parent_path().string());
  out.add(target.filename().string(), contents);
  out.commit();
}

}  // namespace hocbf::io
