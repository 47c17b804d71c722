// Output folders through the command line (issue 9, findings 4 to 8): a
// command's files are committed as a unit (a kill at any step of the commit
// leaves the old output or the new one, never a mix), a second writer is
// refused, no name is predictable or opened through a planted symbolic link,
// what a killed command leaves is cleaned by the next one, a grid too large
// is refused before its product wraps, and merge checks each shard's rows.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "../support/child_process.hpp"
#include "cli_runner.hpp"

namespace hocbf::testing {
namespace {
namespace fs = std::filesystem;

const char* kOutputsScenario = R"(initial_state: {x: 0, y: 10, v: 2, theta: 0}
simulation: {duration: 1, control_period: 0.05}
obstacles:
  - {center: [10, 12], radius: 2}
sensing: {seed: 3, error: {type: uniform_ball, magnitude: 0.5}}
controller: {type: go_to_goal, goal: [20, 10]}
filter: {type: hocbf, class_k: {penalty: 1.5}}
)";

std::set<std::string> hidden(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& n : folder_entries(dir))
    if (n[0] == '.') names.insert(n);
  return names;
}

// summary.yaml without its measured timing block.
std::string without_timing(const std::string& summary) {
  std::istringstream in(summary);
  std::string line, out;
  bool timing = false;
  while (std::getline(in, line)) {
    if (line == "timing:") {
      timing = true;
      continue;
    }
    if (timing && line.rfind("  ", 0) == 0) continue;
    timing = false;
    out += line + "\n";
  }
  return out;
}

class CliOutputs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir(std::string("outputs-") +
                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    write_text(dir_ / "s.yaml", kOutputsScenario);
    write_text(dir_ / "victim.txt", "precious\n");
  }
  void TearDown() override { fs::remove_all(dir_); }
  ChildExit run_child(const std::vector<std::string>& args, std::vector<std::string> env = {}) {
    std::vector<std::string> argv = {HOCBF_CLI};
    argv.insert(argv.end(), args.begin(), args.end());
    ChildOptions options;
    options.workdir = dir_;
    options.environment = std::move(env);
    ChildProcess child(argv, options);
    return child.wait(120);
  }
  fs::path dir_;
};

// Finding 6: a second writer to the same folder is refused, naming the first.
TEST_F(CliOutputs, SecondWriterToTheSameFolderIsRefused) {
  ChildOptions options;
  options.workdir = dir_;
  ChildProcess first(
      {HOCBF_CLI, "run", kFig2, "-o", "out", "-q", "--set", kBusyDuration, "--set", kBusyError},
      options);
  // Once the lock holds the first writer's pid.
  ASSERT_TRUE(wait_until([&] { return !read_text(dir_ / ".out.hocbf-lock").empty(); }, 60));
  const CliResult second = run_cli("run s.yaml -o out", dir_);
  EXPECT_EQ(second.exit_code, 1) << second.err;
  EXPECT_EQ(second.err, "hocbf-sim: failure: another hocbf-sim (pid " +
                            std::to_string(first.pid()) +
                            ") is writing out; refused (wait for it to finish, or write elsewhere "
                            "with -o)\n");
  first.send(SIGTERM);
  EXPECT_EQ(first.wait(60).exit_code, 143);
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  // Free again once the first writer is gone.
  EXPECT_EQ(run_cli("run s.yaml -o out -q", dir_).exit_code, 0);
}

// Finding 6: a kill at any step of the commit leaves the previous output or
// the new one, never trajectory.csv of one run beside summary.yaml of the
// other; finding 8: it leaves at most one staging folder (and the lock file),
// and the next command removes them.
TEST_F(CliOutputs, KillAtAnyStepOfTheCommitLeavesTheOldOrTheNewOutput) {
  ASSERT_EQ(run_cli("run s.yaml -o a -q --set sensing.seed=1", dir_).exit_code, 0);
  ASSERT_EQ(run_cli("run s.yaml -o b -q --set sensing.seed=2", dir_).exit_code, 0);
  const std::string a_csv = read_text(dir_ / "a/trajectory.csv");
  const std::string b_csv = read_text(dir_ / "b/trajectory.csv");
  const std::string a_sum = without_timing(read_text(dir_ / "a/summary.yaml"));
  const std::string b_sum = without_timing(read_text(dir_ / "b/summary.yaml"));
  ASSERT_NE(a_csv, b_csv);
  for (const char* when : {"before", "after"}) {
    for (int n = 1; n <= 4; ++n) {
      const std::string at = std::string(when) + " rename " + std::to_string(n);
      fs::remove_all(dir_ / "out");
      ASSERT_EQ(run_cli("run s.yaml -o out -q --set sensing.seed=1", dir_).exit_code, 0);
      const ChildExit killed =
          run_child({"run", "s.yaml", "-o", "out", "-q", "--set", "sensing.seed=2"},
                    {"LD_PRELOAD=" + std::string(HOCBF_KILL_AT_RENAME),
                     "HOCBF_TEST_KILL_AT_RENAME=" + std::to_string(n),
                     std::string("HOCBF_TEST_KILL_WHEN=") + when, asan_options_for_preload()});
      EXPECT_TRUE(killed.signal == SIGKILL || killed.exit_code == 0) << at << ": " << killed.err;
      const std::string csv = read_text(dir_ / "out/trajectory.csv");
      const std::string sum = without_timing(read_text(dir_ / "out/summary.yaml"));
      EXPECT_TRUE((csv == a_csv && sum == a_sum) || (csv == b_csv && sum == b_sum))
          << at << ": out/ holds neither run A's files nor run B's";
      EXPECT_EQ(folder_entries(dir_ / "out"),
                (std::set<std::string>{"trajectory.csv", "summary.yaml"}))
          << at;
      std::size_t staging = 0;
      for (const auto& h : hidden(dir_)) {
        EXPECT_TRUE(h == ".out.hocbf-lock" || h.rfind(".out.hocbf-staging-", 0) == 0)
            << at << ": " << h;
        staging += h.rfind(".out.hocbf-staging-", 0) == 0;
      }
      EXPECT_LE(staging, 1u) << at;
      // The next command into the folder removes what the killed one left.
      ASSERT_EQ(run_cli("run s.yaml -o out -q --set sensing.seed=2", dir_).exit_code, 0) << at;
      EXPECT_EQ(hidden(dir_), std::set<std::string>{}) << at;
      EXPECT_EQ(read_text(dir_ / "out/trajectory.csv"), b_csv) << at;
    }
  }
}

// Finding 8 with a sweep that keeps its trajectories (many files): killed in
// its write phase it leaves at most one staging folder, the next command
// removes it, and --resume completes the sweep.
TEST_F(CliOutputs, KilledSweepWritePhaseLeavesOneStagingFolderThatTheNextRunRemoves) {
  write_text(dir_ / "keep.yaml", "base: s.yaml\nseeds: 6\nkeep_trajectories: true\n");
  ASSERT_EQ(run_cli("sweep keep.yaml -o whole -q -j 1", dir_).exit_code, 0);
  // Renames: one a finished run (6) into the journal, then runs/ into the
  // staging folder (7), then the exchange (8).
  for (const auto& [n, when] :
       std::vector<std::pair<int, std::string>>{{7, "after"}, {8, "before"}, {8, "after"}}) {
    const std::string at = when + " rename " + std::to_string(n);
    fs::remove_all(dir_ / "out");
    const ChildExit killed =
        run_child({"sweep", "keep.yaml", "-o", "out", "-q", "-j", "1"},
                  {"LD_PRELOAD=" + std::string(HOCBF_KILL_AT_RENAME),
                   "HOCBF_TEST_KILL_AT_RENAME=" + std::to_string(n), "HOCBF_TEST_KILL_WHEN=" + when,
                   asan_options_for_preload()});
    ASSERT_EQ(killed.signal, SIGKILL) << at << ": " << killed.err;
    std::size_t staging = 0;
    for (const auto& h : hidden(dir_)) {
      EXPECT_TRUE(h == ".out.hocbf-lock" || h.rfind(".out.hocbf-staging-", 0) == 0)
          << at << ": " << h;
      staging += h.rfind(".out.hocbf-staging-", 0) == 0;
    }
    EXPECT_LE(staging, 1u) << at;
    // out/ is the old folder (only the journal) or the complete new one.
    const auto out = folder_entries(dir_ / "out");
    EXPECT_TRUE(out == (std::set<std::string>{"sweep.partial"}) ||
                out == (std::set<std::string>{"sweep.csv", "shard.yaml", "runs"}))
        << at;
    const CliResult resumed = run_cli("sweep keep.yaml -o out -q -j 1 --resume", dir_);
    ASSERT_EQ(resumed.exit_code, 0) << at << ": " << resumed.err;
    EXPECT_EQ(hidden(dir_), std::set<std::string>{}) << at;
    EXPECT_EQ(read_text(dir_ / "out/sweep.csv"), read_text(dir_ / "whole/sweep.csv")) << at;
    EXPECT_EQ(folder_entries(dir_ / "out/runs"), folder_entries(dir_ / "whole/runs")) << at;
    for (const auto& run : folder_entries(dir_ / "whole/runs")) {
      EXPECT_EQ(read_text(dir_ / "out/runs" / run / "trajectory.csv"),
                read_text(dir_ / "whole/runs" / run / "trajectory.csv"))
          << at << " " << run;
    }
  }
}

// Finding 8: staging folders of dead processes go, those of live ones stay.
TEST_F(CliOutputs, StaleStagingFoldersOfDeadProcessesAreRemoved) {
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const fs::path stale =
      dir_ / (".out.hocbf-staging-" + std::to_string(dead) + "-0123456789abcdef");
  const fs::path live =
      dir_ / (".out.hocbf-staging-" + std::to_string(::getpid()) + "-0123456789abcdef");
  fs::create_directories(stale / "runs");
  write_text(stale / "runs/x.csv", "left by a killed sweep\n");
  fs::create_directories(live);
  ASSERT_EQ(run_cli("run s.yaml -o out -q", dir_).exit_code, 0);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live)) << "a live writer's folder is not touched";
}

// Finding 5: the names of the old scheme (DIR/.NAME.tmp-<pid>) with links
// planted under them before the command starts: never followed.
TEST_F(CliOutputs, LinksPlantedUnderThePredictableOldTemporaryNamesAreNotFollowed) {
  fs::create_directories(dir_ / "out");
  fs::create_directories(dir_ / "res");
  write_text(dir_ / "in.csv", "x_hat,y_hat,v_hat,theta_hat,u_perf_a,u_perf_omega\n0,10,2,0,1,0\n");
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases = {
      {{"run", "s.yaml", "-o", "out", "-q"},
       {"out/.trajectory.csv.tmp-", "out/.summary.yaml.tmp-"}},
      {{"filter", "s.yaml", "--states", "in.csv", "-o", "res/f.csv"}, {"res/.f.csv.tmp-"}},
  };
  for (const auto& [args, names] : cases) {
    std::vector<std::string> argv = {HOCBF_CLI};
    argv.insert(argv.end(), args.begin(), args.end());
    ChildOptions options;
    options.workdir = dir_;
    options.hold_before_exec = true;  // its pid is known before it runs
    ChildProcess child(argv, options);
    for (const auto& n : names) {
      fs::create_symlink(dir_ / "victim.txt", dir_ / (n + std::to_string(child.pid())));
    }
    child.release();
    const ChildExit exit = child.wait(60);
    EXPECT_EQ(exit.exit_code, 0) << args[0] << ": " << exit.err;
    EXPECT_EQ(read_text(dir_ / "victim.txt"), "precious\n") << args[0];
  }
  EXPECT_EQ(read_text(dir_ / "out/trajectory.csv").rfind("t,x,y,", 0), 0u);
  EXPECT_EQ(read_text(dir_ / "res/f.csv").rfind("x_hat,", 0), 0u);
}

// Finding 5: a link planted at any name the commands do use is refused or
// replaced, never written through.
TEST_F(CliOutputs, LinksPlantedAtTheNamesInUseAreNeverFollowed) {
  fs::create_directories(dir_ / "victim_dir");
  write_text(dir_ / "victim_dir/keep.txt", "precious\n");
  const auto victims_unchanged = [&](const std::string& at) {
    EXPECT_EQ(read_text(dir_ / "victim.txt"), "precious\n") << at;
    EXPECT_EQ(folder_entries(dir_ / "victim_dir"), std::set<std::string>{"keep.txt"}) << at;
    EXPECT_EQ(read_text(dir_ / "victim_dir/keep.txt"), "precious\n") << at;
  };
  // The lock file beside the folder.
  fs::create_symlink(dir_ / "victim.txt", dir_ / ".out.hocbf-lock");
  CliResult r = run_cli("run s.yaml -o out -q", dir_);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("refusing the lock file ./.out.hocbf-lock: it is a symbolic link"),
            std::string::npos)
      << r.err;
  victims_unchanged("lock");
  fs::remove(dir_ / ".out.hocbf-lock");
  // The output folder itself.
  fs::create_directory_symlink(dir_ / "victim_dir", dir_ / "linked");
  r = run_cli("run s.yaml -o linked -q", dir_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("-o linked: a symbolic link; outputs are never written through a link"),
            std::string::npos)
      << r.err;
  victims_unchanged("folder");
  // An output file inside the folder: the folder is replaced, the link goes.
  fs::create_directories(dir_ / "out");
  fs::create_symlink(dir_ / "victim.txt", dir_ / "out/trajectory.csv");
  ASSERT_EQ(run_cli("run s.yaml -o out -q", dir_).exit_code, 0);
  EXPECT_FALSE(fs::is_symlink(dir_ / "out/trajectory.csv"));
  victims_unchanged("trajectory.csv");
  // The sweep journal folder, its journal file and its runs folder.
  write_text(dir_ / "sw.yaml", "base: s.yaml\nseeds: 2\nkeep_trajectories: true\n");
  fs::create_directories(dir_ / "sw1");
  fs::create_directory_symlink(dir_ / "victim_dir", dir_ / "sw1/sweep.partial");
  r = run_cli("sweep sw.yaml -o sw1 -q --resume", dir_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(
      r.err.find("sw1/sweep.partial: not a folder (a symbolic link or a file; never followed)"),
      std::string::npos)
      << r.err;
  victims_unchanged("sweep.partial");
  fs::create_directories(dir_ / "sw2/sweep.partial");
  fs::create_symlink(dir_ / "victim.txt", dir_ / "sw2/sweep.partial/journal.csv");
  r = run_cli("sweep sw.yaml -o sw2 -q --resume", dir_);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(
      r.err.find("cannot open sw2/sweep.partial/journal.csv: Too many levels of symbolic links"),
      std::string::npos)
      << r.err;
  victims_unchanged("journal.csv");
  // An interrupted sweep's journal whose runs/ was replaced by a link.
  ChildOptions options;
  options.workdir = dir_;
  fs::create_directories(dir_ / "sw3/sweep.partial");
  r = run_cli("sweep sw.yaml -o sw4 -q", dir_);  // a journal identity to copy
  ASSERT_EQ(r.exit_code, 0) << r.err;
  write_text(
      dir_ / "sw3/sweep.partial/journal.csv", "# hocbf-sim sweep journal 1: fingerprint " + [&] {
        const std::string m = read_text(dir_ / "sw4/shard.yaml");
        const auto at = m.find("fingerprint: \"") + 14;
        return m.substr(at, 16);
      }() + ", shard 0/1, runs 0..2, keep_trajectories true\n");
  fs::create_directory_symlink(dir_ / "victim_dir", dir_ / "sw3/sweep.partial/runs");
  r = run_cli("sweep sw.yaml -o sw3 -q --resume", dir_);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("sw3/sweep.partial/runs: not a folder"), std::string::npos) << r.err;
  victims_unchanged("runs");
}

// The folder is replaced as a whole: files beside the outputs stay, a folder
// this command does not write is refused up front.
TEST_F(CliOutputs, OtherFilesInTheFolderStayAndOtherFoldersAreRefused) {
  fs::create_directories(dir_ / "out");
  write_text(dir_ / "out/notes.txt", "mine\n");
  fs::create_symlink("../victim.txt", dir_ / "out/link");
  ASSERT_EQ(run_cli("run s.yaml -o out -q", dir_).exit_code, 0);
  EXPECT_EQ(read_text(dir_ / "out/notes.txt"), "mine\n");
  EXPECT_TRUE(fs::is_symlink(dir_ / "out/link"));
  EXPECT_EQ(folder_entries(dir_ / "out"),
            (std::set<std::string>{"notes.txt", "link", "trajectory.csv", "summary.yaml"}));
  fs::create_directories(dir_ / "out/plots");
  const CliResult r = run_cli("run s.yaml -o out -q --set sensing.seed=9", dir_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("-o out: holds the folder 'plots', which this command does not write"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "out/plots"));
  const CliResult dot = run_cli("run s.yaml -o . -q", dir_);
  EXPECT_EQ(dot.exit_code, 2) << dot.err;
  EXPECT_NE(dot.err.find("-o .: name a folder"), std::string::npos) << dot.err;
}

// Finding 4: a grid whose size product would overflow is refused at the key
// where it passes 10^7 runs, before anything runs.
TEST_F(CliOutputs, GridLargerThanTheCapIsRefusedBeforeItsProductWraps) {
  // 64 distinct grid keys of 2 values: the radii of a 64-obstacle scenario
  // (2^64 wraps to 0 in 64-bit arithmetic).
  std::string obstacles = "obstacles:\n";
  for (int k = 0; k < 64; ++k) {
    obstacles += "  - {center: [" + std::to_string(100 + 10 * k) + ", 100], radius: 1}\n";
  }
  write_text(
      dir_ / "many.yaml",
      std::string(kOutputsScenario).substr(0, std::string(kOutputsScenario).find("obstacles:")) +
          obstacles + "controller: {type: go_to_goal, goal: [20, 10]}\n");
  std::string grid = "base: many.yaml\ngrid:\n";
  for (int k = 0; k < 64; ++k) grid += "  obstacles." + std::to_string(k) + ".radius: [1, 2]\n";
  write_text(dir_ / "wide.yaml", grid);
  CliResult r = run_cli("sweep wide.yaml -o out", dir_);
  EXPECT_EQ(r.exit_code, 2) << r.err << r.out;
  // 2^24 > 10^7 >= 2^23: the 24th key (line 3 + 23) is where it passes.
  EXPECT_EQ(r.err,
            "wide.yaml:26:3: grid.obstacles.23.radius: with this key the grid has more "
            "than 10^7 points (a sweep has at most 10^7 runs, grid points x seeds)\n");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  write_text(dir_ / "seeds.yaml",
             "base: s.yaml\ngrid:\n  filter.class_k.penalty: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n"
             "seeds: 1000001\n");
  r = run_cli("sweep seeds.yaml -o out", dir_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err,
            "seeds.yaml:4:8: seeds: 10 grid points x 1000001 seeds is more than 10^7 runs "
            "(at most 10^7 runs, grid points x seeds)\n");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// Finding 6: merge refuses a shard whose sweep.csv is another shard's (same
// number of rows) and one whose rows were edited.
TEST_F(CliOutputs, MergeChecksEachShardsRowsAgainstItsManifest) {
  write_text(dir_ / "sw.yaml", "base: s.yaml\nseeds: 6\n");
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(
        run_cli("sweep sw.yaml -q --shard " + std::to_string(i) + "/3 -o p" + std::to_string(i),
                dir_)
            .exit_code,
        0);
  }
  ASSERT_EQ(run_cli("merge p0 p1 p2 -o merged", dir_).exit_code, 0);
  fs::copy_file(dir_ / "p1/sweep.csv", dir_ / "p0/sweep.csv", fs::copy_options::overwrite_existing);
  CliResult r = run_cli("merge p0 p1 p2 -o merged2", dir_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err,
            "p0/sweep.csv:2:1: run: found '2', expected 0 (p0/shard.yaml says this shard "
            "holds runs 0..1; is this another shard's sweep.csv?)\n");
  EXPECT_FALSE(fs::exists(dir_ / "merged2"));
  // Right runs, edited values: the content hash in shard.yaml tells.
  ASSERT_EQ(run_cli("sweep sw.yaml -q --shard 0/3 -o p0", dir_).exit_code, 0);
  std::string csv = read_text(dir_ / "p0/sweep.csv");
  const auto at = csv.find(",0,");  // a collided or count cell
  ASSERT_NE(at, std::string::npos);
  csv[at + 1] = '1';
  write_text(dir_ / "p0/sweep.csv", csv);
  r = run_cli("merge p0 p1 p2 -o merged2", dir_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("p0/sweep.csv:1:1: (file): its content hash "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the file was changed or replaced after the shard wrote it"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace hocbf::testing
