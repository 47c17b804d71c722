#pragma once
// The hidden names a command uses beside its output, and the removal of the
// ones that a killed process (SIGKILL, power loss) left behind. Each name
// carries the writer's pid: PREFIX + "<pid>-<random>", the random part from
// getrandom(2), so nobody can plant an entry under a name we will use.
#include <filesystem>
#include <string>

namespace hocbf::io {

/// "<pid>-<16 random hex digits>".
std::string unique_suffix();

/// Removes every entry of FOLDER named PREFIX + "<pid>-..." whose process no
/// longer exists (kill(pid, 0) fails with ESRCH). Symbolic links are removed,
/// never followed. Errors are ignored: a leftover is harmless and is tried again
/// next time.
void remove_stale_entries(const std::filesystem::path& folder, const std::string& prefix);

/// The umask of the process (read once; the mode files get is 0666 & ~umask).
unsigned process_umask();

}  // namespace hocbf::io
