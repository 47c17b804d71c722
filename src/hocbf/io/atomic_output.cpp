#include "hocbf/io/atomic_output.hpp"

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>

#include "hocbf/errors.hpp"
#include "hocbf/io/hidden_entries.hpp"
#include "hocbf/io/os_error.hpp"
#include "hocbf/io/output_file.hpp"

namespace hocbf::io {
namespace fs = std::filesystem;

void write_file_atomically(const std::string& path, const std::string& contents) {
  const fs::path target(path);
  const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) {
    throw RuntimeFailure("cannot create directory " + parent.string() + ": " +
                         os_reason(ec.value()));
  }
  const std::string prefix = "." + target.filename().string() + ".hocbf-tmp-";
  remove_stale_entries(parent, prefix);
  std::string temporary;
  std::unique_ptr<OutputFile> file;
  for (int attempt = 0; !file; ++attempt) {
    temporary = (parent / (prefix + unique_suffix())).string();
    try {
      file = std::make_unique<OutputFile>(OutputFile::create(temporary));
    } catch (const RuntimeFailure&) {
      if (attempt >= 100) throw;  // EEXIST on a random name is a planted entry: try another
    }
  }
  try {
    file->write(contents);
    file->close();
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
      throw RuntimeFailure("cannot rename " + temporary + " to " + path + ": " + os_reason(errno));
    }
  } catch (...) {
    file.reset();
    std::remove(temporary.c_str());
    throw;
  }
}

}  // namespace hocbf::io
