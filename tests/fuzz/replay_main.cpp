// The fuzz targets as ordinary programs of the test suite: each argument is
// a file or a folder of inputs (a committed corpus, past crashers), and every
// input is fed to LLVMFuzzerTestOneInput once. A broken invariant aborts
// (fuzz_check.hpp); an input that takes longer than HOCBF_REPLAY_TIMEOUT
// seconds (default 30) is reported by name and fails the test, so a hang
// found once stays found.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

char g_current[4096];

void on_timeout(int) {
  static const char prefix[] = "replay: timed out on ";
  [[maybe_unused]] ssize_t n = ::write(2, prefix, sizeof prefix - 1);
  n = ::write(2, g_current, std::strlen(g_current));
  n = ::write(2, "\n", 1);
  ::_exit(1);
}

// The inputs under PATH, sorted; hidden files (.gitkeep) are not inputs.
std::vector<std::filesystem::path> inputs_of(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  if (fs::is_directory(path)) {
    for (const auto& entry : fs::directory_iterator(path)) {
      if (entry.is_regular_file() && entry.path().filename().string()[0] != '.') {
        files.push_back(entry.path());
      }
    }
    std::sort(files.begin(), files.end());
  } else if (fs::is_regular_file(path)) {
    files.push_back(path);
  } else {
    std::fprintf(stderr, "replay: %s is neither a file nor a folder\n", path.c_str());
    std::exit(1);
  }
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s DIR_OR_FILE...\n", argv[0]);
    return 2;
  }
  const char* timeout_text = std::getenv("HOCBF_REPLAY_TIMEOUT");
  const unsigned timeout = timeout_text ? static_cast<unsigned>(std::atoi(timeout_text)) : 30;
  ::signal(SIGALRM, on_timeout);
  int replayed = 0;
  for (int a = 1; a < argc; ++a) {
    for (const auto& file : inputs_of(argv[a])) {
      std::snprintf(g_current, sizeof g_current, "%s", file.c_str());
      std::ifstream in(file, std::ios::binary);
      std::ostringstream bytes;
      bytes << in.rdbuf();
      const std::string input = bytes.str();
      // Named first, so that a crash report follows the name of its input.
      std::printf("replay: %s\n", file.c_str());
      std::fflush(stdout);
      ::alarm(timeout);
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
      ::alarm(0);
      ++replayed;
    }
  }
  if (replayed == 0) {
    std::fprintf(stderr, "replay: no input found\n");
    return 1;
  }
  std::printf("replay: %d inputs, every invariant held\n", replayed);
  return 0;
}
