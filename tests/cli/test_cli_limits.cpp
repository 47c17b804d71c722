// Issue 22, the reader's and the command line's findings (A6, A7, A12 to
// A16, A18 to A20): each bad input is refused with exit 2 and its exact
// message line, and nothing is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace hocbf::testing {
namespace {

namespace fs = std::filesystem;

const std::string kAttack =
    std::string(HOCBF_SOURCE_DIR) + "/configs/examples/estimation_attack.yaml";

// A scenario without a filter block: filter.epsilon is not in the file.
const char* kNoFilter = R"(initial_state: {x: 0, y: 10, v: 2, theta: 0}
simulation: {duration: 1, control_period: 0.05}
obstacles:
  - {center: [10, 12], radius: 2}
controller: {type: go_to_goal, goal: [20, 10]}
)";

class CliLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir(std::string("limits-") +
                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Runs ARGS, which must be refused as bad input writing nothing (no "out"
  // folder); returns stderr.
  std::string refused(const std::string& args) {
    const CliResult r = run_cli(args, dir_);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << "a refused command wrote output: " << args;
    return r.err;
  }
  std::filesystem::path dir_;
};

std::size_t lines_of(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// A6: a rate with 1 - rate == 1 in doubles passed validation and failed the
// run (exit 1, "chi_squared_quantile: p not in (0, 1)").
TEST_F(CliLimits, FalseAlarmRateWhoseComplementRoundsToOneIsRefusedAtItsKey) {
  const std::string expected =
      " (a number in (0, 1) above 2^-54 = 5.55e-17, so that 1 - rate < 1 in doubles)\n";
  EXPECT_EQ(refused("run '" + kAttack + "' -o out --set estimator.false_alarm_rate=1e-17"),
            "--set:1:28: estimator.false_alarm_rate: out of range, found '1e-17'" + expected);
  EXPECT_EQ(refused("run '" + kAttack + "' -o out --set sensing.attack.false_alarm_rate=5e-324"),
            "--set:1:33: sensing.attack.false_alarm_rate: out of range, found '5e-324'" + expected);
  EXPECT_EQ(
      refused("validate '" + kAttack + "' --set estimator.false_alarm_rate=5.551115123125783e-17"),
      "--set:1:28: estimator.false_alarm_rate: out of range, found '5.551115123125783e-17'" +
          expected);
}

TEST_F(CliLimits, SmallestAndLargestFalseAlarmRatesRun) {
  for (const char* rate : {"5.551115123125784e-17", "0.9999999999999999"}) {
    for (const char* key : {"estimator.false_alarm_rate", "sensing.attack.false_alarm_rate"}) {
      const CliResult r = run_cli(
          "run '" + kAttack + "' -o out -q --set simulation.duration=0.5 --set " + key + "=" + rate,
          dir_);
      EXPECT_EQ(r.exit_code, 0) << key << "=" << rate << ": " << r.err;
      EXPECT_TRUE(fs::exists(dir_ / "out/summary.yaml"));
      fs::remove_all(dir_ / "out");
    }
  }
}

// A7: eps (2 D + eps) = inf for the circle of radius 2 made the filter
// without a relative degree (exit 1) after validation had said yes.
TEST_F(CliLimits, InflatedEpsilonWhoseShiftOverflowsIsRefusedAtFilterEpsilon) {
  EXPECT_EQ(
      refused("validate '" + kFig2 + "' --set filter.type=inflated --set filter.epsilon=1e155"),
      "--set:1:16: filter.epsilon: eps = 1e+155 inflates the circle barrier of obstacles.0 "
      "by c = inf, not a finite double (with `inflated`, an eps whose shift c "
      "(docs/baselines.md) and the chain of h - c are finite doubles)\n");
  // 1.4e154 (4 + 1.4e154) > DBL_MAX: the boundary of the rule for D = 2.
  const std::string err = refused("run '" + kFig2 +
                                  "' -o out --set filter.type=inflated --set filter.epsilon=1.4e154"
                                  " --set filter.allow_unsafe_start=true");
  EXPECT_NE(err.find("--set:1:16: filter.epsilon: eps = 1.4e+154 inflates the circle barrier"),
            std::string::npos)
      << err;
  // A finite shift whose chain overflows: (h - c)^3 with c = 1e300.
  EXPECT_EQ(refused("validate '" + kFig2 +
                    "' --set filter.type=inflated --set filter.epsilon=1e150 --set "
                    "filter.allow_unsafe_start=true --set filter.class_k.type=power --set "
                    "filter.class_k.exponent=3"),
            "--set:1:16: filter.epsilon: eps = 1e+150 inflates the circle barrier of obstacles.0 "
            "by c = 1e+300, and the chain of h - c overflows near the initial state (with "
            "`inflated`, an eps whose shift c (docs/baselines.md) and the chain of h - c are "
            "finite doubles)\n");
}

TEST_F(CliLimits, LargestInflatedEpsilonAcceptedRuns) {
  // c = 1e154 (4 + 1e154) = 1e308 and psi_1 = dh/dt + 1.5 (h - c) = -1.5e308
  // are finite (with 1.3e154, psi_1 is not): accepted, so it must run.
  const CliResult r = run_cli("run '" + kFig2 +
                                  "' -o out -q --set filter.type=inflated --set "
                                  "filter.epsilon=1e154 --set filter.allow_unsafe_start=true "
                                  "--set simulation.duration=0.5",
                              dir_);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "out/trajectory.csv"));
}

// A12: epsilon was a known key only when the file set it.
TEST_F(CliLimits, UnknownFilterKeyListsEpsilonWhenTheFileHasNone) {
  write_text(dir_ / "plain.yaml", kNoFilter);
  EXPECT_EQ(refused("run plain.yaml -o out --set filter.epsilno=1"),
            "--set:1:16: filter.epsilno: unknown key (one of: allow_unsafe_start, class_k, "
            "epsilon, error_components, issf, lipschitz, max_iterations, on_infeasible, rcbf, "
            "solver, tissf, tolerance, trcbf, type)\n");
}

// A13: seeds past the limit said "expected an integer >= 1".
TEST_F(CliLimits, SeedsPastTheRunLimitSayTheLimit) {
  write_text(dir_ / "base.yaml", kNoFilter);
  for (const std::string seeds : {"10000001", "2147483648", "99999999999999999999999"}) {
    write_text(dir_ / "sweep.yaml", "base: base.yaml\nseeds: " + seeds + "\n");
    EXPECT_EQ(refused("sweep sweep.yaml -o out -q"),
              "sweep.yaml:2:8: seeds: " + seeds +
                  " exceeds the 10^7-run limit (an integer in [1, 10^7]: a sweep has at most 10^7 "
                  "runs, grid points x seeds)\n");
  }
  // A quoted number is a string, however large.
  write_text(dir_ / "sweep.yaml", "base: base.yaml\nseeds: '10000001'\n");
  EXPECT_EQ(refused("sweep sweep.yaml -o out -q"),
            "sweep.yaml:2:8: seeds: expected an integer >= 1\n");
  write_text(dir_ / "sweep.yaml", "base: base.yaml\nseeds: 0\n");
  EXPECT_EQ(refused("sweep sweep.yaml -o out -q"),
            "sweep.yaml:2:8: seeds: expected an integer >= 1\n");
}

// A14: every problem was printed, each unknown key's line repeating the
// known-key list (21 MB for 100,000 keys), and a value was echoed whole.
TEST_F(CliLimits, AtMostTwentyProblemsThenOneLineCountingTheRest) {
  std::string text = "filter:\n";
  for (int i = 0; i < 100000; ++i) text += "  k" + std::to_string(i) + ": 1\n";
  write_text(dir_ / "keys.yaml", text);
  const std::string err = refused("run keys.yaml -o out");
  EXPECT_EQ(lines_of(err), 21u) << err.substr(0, 2000);
  EXPECT_EQ(err.rfind("keys.yaml:2:3: filter.k0: unknown key (one of: allow_unsafe_start,", 0), 0u)
      << err.substr(0, 500);
  EXPECT_NE(err.find("\nkeys.yaml:21:3: filter.k19: unknown key"), std::string::npos);
  const std::string last =
      "keys.yaml:1:1: (document): ... 99980 more problems not shown (at most "
      "20 are reported)\n";
  ASSERT_GE(err.size(), last.size());
  EXPECT_EQ(err.substr(err.size() - last.size()), last);
  EXPECT_LT(err.size(), 5000u);
}

TEST_F(CliLimits, SweepFileProblemsAreCappedToo) {
  std::string text = "base: base.yaml\n";
  for (int i = 0; i < 1000; ++i) text += "k" + std::to_string(i) + ": 1\n";
  write_text(dir_ / "sweep.yaml", text);
  write_text(dir_ / "base.yaml", kNoFilter);
  const std::string err = refused("sweep sweep.yaml -o out -q");
  EXPECT_EQ(lines_of(err), 21u) << err.substr(0, 2000);
  EXPECT_NE(err.find("\nsweep.yaml:1:1: (document): ... 980 more problems not shown (at most 20 "
                     "are reported)\n"),
            std::string::npos)
      << err;
}

TEST_F(CliLimits, LongValuesAndKeysAreEchoedShortened) {
  const std::string value(1000000, 'a');
  write_text(dir_ / "big.yaml", std::string(kNoFilter) + "filter: {type: \"" + value + "\"}\n");
  EXPECT_EQ(refused("run big.yaml -o out"),
            "big.yaml:6:16: filter.type: unknown value the quoted string '" + value.substr(0, 100) +
                "...' (one of none, cbf, hocbf, mr-cbf, ho-mr-cbf, inflated, issf, tissf, rcbf, "
                "trcbf)\n");
  // A multi-byte character is never cut: 100 characters are 200 bytes of e-acute.
  std::string accents;
  for (int i = 0; i < 150; ++i) accents += "\xC3\xA9";
  write_text(dir_ / "big.yaml", std::string(kNoFilter) + "filter: {type: \"" + accents + "\"}\n");
  const std::string err = refused("run big.yaml -o out");
  EXPECT_NE(err.find("quoted string '" + accents.substr(0, 200) + "...'"), std::string::npos)
      << err;
  // A long unknown key: the key path is cut like a value.
  const std::string key(500, 'k');  // yaml-cpp: a plain key has at most 1024
  write_text(dir_ / "big.yaml", std::string(kNoFilter) + key + ": 1\n");
  const std::string key_err = refused("run big.yaml -o out");
  EXPECT_EQ(key_err.rfind("big.yaml:6:1: " + key.substr(0, 100) + "...: unknown key (one of:", 0),
            0u)
      << key_err.substr(0, 300);
  EXPECT_LT(key_err.size(), 1000u);
}

TEST_F(CliLimits, LongCommandLineValuesAreEchoedShortened) {
  const std::string shard(1000, '7');
  EXPECT_EQ(refused("sweep sweep.yaml -o out --shard " + shard),
            "--shard: '" + shard.substr(0, 100) +
                "...' is not I/N (e.g. 0/4: the first of 4 "
                "slices)\n");
  const std::string value(1000, 'v');
  EXPECT_EQ(refused("validate '" + kFig2 + "' --set " + value),
            "--set:1:1: --set: '" + value.substr(0, 100) +
                "...' is not an override (KEY.PATH=VALUE, e.g. filter.epsilon=1)\n");
}

// A15: `-o ''` wrote the default folder out/<name>.
TEST_F(CliLimits, EmptyOutputIsRefusedByEveryCommandWithOutput) {
  write_text(dir_ / "plain.yaml", kNoFilter);
  write_text(dir_ / "states.csv",
             "x_hat,y_hat,v_hat,theta_hat,u_perf_a,u_perf_omega\n0,10,2,0,0,0\n");
  write_text(dir_ / "sweep.yaml", "base: plain.yaml\n");
  const std::string line =
      "hocbf-sim: --output: an empty path (a folder or file name) (see hocbf-sim --help)\n";
  for (const std::string args :
       {"run plain.yaml -o ''", "bound-map plain.yaml -o ''", "sweep sweep.yaml -q -o ''",
        "filter plain.yaml --states states.csv -o ''", "merge a b -o ''",
        "run plain.yaml --output ''"}) {
    EXPECT_EQ(refused(args), line) << args;
    EXPECT_EQ(folder_entries(dir_),
              (std::set<std::string>{"plain.yaml", "states.csv", "sweep.yaml"}))
        << args;
  }
}

// A16: merging into one of the shard folders replaced its sweep.csv and
// deleted its runs/, with exit 0.
TEST_F(CliLimits, OutputWithAnEmptyValueAfterTheEqualsSignIsRefusedToo) {
  write_text(dir_ / "plain.yaml", kNoFilter);
  // CLI11 reads `--output=` as the option without its value.
  EXPECT_EQ(refused("run plain.yaml --output="),
            "hocbf-sim: --output: 1 required TEXT missing (see hocbf-sim --help)\n");
}

TEST_F(CliLimits, MergeRefusesAnOutputThatIsOneOfItsInputs) {
  write_text(dir_ / "base.yaml", kNoFilter);
  write_text(dir_ / "sweep.yaml",
             "base: base.yaml\ngrid: {filter.type: [none, hocbf]}\nset: "
             "{simulation.duration: 0.2}\nkeep_trajectories: true\n");
  ASSERT_EQ(run_cli("sweep sweep.yaml -o s0 --shard 0/2 -q", dir_).exit_code, 0);
  ASSERT_EQ(run_cli("sweep sweep.yaml -o s1 --shard 1/2 -q", dir_).exit_code, 0);
  ASSERT_TRUE(fs::exists(dir_ / "s0/runs"));
  const std::string csv = read_text(dir_ / "s0/sweep.csv");
  const std::set<std::string> runs = folder_entries(dir_ / "s0/runs");
  fs::create_directory_symlink("s0", dir_ / "link");
  const std::vector<std::string> outputs = {"s0", "./s0", "s0/", "link",
                                            "../" + dir_.filename().string() + "/s0"};
  for (const std::string& out : outputs) {
    EXPECT_EQ(refused("merge s0 s1 -o '" + out + "'"),
              "-o: '" + out +
                  "' is the shard folder 's0' given as input (a merge replaces the output folder's "
                  "sweep.csv, shard.yaml and runs/: write it to a folder that is none of the "
                  "inputs)\n")
        << out;
    EXPECT_EQ(read_text(dir_ / "s0/sweep.csv"), csv);
    EXPECT_EQ(folder_entries(dir_ / "s0/runs"), runs);
  }
  EXPECT_EQ(refused("merge s0 s1 -o s1"),
            "-o: 's1' is the shard folder 's1' given as input (a merge replaces the output "
            "folder's sweep.csv, shard.yaml and runs/: write it to a folder that is none of the "
            "inputs)\n");
  // Elsewhere it merges.
  const CliResult r = run_cli("merge s0 s1 -o merged", dir_);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "merged/sweep.csv"));
}

// A18: U+2028 and U+2029 reached the terminal raw (U+0085 was escaped).
TEST_F(CliLimits, LineAndParagraphSeparatorsAreEscaped) {
  write_text(dir_ / "plain.yaml", kNoFilter);
  EXPECT_EQ(refused("run plain.yaml -o out --set 'filter.type=a\xE2\x80\xA8"
                    "b\xE2\x80\xA9"
                    "c'"),
            "--set:1:13: filter.type: unknown value 'a\\u2028b\\u2029c' (one of none, cbf, "
            "hocbf, mr-cbf, ho-mr-cbf, inflated, issf, tissf, rcbf, trcbf)\n");
}

// A19: a key the override made under a map of the file was reported at
// that map's line of the file.
TEST_F(CliLimits, KeyMadeByAnOverrideIsReportedAtTheOverride) {
  EXPECT_EQ(refused("run '" + kFig2 + "' -o out --set filter.class_k.x.y=1"),
            "--set:1:20: filter.class_k.x: unknown key (one of: exponent, penalty, type)\n");
  // A key of the file keeps its line.
  write_text(dir_ / "plain.yaml", std::string(kNoFilter) + "filter: {class_k: {x: 1}}\n");
  EXPECT_EQ(refused("run plain.yaml -o out --set filter.class_k.penalty=2"),
            "plain.yaml:6:20: filter.class_k.x: unknown key (one of: exponent, penalty, type)\n");
}

// A20: "expected a list, found a list".
TEST_F(CliLimits, EmptyListIsCalledAnEmptyList) {
  EXPECT_EQ(refused("run '" + kFig2 + "' -o out --set 'filter.error_components=[]'"),
            "--set:1:25: filter.error_components: expected a list, found an empty list (a "
            "non-empty list of distinct state names (x, y, v, theta) or indices 0..3)\n");
}

}  // namespace
}  // namespace hocbf::testing
