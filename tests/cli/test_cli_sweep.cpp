// Sweeps through the command line: sweep.csv is the same whatever -j, whatever
// the shard split, and through GNU parallel; failed runs are recorded.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <vector>

#include "cli_runner.hpp"

namespace hocbf::testing {
namespace {

const char* kBase = R"(initial_state: {x: 0, y: 10, v: 2, theta: 0}
simulation: {duration: 2, control_period: 0.05}
obstacles:
  - {center: [10, 12], radius: 2}
sensing: {error: {type: random_bias, magnitude: 1}}
controller: {type: go_to_goal, goal: [20, 10]}
filter: {type: hocbf, class_k: {penalty: 1.5}}
)";

const char* kSweep = R"(base: base.yaml
grid:
  filter.type: [hocbf, ho-mr-cbf]
  filter.epsilon: [0.5, 1]
seeds: 3
seed: 11
)";

class CliSweep : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir(std::string("sweep-") +
                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    write_text(dir_ / "base.yaml", kBase);
    write_text(dir_ / "sweep.yaml", kSweep);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(CliSweep, SameCsvWhateverTheThreadCount) {
  CliResult r = run_cli("sweep sweep.yaml -o j1 -j 1 -q", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli("sweep sweep.yaml -o j2 -j 2 -q", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string j1 = read_text(dir_ / "j1/sweep.csv");
  EXPECT_EQ(j1, read_text(dir_ / "j2/sweep.csv"));
  EXPECT_EQ(std::count(j1.begin(), j1.end(), '\n'), 13) << j1;  // header + 12 runs
  EXPECT_EQ(j1.rfind("run,filter.type,filter.epsilon,seed,steps,min_h,", 0), 0u) << j1;
  EXPECT_NE(j1.find("min_distance,"), std::string::npos);
  EXPECT_NE(j1.find(",collided,"), std::string::npos);
  EXPECT_NE(j1.find("\n11,ho-mr-cbf,1,"), std::string::npos) << j1;
}

TEST_F(CliSweep, ProgressGoesToStderrAsPlainLinesWhenNotATerminal) {
  const CliResult r = run_cli("sweep sweep.yaml -o out -j 2", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("sweep: 12/12 done"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << "no bar redrawing into a log";
  EXPECT_NE(r.out.find("wrote out/sweep.csv (12 runs"), std::string::npos) << r.out;
}

TEST_F(CliSweep, ProgressIsABarRedrawnInPlaceOnATerminal) {
  // script(1) (Debian's essential bsdutils) gives the command a pseudo-terminal.
  const std::string command = "cd '" + dir_.string() + "' && script -qec \"'" +
                              std::string(HOCBF_CLI) +
                              "' sweep sweep.yaml -o out -j 2\" /dev/null > tty.txt 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const std::string tty = read_text(dir_ / "tty.txt");
  EXPECT_NE(tty.find("\rsweep [#"), std::string::npos) << tty;
  EXPECT_NE(tty.find("12/12"), std::string::npos) << tty;
  EXPECT_NE(tty.find("left"), std::string::npos) << tty;
}

TEST_F(CliSweep, ShardsMergeIntoTheWholeSweep) {
  ASSERT_EQ(run_cli("sweep sweep.yaml -o whole -q", dir_).exit_code, 0);
  for (int i = 0; i < 3; ++i) {
    const CliResult r = run_cli(
        "sweep sweep.yaml -q --shard " + std::to_string(i) + "/3 -o shard" + std::to_string(i),
        dir_);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  CliResult r = run_cli("merge shard2 shard0 shard1 -o merged", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(dir_ / "whole/sweep.csv"), read_text(dir_ / "merged/sweep.csv"));
  // An incomplete set of shards is refused.
  r = run_cli("merge shard0 shard2 -o partial", dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "partial"));
  r = run_cli("merge shard0 shard0 shard1 shard2 -o overlap", dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("runs 0..3 are in two shards"), std::string::npos) << r.err;
}

TEST_F(CliSweep, MergeNamesTheReasonAShardCannotBeRead) {
  ASSERT_EQ(run_cli("sweep sweep.yaml -q --shard 0/1 -o shard0", dir_).exit_code, 0);
  std::filesystem::create_directories(dir_ / "empty");
  CliResult r = run_cli("merge shard0 empty -o merged", dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("empty/shard.yaml:1:1: (file): cannot open the shard file: No such file "
                       "or directory"),
            std::string::npos)
      << r.err;
  std::filesystem::remove(dir_ / "shard0" / "sweep.csv");
  std::filesystem::create_directories(dir_ / "shard0" / "sweep.csv");
  r = run_cli("merge shard0 -o merged", dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("shard0/sweep.csv:1:1: (file): is a directory"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "merged"));
}

TEST_F(CliSweep, GnuParallelShardsMergeIntoTheWholeSweep) {
  ASSERT_EQ(std::system("command -v parallel >/dev/null 2>&1"), 0)
      << "GNU parallel is missing: scripts/setup.sh installs Debian's package 'parallel'";
  ASSERT_EQ(run_cli("sweep sweep.yaml -o whole -q -j 1", dir_).exit_code, 0);
  const std::string command = "cd '" + dir_.string() + "' && parallel --will-cite -j 2 '" +
                              std::string(HOCBF_CLI) +
                              "' sweep sweep.yaml -q -j 1 --shard {}/4 -o part{} ::: 0 1 2 3 && '" +
                              std::string(HOCBF_CLI) + "' merge part0 part1 part2 part3 -o merged";
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_EQ(read_text(dir_ / "whole/sweep.csv"), read_text(dir_ / "merged/sweep.csv"));
}

TEST_F(CliSweep, FailedRunIsRecordedAndTheSweepGoesOn) {
  write_text(dir_ / "fail.yaml",
             "base: base.yaml\ngrid:\n  simulation.max_internal_steps: [1, 10000]\n");
  const CliResult r = run_cli("sweep fail.yaml -o out -q", dir_);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("1 of 2 runs failed"), std::string::npos) << r.err;
  const std::string csv = read_text(dir_ / "out/sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3) << csv;
  // Every row has as many cells as the header, the failed one included, and
  // its message is in the last column, `error`.
  std::istringstream lines(csv);
  std::string line;
  std::vector<std::size_t> cells;
  std::string last_cell_of_failed;
  while (std::getline(lines, line)) {
    std::size_t n = 1;
    bool quoted = false;
    std::size_t last_comma = 0;
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '"') quoted = !quoted;
      if (line[i] == ',' && !quoted) {
        ++n;
        last_comma = i;
      }
    }
    cells.push_back(n);
    if (line.find("CV_TOO_MUCH_WORK") != std::string::npos)
      last_cell_of_failed = line.substr(last_comma + 1);
  }
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_EQ(cells[1], cells[0]);
  EXPECT_EQ(cells[2], cells[0]);
  EXPECT_NE(last_cell_of_failed.find("CV_TOO_MUCH_WORK"), std::string::npos) << csv;
  EXPECT_NE(csv.find("CV_TOO_MUCH_WORK"), std::string::npos) << csv;
}

TEST_F(CliSweep, KeepsTrajectoriesOnRequest) {
  write_text(dir_ / "keep.yaml", "base: base.yaml\nseeds: 2\nkeep_trajectories: true\n");
  ASSERT_EQ(run_cli("sweep keep.yaml -o out -q", dir_).exit_code, 0);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out/runs/run-000000/trajectory.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out/runs/run-000001/summary.yaml"));
}

TEST_F(CliSweep, BadValueFailsTheWholeSweepUpFront) {
  write_text(dir_ / "bad.yaml", "base: base.yaml\ngrid:\n  obstacles.0.radius: [2, 0]\n");
  const CliResult r = run_cli("sweep bad.yaml -o out", dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml:3:3: obstacles.0.radius: out of range"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out"));
  write_text(dir_ / "key.yaml", "base: base.yaml\n? [a]\n: 1\nseeds: 2\nseeds: 3\n");
  const CliResult k = run_cli("sweep key.yaml -o out", dir_);
  EXPECT_EQ(k.exit_code, 2) << k.err;
  EXPECT_NE(k.err.find("key.yaml:2:3: ?: a key that is not a string"), std::string::npos) << k.err;
  EXPECT_NE(k.err.find("key.yaml:5:1: seeds: duplicate key"), std::string::npos) << k.err;
  const CliResult s = run_cli("sweep sweep.yaml --shard 3/3 -o out", dir_);
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(s.err.find("--shard"), std::string::npos) << s.err;
}

}  // namespace
}  // namespace hocbf::testing
