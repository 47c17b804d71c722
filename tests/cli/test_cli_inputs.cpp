// Issue 9, findings 2, 3, 9, 11 and 13 through the command line, with the
// audit's reproducers: a touch of an obstacle is a result (exit 0), strict
// values for --set and files (exit 2, one line at the value), large numbers
// judged by their scale, a bisection tolerance that cannot be met refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "cli_runner.hpp"

namespace hocbf::testing {
namespace {

class CliInputs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir(std::string("inputs-") +
                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // Runs and checks the bad-input contract (exit 2, one line, nothing written);
  // returns stderr.
  std::string expect_bad_input(const std::string& args) {
    const CliResult r = run_cli(args, dir_);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out")) << "a failed command left output";
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    return r.err;
  }
  // The value of KEY in summary.yaml under DIR ("" when missing).
  std::string summary_value(const std::string& dir, const std::string& key) {
    const std::string text = "\n" + read_text(dir_ / dir / "summary.yaml");
    const auto at = text.find("\n" + key + ": ");
    if (at == std::string::npos) return "";
    const auto start = at + key.size() + 3;
    return text.substr(start, text.find('\n', start) - start);
  }
  std::filesystem::path dir_;
};

// --- finding 3: a touch is a result --------------------------------------------

// Start y = 10, obstacle at y = 12 with radius 2 and no input: the straight
// line is tangent to the obstacle at t = 4. It used to exit 1 with
// "CVODE CVode failed with CV_ILL_INPUT ... Root found at and very near t = 4".
TEST_F(CliInputs, TheAuditsTangentReproducerRunsToTheEnd) {
  const CliResult r = run_cli("run '" + kFig2 +
                                  "' -o out -q --set 'input_bounds.a=[0,0]' "
                                  "--set 'input_bounds.omega=[0,0]'",
                              dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(summary_value("out", "steps"), "240");
  EXPECT_EQ(summary_value("out", "collided"), "false");
  EXPECT_EQ(summary_value("out", "collision_time"), "-1");
  const double min_distance = std::stod(summary_value("out", "min_distance"));
  EXPECT_GE(min_distance, 0.0);
  EXPECT_LT(min_distance, 1e-20);
  EXPECT_GE(std::stod(summary_value("out", "min_h")), 0.0);
  EXPECT_EQ(summary_value("out", "final_state"), "[30, 10, 2.5, 0]");
}

// A start exactly on the boundary is valid; moving out or along it is not a
// collision, moving in is one at t = 0.
TEST_F(CliInputs, AStartOnTheBoundary) {
  const std::string base = R"(simulation: {duration: 1, control_period: 0.05}
input_bounds: {a: [0, 0], omega: [0, 0]}
obstacles:
  - {center: [10, 12], radius: 2}
controller: {type: go_to_goal, goal: [20, 10]}
)";
  struct Case {
    std::string name, start, collided;
  };
  const Case cases[] = {
      {"tangent", "{x: 10, y: 10, v: 2, theta: 0}", "false"},
      {"outwards", "{x: 10, y: 10, v: 2, theta: -1.5707963267948966}", "false"},
      {"inwards", "{x: 10, y: 10, v: 2, theta: 1.5707963267948966}", "true"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    write_text(dir_ / (c.name + ".yaml"), base + "initial_state: " + c.start + "\n");
    const CliResult r = run_cli("run " + c.name + ".yaml -o " + c.name + " -q", dir_);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(summary_value(c.name, "collided"), c.collided);
    if (c.collided == "true") {
      EXPECT_EQ(summary_value(c.name, "collision_time"), "0");
      EXPECT_LT(std::stod(summary_value(c.name, "min_distance")), 0.0);
    } else {
      EXPECT_EQ(summary_value(c.name, "min_distance"), "0");
    }
  }
}

// --- finding 9: --set and file values --------------------------------------------

TEST_F(CliInputs, StrayDotsInAKeyPathAreRefusedAtTheOverride) {
  std::string err = expect_bad_input("validate '" + kFig2 + "' --set filter.epsilon.=0");
  EXPECT_NE(err.find("--set:1:17: filter.epsilon.: empty component in the key path"),
            std::string::npos)
      << err;
  err = expect_bad_input("run '" + kFig2 + "' -o out --set controller.=1");
  EXPECT_NE(err.find("--set:1:13: controller.: empty component"), std::string::npos) << err;
}

TEST_F(CliInputs, NullDoesNotResetABlock) {
  for (const std::string value : {"null", "~"}) {
    const std::string err =
        expect_bad_input("run '" + kFig2 + "' -o out --set 'simulation=" + value + "'");
    EXPECT_NE(err.find("--set:1:12: simulation: expected a map, found nothing (null)"),
              std::string::npos)
        << err;
  }
  write_text(dir_ / "null.yaml", "simulation: ~\n");
  const std::string err = expect_bad_input("validate null.yaml");
  EXPECT_NE(err.find("null.yaml:1:13: simulation: expected a map, found nothing"),
            std::string::npos)
      << err;
}

TEST_F(CliInputs, AnchorsAreRefused) {
  write_text(dir_ / "anchor.yaml", "filter: &f {type: none}\n");
  std::string err = expect_bad_input("validate anchor.yaml");
  EXPECT_NE(err.find("anchor.yaml:1:9: (document): YAML anchors are not supported"),
            std::string::npos)
      << err;
  err = expect_bad_input("validate '" + kFig2 + "' --set 'filter.epsilon=&e 1'");
  EXPECT_NE(err.find("YAML anchors are not supported"), std::string::npos) << err;
}

TEST_F(CliInputs, QuotedNumbersAreStrings) {
  std::string err = expect_bad_input("validate '" + kFig2 + "' --set \"filter.epsilon='1'\"");
  EXPECT_NE(err.find("--set:1:16: filter.epsilon: expected a number, found the quoted string '1'"),
            std::string::npos)
      << err;
  write_text(dir_ / "quoted.yaml", "filter: {epsilon: '1'}\n");
  err = expect_bad_input("validate quoted.yaml");
  EXPECT_NE(err.find("quoted.yaml:1:19: filter.epsilon: expected a number, found the quoted"),
            std::string::npos)
      << err;
  // The same in a sweep file's grid, set: and sweep-level numbers.
  write_text(dir_ / "base.yaml", "controller: {type: go_to_goal}\n");
  write_text(dir_ / "grid.yaml", "base: base.yaml\ngrid:\n  filter.epsilon: ['1', 2]\n");
  err = expect_bad_input("sweep grid.yaml -o out -q");
  EXPECT_NE(err.find("filter.epsilon: expected a number, found the quoted string '1'"),
            std::string::npos)
      << err;
  write_text(dir_ / "set.yaml", "base: base.yaml\nset:\n  controller.horizon: \"4\"\n");
  err = expect_bad_input("sweep set.yaml -o out -q");
  EXPECT_NE(err.find("set.yaml:3:3: controller.horizon: expected an integer, found the quoted"),
            std::string::npos)
      << err;
  write_text(dir_ / "seeds.yaml", "base: base.yaml\nseeds: '3'\n");
  err = expect_bad_input("sweep seeds.yaml -o out -q");
  EXPECT_NE(err.find("seeds.yaml:2:8: seeds: expected an integer"), std::string::npos) << err;
  // A quoted string where a string is expected is fine.
  write_text(dir_ / "strings.yaml",
             "base: base.yaml\nset: {simulation.duration: 1}\ngrid:\n"
             "  filter.type: ['none', \"none\"]\n");
  const CliResult r = run_cli("sweep strings.yaml -o strings -q", dir_);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// --- finding 11: large numbers ------------------------------------------------------

TEST_F(CliInputs, LargePenaltiesKeepTheirRelativeDegree) {
  for (const std::string penalty : {"1e11", "[1e12, 1.5]", "[1.5, 1e12]"}) {
    SCOPED_TRACE(penalty);
    const CliResult r =
        run_cli("validate '" + kFig2 + "' --set 'filter.class_k.penalty=" + penalty + "'", dir_);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
  }
}

TEST_F(CliInputs, AnObstacleTooFarForDoublesSaysSo) {
  const std::string err =
      expect_bad_input("validate '" + kFig2 + "' --set 'obstacles.0.center=[1e200, 12]'");
  EXPECT_NE(err.find(":10:5: obstacles.0: the barrier's derivatives overflow (not finite)"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("centre [1e+200, 12]"), std::string::npos) << err;
  EXPECT_EQ(err.find("nan"), std::string::npos) << err;
}

// --- finding 13: one rule a key ---------------------------------------------------

TEST_F(CliInputs, ClassKExponentBelowOneIsRefusedByTheReader) {
  for (const std::string type : {"linear", "power"}) {
    SCOPED_TRACE(type);
    const std::string err = expect_bad_input("validate '" + kFig2 +
                                             "' --set filter.class_k.exponent=0.5 --set "
                                             "filter.class_k.type=" +
                                             type + " --set filter.lipschitz.mode=sampled");
    EXPECT_NE(err.find("filter.class_k.exponent: out of range, found '0.5' (a finite number >= 1"),
              std::string::npos)
        << err;
  }
}

TEST_F(CliInputs, GainsOfZeroAreRefusedLikeTheREADMESays) {
  std::string err = expect_bad_input("validate '" + kFig2 + "' --set controller.k_speed=0");
  EXPECT_NE(err.find("controller.k_speed: out of range, found '0' (a finite number > 0)"),
            std::string::npos)
      << err;
  err = expect_bad_input("validate '" + kFig2 + "' --set controller.tolerance=0");
  EXPECT_NE(err.find("controller.tolerance: out of range"), std::string::npos) << err;
}

// --- finding 2: a tolerance the bisection cannot meet --------------------------------

TEST_F(CliInputs, BoundMapToleranceBelowTheSpacingOfDoublesIsRefused) {
  // Before the fix this command never ended (ctest's timeout catches a regression).
  const std::string map =
      "'" + kFig2 + "' -o out -q --set 'bound_map.x=[5,5,1]' --set 'bound_map.y=[5,5,1]' ";
  const CliResult r = run_cli("bound-map " + map + "--set bound_map.eps_tolerance=1e-16", dir_);
  ASSERT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--set:1:25: bound_map.eps_tolerance: below the spacing of doubles near "
                       "eps_max (eps_max * 2^-52 = 2.22044604925e-15)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out"));
  // The finest accepted tolerance ends, and gives a cell within it of the default.
  const CliResult fine =
      run_cli("bound-map " + map + "--set bound_map.eps_tolerance=2.3e-15", dir_);
  ASSERT_EQ(fine.exit_code, 0) << fine.err;
  const std::string csv = read_text(dir_ / "out/bound_map.csv");
  EXPECT_EQ(csv.rfind("x,y,eps_prop2,eps_feasible\n5,5,", 0), 0u) << csv;
}

}  // namespace
}  // namespace hocbf::testing
