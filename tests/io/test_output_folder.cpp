// The io layer on its own: streamed trajectory.csv against the in-memory one,
// OutputFolder's commit as a unit, its writer lock and cleanup, and files
// that are never opened through a planted link.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "hocbf/errors.hpp"
#include "hocbf/io/atomic_output.hpp"
#include "hocbf/io/output_folder.hpp"
#include "hocbf/io/run_output.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sim/scenario_loading.hpp"

namespace hocbf::io {
namespace {
namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    names.insert(it->path().filename().string());
  }
  return names;
}

pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hocbf-io-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

sim::RunResult fig2_run(const std::vector<std::string>& sets, sim::StepSink* sink = nullptr) {
  const std::string file = std::string(HOCBF_SOURCE_DIR) + "/configs/paper/fig2_homrcbf.yaml";
  sim::ClosedLoop loop(sim::load_scenario(file, sets).scenario);
  if (!sink) return loop.run();
  sim::RunResult r;
  r.summary = loop.run(*sink);
  return r;
}

TEST_F(OutputFolderTest, StreamedTrajectoryIsTheInMemoryOneByteForByte) {
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{"simulation.duration=3"},
        std::vector<std::string>{"simulation.duration=3", "obstacles=[]", "filter.type=none"}}) {
    const sim::RunResult kept = fig2_run(sets);
    const fs::path path = dir_ / "t.csv";
    fs::remove(path);
    OutputFile file = OutputFile::create(path.string());
    const config::Scenario unicycle;  // the paper's robot: its names make the header
    TrajectoryWriter writer(file, unicycle.system_model());
    const sim::RunResult streamed = fig2_run(sets, &writer);
    file.close();
    EXPECT_EQ(read(path), trajectory_csv(kept, unicycle.system_model()));
    const std::string csv = read(path);
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), kept.summary.steps + 1);
    EXPECT_EQ(file.hash().hex(), fnv1a_hex(read(path)));
    EXPECT_EQ(streamed.summary.steps, kept.summary.steps);
    EXPECT_EQ(streamed.summary.min_h, kept.summary.min_h);
  }
}

TEST_F(OutputFolderTest, NothingIsVisibleBeforeCommitAndAllOfItAfter) {
  const fs::path out = dir_ / "a/b/out";
  {
    OutputFolder folder(out.string(), {"x.csv", "y.yaml"});
    EXPECT_TRUE(fs::exists(dir_ / "a/b/.out.hocbf-lock"));
    OutputFile f = folder.create("x.csv");
    f.write("1,2\n");
    f.close();
    folder.write("y.yaml", "k: 1\n");
    EXPECT_FALSE(fs::exists(out));
    folder.commit();
    EXPECT_EQ(read(out / "x.csv"), "1,2\n");
    EXPECT_EQ(read(out / "y.yaml"), "k: 1\n");
  }
  EXPECT_EQ(entries(dir_ / "a/b"), std::set<std::string>{"out"}) << "lock and staging gone";
  // A second commit replaces the owned names, keeps other files, drops what it no longer writes.
  write(out / "notes.txt", "mine\n");
  {
    OutputFolder folder(out.string(), {"x.csv", "y.yaml"});
    folder.write("x.csv", "3,4\n");
    EXPECT_EQ(read(out / "x.csv"), "1,2\n") << "the old output until the commit";
    folder.commit();
  }
  EXPECT_EQ(entries(out), (std::set<std::string>{"x.csv", "notes.txt"}));
  EXPECT_EQ(read(out / "x.csv"), "3,4\n");
  EXPECT_EQ(read(out / "notes.txt"), "mine\n");
}

TEST_F(OutputFolderTest, WithoutCommitNothingIsLeftNotEvenTheParentsItCreated) {
  {
    OutputFolder folder((dir_ / "p/q/out").string(), {"x.csv"});
    folder.ensure_directory();
    folder.write("x.csv", "1\n");
    EXPECT_TRUE(fs::exists(dir_ / "p/q/out"));
  }
  EXPECT_EQ(entries(dir_), std::set<std::string>{});
  // An existing folder is left as it was.
  fs::create_directories(dir_ / "kept");
  write(dir_ / "kept/x.csv", "old\n");
  {
    OutputFolder folder((dir_ / "kept").string(), {"x.csv"});
    folder.write("x.csv", "new\n");
  }
  EXPECT_EQ(read(dir_ / "kept/x.csv"), "old\n");
  EXPECT_EQ(entries(dir_), std::set<std::string>{"kept"});
}

TEST_F(OutputFolderTest, SecondWriterIsRefusedWithTheFirstOnesPid) {
  OutputFolder first((dir_ / "out").string(), {"x.csv"});
  try {
    OutputFolder second((dir_ / "out").string(), {"x.csv"});
    FAIL() << "not refused";
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("another hocbf-sim (pid " + std::to_string(::getpid()) +
                                         ") is writing "),
              std::string::npos)
        << e.what();
  }
}

TEST_F(OutputFolderTest, StaleStagingOfDeadProcessesGoesLiveOnesStay) {
  const fs::path dead = dir_ / (".out.hocbf-staging-" + std::to_string(dead_pid()) + "-00");
  const fs::path old = dir_ / (".out.hocbf-old-" + std::to_string(dead_pid()) + "-00");
  const fs::path live = dir_ / (".out.hocbf-staging-" + std::to_string(::getpid()) + "-00");
  const fs::path other = dir_ / (".other.hocbf-staging-" + std::to_string(dead_pid()) + "-00");
  for (const auto& p : {dead, old, live, other}) fs::create_directories(p / "runs");
  { OutputFolder folder((dir_ / "out").string(), {"x.csv"}); }
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_FALSE(fs::exists(old));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other)) << "another folder's staging is its own writer's business";
}

TEST_F(OutputFolderTest, LinksAndForeignFoldersAreRefused) {
  write(dir_ / "victim.txt", "precious\n");
  fs::create_symlink(dir_ / "victim.txt", dir_ / ".out.hocbf-lock");
  EXPECT_THROW(OutputFolder((dir_ / "out").string(), {"x.csv"}), RuntimeFailure);
  EXPECT_EQ(read(dir_ / "victim.txt"), "precious\n");
  fs::create_directories(dir_ / "real");
  fs::create_directory_symlink(dir_ / "real", dir_ / "link");
  EXPECT_THROW(OutputFolder((dir_ / "link").string(), {"x.csv"}), InputError);
  fs::create_directories(dir_ / "real/sub");
  EXPECT_THROW(OutputFolder((dir_ / "real").string(), {"x.csv"}), InputError);
  EXPECT_NO_THROW(OutputFolder((dir_ / "real").string(), {"x.csv", "sub"}));
  EXPECT_THROW(OutputFolder(".", {"x.csv"}), InputError);
}

TEST_F(OutputFolderTest, FilesAreCreatedExclusivelyAndNeverThroughALink) {
  write(dir_ / "victim.txt", "precious\n");
  fs::create_symlink(dir_ / "victim.txt", dir_ / "link.csv");
  try {
    OutputFile::create((dir_ / "link.csv").string());
    FAIL();
  } catch (const WriteFailure& e) {
    EXPECT_NE(std::string(e.what()).find("File exists"), std::string::npos) << e.what();
  }
  fs::create_symlink(dir_ / "nowhere.txt", dir_ / "dangling.csv");
  EXPECT_THROW(OutputFile::create((dir_ / "dangling.csv").string()), WriteFailure);
  EXPECT_FALSE(fs::exists(dir_ / "nowhere.txt")) << "a dangling link is not followed either";
  EXPECT_EQ(read(dir_ / "victim.txt"), "precious\n");
}

TEST_F(OutputFolderTest, SingleFilesReplaceALinkInsteadOfWritingThroughIt) {
  write(dir_ / "victim.txt", "precious\n");
  fs::create_symlink(dir_ / "victim.txt", dir_ / "f.csv");
  const fs::path stale = dir_ / (".f.csv.hocbf-tmp-" + std::to_string(dead_pid()) + "-00");
  write(stale, "left by a killed filter command\n");
  write_file_atomically((dir_ / "f.csv").string(), "a,b\n");
  EXPECT_FALSE(fs::is_symlink(dir_ / "f.csv"));
  EXPECT_EQ(read(dir_ / "f.csv"), "a,b\n");
  EXPECT_EQ(read(dir_ / "victim.txt"), "precious\n");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_EQ(entries(dir_), (std::set<std::string>{"f.csv", "victim.txt"}));
}

}  // namespace
}  // namespace hocbf::io
