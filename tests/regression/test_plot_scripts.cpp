// Smoke tests of the plot scripts on tiny committed fixtures: each writes a
// PNG, and bad input exits 2. Skipped (not failed) when no Python with
// matplotlib, numpy and yaml exists, since the simulator does not need one.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "gtest/gtest.h"

namespace {

const std::string kSource = HOCBF_SOURCE_DIR;
const std::string kFixtures = kSource + "/tests/regression/fixtures";

int run_shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class PlotScripts : public ::testing::Test {
 protected:
  void SetUp() override {
    if (run_shell("'" + kSource + "/scripts/find_python.sh' >/dev/null 2>&1") != 0) {
      GTEST_SKIP() << "no Python with matplotlib, numpy and yaml (scripts/find_python.sh)";
    }
    dir_ = std::filesystem::temp_directory_path() /
           ("hocbf-plot-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }

  /// Runs SCRIPT directly, so its shebang and interpreter hand-off are tested too.
  int plot(const std::string& script, const std::string& args) {
    return run_shell("'" + kSource + "/scripts/" + script + "' " + args + " 2>'" +
                     (dir_ / "stderr").string() + "'");
  }

  static bool is_png(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    char magic[8] = {};
    in.read(magic, sizeof magic);
    return in && std::string(magic, 8) == "\x89PNG\r\n\x1a\n" &&
           std::filesystem::file_size(p) > 10000;  // a blank canvas alone is smaller
  }

  std::filesystem::path dir_;
};

TEST_F(PlotScripts, TrajectoryWritesPng) {
  const auto out = dir_ / "trajectory.png";
  ASSERT_EQ(
      plot("plot_trajectory.py", "'" + kFixtures + "/plot_run' '" + kFixtures +
                                     "/plot_run' --labels a,b --panels -o '" + out.string() + "'"),
      0);
  EXPECT_TRUE(is_png(out));
}

TEST_F(PlotScripts, BoundMapWritesPng) {
  const auto out = dir_ / "map.png";
  ASSERT_EQ(plot("plot_bound_map.py",
                 "'" + kFixtures + "/plot_map' --column both -o '" + out.string() + "'"),
            0);
  EXPECT_TRUE(is_png(out));
}

TEST_F(PlotScripts, MissingRunDirExitsTwoAndWritesNothing) {
  const auto out = dir_ / "none.png";
  EXPECT_EQ(
      plot("plot_trajectory.py", "'" + (dir_ / "absent").string() + "' -o '" + out.string() + "'"),
      2);
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
