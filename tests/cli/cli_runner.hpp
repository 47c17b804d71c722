#pragma once
// Runs the hocbf-sim binary as a user would, capturing exit code and output.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace hocbf::testing {

/// The paper's Fig. 2 scenario (configs/paper/fig2_homrcbf.yaml).
inline const std::string kFig2 = std::string(HOCBF_SOURCE_DIR) + "/configs/paper/fig2_homrcbf.yaml";

/// `--set` values that make kFig2 a run far longer than any test waits for (10^6 MPC steps).
/// The estimate is redrawn at every step (uniform_ball), so the robot never settles at the
/// goal, where a step costs almost nothing: a settled 40 000-step run ends within a second.
inline const std::string kBusyDuration = "simulation.duration=50000";
inline const std::string kBusyError = "sensing.error={type: uniform_ball, magnitude: 1}";

/// The names in DIR (none when it cannot be read).
inline std::set<std::string> folder_entries(const std::filesystem::path& dir) {
  std::set<std::string> names;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    names.insert(it->path().filename().string());
  }
  return names;
}

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hocbf-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Runs `hocbf-sim ARGS` (ARGS already shell-quoted) in WORKDIR.
inline CliResult run_cli(const std::string& args, const std::filesystem::path& workdir) {
  const auto out = workdir / "cli.stdout";
  const auto err = workdir / "cli.stderr";
  const std::string command = "cd '" + workdir.string() + "' && '" + std::string(HOCBF_CLI) + "' " +
                              args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

#ifdef HOCBF_CSV_COMPARE
/// hocbf-csv-compare A B TOLERANCES, its output in DIR/cmp.txt: its exit code
/// (0 match, 1 mismatch, 2 bad input). For the programs that define
/// HOCBF_CSV_COMPARE (tests/cli/tests.cmake).
inline int compare(const std::filesystem::path& a, const std::filesystem::path& b,
                   const std::string& tolerances, const std::filesystem::path& dir) {
  const std::string command = "'" + std::string(HOCBF_CSV_COMPARE) + "' '" + a.string() + "' '" +
                              b.string() + "' " + tolerances + " > '" + (dir / "cmp.txt").string() +
                              "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
#endif

}  // namespace hocbf::testing
