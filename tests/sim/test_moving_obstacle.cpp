// Moving obstacles (obstacles.N.velocity, issue 23) end to end through the
// command line: the true clearance recomputed from trajectory.csv and the
// obstacle's own path c0 + v t, the root-found collision time against the
// analytic crossing, a static obstacle with velocity [0, 0] against one
// without the key (byte for byte), and the refusals of what cannot evaluate
// a barrier in time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "../cli/cli_runner.hpp"
#include "hocbf/io/csv_table.hpp"

namespace hocbf::testing {
namespace {

const std::string kExample =
    std::string(HOCBF_SOURCE_DIR) + "/configs/examples/moving_obstacle.yaml";

// The example's obstacle, written out here independently of the reader.
const double kX0 = 10.0, kY0 = -6.0, kVx = 0.0, kVy = 1.5, kRadius = 1.5;

class MovingObstacle : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir(std::string("moving-") +
                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

// summary.yaml without its timing lines (they differ from run to run).
std::string without_timing(const std::string& summary) {
  std::istringstream in(summary);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.find("_us_") != std::string::npos || line.find("wall_s") != std::string::npos) {
      continue;
    }
    out += line + "\n";
  }
  return out;
}

double summary_number(const std::string& summary, const std::string& key) {
  const auto at = summary.find("\n" + key + ": ");
  if (at == std::string::npos) return std::nan("");
  return std::stod(summary.substr(at + key.size() + 3));
}

TEST_F(MovingObstacle, HocbfKeepsTheTrueClearanceToTheMovingCircleNonNegative) {
  const CliResult r = run_cli("run '" + kExample + "' -o out", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::CsvTable csv = io::read_csv((dir_ / "out/trajectory.csv").string());
  const int it = csv.column("t"), ix = csv.column("x"), iy = csv.column("y"), ih = csv.column("h");
  ASSERT_GE(ih, 0);
  ASSERT_GT(csv.rows.size(), 100u);
  double closest = 1e300;
  for (const auto& row : csv.rows) {
    const double t = row[static_cast<size_t>(it)];
    const double dx = row[static_cast<size_t>(ix)] - (kX0 + kVx * t);
    const double dy = row[static_cast<size_t>(iy)] - (kY0 + kVy * t);
    const double clearance = std::hypot(dx, dy) - kRadius;
    EXPECT_GE(clearance, 0.0) << "t = " << t;
    closest = std::min(closest, clearance);
    // the h column is the moving barrier at the row's time
    const double h = dx * dx + dy * dy - kRadius * kRadius;
    EXPECT_NEAR(row[static_cast<size_t>(ih)], h, 1e-6 * (1 + std::abs(h))) << "t = " << t;
  }
  // The obstacle does get close (the filter had work to do): a static circle
  // at the start's centre would never come within 5 m of the path.
  EXPECT_LT(closest, 1.0);
  const std::string summary = read_text(dir_ / "out/summary.yaml");
  EXPECT_NE(summary.find("collided: false"), std::string::npos) << summary;
  EXPECT_GE(summary_number(summary, "min_distance"), 0.0);
  EXPECT_NE(summary.find("obstacles: [[10, -6, 1.5, 0, 1.5]]"), std::string::npos) << summary;
}

TEST_F(MovingObstacle, UnfilteredCollidesAtTheAnalyticCrossingTime) {
  // No filter, zero inputs: the robot drives (2 t, 0), the centre is
  // (10, -6 + 1.5 t); |p - c|^2 = D^2 gives 6.25 t^2 - 58 t + 133.75 = 0,
  // t = (58 - sqrt(20.25)) / 12.5 = 4.28 s, between two control instants
  // (4.25, 4.30): only the integrator's root finding on h(x, t) finds it.
  const CliResult r = run_cli("run '" + kExample +
                                  "' -o out --set filter.type=none --set 'input_bounds.a=[0,0]' "
                                  "--set 'input_bounds.omega=[0,0]'",
                              dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string summary = read_text(dir_ / "out/summary.yaml");
  EXPECT_NE(summary.find("collided: true"), std::string::npos) << summary;
  const double a = 6.25, b = -58.0, c = 133.75;
  const double crossing = (-b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
  EXPECT_NEAR(summary_number(summary, "collision_time"), crossing, 1e-6) << summary;
  // A static circle at the centre's start would not be hit at all.
  const CliResult s = run_cli("run '" + kExample +
                                  "' -o static --set filter.type=none --set 'input_bounds.a=[0,0]' "
                                  "--set 'input_bounds.omega=[0,0]' "
                                  "--set 'obstacles=[{center: [10, -6], radius: 1.5}]'",
                              dir_);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NE(read_text(dir_ / "static/summary.yaml").find("collided: false"), std::string::npos);
}

TEST_F(MovingObstacle, ZeroVelocityIsByteIdenticalToNoVelocity) {
  const std::string base = std::string(HOCBF_SOURCE_DIR) + "/configs/examples/two_obstacles.yaml";
  const CliResult a = run_cli("run '" + base + "' -o a", dir_);
  const CliResult b = run_cli("run '" + base +
                                  "' -o b --set 'obstacles.0.velocity=[0, 0]' "
                                  "--set 'obstacles.1.velocity=[0.0, -0.0]'",
                              dir_);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(read_text(dir_ / "a/trajectory.csv"), read_text(dir_ / "b/trajectory.csv"));
  EXPECT_EQ(without_timing(read_text(dir_ / "a/summary.yaml")),
            without_timing(read_text(dir_ / "b/summary.yaml")));
}

TEST_F(MovingObstacle, ReaderRefusesABadVelocityWithItsKey) {
  const struct {
    const char* velocity;
    const char* message;
  } cases[] = {
      {"[1]", "s.yaml:2:45: obstacles.0.velocity: expected a list of 2 numbers"},
      {"[1, 2, 3]", "s.yaml:2:45: obstacles.0.velocity: expected a list of 2 numbers"},
      {"[.nan, 1]", "s.yaml:2:46: obstacles.0.velocity.0: NaN and infinity are not allowed"},
      {"[1, .inf]", "s.yaml:2:49: obstacles.0.velocity.1: NaN and infinity are not allowed"},
      {"fast", "s.yaml:2:45: obstacles.0.velocity: expected a list of 2 numbers"},
  };
  for (const auto& c : cases) {
    write_text(dir_ / "s.yaml", std::string("obstacles:\n  - {center: [10, 12], radius: 2, "
                                            "velocity: ") +
                                    c.velocity + "}\n");
    const CliResult r = run_cli("validate s.yaml", dir_);
    EXPECT_EQ(r.exit_code, 2) << c.velocity;
    EXPECT_EQ(r.err.rfind(c.message, 0), 0u) << c.velocity << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST_F(MovingObstacle, WhatCannotEvaluateInTimeRefusesTheMovingObstacle) {
  const std::string states =
      std::string(HOCBF_SOURCE_DIR) + "/tests/regression/fixtures/filter_states.csv";
  const struct {
    std::string args;
    std::string message;
  } cases[] = {
      {"bound-map '" + kExample + "' -o map",
       "moving_obstacle.yaml:12:51: obstacles.0.velocity: the bound map"},
      {"filter '" + kExample + "' --states '" + states + "' -o f.csv",
       "moving_obstacle.yaml:12:51: obstacles.0.velocity: the filter command"},
      {"validate '" + kExample +
           "' --set sensing.error.type=worst_case --set sensing.error.magnitude=0.1",
       "--set:1:20: sensing.error.type: worst_case is defined for static barriers"},
  };
  for (const auto& c : cases) {
    const CliResult r = run_cli(c.args, dir_);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir_ / "map"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "f.csv"));
  // The robust filter runs with sampled and with analytic constants (the
  // moving circle's, docs/math.md), and stays clear.
  for (const char* mode : {"sampled", "analytic"}) {
    const std::string out = std::string("mr-") + mode;
    const CliResult mr = run_cli("run '" + kExample + "' -o " + out +
                                     " --set filter.type=ho-mr-cbf --set filter.epsilon=0.1 "
                                     "--set filter.lipschitz.mode=" +
                                     mode,
                                 dir_);
    ASSERT_EQ(mr.exit_code, 0) << mr.err;
    const std::string summary = read_text(dir_ / out / "summary.yaml");
    EXPECT_NE(summary.find("collided: false"), std::string::npos) << mode << ": " << summary;
  }
}

TEST_F(MovingObstacle, PythonRunsItAndRefusesTheTimelessSafetyFilter) {
#ifdef HOCBF_UNDER_SANITIZER
  // The instrumented module needs the sanitizer runtime preloaded into the
  // interpreter, which the python.* tests arrange; this one is for the normal build.
  GTEST_SKIP() << "the sanitized module runs in the python.* tests only";
#endif
  // The module sits beside the binary's folder (build/bin -> build/python).
  const auto module = std::filesystem::path(HOCBF_CLI).parent_path().parent_path() / "python";
  if (!std::filesystem::exists(module) || std::system("/usr/bin/python3 -c 'import numpy' "
                                                      ">/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "no Python module or numpy";
  }
  write_text(
      dir_ / "p.py",
      "import hocbf\n"
      "s = hocbf.load_scenario('" +
          kExample +
          "')\n"
          "r = hocbf.run(s)\n"
          "print('collided', r['summary']['collided'] if 'summary' in r else r.get('collided'))\n"
          "try:\n"
          "    hocbf.SafetyFilter(s)\n"
          "    print('built')\n"
          "except hocbf.ScenarioError as e:\n"
          "    print('refused', e)\n");
  const std::string command = "cd '" + dir_.string() + "' && PYTHONPATH='" + module.string() +
                              "' /usr/bin/python3 p.py > p.out 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(dir_ / "p.out");
  const std::string out = read_text(dir_ / "p.out");
  EXPECT_NE(out.find("collided False"), std::string::npos) << out;
  EXPECT_NE(out.find("refused "), std::string::npos) << out;
  EXPECT_NE(out.find("moving_obstacle.yaml:12:51: obstacles.0.velocity: SafetyFilter"),
            std::string::npos)
      << out;
}

}  // namespace
}  // namespace hocbf::testing
