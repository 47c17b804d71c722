// Interrupted work (issue 9), through the command line with real signals:
// SIGINT / SIGTERM during `run`, `sweep` or `bound-map` remove every
// temporary file, write no partial output, exit 130 / 143 and say in one line
// what was abandoned; a sweep keeps its finished runs in DIR/sweep.partial and
// `--resume` completes it into the bytes of an uninterrupted sweep.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "../support/child_process.hpp"
#include "cli_runner.hpp"

namespace hocbf::testing {
namespace {
namespace fs = std::filesystem;

// MPC runs of 800 steps, so that a sweep of them is interrupted mid-way: the signal follows
// the journal's first rows within tens of milliseconds, and a sweep of 24 or 32 of them lasts
// hundreds. The estimate is redrawn at every step (uniform_ball), so a run never settles at the
// goal, where steps cost almost nothing (a sweep of 32 settled 40-step runs lasted 27 ms).
const char* kSignalsBase = R"(initial_state: {x: 0, y: 10, v: 2, theta: 0}
simulation: {duration: 40, control_period: 0.05}
obstacles:
  - {center: [10, 12], radius: 2}
sensing: {error: {type: uniform_ball, magnitude: 1}}
controller: {type: mpc, goal: [20, 10]}
filter: {type: hocbf, class_k: {penalty: 1.5}}
)";

long journal_rows(const fs::path& out) {
  const std::string j = read_text(out / "sweep.partial/journal.csv");
  return std::max<long>(0, static_cast<long>(std::count(j.begin(), j.end(), '\n')) - 1);
}

int expected_exit(int signal) { return 128 + signal; }
std::string name_of(int signal) { return signal == SIGINT ? "SIGINT" : "SIGTERM"; }

class CliSignals : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    // The parameterized test's name holds a '/': one flat folder name.
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '-');
    dir_ = fresh_dir("signals-" + name);
    write_text(dir_ / "base.yaml", kSignalsBase);
  }
  void TearDown() override { fs::remove_all(dir_); }
  ChildProcess start(const std::vector<std::string>& args) {
    std::vector<std::string> argv = {HOCBF_CLI};
    argv.insert(argv.end(), args.begin(), args.end());
    ChildOptions options;
    options.workdir = dir_;
    return ChildProcess(argv, options);
  }
  fs::path dir_;
};

std::string single_line(const std::string& err) {
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  return err;
}

TEST_P(CliSignals, RunIsAbandonedWithNothingWritten) {
  const int signal = GetParam();
  // Far longer than the test waits (kBusyDuration).
  ChildProcess child =
      start({"run", kFig2, "-o", "out/fig2", "-q", "--set", kBusyDuration, "--set", kBusyError});
  // Stopped once rows are being written into the staging folder.
  ASSERT_TRUE(wait_until(
      [&] {
        for (const auto& n : folder_entries(dir_ / "out")) {
          if (n.rfind(".fig2.hocbf-staging-", 0) == 0) {
            std::error_code ec;
            return fs::file_size(dir_ / "out" / n / "trajectory.csv", ec) > 1000 && !ec;
          }
        }
        return false;
      },
      60));
  child.send(signal);
  const ChildExit exit = child.wait(60);
  EXPECT_EQ(exit.exit_code, expected_exit(signal)) << exit.err;
  const std::string err = single_line(exit.err);
  EXPECT_EQ(
      err.rfind("hocbf-sim: interrupted (" + name_of(signal) + "): run abandoned at step ", 0), 0u)
      << err;
  EXPECT_NE(err.find(" of 1000000; nothing written\n"), std::string::npos) << err;
  // Nothing at all: no staging folder, no lock, not even the out/ it created.
  EXPECT_EQ(folder_entries(dir_), (std::set<std::string>{"base.yaml"}));
}

TEST_P(CliSignals, BoundMapIsAbandonedWithNothingWritten) {
  const int signal = GetParam();
  const std::string scenario =
      std::string(HOCBF_SOURCE_DIR) + "/configs/paper/fig4a_bound_map.yaml";
  // 1001 x 1001 cells: tens of seconds on two threads.
  ChildProcess child = start({"bound-map", scenario, "-o", "map", "-q", "-j", "2", "--set",
                              "bound_map.x=[0, 20, 1001]", "--set", "bound_map.y=[2, 22, 1001]"});
  ASSERT_TRUE(wait_until([&] { return fs::exists(dir_ / ".map.hocbf-lock"); }, 60));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  child.send(signal);
  const ChildExit exit = child.wait(60);
  EXPECT_EQ(exit.exit_code, expected_exit(signal)) << exit.err;
  const std::string err = single_line(exit.err);
  EXPECT_EQ(
      err.rfind("hocbf-sim: interrupted (" + name_of(signal) + "): bound-map abandoned after ", 0),
      0u)
      << err;
  EXPECT_NE(err.find(" of 1001 rows of cells; nothing written\n"), std::string::npos) << err;
  EXPECT_EQ(folder_entries(dir_), (std::set<std::string>{"base.yaml"}));
}

// A sweep interrupted mid-way keeps exactly its journal; without --resume
// that journal is protected; --resume completes it into the same bytes as an
// uninterrupted sweep, with or without kept trajectories.
void interrupt_and_resume(const fs::path& dir, int signal, bool keep) {
  write_text(dir / "s.yaml", std::string("base: base.yaml\nseeds: 16\nseed: 5\n") +
                                 "grid: {filter.epsilon: [0.5, 1]}\n" +
                                 (keep ? "keep_trajectories: true\n" : ""));
  ASSERT_EQ(run_cli("sweep s.yaml -o whole -q -j 1", dir).exit_code, 0);

  ChildOptions options;
  options.workdir = dir;
  {
    ChildProcess child({HOCBF_CLI, "sweep", "s.yaml", "-o", "out", "-q", "-j", "2"}, options);
    ASSERT_TRUE(wait_until([&] { return journal_rows(dir / "out") >= 3; }, 120));
    child.send(signal);
    const ChildExit exit = child.wait(120);
    EXPECT_EQ(exit.exit_code, expected_exit(signal)) << exit.err;
    const std::string err = single_line(exit.err);
    EXPECT_EQ(
        err.rfind("hocbf-sim: interrupted (" + name_of(signal) + "): sweep abandoned after ", 0),
        0u)
        << err;
    EXPECT_NE(err.find(" of 32 runs; the "), std::string::npos) << err;
    EXPECT_NE(err.find(" finished runs are kept in out/sweep.partial (continue with: hocbf-sim "
                       "sweep s.yaml -o out --resume)\n"),
              std::string::npos)
        << err;
  }
  const long kept = journal_rows(dir / "out");
  EXPECT_GE(kept, 3);
  EXPECT_LT(kept, 32) << "the signal came too late to test anything";
  // Only the documented journal is left: no lock, no staging, no sweep.csv.
  EXPECT_EQ(folder_entries(dir), (std::set<std::string>{"base.yaml", "s.yaml", "whole", "out"}));
  EXPECT_EQ(folder_entries(dir / "out"), (std::set<std::string>{"sweep.partial"}));
  std::set<std::string> journal = {"journal.csv"};
  if (keep) journal.insert("runs");
  EXPECT_EQ(folder_entries(dir / "out/sweep.partial"), journal);
  if (keep) {
    for (const auto& n : folder_entries(dir / "out/sweep.partial/runs")) {
      EXPECT_EQ(n.rfind("run-", 0), 0u) << "a run in flight left " << n;
    }
  }

  // Not overwritten by accident.
  CliResult again = run_cli("sweep s.yaml -o out -q", dir);
  EXPECT_EQ(again.exit_code, 2) << again.err;
  EXPECT_NE(again.err.find("out/sweep.partial: holds the finished runs of an interrupted sweep; "
                           "continue it with --resume"),
            std::string::npos)
      << again.err;

  CliResult resumed = run_cli("sweep s.yaml -o out -j 2 --resume", dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("sweep: resuming out/sweep.partial: " + std::to_string(kept) +
                             " of 32 runs already done"),
            std::string::npos)
      << resumed.err;
  EXPECT_NE(resumed.out.find("(32 runs, " + std::to_string(kept) + " of them resumed"),
            std::string::npos)
      << resumed.out;
  EXPECT_EQ(read_text(dir / "out/sweep.csv"), read_text(dir / "whole/sweep.csv"));
  EXPECT_EQ(read_text(dir / "out/shard.yaml"), read_text(dir / "whole/shard.yaml"));
  std::set<std::string> outputs = {"sweep.csv", "shard.yaml"};
  if (keep) outputs.insert("runs");
  EXPECT_EQ(folder_entries(dir / "out"), outputs);
  if (keep) {
    EXPECT_EQ(folder_entries(dir / "out/runs"), folder_entries(dir / "whole/runs"));
    for (const auto& run : folder_entries(dir / "whole/runs")) {
      EXPECT_EQ(read_text(dir / "out/runs" / run / "trajectory.csv"),
                read_text(dir / "whole/runs" / run / "trajectory.csv"))
          << run;
      EXPECT_TRUE(fs::exists(dir / "out/runs" / run / "summary.yaml")) << run;
    }
  }
  EXPECT_EQ(folder_entries(dir), (std::set<std::string>{"base.yaml", "s.yaml", "whole", "out"}));
}

TEST_P(CliSignals, SweepKeepsFinishedRunsAndResumesToTheSameBytes) {
  interrupt_and_resume(dir_, GetParam(), false);
}

TEST_P(CliSignals, SweepKeepingTrajectoriesResumesToTheSameFiles) {
  interrupt_and_resume(dir_, GetParam(), true);
}

TEST_P(CliSignals, LongRunsInsideASweepStopPromptly) {
  const int signal = GetParam();
  // Two runs of 10^6 MPC steps (kBusyDuration), one a thread: each takes far longer than the
  // wait below.
  write_text(dir_ / "long.yaml", "base: " + kFig2 +
                                     "\nset: {simulation.duration: 50000, sensing.error: "
                                     "{type: uniform_ball, magnitude: 1}}\n"
                                     "grid: {filter.type: [hocbf, ho-mr-cbf]}\n");
  ChildProcess child = start({"sweep", "long.yaml", "-o", "out", "-q", "-j", "2"});
  ASSERT_TRUE(wait_until([&] { return fs::exists(dir_ / "out/sweep.partial/journal.csv"); }, 60));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto signalled = std::chrono::steady_clock::now();
  child.send(signal);
  const ChildExit exit = child.wait(120);
  const double after =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
  EXPECT_EQ(exit.exit_code, expected_exit(signal)) << exit.err;
  // A step is milliseconds; the runs themselves would need tens of seconds more.
  EXPECT_LT(after, 10.0);
  EXPECT_EQ(single_line(exit.err), "hocbf-sim: interrupted (" + name_of(signal) +
                                       "): sweep abandoned after 0 of 2 runs; nothing written\n");
  EXPECT_EQ(folder_entries(dir_), (std::set<std::string>{"base.yaml", "long.yaml"}));
}

TEST_P(CliSignals, PlanningShowsProgressAndIsAbandonedWithNothingWritten) {
  const int signal = GetParam();
  // 400 x 250 = 100 000 distinct grid points to check: much longer than the wait.
  std::string penalties, radii;
  for (int i = 0; i < 400; ++i) penalties += (i ? ", " : "") + std::to_string(1.0 + i * 0.01);
  for (int i = 0; i < 250; ++i) radii += (i ? ", " : "") + std::to_string(1.0 + i * 0.001);
  write_text(dir_ / "big.yaml", "base: base.yaml\ngrid:\n  filter.class_k.penalty: [" + penalties +
                                    "]\n  obstacles.0.radius: [" + radii + "]\n");
  ChildProcess child = start({"sweep", "big.yaml", "-o", "out", "-j", "2"});
  // Planning progress appears after its first second.
  ASSERT_TRUE(wait_until(
      [&] { return child.err_so_far().find("sweep: planning: ") != std::string::npos; }, 60))
      << child.err_so_far();
  child.send(signal);
  const ChildExit exit = child.wait(60);
  EXPECT_EQ(exit.exit_code, expected_exit(signal)) << exit.err;
  EXPECT_NE(exit.err.find("/100000 grid points checked"), std::string::npos) << exit.err;
  const std::string last = exit.err.substr(exit.err.rfind("hocbf-sim:"));
  EXPECT_EQ(last.rfind("hocbf-sim: interrupted (" + name_of(signal) +
                           "): sweep abandoned while checking its grid points (",
                       0),
            0u)
      << exit.err;
  EXPECT_NE(last.find(" of 100000 checked); nothing written\n"), std::string::npos) << last;
  EXPECT_EQ(folder_entries(dir_), (std::set<std::string>{"base.yaml", "big.yaml"}));
}

INSTANTIATE_TEST_SUITE_P(Signals, CliSignals, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& param_info) {
                           return param_info.param == SIGINT ? std::string("SIGINT")
                                                             : std::string("SIGTERM");
                         });

TEST(CliSignalsKill, SweepKilledWithSigkillResumesToTheSameBytes) {
  const auto dir = fresh_dir("signals-sigkill");
  write_text(dir / "base.yaml", kSignalsBase);
  write_text(dir / "s.yaml", "base: base.yaml\nseeds: 24\nseed: 9\n");
  ASSERT_EQ(run_cli("sweep s.yaml -o whole -q -j 2", dir).exit_code, 0);
  ChildOptions options;
  options.workdir = dir;
  {
    ChildProcess child({HOCBF_CLI, "sweep", "s.yaml", "-o", "out", "-q", "-j", "2"}, options);
    ASSERT_TRUE(wait_until([&] { return journal_rows(dir / "out") >= 2; }, 120));
    child.send(SIGKILL);
    EXPECT_EQ(child.wait(60).signal, SIGKILL);
  }
  const CliResult r = run_cli("sweep s.yaml -o out -q --resume", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(dir / "out/sweep.csv"), read_text(dir / "whole/sweep.csv"));
  // The killed writer's lock file went with the resumed sweep.
  EXPECT_EQ(folder_entries(dir), (std::set<std::string>{"base.yaml", "s.yaml", "whole", "out"}));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hocbf::testing
