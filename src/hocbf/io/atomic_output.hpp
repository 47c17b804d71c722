#pragma once
// One output file written atomically (the `filter` command's OUT.csv): the
// contents go to a temporary file beside the target, created exclusively
// with a random name (PARENT/.NAME.hocbf-tmp-<pid>-<random>, O_EXCL |
// O_NOFOLLOW: never an existing file, never through a planted link), and
// are renamed over the target only when completely written. Temporaries of
// dead processes beside the same target are removed. Output folders of
// several files are committed as a unit by io::OutputFolder instead.
#include <string>

namespace hocbf::io {

/// Writes PATH atomically, creating its parents. RuntimeFailure naming the
/// OS reason on any I/O error; then nothing is left behind.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace hocbf::io
