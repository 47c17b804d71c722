// The compiled systems re-written as expression systems (issue 23, item 6 and
// its first test): each benchmark and paper scenario run once with the
// compiled system and once with its expression twin (the model: block of
// configs/examples/expression/<system>.yaml in place of the compiled one's,
// everything else the same), through the closed loop the CLI runs. The
// trajectories agree within the tolerances below, and every claim the
// compiled scenario makes (collides or not, min h, the gap bias) holds for
// the twin too. Then the examples of configs/examples/expression/ run with
// the claims their comments make: the cart-pole's and the quadrotor's angle
// bounds, the bicycle's stop (the moving obstacle's true clearance is checked
// from its CSV in tests/cli/test_cli_expression_system.cpp).
//
// Why the twins are not the same doubles: the expressions are the compiled
// structs' formulas, but
//  - the evaluation order differs where the compiled code folds constants or
//    reorders (the Dubins car's S(v) * cos(theta) is the same; the double
//    integrator's speed sqrt(vx^2 + vy^2 + eta^2) adds eta^2 computed at
//    run time; the acc's g = 1/mass is the same double);
//  - a system of fewer states than its capacity (the Dubins car and the acc,
//    3 states in capacity 4) has a padded state, which changes Eigen's
//    vectorised summation order in the chain and the MPC's products;
//  - the compiled systems' MPC skips the states their dynamics never read
//    (control/unread_states.hpp), the expression MPC differentiates them all,
//    and the compiled MPC cold-starts from the go-to-goal law, the expression
//    one from the input nearest zero;
// so the MPC's solutions differ at the level of its convergence tolerance,
// and that difference is carried along the closed loop. Measured on Fig. 2
// (the unicycle): states within ~5e-6, inputs within ~3e-5 over 240 steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../cli/cli_runner.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/filter/filter_types.hpp"
#include "hocbf/io/csv_table.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sim/scenario_loading.hpp"

namespace hocbf {
namespace {

const std::string kRoot = HOCBF_SOURCE_DIR;

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The model: block of an example (from "model:" to the next top-level key).
std::string model_block(const std::string& system) {
  std::istringstream in(file_text(kRoot + "/configs/examples/expression/" + system + ".yaml"));
  std::string line, block;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("model:", 0) == 0) {
      inside = true;
    } else if (inside && !line.empty() && line[0] != ' ' && line[0] != '#') {
      break;
    }
    if (inside) block += line + "\n";
  }
  return block;
}

// A compiled scenario's text with its one-line model: replaced by the
// expression twin's block.
std::string twin_text(const std::string& compiled_text, const std::string& system) {
  std::istringstream in(compiled_text);
  std::string line, out;
  bool replaced = false;
  while (std::getline(in, line)) {
    if (line.rfind("model:", 0) == 0) {
      out += model_block(system);
      replaced = true;
    } else {
      out += line + "\n";
    }
  }
  if (!replaced) out = model_block(system) + out;
  return out;
}

struct Twin {
  std::string name;    // for messages
  std::string file;    // the compiled scenario, under configs/
  std::string system;  // configs/examples/expression/<system>.yaml
  // --set on both runs (what makes them comparable: a controller the
  // expression system has, the Lipschitz constants it has).
  std::vector<std::string> both;
  // --set on the twin only: the compiled system's defaults that an
  // expression system does not share.
  std::vector<std::string> twin;
  // Text appended to the twin (keys the compiled file leaves to defaults).
  std::string twin_extra;
};

// The compiled unicycle's MPC weights (the Scenario's defaults for it).
const std::vector<std::string> kUnicycleWeights{
    "controller.weights.effort_a=0.05", "controller.weights.effort_omega=0.1",
    "controller.weights.rate_a=0.1", "controller.weights.rate_omega=0.5"};
// The acc's force box |F| <= 0.3 m g, its CLF-QP input weight 2 / m^2 and its
// MPC weights per N^2 (model/adaptive_cruise.hpp).
const std::string kAccBounds = "input_bounds: {F: [-4855.95, 4855.95]}\n";
const std::vector<std::string> kAccDefaults{"controller.clf_qp.input_weight=7.346189164370983e-07",
                                            "controller.weights.effort_F=1e-8",
                                            "controller.weights.rate_F=1e-8"};

std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

struct Pair {
  sim::RunResult compiled, expression;
};

Pair run_pair(const Twin& c, const std::vector<std::string>& sets = {}) {
  const std::string path = kRoot + "/configs/" + c.file;
  const std::string text = file_text(path);
  const std::vector<std::string> both = plus(c.both, sets);
  const config::Scenario compiled = sim::load_scenario(path, both).scenario;
  const config::Scenario twin =
      sim::load_scenario_text(twin_text(text, c.system) + c.twin_extra,
                              "twin_" + c.system + ".yaml", plus(both, c.twin))
          .scenario;
  EXPECT_EQ(std::string(twin.system_model().type()), "expression") << c.name;
  Pair p;
  p.compiled = sim::ClosedLoop(compiled).run();
  p.expression = sim::ClosedLoop(twin).run();
  return p;
}

struct Deviation {
  double state = 0.0, input = 0.0;  // the largest, relative to 1 + |value|
};

Deviation deviation(const Pair& p) {
  Deviation d;
  const auto& a = p.compiled.trajectory;
  const auto& b = p.expression.trajectory;
  EXPECT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    EXPECT_EQ(a[k].t, b[k].t);
    for (int i = 0; i < a[k].x.size(); ++i) {
      d.state = std::max(d.state, std::abs(a[k].x(i) - b[k].x(i)) / (1.0 + std::abs(a[k].x(i))));
    }
    for (int j = 0; j < a[k].u.size(); ++j) {
      d.input = std::max(d.input, std::abs(a[k].u(j) - b[k].u(j)) / (1.0 + std::abs(a[k].u(j))));
    }
  }
  return d;
}

// The summaries' claims agree: the same collision verdict and step counts,
// min h to the trajectories' tolerance.
void expect_same_claims(const Pair& p, const std::string& what, double tol) {
  const sim::RunSummary& a = p.compiled.summary;
  const sim::RunSummary& b = p.expression.summary;
  EXPECT_EQ(a.collided, b.collided) << what;
  EXPECT_EQ(a.steps, b.steps) << what;
  EXPECT_EQ(a.infeasible_steps, b.infeasible_steps) << what;
  EXPECT_EQ(a.filter_failed_steps, b.filter_failed_steps) << what;
  EXPECT_NEAR(a.min_h, b.min_h, tol * (1.0 + std::abs(a.min_h))) << what;
  EXPECT_NEAR(a.min_distance, b.min_distance, tol * (1.0 + std::abs(a.min_distance))) << what;
}

const Twin kFig1{"fig1", "paper/fig1_hocbf.yaml", "unicycle", {}, kUnicycleWeights, ""};
const Twin kFig2{"fig2",           "paper/fig2_homrcbf.yaml",
                 "unicycle",       {"filter.lipschitz.mode=sampled"},
                 kUnicycleWeights, ""};

}  // namespace

// The tolerances of every comparison below (relative to 1 + |value|, over
// the whole run). See the header for why they are not 0.
constexpr double kStateTol = 2e-5;
constexpr double kInputTol = 2e-4;

TEST(ExpressionTwins, PaperFig1HocbfCollidesWithTheExpressionUnicycle) {
  const Pair p = run_pair(kFig1);
  EXPECT_TRUE(p.expression.summary.collided);  // the paper's Fig. 1 claim
  EXPECT_LT(p.expression.summary.min_distance, 0.0);
  expect_same_claims(p, "fig1", kStateTol);
  const Deviation d = deviation(p);
  EXPECT_LT(d.state, kStateTol);
  EXPECT_LT(d.input, kInputTol);
  std::printf("fig1: states %.2g, inputs %.2g\n", d.state, d.input);
}

TEST(ExpressionTwins, PaperFig2HoMrCbfDoesNotCollideWithTheExpressionUnicycle) {
  const Pair p = run_pair(kFig2);
  EXPECT_FALSE(p.expression.summary.collided);  // the paper's Fig. 2 claim
  EXPECT_GT(p.expression.summary.min_distance, 0.0);
  EXPECT_EQ(p.expression.summary.infeasible_steps, 0);
  expect_same_claims(p, "fig2", kStateTol);
  const Deviation d = deviation(p);
  EXPECT_LT(d.state, kStateTol);
  EXPECT_LT(d.input, kInputTol);
  std::printf("fig2: states %.2g, inputs %.2g\n", d.state, d.input);
}

TEST(ExpressionTwins, TheExampleUnicycleIsTheFig2Twin) {
  // configs/examples/expression/unicycle.yaml is Fig. 2 with the expression
  // unicycle: its run is the twin's (the same text but for comments).
  const config::Scenario example =
      sim::load_scenario(kRoot + "/configs/examples/expression/unicycle.yaml", {}).scenario;
  const sim::RunResult a = sim::ClosedLoop(example).run();
  const Pair p = run_pair(kFig2);
  ASSERT_EQ(a.trajectory.size(), p.expression.trajectory.size());
  for (std::size_t k = 0; k < a.trajectory.size(); ++k) {
    ASSERT_EQ(a.trajectory[k].x, p.expression.trajectory[k].x) << "step " << k;
    ASSERT_EQ(a.trajectory[k].u, p.expression.trajectory[k].u) << "step " << k;
  }
}

// Every filter type of the registry (filter/filter_types.hpp) on Fig. 2 with
// the expression unicycle gives the compiled unicycle's run, within the same
// tolerances; the first-order types (cbf, mr-cbf) are refused on both, the
// circle having relative degree 2, with the same message.
TEST(ExpressionTwins, EveryFilterTypeGivesTheCompiledUnicyclesRun) {
  int compared = 0;
  for (const auto& type : filter::filter_types()) {
    const std::string name = type.name;
    std::vector<std::string> both{"filter.type=" + name};
    if (type.robust) both.push_back("filter.lipschitz.mode=sampled");
    const Twin twin{name, "paper/fig2_homrcbf.yaml", "unicycle", both, kUnicycleWeights, ""};
    if (type.first_order) {
      const std::string path = kRoot + "/configs/" + twin.file;
      const auto refusal = [](const auto& load) {
        try {
          load();
        } catch (const InputError& e) {
          return std::string(e.what());
        }
        return std::string("(accepted)");
      };
      const std::string compiled = refusal([&] { sim::load_scenario(path, both); });
      const std::string expression = refusal([&] {
        sim::load_scenario_text(twin_text(file_text(path), "unicycle"), "twin.yaml",
                                plus(both, kUnicycleWeights));
      });
      EXPECT_NE(compiled.find(type.instead), std::string::npos) << name << ": " << compiled;
      EXPECT_NE(expression.find(type.instead), std::string::npos) << name << ": " << expression;
      continue;
    }
    const Pair p = run_pair(twin);
    const Deviation d = deviation(p);
    std::printf("filter %s: states %.2g, inputs %.2g, collided %d\n", name.c_str(), d.state,
                d.input, p.expression.summary.collided ? 1 : 0);
    // issf amplifies: near the obstacle its input jumps between the box's
    // faces (u_a from -1.28 to 4.28 in one step at t = 1.25 s), where the
    // MPC's differences of 2e-5 grow to 1.4e-3 in the states and 2.8e-2 in
    // the inputs by t = 2.4 s (measured); the claims still agree.
    const bool amplifies = name == "issf";
    EXPECT_LT(d.state, amplifies ? 1e-2 : kStateTol) << name;
    EXPECT_LT(d.input, amplifies ? 1e-1 : kInputTol) << name;
    expect_same_claims(p, name, kStateTol);
    ++compared;
  }
  EXPECT_EQ(compared + 2, static_cast<int>(filter::filter_types().size()));
}

// Every benchmark scenario (configs/benchmarks/, the sweeps through their
// grids below) with its twin: the same trajectory within the tolerances and
// the same claims (tests/systems/test_benchmarks.cpp checks them on the
// compiled runs; here the twin's own are checked again).
TEST(ExpressionTwins, EveryBenchmarkScenarioReproducesTheCompiledRun) {
  const std::vector<std::string> dubins_mpc{"controller.type=mpc"};
  const struct {
    Twin twin;
    bool collides;  // the scenario's claim
    // The Dubins car's twin moves further (measured 3.6e-4): its 3 states sit
    // in a capacity of 4 and its MPC differentiates all of them, so the
    // MPC's solutions differ at its tolerance from the first step on.
    double state_tol = kStateTol;
  } cases[] = {
      {{"unicycle",
        "benchmarks/unicycle.yaml",
        "unicycle",
        {"filter.lipschitz.mode=sampled"},
        kUnicycleWeights,
        ""},
       false},
      {{"double_integrator", "benchmarks/double_integrator.yaml", "double_integrator", {}, {}, ""},
       false},
      {{"double_integrator_bias",
        "benchmarks/double_integrator_bias.yaml",
        "double_integrator",
        {"filter.lipschitz.mode=sampled"},
        {},
        ""},
       false},
      {{"double_integrator_bias hocbf",
        "benchmarks/double_integrator_bias.yaml",
        "double_integrator",
        {"filter.type=hocbf"},
        {},
        ""},
       true},
      // The go-to-goal law is the compiled systems' only: both run the MPC.
      {{"dubins_car", "benchmarks/dubins_car.yaml", "dubins_car", dubins_mpc, {}, ""}, false, 1e-3},
      {{"dubins_car_bias", "benchmarks/dubins_car_bias.yaml", "dubins_car", dubins_mpc, {}, ""},
       false},
      {{"dubins_car_bias hocbf",
        "benchmarks/dubins_car_bias.yaml",
        "dubins_car",
        plus(dubins_mpc, {"filter.type=hocbf"}),
        {},
        ""},
       true},
      {{"acc", "benchmarks/acc.yaml", "acc", {}, kAccDefaults, kAccBounds}, false},
      // The compiled MR-CBF's analytic constants (L[Lf h] = 0, L[alpha o h] = p,
      // L[Lg h] = 0) against the same numbers written by hand for the twin.
      {{"acc_gap_bias",
        "benchmarks/acc_gap_bias.yaml",
        "acc",
        {},
        plus(kAccDefaults, {"filter.lipschitz={mode: manual, l_sum: 5, l_g: 0}"}),
        kAccBounds},
       false},
      {{"acc_gap_bias cbf",
        "benchmarks/acc_gap_bias.yaml",
        "acc",
        {"filter.type=cbf"},
        kAccDefaults,
        kAccBounds},
       true},
  };
  for (const auto& c : cases) {
    const Pair p = run_pair(c.twin);
    const Deviation d = deviation(p);
    std::printf("%s: states %.2g, inputs %.2g\n", c.twin.name.c_str(), d.state, d.input);
    EXPECT_LT(d.state, c.state_tol) << c.twin.name;
    EXPECT_LT(d.input, kInputTol) << c.twin.name;
    expect_same_claims(p, c.twin.name, c.state_tol);
    EXPECT_EQ(p.expression.summary.collided, c.collides) << c.twin.name;
    if (!c.collides) {
      EXPECT_GE(p.expression.summary.min_h, 0.0) << c.twin.name;
    }
  }
}

// ---------------------------------------------------------------------------
// The examples' own claims.
namespace {

config::Scenario example(const std::string& name, const std::vector<std::string>& sets = {}) {
  return sim::load_scenario(kRoot + "/configs/examples/expression/" + name + ".yaml", sets)
      .scenario;
}

}  // namespace

class ExpressionExamples : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::fresh_dir(std::string("xex-") +
                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(ExpressionExamples, CartPoleKeepsThePoleWithinItsBound) {
  const double theta_max = 0.3;
  const sim::RunResult r = sim::ClosedLoop(example("cart_pole")).run();
  EXPECT_FALSE(r.summary.collided);
  EXPECT_GE(r.summary.min_h, 0.0);
  EXPECT_EQ(r.summary.infeasible_steps, 0);
  double largest = 0.0;
  for (const auto& row : r.trajectory) largest = std::max(largest, std::abs(row.x(2)));
  EXPECT_LE(largest, theta_max);
  // The CLF-QP does push the cart to its speed.
  EXPECT_GT(r.summary.final_state(1), 1.0);
  // Without the filter the pole falls past the bound.
  const sim::RunSummary none =
      sim::ClosedLoop(example("cart_pole", {"filter.type=none"})).run().summary;
  EXPECT_TRUE(none.collided);
}

TEST_F(ExpressionExamples, QuadrotorPitchBoundHoldsUnderTheAttitudeBias) {
  // The example's comment: the HO-MR-CBF keeps the true pitch within
  // theta_max under the 0.1 rad bias, and in this flight the plain HOCBF does
  // too, with min_h about 0.11 rad (the pitch never comes within the bias of
  // its limit).
  const double theta_max = 0.35;
  const auto largest_pitch = [](const sim::RunResult& r) {
    double largest = 0.0;
    for (const auto& row : r.trajectory) largest = std::max(largest, std::abs(row.x(2)));
    return largest;
  };
  const sim::RunResult robust = sim::ClosedLoop(example("planar_quadrotor")).run();
  EXPECT_FALSE(robust.summary.collided);
  EXPECT_GE(robust.summary.min_h, 0.0);
  EXPECT_EQ(robust.summary.infeasible_steps, 0);
  EXPECT_LE(largest_pitch(robust), theta_max);
  const sim::RunResult plain =
      sim::ClosedLoop(example("planar_quadrotor", {"filter.type=hocbf"})).run();
  EXPECT_FALSE(plain.summary.collided);
  EXPECT_NEAR(plain.summary.min_h, 0.11, 0.01);
  EXPECT_LE(largest_pitch(plain), theta_max);
  std::printf("quadrotor: largest pitch %.4f (ho-mr-cbf), %.4f (hocbf), min_h %.4f (hocbf)\n",
              largest_pitch(robust), largest_pitch(plain), plain.summary.min_h);
}

TEST_F(ExpressionExamples, BicycleStopsSafelyInFrontOfTheObstacle) {
  // The example's comment: the steering rate enters the circle's chain one
  // derivative too late, so the filter acts through the brake only and stops
  // the car in front of the obstacle, safe (min_h about 7e-5 m^2) but short
  // of the goal; unfiltered, the MPC drives into it.
  const sim::RunResult bicycle = sim::ClosedLoop(example("bicycle")).run();
  EXPECT_FALSE(bicycle.summary.collided);
  EXPECT_GE(bicycle.summary.min_h, 0.0);
  EXPECT_LT(bicycle.summary.min_h, 1e-3);
  EXPECT_LT(bicycle.summary.final_state(0), 10.0);  // in front of the circle (centre x = 10)
  EXPECT_LT(std::abs(bicycle.summary.final_state(3)), 1e-2);  // stopped
  const sim::RunSummary none =
      sim::ClosedLoop(example("bicycle", {"filter.type=none"})).run().summary;
  EXPECT_TRUE(none.collided);
  std::printf("bicycle: min_h %.3g, final x %.3f, final v %.3g\n", bicycle.summary.min_h,
              bicycle.summary.final_state(0), bicycle.summary.final_state(3));
}

}  // namespace hocbf
