#pragma once
// Reading a whole input file (scenario, sweep file, --states CSV) with one
// message for each way it can fail: a directory, something that is not a
// regular file (a FIFO would block), or the OS's reason it cannot be opened.
#include <string>

namespace hocbf::io {

/// The whole of FILE; InputError "FILE:1:1: (file): ... (an existing,
/// readable file)" otherwise. WHAT names the file's role, e.g. "scenario file".
std::string read_input_file(const std::string& file, const std::string& what);

}  // namespace hocbf::io
