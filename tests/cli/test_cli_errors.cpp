// The command line's contract for bad input: exit code 2, one line a problem
// naming the key, nothing written.
#include <gtest/gtest.h>

#include <algorithm>

#include "cli_runner.hpp"

namespace hocbf::testing {
namespace {

const char* kGood = R"(initial_state: {x: 0, y: 10, v: 2, theta: 0}
simulation: {duration: 1, control_period: 0.05}
obstacles:
  - {center: [10, 12], radius: 2}
controller: {type: go_to_goal, goal: [20, 10]}
)";

class CliErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    write_text(dir_ / "good.yaml", kGood);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // Runs and checks the bad-input contract; returns stderr.
  std::string expect_bad_input(const std::string& args) {
    const CliResult r = run_cli(args, dir_);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out")) << "a failed command left output";
    EXPECT_TRUE(r.out.empty()) << r.out;
    return r.err;
  }
  std::filesystem::path dir_;
};

TEST_F(CliErrors, ValidatePrintsNothingForAGoodScenario) {
  const CliResult r = run_cli("validate good.yaml", dir_);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST_F(CliErrors, UnknownKeyViaSetNamesIt) {
  const std::string err = expect_bad_input("run good.yaml -o out --set filter.epsilno=1");
  EXPECT_NE(err.find("filter.epsilno: unknown key"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

TEST_F(CliErrors, WrongTypeInFile) {
  write_text(dir_ / "bad.yaml", std::string(kGood) + "filter: {epsilon: [1]}\n");
  const std::string err = expect_bad_input("run bad.yaml -o out");
  EXPECT_NE(err.find("bad.yaml:6:19: filter.epsilon: expected a number"), std::string::npos) << err;
}

TEST_F(CliErrors, NanViaSet) {
  const std::string err = expect_bad_input("run good.yaml -o out --set simulation.duration=.nan");
  EXPECT_NE(err.find("simulation.duration: NaN"), std::string::npos) << err;
}

TEST_F(CliErrors, DomainViolations) {
  EXPECT_NE(expect_bad_input("run good.yaml -o out --set obstacles.0.radius=0")
                .find("obstacles.0.radius: out of range"),
            std::string::npos);
  EXPECT_NE(expect_bad_input("run good.yaml -o out --set simulation.control_period=-1")
                .find("simulation.control_period"),
            std::string::npos);
  EXPECT_NE(expect_bad_input("run good.yaml -o out --set simulation.duration=0.01")
                .find("simulation.duration: shorter than control_period"),
            std::string::npos);
  EXPECT_NE(expect_bad_input("run good.yaml -o out --set input_bounds.a=[3,-3]")
                .find("input_bounds.a: lo > hi"),
            std::string::npos);
  EXPECT_NE(expect_bad_input("run good.yaml -o out --set simulation.rel_tol=0")
                .find("simulation.rel_tol"),
            std::string::npos);
  EXPECT_NE(
      expect_bad_input("run good.yaml -o out --set initial_state.y=12 --set initial_state.x=9")
          .find("initial_state: the start lies inside obstacle 0"),
      std::string::npos);
}

TEST_F(CliErrors, MissingAndMalformedFiles) {
  EXPECT_NE(
      expect_bad_input("run missing.yaml -o out").find("missing.yaml:1:1: (file): cannot open"),
      std::string::npos);
  write_text(dir_ / "malformed.yaml", "a: [1,\n");
  EXPECT_NE(expect_bad_input("run malformed.yaml -o out")
                .find("malformed.yaml:2:1: (document): malformed YAML"),
            std::string::npos);
}

TEST_F(CliErrors, BadCommandLine) {
  expect_bad_input("run");
  expect_bad_input("frobnicate good.yaml");
  expect_bad_input("run good.yaml --set");
}

TEST_F(CliErrors, HelpAndVersion) {
  CliResult r = run_cli("--help", dir_);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("validate"), std::string::npos);
  r = run_cli("--version", dir_);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("hocbf-sim "), std::string::npos);
  r = run_cli("run --help", dir_);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--set"), std::string::npos);
}

}  // namespace
}  // namespace hocbf::testing
