// The expression barrier (barriers: [{type: expression, h: ...}], issue 23,
// item 2) end to end through hocbf-sim: the paper's Fig. 2 and the filter
// command with the obstacle re-written as an expression agree with the
// compiled circle (hocbf-csv-compare), a moving circle written with t agrees
// with the compiled moving obstacle, the example runs collision-free, and the
// refusals (no relative degree, analytic Lipschitz constants, `inflated`)
// are one line with exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "cli_runner.hpp"
#include "hocbf/io/csv_table.hpp"

namespace hocbf::testing {
namespace {

const std::string kSource = HOCBF_SOURCE_DIR;
const std::string kExpressionExample = kSource + "/configs/examples/expression_barrier.yaml";
const std::string kMovingExample = kSource + "/configs/examples/moving_obstacle.yaml";
const std::string kStates = kSource + "/tests/regression/fixtures/filter_states.csv";

// Fig. 2 with its obstacle (the circle of centre (10, 12), radius 2) as an
// expression barrier.
const std::string kFig2Expression =
    "model: {type: unicycle}\n"
    "initial_state: {x: 0.0, y: 10.0, v: 2.5, theta: 0.0}\n"
    "input_bounds: {a: [-5.0, 5.0], omega: [-1.0, 1.0]}\n"
    "simulation: {duration: 12.0, control_period: 0.05}\n"
    "obstacles: []\n"
    "barriers:\n"
    "  - {type: expression, h: \"(x - 10)^2 + (y - 12)^2 - 4\"}\n"
    "sensing:\n"
    "  seed: 1\n"
    "  error: {type: constant_bias, bias: {x: 0.0, y: -1.0}}\n"
    "controller: {type: mpc, goal: [20.0, 13.0], speed_ref: 2.5}\n"
    "filter:\n"
    "  type: ho-mr-cbf\n"
    "  epsilon: 1.0\n"
    "  class_k: {type: linear, penalty: 1.5}\n"
    "  lipschitz: {mode: sampled}\n";

// The trajectory without its h and h_hat columns: the expression's h is the
// same function, but AnyBarrier::distance (the summary's min_distance) is h
// itself for an expression, not metres.
void drop_h_columns(const std::filesystem::path& in, const std::filesystem::path& out) {
  const io::CsvTable csv = io::read_csv(in.string());
  std::string text;
  std::vector<std::size_t> keep;
  for (std::size_t c = 0; c < csv.header.size(); ++c)
    if (csv.header[c] != "h" && csv.header[c] != "h_hat") keep.push_back(c);
  for (std::size_t k = 0; k < keep.size(); ++k) text += (k ? "," : "") + csv.header[keep[k]];
  text += "\n";
  for (const auto& row : csv.rows) {
    for (std::size_t k = 0; k < keep.size(); ++k) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", row[keep[k]]);
      text += (k ? "," : "") + std::string(buf);
    }
    text += "\n";
  }
  write_text(out, text);
}

}  // namespace

class ExpressionBarrierCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir(std::string("xbar-") +
                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(ExpressionBarrierCli, Fig2WithTheExpressionCircleAgreesWithTheCompiledCircle) {
  write_text(dir_ / "fig2_expression.yaml", kFig2Expression);
  const CliResult e = run_cli("run fig2_expression.yaml -o expr", dir_);
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const CliResult c =
      run_cli("run '" + kFig2 + "' -o compiled --set filter.lipschitz.mode=sampled", dir_);
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const std::string summary = read_text(dir_ / "expr/summary.yaml");
  EXPECT_NE(summary.find("collided: false"), std::string::npos) << summary;
  EXPECT_NE(summary.find("barriers: [{type: expression, h: \"(x - 10)^2 + (y - 12)^2 - 4\"}]"),
            std::string::npos)
      << summary;
  // The chain agrees with the circle's to rounding (pow(x - 10, 2) against
  // dx * dx, test_expression_barrier), so the trajectories agree to 1e-9
  // (on x86-64 they are the same doubles); h differs by the circle's one
  // rounding of the offset x - 10 (about an ulp of h).
  EXPECT_EQ(compare(dir_ / "compiled/trajectory.csv", dir_ / "expr/trajectory.csv",
                    "--abs 1e-9 --rel 1e-9", dir_),
            0)
      << read_text(dir_ / "cmp.txt");
  // The true clearance to the circle, recomputed from the CSV, in metres.
  const io::CsvTable csv = io::read_csv((dir_ / "expr/trajectory.csv").string());
  const int ix = csv.column("x"), iy = csv.column("y"), ih = csv.column("h");
  double closest = 1e300;
  for (const auto& row : csv.rows) {
    const double dx = row[static_cast<std::size_t>(ix)] - 10.0;
    const double dy = row[static_cast<std::size_t>(iy)] - 12.0;
    closest = std::min(closest, std::hypot(dx, dy) - 2.0);
    EXPECT_NEAR(row[static_cast<std::size_t>(ih)], dx * dx + dy * dy - 4.0,
                1e-10 * (1 + std::abs(dx * dx + dy * dy)));  // 12 digits in the CSV
  }
  EXPECT_GT(closest, 0.0);
  // Fig. 2's margin: the filter keeps the robot about eps = 1 m away.
  EXPECT_LT(closest, 2.5);
}

TEST_F(ExpressionBarrierCli, FilterCommandOutputsMatchTheCompiledCircle) {
  write_text(dir_ / "fig2_expression.yaml", kFig2Expression);
  const CliResult e =
      run_cli("filter fig2_expression.yaml --states '" + kStates + "' -o expr.csv", dir_);
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const CliResult c = run_cli("filter '" + kFig2 + "' --states '" + kStates +
                                  "' -o compiled.csv --set filter.lipschitz.mode=sampled",
                              dir_);
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(compare(dir_ / "compiled.csv", dir_ / "expr.csv", "--abs 1e-9 --rel 1e-9", dir_), 0)
      << read_text(dir_ / "cmp.txt");
}

TEST_F(ExpressionBarrierCli, MovingCircleWithTAgreesWithTheCompiledMovingObstacle) {
  // The example's obstacle (centre (10, -6) + (0, 1.5) t, radius 1.5)
  // written with t.
  std::string text = read_text(kMovingExample);
  const std::string obstacle =
      "obstacles:\n  - {center: [10.0, -6.0], radius: 1.5, velocity: [0.0, 1.5]}\n";
  const auto at = text.find(obstacle);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, obstacle.size(),
               "obstacles: []\nbarriers:\n"
               "  - {type: expression, h: \"(x - 10)^2 + (y - (-6 + 1.5*t))^2 - 1.5^2\"}\n");
  write_text(dir_ / "moving_expression.yaml", text);
  const CliResult e = run_cli("run moving_expression.yaml -o expr", dir_);
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const CliResult c = run_cli("run '" + kMovingExample + "' -o compiled", dir_);
  ASSERT_EQ(c.exit_code, 0) << c.err;
  drop_h_columns(dir_ / "expr/trajectory.csv", dir_ / "expr.csv");
  drop_h_columns(dir_ / "compiled/trajectory.csv", dir_ / "compiled.csv");
  EXPECT_EQ(compare(dir_ / "compiled.csv", dir_ / "expr.csv", "--abs 1e-9 --rel 1e-9", dir_), 0)
      << read_text(dir_ / "cmp.txt");
  // The same clearance, recomputed from each CSV and the obstacle's path.
  auto clearance = [](const std::filesystem::path& p) {
    const io::CsvTable csv = io::read_csv(p.string());
    const int it = csv.column("t"), ix = csv.column("x"), iy = csv.column("y");
    double closest = 1e300;
    for (const auto& row : csv.rows) {
      const double t = row[static_cast<std::size_t>(it)];
      closest = std::min(closest, std::hypot(row[static_cast<std::size_t>(ix)] - 10.0,
                                             row[static_cast<std::size_t>(iy)] - (-6.0 + 1.5 * t)) -
                                      1.5);
    }
    return closest;
  };
  const double ce = clearance(dir_ / "expr/trajectory.csv");
  EXPECT_GE(ce, 0.0);
  EXPECT_NEAR(ce, clearance(dir_ / "compiled/trajectory.csv"), 1e-9);
  EXPECT_NE(read_text(dir_ / "expr/summary.yaml").find("collided: false"), std::string::npos);
  // What evaluates states without a time refuses it at the h.
  const CliResult map = run_cli("bound-map moving_expression.yaml -o map", dir_);
  EXPECT_EQ(map.exit_code, 2);
  EXPECT_NE(map.err.find("moving_expression.yaml:13:27: barriers.0.h: the bound map"),
            std::string::npos)
      << map.err;
}

TEST_F(ExpressionBarrierCli, TheExampleRunsCollisionFreeAndItsHColumnIsTheEllipse) {
  const CliResult r = run_cli("run '" + kExpressionExample + "' -o out", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::CsvTable csv = io::read_csv((dir_ / "out/trajectory.csv").string());
  const int ix = csv.column("x"), iy = csv.column("y"), ih = csv.column("h");
  for (const auto& row : csv.rows) {
    const double qx = (row[static_cast<std::size_t>(ix)] - 10.0) / 3.0;
    const double qy = (row[static_cast<std::size_t>(iy)] - 12.5) / 1.5;
    EXPECT_GE(qx * qx + qy * qy - 1.0, 0.0);
    EXPECT_NEAR(row[static_cast<std::size_t>(ih)], qx * qx + qy * qy - 1.0, 1e-9);
  }
  const std::string summary = read_text(dir_ / "out/summary.yaml");
  EXPECT_NE(summary.find("collided: false"), std::string::npos) << summary;
  // Unfiltered, the same robot drives through it (the barrier does work).
  const CliResult none =
      run_cli("run '" + kExpressionExample + "' -o none --set filter.type=none", dir_);
  ASSERT_EQ(none.exit_code, 0) << none.err;
  EXPECT_NE(read_text(dir_ / "none/summary.yaml").find("collided: true"), std::string::npos);
  // A parameter overridden with --set moves the barrier.
  const CliResult wide = run_cli("validate '" + kExpressionExample +
                                     "' --set barriers.0.parameters.cy=12 "
                                     "--set barriers.0.parameters.b=0.5",
                                 dir_);
  EXPECT_EQ(wide.exit_code, 0) << wide.err;
}

TEST_F(ExpressionBarrierCli, RefusalsAreOneLineWithExitTwo) {
  write_text(dir_ / "fig2_expression.yaml", kFig2Expression);
  const struct {
    std::string args;
    std::string message;
  } cases[] = {
      // analytic Lipschitz constants exist for the compiled circle only
      {"validate fig2_expression.yaml --set filter.lipschitz.mode=analytic",
       "filter.lipschitz.mode: analytic Lipschitz constants are derived for circles "
       "only with unicycle, and this barrier is an expression (barriers.0)"},
      // `inflated` needs an exact shift, which an expression has no rule for
      {"validate fig2_expression.yaml --set filter.type=inflated",
       "filter.type: `inflated` has no inflation rule for the expression barrier "
       "(filter/inflated_barrier.hpp) (barriers.0)"},
      // no relative degree
      {"validate fig2_expression.yaml --set 'barriers.0.h=1 + 0*x'",
       "barriers.0: the input never reaches this barrier"},
      // the initial state at a kink (y = 10 - 10 = 0)
      {"validate fig2_expression.yaml --set 'barriers.0.h=abs(y - 10) + 1'",
       "barriers.0.h: abs is at its kink at the initial state"},
  };
  for (const auto& c : cases) {
    const CliResult r = run_cli(c.args, dir_);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  // sampled and manual constants are accepted
  EXPECT_EQ(run_cli("validate fig2_expression.yaml", dir_).exit_code, 0);
}

}  // namespace hocbf::testing
