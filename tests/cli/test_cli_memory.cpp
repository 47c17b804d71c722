// Memory flat in the run length (issue 9): the peak resident memory of
// `hocbf-sim run` does not depend on the number of steps, nor that of a sweep
// keeping its trajectories on the runs' lengths. Measured as VmHWM of the
// child at its exit (tests/support/child_process.hpp explains why not
// ru_maxrss). Before rows were streamed, a run kept about 0.5 KB a step
// (40 000 steps: about 20 MB more than 40 steps).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "../support/child_process.hpp"
#include "cli_runner.hpp"

namespace hocbf::testing {
namespace {

constexpr long kToleranceKb = 1024;  // "within 1 MB"

// Under a sanitizer the child's resident memory is the sanitizer's (shadow
// memory; AddressSanitizer's quarantine keeps freed blocks, so it grows with
// the number of allocations, which is the number of solver calls), and the
// comparison says nothing about our code: skipped there, by name
// (HOCBF_UNDER_SANITIZER: the sanitized suite, tests/CMakeLists.txt).
#if defined(HOCBF_UNDER_SANITIZER) || defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

#define SKIP_WHEN_SANITIZED()                                              \
  if (kSanitized)                                                          \
  GTEST_SKIP() << "peak memory under a sanitizer measures the sanitizer; " \
                  "run this test in a normal build"

struct Measured {
  long peak_kb = -1;
  std::string csv;
};

// fig2's set-up with the go-to-goal law (a 40 000-step MPC run would take
// half a minute; the controller does not change what is kept per step).
Measured run_steps(const std::filesystem::path& dir, int steps) {
  const std::string scenario = std::string(HOCBF_SOURCE_DIR) + "/configs/paper/fig2_homrcbf.yaml";
  const std::string out = "out" + std::to_string(steps);
  ChildOptions options;
  options.workdir = dir;
  options.trace_peak_memory = true;
  ChildProcess child(
      {HOCBF_CLI, "run", scenario, "-o", out, "-q", "--set",
       "simulation.duration=" + std::to_string(steps * 0.05), "--set", "controller.type=go_to_goal",
       "--set", "sensing.error={type: uniform_ball, magnitude: 1}"},
      options);
  const ChildExit exit = child.wait();
  EXPECT_EQ(exit.exit_code, 0) << exit.err;
  return {exit.peak_kb, read_text(dir / out / "trajectory.csv")};
}

TEST(CliMemory, PeakOfARunIsTheSameForFortyAndFortyThousandSteps) {
  SKIP_WHEN_SANITIZED();
  const auto dir = fresh_dir("memory-run");
  const Measured short_run = run_steps(dir, 40);
  const Measured long_run = run_steps(dir, 40000);
  ASSERT_GT(short_run.peak_kb, 0) << "VmHWM not read (is ptrace allowed here?)";
  ASSERT_GT(long_run.peak_kb, 0);
  // The long run really ran its 40 000 steps (header + one line a step).
  EXPECT_EQ(std::count(long_run.csv.begin(), long_run.csv.end(), '\n'), 40001);
  EXPECT_EQ(std::count(short_run.csv.begin(), short_run.csv.end(), '\n'), 41);
  RecordProperty("peak_kb_40_steps", std::to_string(short_run.peak_kb));
  RecordProperty("peak_kb_40000_steps", std::to_string(long_run.peak_kb));
  std::cout << "peak RSS: 40 steps " << short_run.peak_kb << " kB, 40000 steps " << long_run.peak_kb
            << " kB\n";
  EXPECT_LE(std::abs(long_run.peak_kb - short_run.peak_kb), kToleranceKb)
      << "40 steps: " << short_run.peak_kb << " kB, 40000 steps: " << long_run.peak_kb << " kB";
  std::filesystem::remove_all(dir);
}

TEST(CliMemory, SweepKeepingTrajectoriesDoesNotHoldThem) {
  SKIP_WHEN_SANITIZED();
  const auto dir = fresh_dir("memory-sweep");
  write_text(dir / "base.yaml",
             "initial_state: {x: 0, y: 10, v: 2, theta: 0}\n"
             "obstacles: [{center: [10, 12], radius: 2}]\n"
             "controller: {type: go_to_goal, goal: [20, 10]}\n"
             "filter: {type: hocbf}\n");
  const auto peak = [&](int steps) {
    write_text(dir / "s.yaml",
               "base: base.yaml\nseeds: 3\nkeep_trajectories: true\nset:\n"
               "  simulation.duration: " +
                   std::to_string(steps * 0.05) + "\n");
    ChildOptions options;
    options.workdir = dir;
    options.trace_peak_memory = true;
    ChildProcess child(
        {HOCBF_CLI, "sweep", "s.yaml", "-o", "out" + std::to_string(steps), "-q", "-j", "1"},
        options);
    const ChildExit exit = child.wait();
    EXPECT_EQ(exit.exit_code, 0) << exit.err;
    const std::string csv =
        read_text(dir / ("out" + std::to_string(steps)) / "runs/run-000002/trajectory.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), steps + 1);
    return exit.peak_kb;
  };
  const long short_kb = peak(40);
  const long long_kb = peak(20000);
  ASSERT_GT(short_kb, 0);
  std::cout << "peak RSS: sweep of 3 x 40 steps " << short_kb << " kB, 3 x 20000 steps " << long_kb
            << " kB\n";
  EXPECT_LE(std::abs(long_kb - short_kb), kToleranceKb)
      << "3 x 40 steps: " << short_kb << " kB, 3 x 20000 steps: " << long_kb << " kB";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hocbf::testing
