// Issue 22, finding A21: a thread that cannot start (a memory limit, a full
// process table) ended `bound-map -j 256` and `sweep -j 4096` with
// std::terminate (exit 134, the lock file left). Now the command stops the
// threads it started, writes nothing, leaves nothing, and exits 1 with one
// line. The refusal is made deterministic by an LD_PRELOAD shim whose
// pthread_create fails from its N-th call on (tests/support/fail_thread_start.cpp;
// under ASan too: its interceptor calls the next pthread_create, the shim's).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "../support/child_process.hpp"
#include "cli_runner.hpp"

namespace fs = std::filesystem;
using namespace hocbf::testing;

class CliThreads : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir("cli-threads");
    write_text(dir_ / "sweep.yaml", "base: " + kFig2 +
                                        "\nset: {simulation.duration: 0.5}\n"
                                        "grid: {filter.class_k.penalty: [1.0, 2.0, 3.0]}\n"
                                        "seeds: 2\n");
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  // hocbf-sim ARGS with pthread_create refused from its FROM-th call on.
  ChildExit refused_from(int from, const std::vector<std::string>& args) {
    std::vector<std::string> argv{HOCBF_CLI};
    argv.insert(argv.end(), args.begin(), args.end());
    ChildOptions options;
    options.workdir = dir_;
    options.environment = {"LD_PRELOAD=" + std::string(HOCBF_FAIL_THREAD_START),
                           "HOCBF_TEST_FAIL_THREAD_FROM=" + std::to_string(from),
                           asan_options_for_preload()};
    return ChildProcess(argv, options).wait();
  }
  fs::path dir_;
};

TEST_F(CliThreads, BoundMapWhoseThreadCannotStartExitsOneAndLeavesNothing) {
  // The third thread of 8 (the calling thread is the first, the second starts).
  const ChildExit r = refused_from(2, {"bound-map", kFig2, "-o", "bm", "-q", "-j", "8"});
  EXPECT_EQ(r.signal, 0) << r.err;
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err,
            "hocbf-sim: failure: cannot start thread 3 of 8: Resource temporarily unavailable\n");
  EXPECT_EQ(folder_entries(dir_), (std::set<std::string>{"sweep.yaml"}));
}

TEST_F(CliThreads, SweepWhoseThreadCannotStartExitsOneAndLeavesNothing) {
  // Refused at the first thread started: the grid points' check runs on -j threads first.
  const ChildExit r = refused_from(1, {"sweep", "sweep.yaml", "-o", "sw", "-q", "-j", "4"});
  EXPECT_EQ(r.signal, 0) << r.err;
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err,
            "hocbf-sim: failure: cannot start thread 2 of 3: Resource temporarily unavailable\n");
  EXPECT_EQ(folder_entries(dir_), (std::set<std::string>{"sweep.yaml"}));
}

TEST_F(CliThreads, SweepWhoseRunThreadCannotStartRunsNothingAndKeepsAnEmptyJournal) {
  // The check of the 3 grid points starts 2 threads; the 3rd pthread_create is the runs' first.
  const ChildExit r = refused_from(3, {"sweep", "sweep.yaml", "-o", "sw", "-q", "-j", "4"});
  EXPECT_EQ(r.signal, 0) << r.err;
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err,
            "hocbf-sim: failure: cannot start thread 2 of 4: Resource temporarily unavailable\n");
  EXPECT_FALSE(fs::exists(dir_ / "sw/sweep.csv"));
  EXPECT_EQ(folder_entries(dir_), (std::set<std::string>{"sweep.yaml", "sw"}));
  EXPECT_EQ(folder_entries(dir_ / "sw"), (std::set<std::string>{"sweep.partial"}));
  // A failed sweep keeps its journal for --resume, as after any failure; no
  // run began before every thread had started, so it holds no row.
  const std::string journal = read_text(dir_ / "sw/sweep.partial/journal.csv");
  EXPECT_EQ(journal.rfind("# hocbf-sim sweep journal", 0), 0u) << journal;
  EXPECT_EQ(std::count(journal.begin(), journal.end(), '\n'), 1) << journal;
}

TEST_F(CliThreads, JobsAboveTheDocumentedLimitAreRefusedAtTheCommandLine) {
  const CliResult r = run_cli("bound-map '" + kFig2 + "' -o bm -q -j 4097", dir_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("4097"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("4096"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "bm"));
}
