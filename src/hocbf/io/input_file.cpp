#include "hocbf/io/input_file.hpp"

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "hocbf/errors.hpp"
#include "hocbf/io/os_error.hpp"
#include "hocbf/printable_text.hpp"

namespace hocbf::io {

std::string read_input_file(const std::string& file, const std::string& what) {
  namespace fs = std::filesystem;
  const std::string where = printable(file) + ":1:1: (file): ";
  const std::string expected = " (an existing, readable file)";
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (fs::is_directory(status)) {
    throw InputError(where + "is a directory, not a " + what + expected);
  }
  // Opening or reading a FIFO or a device could block forever.
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    throw InputError(where + "the " + what + " is not a regular file" + expected);
  }
  errno = 0;
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw InputError(where + "cannot open the " + what + ": " + os_reason(errno) + expected);
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    throw InputError(where + "cannot read the " + what + ": " + os_reason(errno) + expected);
  }
  return text.str();
}

}  // namespace hocbf::io
