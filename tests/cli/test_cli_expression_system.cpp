// Expression systems (model: {type: expression, ...}, issue 23, item 1) end
// to end through hocbf-sim: the paper's robot written as expressions
// reproduces the compiled unicycle's Fig. 2 run within the MPC's tolerance,
// and a non-finite f is refused at the initial state (exit 2, at its key) or
// reported during a run naming the expression, the time and the state (exit 1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "hocbf/io/csv_table.hpp"

namespace hocbf::testing {
namespace {

const std::string kSource = HOCBF_SOURCE_DIR;
const std::string kExpressionUnicycle = kSource + "/configs/examples/expression/unicycle.yaml";

// A two-state system whose f reaches the square root of a negative number at t = 1:
// x' = sqrt(1 - y), y' = 1.
const char* kSqrtSystem = R"yaml(model:
  type: expression
  states: [x, y]
  inputs: [u]
  f: ["sqrt(1 - y)", "1"]
  g: [[1], [0]]
initial_state: {x: 0, y: 0}
input_bounds: {u: [-1, 1]}
simulation: {duration: 2, control_period: 0.05}
controller: {type: mpc}
filter: {type: none}
)yaml";

TEST(CliExpressionSystem, TheUnicycleAsExpressionsReproducesTheCompiledFig2Run) {
  const auto dir = fresh_dir("cli-expression-system-fig2");
  ASSERT_EQ(run_cli("run '" + kFig2 + "' -o compiled -q --set filter.lipschitz.mode=sampled", dir)
                .exit_code,
            0);
  const CliResult r = run_cli("run '" + kExpressionUnicycle + "' -o expression -q", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Not bit for bit: the compiled unicycle's MPC skips the states its dynamics
  // and cost do not read (control/unread_states.hpp), which changes the order of
  // the arithmetic, and the MPC converges to its own tolerance. Measured: states
  // within 5e-6, inputs within 3e-5, h within 4e-5 (m^2); checked at 1e-4 and
  // 2e-4 for h, and never closer than 1e-7 (the two differ at all).
  EXPECT_EQ(compare(dir / "compiled/trajectory.csv", dir / "expression/trajectory.csv",
                    "--abs 1e-4 --rel 0 --column h:2e-4:0 --column h_hat:2e-4:0", dir),
            0)
      << read_text(dir / "cmp.txt");
  EXPECT_EQ(compare(dir / "compiled/trajectory.csv", dir / "expression/trajectory.csv",
                    "--abs 1e-9 --rel 0", dir),
            1)
      << "bit for bit: the test would not see a difference in the arithmetic";
  // The paper's claim holds with the expression unicycle: no collision.
  EXPECT_NE(read_text(dir / "expression/summary.yaml").find("collided: false"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(CliExpressionSystem, AnFNotFiniteAtTheInitialStateIsRefusedAtItsKey) {
  const auto dir = fresh_dir("cli-expression-system-initial");
  std::string text = kSqrtSystem;
  text.replace(text.find("initial_state: {x: 0, y: 0}"), 27, "initial_state: {x: 0, y: 2}");
  write_text(dir / "s.yaml", text);
  const CliResult r = run_cli("run s.yaml -o out", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err,
            "s.yaml:5:7: model.f.0: 'sqrt(1 - y)' is NaN at the initial state (an expression "
            "finite at initial_state)\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  std::filesystem::remove_all(dir);
}

TEST(CliExpressionSystem, ANonFiniteFDuringARunNamesTheExpressionTheTimeAndTheState) {
  const auto dir = fresh_dir("cli-expression-system-run");
  write_text(dir / "s.yaml", kSqrtSystem);
  const CliResult r = run_cli("run s.yaml -o out", dir);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("hocbf-sim: failure: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("non-finite state derivative at t = 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("state (x = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("y = 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("model.f.0 'sqrt(1 - y)' is NaN"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  std::filesystem::remove_all(dir);
}

// Names and terms f and g may not hold: each one line at its key, the column
// at the name inside the text.
TEST(CliExpressionSystem, ATimeOrAnInputInFAndAStateNamedTAreRefusedWhereTheyAre) {
  const auto dir = fresh_dir("cli-expression-system-names");
  const auto refused = [&](const std::string& from, const std::string& to) {
    std::string text = kSqrtSystem;
    text.replace(text.find(from), from.size(), to);
    write_text(dir / "s.yaml", text);
    const CliResult r = run_cli("validate s.yaml", dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    return r.err;
  };
  EXPECT_EQ(refused("\"1\"]", "\"1 + u\"]"),
            "s.yaml:5:27: model.f.1: f and g cannot use the inputs (x' = f(x) + g(x) u: an "
            "input's coefficient goes in g) (an expression of the states and parameters)\n");
  EXPECT_EQ(refused("\"1\"]", "\"1 + t\"]"),
            "s.yaml:5:27: model.f.1: the dynamics cannot depend on the time t (a barrier can) (an "
            "expression of the states and parameters)\n");
  // (before the fix: "model.time.0: time: 't' is already declared")
  EXPECT_EQ(refused("states: [x, y]", "states: [x, t]"),
            "s.yaml:3:15: model.states.1: 't' clashes with the time t (usable in a barrier's h) "
            "(a name distinct from the others, t, pi and the functions)\n");
  EXPECT_EQ(refused("states: [x, y]", "states: [x, sin]"),
            "s.yaml:3:15: model.states.1: states[1]: 'sin' clashes with the function sin() (a "
            "name distinct from the others, t, pi and the functions)\n");
  std::filesystem::remove_all(dir);
}

// Every example runs to its end with no collision (the comment of each says
// what it shows).
TEST(CliExpressionSystem, EveryExampleRunsWithoutCollision) {
  const auto dir = fresh_dir("cli-expression-system-examples");
  int count = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(kSource + "/configs/examples/expression")) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    const std::string name = entry.path().stem().string();
    const CliResult r = run_cli("run '" + entry.path().string() + "' -o " + name + " -q", dir);
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    EXPECT_NE(read_text(dir / name / "summary.yaml").find("collided: false"), std::string::npos)
        << name;
  }
  EXPECT_EQ(count, 8);
  std::filesystem::remove_all(dir);
}

// The examples' filters matter: without them, the pole falls and the point
// mass hits the moving obstacle.
TEST(CliExpressionSystem, WithoutTheFilterTheCartPoleAndTheMovingObstacleExamplesCollide) {
  const auto dir = fresh_dir("cli-expression-system-unfiltered");
  for (const std::string name : {"cart_pole", "moving_obstacle"}) {
    const CliResult r = run_cli("run '" + kSource + "/configs/examples/expression/" + name +
                                    ".yaml' -o " + name + " -q --set filter.type=none",
                                dir);
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    EXPECT_NE(read_text(dir / name / "summary.yaml").find("collided: true"), std::string::npos)
        << name;
  }
  std::filesystem::remove_all(dir);
}

// The moving-obstacle example's true clearance, recomputed from
// trajectory.csv and the obstacle's path c(t) = (10, -6) + (0, 1.5) t (the
// numbers of the file), never negative with HOCBF and no error; and it does
// come close (the obstacle crosses the path), so the check has something to see.
TEST(CliExpressionSystem, TheMovingObstacleExampleKeepsItsTrueClearanceFromTheCsv) {
  const auto dir = fresh_dir("cli-expression-system-moving");
  const CliResult r = run_cli(
      "run '" + kSource + "/configs/examples/expression/moving_obstacle.yaml' -o out -q", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::CsvTable csv = io::read_csv((dir / "out/trajectory.csv").string());
  const int t = csv.column("t"), x = csv.column("x"), y = csv.column("y");
  ASSERT_GE(t, 0);
  ASSERT_GE(x, 0);
  ASSERT_GE(y, 0);
  double closest = 1e300;
  for (const auto& row : csv.rows) {
    const double dx = row[static_cast<std::size_t>(x)] - 10.0;
    const double dy =
        row[static_cast<std::size_t>(y)] - (-6.0 + 1.5 * row[static_cast<std::size_t>(t)]);
    closest = std::min(closest, std::sqrt(dx * dx + dy * dy) - 1.5);
  }
  EXPECT_GE(closest, 0.0);
  EXPECT_LT(closest, 0.5) << "the obstacle never came near: the example checks nothing";
  std::filesystem::remove_all(dir);
}

// bound-map and filter take an expression system as a compiled one: the
// expression unicycle's map and filtered inputs are the compiled unicycle's
// (the same sampled constants) to 1e-9. The held speed is given: the compiled
// unicycle's map holds v = 10 (the paper's Fig. 4), an expression system's
// holds its default initial state (0).
TEST(CliExpressionSystem, BoundMapAndFilterGiveTheCompiledUnicyclesNumbers) {
  const auto dir = fresh_dir("cli-expression-system-map");
  const std::string grid =
      " -q --set 'bound_map.x=[0, 20, 11]' --set 'bound_map.y=[2, 22, 11]' --set bound_map.v=10 "
      "--set bound_map.theta=0";
  ASSERT_EQ(run_cli("bound-map '" + kFig2 + "' -o compiled" + grid +
                        " --set filter.lipschitz.mode=sampled",
                    dir)
                .exit_code,
            0);
  const CliResult map =
      run_cli("bound-map '" + kExpressionUnicycle + "' -o expression" + grid, dir);
  ASSERT_EQ(map.exit_code, 0) << map.err;
  EXPECT_EQ(compare(dir / "compiled/bound_map.csv", dir / "expression/bound_map.csv",
                    "--abs 1e-9 --rel 1e-9", dir),
            0)
      << read_text(dir / "cmp.txt");
  const std::string states = kSource + "/tests/regression/fixtures/filter_states.csv";
  ASSERT_EQ(run_cli("filter '" + kFig2 + "' --states '" + states +
                        "' -o compiled.csv --set filter.lipschitz.mode=sampled",
                    dir)
                .exit_code,
            0);
  const CliResult f = run_cli(
      "filter '" + kExpressionUnicycle + "' --states '" + states + "' -o expression.csv", dir);
  ASSERT_EQ(f.exit_code, 0) << f.err;
  EXPECT_EQ(compare(dir / "compiled.csv", dir / "expression.csv", "--abs 1e-9 --rel 1e-9", dir), 0)
      << read_text(dir / "cmp.txt");
  std::filesystem::remove_all(dir);
}

// The twins of the compiled benchmark systems reproduce their runs. Measured:
// double integrator 2e-4 (h), acc the same doubles, Dubins car 4e-3 (h) with
// the MPC on both (the compiled car's go-to-goal law has no expression twin).
TEST(CliExpressionSystem, TheTwinsOfTheCompiledBenchmarksReproduceTheirRuns) {
  const auto dir = fresh_dir("cli-expression-system-twins");
  struct Twin {
    std::string name, compiled, sets, tolerance;
  };
  const std::vector<Twin> twins = {
      {"double_integrator", "double_integrator.yaml", "--set filter.lipschitz.mode=sampled",
       "--abs 1e-3 --rel 0"},
      {"acc", "acc.yaml", "", "--abs 1e-9 --rel 1e-12"},
      {"dubins_car", "dubins_car.yaml", "--set controller.type=mpc", "--abs 1e-2 --rel 0"},
  };
  for (const Twin& t : twins) {
    ASSERT_EQ(run_cli("run '" + kSource + "/configs/benchmarks/" + t.compiled + "' -o " + t.name +
                          "_compiled -q " + t.sets,
                      dir)
                  .exit_code,
              0)
        << t.name;
    const CliResult r = run_cli("run '" + kSource + "/configs/examples/expression/" + t.name +
                                    ".yaml' -o " + t.name + " -q",
                                dir);
    ASSERT_EQ(r.exit_code, 0) << t.name << ": " << r.err;
    EXPECT_EQ(compare(dir / (t.name + "_compiled") / "trajectory.csv",
                      dir / t.name / "trajectory.csv", t.tolerance, dir),
              0)
        << t.name << ": " << read_text(dir / "cmp.txt");
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hocbf::testing
