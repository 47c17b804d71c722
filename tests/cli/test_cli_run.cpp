// End-to-end runs through the command line: outputs as the README's "Outputs",
// byte-identical reruns, the filter command's row contract.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "cli_runner.hpp"
#include "hocbf/io/csv_table.hpp"

namespace hocbf::testing {
namespace {

const char* kScenario = R"(initial_state: {x: 0, y: 10, v: 2, theta: 0}
simulation: {duration: 3, control_period: 0.05}
obstacles:
  - {center: [10, 12], radius: 2}
sensing: {seed: 3, error: {type: uniform_ball, magnitude: 0.5}}
controller: {type: go_to_goal, goal: [20, 10]}
filter: {type: hocbf, class_k: {penalty: 1.5}}
)";

class CliRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir(std::string("run-") +
                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    write_text(dir_ / "s.yaml", kScenario);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(CliRun, WritesTrajectoryAndSummaryWithTheContractColumns) {
  const CliResult r = run_cli("run s.yaml -o out", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = read_text(dir_ / "out/trajectory.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.rfind("t,x,y,v,theta,x_hat,y_hat,v_hat,theta_hat,u_perf_a,u_perf_omega,u_a,"
                         "u_omega,h,h_hat,feasible",
                         0),
            0u)
      << header;
  const io::CsvTable table = io::parse_csv(csv, "trajectory.csv");
  EXPECT_EQ(table.rows.size(), 60u);  // 3 s / 0.05 s
  const std::string summary = read_text(dir_ / "out/summary.yaml");
  for (const char* key :
       {"steps:", "min_h:", "min_h_hat:", "min_distance:", "min_distance_hat:", "collided:",
        "infeasible_steps:", "reached_goal:", "timing:", "filter_us_median:", "filter_us_p99:",
        "mpc_us_median:", "mpc_us_p99:", "wall_s:"}) {
    EXPECT_NE(summary.find(key), std::string::npos) << key << "\n" << summary;
  }
  EXPECT_NE(summary.find("steps: 60\n"), std::string::npos) << summary;
}

TEST_F(CliRun, SameScenarioAndSeedGiveIdenticalBytes) {
  ASSERT_EQ(run_cli("run s.yaml -o a -q", dir_).exit_code, 0);
  ASSERT_EQ(run_cli("run s.yaml -o b -q", dir_).exit_code, 0);
  EXPECT_EQ(read_text(dir_ / "a/trajectory.csv"), read_text(dir_ / "b/trajectory.csv"));
  // Everything but the measured timing block is reproducible.
  const auto strip_timing = [](const std::string& s) {
    std::istringstream in(s);
    std::string line, out;
    bool in_timing = false;
    while (std::getline(in, line)) {
      if (line == "timing:") {
        in_timing = true;
        continue;
      }
      if (in_timing && line.rfind("  ", 0) == 0) continue;
      in_timing = false;
      out += line + "\n";
    }
    return out;
  };
  EXPECT_EQ(strip_timing(read_text(dir_ / "a/summary.yaml")),
            strip_timing(read_text(dir_ / "b/summary.yaml")));
  ASSERT_EQ(run_cli("run s.yaml -o c -q --set sensing.seed=4", dir_).exit_code, 0);
  EXPECT_NE(read_text(dir_ / "a/trajectory.csv"), read_text(dir_ / "c/trajectory.csv"));
}

TEST_F(CliRun, RuntimeFailureExitsOneAndWritesNothing) {
  // One CVODE step per control period cannot cover 0.05 s at these tolerances.
  const CliResult r = run_cli("run s.yaml -o out --set simulation.max_internal_steps=1", dir_);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("CV_TOO_MUCH_WORK"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out/trajectory.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out/summary.yaml"));
}

TEST_F(CliRun, FilterCommandAnswersRowByRowInOrder) {
  write_text(dir_ / "in.csv",
             "x_hat,y_hat,v_hat,theta_hat,u_perf_a,u_perf_omega\n"
             "0,10,2,0,1,0\n"
             "7,11.5,3,0,2,0\n"
             "0,0,1,1,0,0.5\n");
  const CliResult r = run_cli("filter s.yaml --states in.csv -o out/filtered.csv", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::CsvTable t = io::read_csv((dir_ / "out/filtered.csv").string());
  ASSERT_EQ(t.rows.size(), 3u);
  ASSERT_EQ(t.header, (std::vector<std::string>{"x_hat", "y_hat", "v_hat", "theta_hat", "u_perf_a",
                                                "u_perf_omega", "u_a", "u_omega", "feasible"}));
  EXPECT_EQ(t.rows[1][0], 7.0);
  // Far from the obstacle the filter leaves the input alone.
  EXPECT_NEAR(t.rows[2][6], 0.0, 1e-9);
  EXPECT_NEAR(t.rows[2][7], 0.5, 1e-9);
  // Heading at the obstacle at 3 m/s from 7 m away: the filter must change the input.
  EXPECT_GT(std::abs(t.rows[1][6] - 2.0) + std::abs(t.rows[1][7]), 1e-3);
}

TEST_F(CliRun, FilterCommandRejectsBadStates) {
  write_text(dir_ / "in.csv", "x_hat,y_hat,v_hat,theta_hat,u_perf_a\n0,10,2,0,1\n");
  CliResult r = run_cli("filter s.yaml --states in.csv -o out/f.csv", dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("u_perf_omega: missing column"), std::string::npos) << r.err;
  write_text(dir_ / "in.csv",
             "x_hat,y_hat,v_hat,theta_hat,u_perf_a,u_perf_omega\n0,10,abc,0,1,0\n");
  r = run_cli("filter s.yaml --states in.csv -o out/f.csv", dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("in.csv:2:6: v_hat: 'abc' is not a number"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out"));
}

}  // namespace
}  // namespace hocbf::testing

namespace hocbf::testing {
namespace {

TEST(CliBoundMap, WritesTheMapWithEmptyCellsInsideTheObstacleWhateverTheThreads) {
  const auto dir = fresh_dir("bound-map");
  const std::string scenario =
      std::string(HOCBF_SOURCE_DIR) + "/configs/paper/fig4a_bound_map.yaml";
  const std::string grid = " --set 'bound_map.x=[6, 14, 17]' --set 'bound_map.y=[8, 16, 9]'";
  CliResult r = run_cli("bound-map '" + scenario + "' -q -j 1 -o one" + grid, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli("bound-map '" + scenario + "' -q -j 2 -o two" + grid, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = read_text(dir / "one/bound_map.csv");
  EXPECT_EQ(csv, read_text(dir / "two/bound_map.csv"));
  EXPECT_EQ(csv.rfind("x,y,eps_prop2,eps_feasible\n", 0), 0u);
  const io::CsvTable t = io::parse_csv(csv, "bound_map.csv", true);
  ASSERT_EQ(t.rows.size(), 17u * 9u);
  int inside = 0;
  for (const auto& row : t.rows) {
    const bool in = std::hypot(row[0] - 10.0, row[1] - 12.0) < 2.0;
    EXPECT_EQ(in, std::isnan(row[2])) << row[0] << "," << row[1];
    EXPECT_EQ(in, std::isnan(row[3])) << row[0] << "," << row[1];
    if (!in) {
      EXPECT_GE(row[2], 0.0);
      EXPECT_GE(row[3], 0.0);
    }
    inside += in;
  }
  EXPECT_GT(inside, 0);
  EXPECT_NE(read_text(dir / "one/bound_map.yaml").find("eps_feasible: {cells: "),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hocbf::testing
