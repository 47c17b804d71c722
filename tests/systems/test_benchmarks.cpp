// The benchmark scenarios of configs/benchmarks/ (docs/benchmarks.md): what
// each is meant to show, checked on real runs, and the filters' conditions
// checked against the closed forms of the literature they reproduce.
//   acc:               Ames et al. (CDC 2014) / the CBF-CLF-Helper ACC demo: the
//                      CBF keeps h >= 0, the follower settles at the lead's speed
//                      and the headway T v0 (against the closed-form solution of
//                      the motion on h = 0); without a filter h < 0; under a gap
//                      bias the CBF violates h >= 0 and the MR-CBF with eps >= bias
//                      does not; the MR-CBF condition is Dean et al.'s / Cosner et
//                      al.'s closed form with L[Lf h] = 0, L[alpha o h] = p, L[Lg h] = 0
//   double integrator, Dubins car: the (HO-)MR-CBF runs stay safe, the plain
//                      HOCBF under the bias collides; the Dubins car's psi_1 is the
//                      CBF-CLF-Helper demo's CBF
//   every scenario:    runs through `run`, `sweep` and `bound-map` on the command
//                      line, with the map over the two state components it names
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "../cli/cli_runner.hpp"
#include "hocbf/analysis/bound_map.hpp"
#include "hocbf/filter/filter_problem.hpp"
#include "hocbf/filter/safety_filter.hpp"
#include "hocbf/io/csv_table.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sim/scenario_loading.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace hocbf {
namespace {

namespace fs = std::filesystem;
using testing::fresh_dir;
using testing::run_cli;

std::string bench(const std::string& name) {
  return std::string(HOCBF_SOURCE_DIR) + "/configs/benchmarks/" + name;
}

config::Scenario load(const std::string& file, const std::vector<std::string>& sets = {}) {
  return sim::load_scenario(bench(file), sets).scenario;
}

sim::RunResult run(const std::string& file, const std::vector<std::string>& sets = {}) {
  const config::Scenario scenario = load(file, sets);
  sim::ClosedLoop loop(scenario);
  return loop.run();
}

std::string describe(const std::string& file, const std::vector<std::string>& sets) {
  std::string s = file;
  for (const auto& x : sets) s += " --set " + x;
  return s;
}

// ---------------------------------------------------------------------------
// Adaptive cruise control: the model's and the barrier's numbers (acc.yaml).
constexpr double kMass = 1650.0, kG = 9.81, kF0 = 0.1, kF1 = 5.0, kF2 = 0.25;
constexpr double kV0 = 14.0;  // lead speed, m/s
constexpr double kT = 1.8;    // time headway, s
constexpr double kCd = 0.3;
constexpr double kRate = 5.0;  // the CBF's linear class-K penalty p

// The headway barrier and its Lie derivatives by hand:
//   h = z - T v - (v0 - v)^2 / (2 cd g),  dh/dv = -T + (v0 - v) / (cd g),  dh/dz = 1,
//   Lf h = dh/dv (-Fr(v) / m) + (v0 - v),  Lg h = dh/dv / m.
struct AccHand {
  double h, lf_h, lg_h;
};
AccHand acc_by_hand(double v, double z) {
  const double fr = kF0 + kF1 * v + kF2 * v * v;
  const double dh_dv = -kT + (kV0 - v) / (kCd * kG);
  return {z - kT * v - (kV0 - v) * (kV0 - v) / (2.0 * kCd * kG), dh_dv * (-fr / kMass) + (kV0 - v),
          dh_dv / kMass};
}

TEST(AccBenchmark, CbfKeepsTheHeadwayBarrierNonNegativeOverTheWholeRun) {
  const sim::RunSummary s = run("acc.yaml").summary;
  EXPECT_EQ(s.steps, 1000);
  EXPECT_GE(s.min_h, 0.0);  // continuous time (CVODE's segment minima and roots)
  EXPECT_FALSE(s.collided);
  EXPECT_EQ(s.infeasible_steps, 0);
  EXPECT_EQ(s.filter_failed_steps, 0);
  // The barrier does bind: the follower closes in on the lead car until h ~ 0.
  EXPECT_LT(s.min_h, 1e-3);
}

TEST(AccBenchmark, FollowerSettlesAtTheLeadSpeedAndTheHeadwayGap) {
  // Once the CBF binds (t ~ 5.5 s) it holds h' = -p h with h ~ 0, so the
  // motion follows h = 0: z = T v + (v0 - v)^2 / (2 cd g), and with z' = v0 - v
  // that gives, for e = v - v0 > 0, e' = -e / (T + e / (cd g)): solved,
  //   T ln(e(t) / e(t1)) + (e(t) - e(t1)) / (cd g) = -(t - t1).
  // From the simulated state at t1 = 7 s (h ~ 1e-3 there) this predicts the
  // speed error at 20 s; the follower has settled at the lead speed when its
  // final error is that prediction (within 3 %, what h ~ 1e-3 rather than 0 and
  // the 0.02 s hold allow) and so below 0.02 m/s (the prediction is 0.0145:
  // 20 s is 8 headway time constants after the barrier binds, not infinity).
  const sim::RunResult r = run("acc.yaml");
  const sim::RunSummary& s = r.summary;
  const int k1 = 350;  // t = 7 s
  ASSERT_NEAR(r.trajectory[k1].t, 7.0, 1e-9);
  ASSERT_LT(r.trajectory[k1].h, 1e-2);  // the barrier binds from here on
  const double e1 = r.trajectory[k1].x(1) - kV0;
  ASSERT_GT(e1, 0.0);
  const double t_end = 20.0;
  // Bisection on the monotone residual (e in (0, e1]).
  double lo = 1e-12, hi = e1;
  for (int i = 0; i < 200; ++i) {
    const double e = 0.5 * (lo + hi);
    const double residual = kT * std::log(e / e1) + (e - e1) / (kCd * kG) + (t_end - 7.0);
    (residual > 0.0 ? hi : lo) = e;
  }
  const double e_predicted = 0.5 * (lo + hi);
  const double v_end = s.final_state(1), z_end = s.final_state(2);
  EXPECT_NEAR(v_end - kV0, e_predicted, 0.03 * e_predicted);
  EXPECT_GT(v_end, kV0);  // approached from above, never undershooting
  EXPECT_LT(std::abs(v_end - kV0), 0.02);
  // The gap: z = T v + (v0 - v)^2 / (2 cd g) + h, so |z - T v0| is at most
  // T 0.02 + 0.02^2 / (2 cd g) + h_end: 0.036 m + h_end.
  const double h_end = acc_by_hand(v_end, z_end).h;
  EXPECT_GE(h_end, 0.0);
  EXPECT_LT(h_end, 1e-3);
  EXPECT_LT(std::abs(z_end - kT * kV0), 0.036 + h_end);
  // Throughout the run the speed never drops below the lead's (no braking
  // harder than the barrier needs) and never exceeds the desired 24 m/s.
  for (const auto& row : r.trajectory) {
    EXPECT_GT(row.x(1), kV0) << "t = " << row.t;
    EXPECT_LT(row.x(1), 24.0) << "t = " << row.t;
  }
}

TEST(AccBenchmark, WithoutAFilterTheFollowerViolatesTheHeadway) {
  const sim::RunSummary s = run("acc.yaml", {"filter.type=none"}).summary;
  EXPECT_LT(s.min_h, 0.0);
  EXPECT_TRUE(s.collided);
  // The CLF-QP alone chases 24 m/s: far past the lead car (z < 0 at the end).
  EXPECT_LT(s.final_state(2), 0.0);
}

TEST(AccGapBias, PlainCbfViolatesTheHeadwayAndMrCbfWithEpsAtLeastTheBiasDoesNot) {
  const double bias = 5.0;  // acc_gap_bias.yaml: the radar reads the gap 5 m long
  {
    // The CBF keeps the estimate's h at ~0, so the true h ends at about -bias.
    const sim::RunSummary s = run("acc_gap_bias.yaml", {"filter.type=cbf"}).summary;
    EXPECT_LT(s.min_h, 0.0);
    EXPECT_TRUE(s.collided);
    EXPECT_NEAR(s.min_h, -bias, 0.01);
    EXPECT_GE(s.min_h_hat, 0.0);
  }
  for (const char* eps : {"5", "6", "8"}) {
    const std::vector<std::string> sets{std::string("filter.epsilon=") + eps};
    const sim::RunSummary s = run("acc_gap_bias.yaml", sets).summary;
    EXPECT_GE(s.min_h, 0.0) << describe("acc_gap_bias.yaml", sets);
    EXPECT_FALSE(s.collided) << describe("acc_gap_bias.yaml", sets);
    EXPECT_EQ(s.infeasible_steps, 0) << describe("acc_gap_bias.yaml", sets);
    // The margin it keeps is eps - bias.
    EXPECT_NEAR(s.min_h, std::stod(eps) - bias, 0.01) << describe("acc_gap_bias.yaml", sets);
  }
  {
    // eps below the bias: not covered, and it shows (h ends at eps - bias).
    const sim::RunSummary s = run("acc_gap_bias.yaml", {"filter.epsilon=4"}).summary;
    EXPECT_LT(s.min_h, 0.0);
    EXPECT_NEAR(s.min_h, 4.0 - bias, 0.01);
  }
}

TEST(AccGapBias, MrCbfConditionIsTheClosedFormForRelativeDegreeOne) {
  // Dean et al. / Cosner et al., relative degree 1, error bound eps on z:
  //   Lf h + Lg h u + alpha(h) - eps (L[Lf h] + L[alpha o h]) - eps L[Lg h] |u| >= 0,
  // with L[Lf h] = 0, L[alpha o h] = p, L[Lg h] = 0 for this barrier. The filter
  // problem's F, G, l_sum, l_g at random states against Lf h and Lg h by hand.
  const config::Scenario scenario = load("acc_gap_bias.yaml");
  const auto problem = systems::make_filter_problem(scenario);
  ASSERT_EQ(problem->barrier_count(), 1);
  ASSERT_EQ(problem->relative_degree(0), 1);
  ASSERT_TRUE(problem->robust());
  const double eps = problem->filter_epsilon();
  ASSERT_EQ(eps, 5.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> p(-50.0, 400.0), v(0.0, 35.0), z(-10.0, 150.0);
  for (int trial = 0; trial < 200; ++trial) {
    StateVector x(3);
    x << p(rng), v(rng), z(rng);
    const AccHand hand = acc_by_hand(x(1), x(2));
    const filter::BarrierTerms t = problem->terms(0, x, eps);
    const double scale = 1.0 + std::abs(hand.lf_h) + kRate * std::abs(hand.h);
    EXPECT_NEAR(t.psi[0], hand.h, 1e-12 * (1 + std::abs(hand.h))) << "trial " << trial;
    EXPECT_NEAR(t.lf_m_h, hand.lf_h, 1e-12 * scale) << "trial " << trial;
    EXPECT_NEAR(t.alpha_m_psi, kRate * hand.h, 1e-12 * scale) << "trial " << trial;
    EXPECT_NEAR(t.F, hand.lf_h + kRate * hand.h, 1e-12 * scale) << "trial " << trial;
    ASSERT_EQ(t.lg_lf_m1_h.size(), 1);
    EXPECT_NEAR(t.lg_lf_m1_h(0), hand.lg_h, 1e-15) << "trial " << trial;
    EXPECT_DOUBLE_EQ(t.l_sum, 0.0 + kRate);  // L[Lf h] + L[alpha o h]
    EXPECT_EQ(t.l_g, 0.0);                   // L[Lg h]
  }
}

TEST(AccGapBias, MrCbfFilteredForceIsTheClosedFormProjection) {
  // One input and L[Lg h] = 0: the margin F + G u - eps p is affine in u, so
  // the filter's answer is u_perf clipped to {margin >= 0} and to the box. For
  // v > v0 - T cd g (8.7 m/s) G < 0, and the set is u <= (F - eps p) / (-G).
  const config::Scenario scenario = load("acc_gap_bias.yaml");
  const auto safety = systems::make_safety_filter(scenario);
  const double lo = scenario.input_bounds.lo(0), hi = scenario.input_bounds.hi(0);
  ASSERT_NEAR(hi, 0.3 * kMass * kG, 1e-9);
  const double eps = 5.0;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> v(10.0, 30.0), slack(-200.0, 200.0), unit(0.0, 1.0);
  int interior = 0;
  for (int trial = 0; trial < 300; ++trial) {
    // A gap that puts the force bound at a random point of the box (or near it).
    const double vi = v(rng);
    const double target_u = lo + (hi - lo) * unit(rng);
    const AccHand at_zero_gap = acc_by_hand(vi, 0.0);
    // F - eps p + G target_u = 0 with F = Lf h + p (h0 + z): solve for z.
    const double z =
        -(at_zero_gap.lf_h + kRate * (at_zero_gap.h - eps) + at_zero_gap.lg_h * target_u) / kRate;
    StateVector x(3);
    x << 0.0, vi, z;
    const AccHand hand = acc_by_hand(vi, z);
    ASSERT_LT(hand.lg_h, 0.0);
    const double bound = (hand.lf_h + kRate * (hand.h - eps)) / (-hand.lg_h);
    InputVector u_perf(1);
    u_perf << target_u + slack(rng);
    const filter::FilterResult& r = safety->filter(x, u_perf);
    const double expected = std::clamp(std::min(u_perf(0), bound), lo, hi);
    ASSERT_EQ(r.status, filter::FilterStatus::kSolved) << "trial " << trial;
    EXPECT_NEAR(r.u(0), expected, 1e-6 * (1.0 + std::abs(expected))) << "trial " << trial;
    if (u_perf(0) > bound && bound > lo && bound < hi) ++interior;
  }
  EXPECT_GT(interior, 50);  // the bound did bind inside the box in many trials
}

// ---------------------------------------------------------------------------
// The planar benchmarks.

void expect_safe(const std::string& file, const std::vector<std::string>& sets, double eps) {
  const sim::RunSummary s = run(file, sets).summary;
  EXPECT_FALSE(s.collided) << describe(file, sets);
  EXPECT_GT(s.min_distance, 0.0) << describe(file, sets);
  EXPECT_EQ(s.infeasible_steps, 0) << describe(file, sets);
  EXPECT_EQ(s.filter_failed_steps, 0) << describe(file, sets);
  // The robust filters keep the whole error set (the eps-disk around the
  // estimate) outside too.
  EXPECT_GE(s.min_distance_hat, eps) << describe(file, sets);
}

// A collision of the true state; with a filter the estimate stayed outside
// (the filter did its job on what it saw: the error is what hurt).
void expect_collides(const std::string& file, const std::vector<std::string>& sets,
                     bool filtered = true) {
  const sim::RunSummary s = run(file, sets).summary;
  EXPECT_TRUE(s.collided) << describe(file, sets);
  EXPECT_LT(s.min_distance, 0.0) << describe(file, sets);
  if (filtered) {
    EXPECT_GT(s.min_distance_hat, 0.0) << describe(file, sets);
  }
}

TEST(DoubleIntegratorBenchmark, HocbfStaysSafeWithoutError) {
  expect_safe("double_integrator.yaml", {}, 0.0);
  const sim::RunSummary s = run("double_integrator.yaml").summary;
  EXPECT_TRUE(s.reached_goal);
  // Without a filter the MPC (which knows nothing of the obstacle) drives in.
  expect_collides("double_integrator.yaml", {"filter.type=none"}, false);
}

TEST(DoubleIntegratorBenchmark, HoMrCbfStaysSafeUnderTheBiasAndThePlainHocbfCollides) {
  expect_safe("double_integrator_bias.yaml", {}, 1.0);
  expect_collides("double_integrator_bias.yaml", {"filter.type=hocbf"});
}

TEST(DubinsCarBenchmark, HocbfStaysSafeWithoutError) {
  expect_safe("dubins_car.yaml", {}, 0.0);
  const sim::RunSummary s = run("dubins_car.yaml").summary;
  EXPECT_TRUE(s.reached_goal);
  expect_collides("dubins_car.yaml", {"filter.type=none"}, false);
}

TEST(DubinsCarBenchmark, HoMrCbfStaysSafeUnderTheBiasAndThePlainHocbfCollides) {
  expect_safe("dubins_car_bias.yaml", {}, 0.3);
  expect_collides("dubins_car_bias.yaml", {"filter.type=hocbf"});
  // The bias on the obstacle's side of the car (the file's first version)
  // only makes the plain HOCBF more careful: no collision.
  const sim::RunSummary s =
      run("dubins_car_bias.yaml", {"filter.type=hocbf", "sensing.error.bias={x: 0, y: 0.5}"})
          .summary;
  EXPECT_FALSE(s.collided);
  EXPECT_GT(s.min_distance, 0.3);
}

TEST(DubinsCarBenchmark, HocbfPsi1IsTheCbfClfHelperDemosCbf) {
  // The demo's CBF: B = dh/dt + gamma0 h = 2 (x - xo) v cos(theta) +
  // 2 (y - yo) v sin(theta) + gamma0 h, gamma0 = 1, and its condition
  // B' + rate B >= 0. With penalties [gamma0, rate] the HOCBF's psi_1 is B and
  // its condition F + G omega is Lf B + rate B + Lg B omega, where
  //   Lf B = 2 v^2 + 2 gamma0 v d.n,   Lg B = 2 v ((y - yo) cos(theta) - (x - xo) sin(theta)).
  // Checked at speed 1 (the demo's) and 2 (where v matters).
  const double xo = 5.0, yo = 4.0, radius = 2.0, gamma0 = 1.0;
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> pos(-5.0, 15.0), th(-3.5, 3.5);
  for (const double rate : {1.0, 2.5}) {
    for (const double v : {1.0, 2.0}) {
      const std::vector<std::string> sets{
          "model.speed=" + std::to_string(v),
          "filter.class_k.penalty=[1, " + std::to_string(rate) + "]"};
      const config::Scenario scenario = load("dubins_car.yaml", sets);
      const auto problem = systems::make_filter_problem(scenario);
      ASSERT_EQ(problem->relative_degree(0), 2);
      for (int trial = 0; trial < 200; ++trial) {
        StateVector x(3);
        x << pos(rng), pos(rng), th(rng);
        const double dx = x(0) - xo, dy = x(1) - yo, c = std::cos(x(2)), s = std::sin(x(2));
        const double h = dx * dx + dy * dy - radius * radius;
        const double b = 2.0 * dx * v * c + 2.0 * dy * v * s + gamma0 * h;
        const double lf_b = 2.0 * v * v + gamma0 * 2.0 * v * (dx * c + dy * s);
        const double lg_b = 2.0 * v * (dy * c - dx * s);
        const filter::BarrierTerms t = problem->terms(0, x, 0.0);
        const double scale = 1.0 + std::abs(h) + std::abs(b);
        EXPECT_NEAR(t.psi[1], b, 1e-12 * scale) << "v " << v << " trial " << trial;
        EXPECT_NEAR(t.F, lf_b + rate * b, 1e-12 * (scale + std::abs(lf_b))) << "trial " << trial;
        EXPECT_NEAR(t.lg_lf_m1_h(0), lg_b, 1e-12 * scale) << "trial " << trial;
        if (v == 1.0) {
          // The demo's code writes 2 (p_y - yo) sin(theta) without v: the same at v = 1.
          const double demo = 2.0 * dx * v * c + 2.0 * dy * s + gamma0 * h;
          EXPECT_NEAR(t.psi[1], demo, 1e-12 * scale) << "trial " << trial;
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------
// Every benchmark through the command line: run, sweep, bound-map.

struct BenchmarkFile {
  std::string name;          // configs/benchmarks/<name>.yaml
  std::string axis0, axis1;  // the bound map's axes, in state order
};

const std::vector<BenchmarkFile> kBenchmarks = {
    {"acc", "v", "z"},
    {"acc_gap_bias", "v", "z"},
    {"double_integrator", "x", "y"},
    {"double_integrator_bias", "x", "y"},
    {"dubins_car", "x", "y"},
    {"dubins_car_bias", "x", "y"},
    {"unicycle", "x", "y"},
};

TEST(BenchmarkCli, HelpListsEveryRegisteredSystem) {
  // The top-level help names every model.type from the registry, and no
  // longer describes the program as a unicycle simulator.
  const fs::path dir = fresh_dir("bench-help");
  const auto r = run_cli("--help", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& entry : systems::system_entries()) {
    EXPECT_NE(r.out.find("  " + entry.type + ": " + entry.summary), std::string::npos)
        << entry.type;
  }
  EXPECT_EQ(r.out.find("of a unicycle robot"), std::string::npos);
  fs::remove_all(dir);
}

TEST(BenchmarkCli, EveryScenarioRunsAndItsSummaryMatchesTheLibraryRun) {
  const fs::path dir = fresh_dir("bench-run");
  for (const auto& b : kBenchmarks) {
    const auto r = run_cli("run '" + bench(b.name + ".yaml") + "' -q -o " + b.name, dir);
    ASSERT_EQ(r.exit_code, 0) << b.name << ": " << r.err;
    const io::CsvTable t = io::read_csv((dir / b.name / "trajectory.csv").string(), true);
    const sim::RunResult lib = run(b.name + ".yaml");
    ASSERT_EQ(t.rows.size(), lib.trajectory.size()) << b.name;
    // The true state columns are the system's state names, and the last row is the run's.
    const config::Scenario sc = load(b.name + ".yaml");
    for (int i = 0; i < sc.system_model().state_dim(); ++i) {
      const std::string& name = sc.system_model().states()[static_cast<std::size_t>(i)].name;
      const int col = t.column(name);
      ASSERT_GE(col, 0) << b.name << ": no column " << name;
      EXPECT_NEAR(t.rows.back()[static_cast<std::size_t>(col)], lib.trajectory.back().x(i),
                  1e-9 * (1 + std::abs(lib.trajectory.back().x(i))))
          << b.name << " " << name;
    }
  }
  fs::remove_all(dir);
}

TEST(BenchmarkCli, EveryBoundMapSpansTheTwoComponentsTheScenarioNames) {
  const fs::path dir = fresh_dir("bench-map");
  for (const auto& b : kBenchmarks) {
    // A coarse grid of the scenario's own axes (the file's ranges kept).
    const config::Scenario sc = load(b.name + ".yaml");
    const auto& g = sc.bound_map;
    ASSERT_TRUE(g.configured) << b.name;
    const auto axis = [&](int k) {
      return "[" + std::to_string(g.axes[k].min) + ", " + std::to_string(g.axes[k].max) + ", 9]";
    };
    const std::string sets = " --set 'bound_map." + b.axis0 + "=" + axis(0) +
                             "' --set 'bound_map." + b.axis1 + "=" + axis(1) + "'";
    const auto r =
        run_cli("bound-map '" + bench(b.name + ".yaml") + "' -q -j 1 -o " + b.name + sets, dir);
    ASSERT_EQ(r.exit_code, 0) << b.name << ": " << r.err;
    const io::CsvTable t =
        io::parse_csv(testing::read_text(dir / b.name / "bound_map.csv"), b.name, true);
    ASSERT_EQ(t.header, (std::vector<std::string>{b.axis0, b.axis1, "eps_prop2", "eps_feasible"}))
        << b.name;
    EXPECT_EQ(t.rows.size(), 81u) << b.name;
    int outside = 0;
    for (const auto& row : t.rows) {
      // Empty (NaN when read) inside the unsafe set; otherwise within [0, eps_max].
      if (std::isnan(row[3])) continue;
      ++outside;
      EXPECT_GE(row[3], 0.0) << b.name;
      EXPECT_LE(row[3], g.eps_max) << b.name;
      EXPECT_GE(row[2], 0.0) << b.name;
    }
    EXPECT_GT(outside, 40) << b.name;  // most of each grid is safe
  }
  fs::remove_all(dir);
}

TEST(BenchmarkCli, AccBoundMapIsItsClosedForm) {
  // With L[Lg h] = 0 and L_sum = p the margin at eps is F + G F_wheel - eps p,
  // so the largest feasible eps is (F + max over the box of G F_wheel) / p, and
  // Proposition 2's bound (F + r |G|) / (2 p) with r = 0.3 m g: half of it.
  const fs::path dir = fresh_dir("bench-acc-map");
  const auto r = run_cli("bound-map '" + bench("acc.yaml") +
                             "' -q -j 1 -o map --set 'bound_map.v=[10, 30, 11]' --set "
                             "'bound_map.z=[10, 110, 11]'",
                         dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::CsvTable t = io::read_csv((dir / "map" / "bound_map.csv").string(), true);
  const double r_box = 0.3 * kMass * kG, eps_max = 100.0, tol = 1e-6;
  int checked = 0;
  for (const auto& row : t.rows) {
    const AccHand hand = acc_by_hand(row[0], row[1]);
    if (hand.h < 0.0) {
      EXPECT_TRUE(std::isnan(row[2]) && std::isnan(row[3])) << row[0] << " " << row[1];
      continue;
    }
    const double F = hand.lf_h + kRate * hand.h;
    const double feasible = std::clamp((F + r_box * std::abs(hand.lg_h)) / kRate, 0.0, eps_max);
    const double prop2 =
        std::clamp((F + r_box * std::abs(hand.lg_h)) / (2.0 * kRate), 0.0, eps_max);
    EXPECT_NEAR(row[3], feasible, 2 * tol) << row[0] << " " << row[1];
    EXPECT_NEAR(row[2], prop2, 2 * tol) << row[0] << " " << row[1];
    ++checked;
  }
  EXPECT_GT(checked, 60);
  fs::remove_all(dir);
}

// Each benchmark sweep file runs, and its rows say what its comment says.
TEST(BenchmarkCli, EverySweepRunsWithTheExpectedOutcome) {
  const fs::path dir = fresh_dir("bench-sweep");
  struct Expect {
    std::string file;
    // collided per run, in run order (grid: filter.type slowest, then the parameter)
    std::vector<int> collided;
  };
  const std::vector<Expect> sweeps = {
      {"acc_sweep", {0, 1, 1, 0, 0, 0}},  // cbf: bias 0, 2.5, 5; mr-cbf: the same
      {"double_integrator_sweep", {1, 1, 1, 0, 0, 0}},
      {"dubins_car_sweep", {0, 1, 1, 0, 0, 0}},
      {"unicycle_sweep", {0, 1, 1, 0, 0, 0}},
  };
  for (const auto& s : sweeps) {
    const auto r = run_cli("sweep '" + bench(s.file + ".yaml") + "' -q -j 2 -o " + s.file, dir);
    ASSERT_EQ(r.exit_code, 0) << s.file << ": " << r.err;
    // sweep.csv has quoted list values (the Dubins penalties): read its
    // collided column by the header's position, splitting outside quotes.
    const std::string text = testing::read_text(dir / s.file / "sweep.csv");
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (const char c : text) {
      if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        cells.push_back(cell);
        cell.clear();
      } else if (c == '\n' && !quoted) {
        cells.push_back(cell);
        cell.clear();
        rows.push_back(cells);
        cells.clear();
      } else {
        cell += c;
      }
    }
    ASSERT_EQ(rows.size(), s.collided.size() + 1) << s.file;
    const auto& header = rows[0];
    const auto col = std::find(header.begin(), header.end(), "collided") - header.begin();
    const auto err = std::find(header.begin(), header.end(), "error") - header.begin();
    ASSERT_LT(static_cast<std::size_t>(col), header.size()) << s.file;
    for (std::size_t i = 0; i < s.collided.size(); ++i) {
      EXPECT_EQ(rows[i + 1][static_cast<std::size_t>(err)], "") << s.file << " run " << i;
      EXPECT_EQ(rows[i + 1][static_cast<std::size_t>(col)], std::to_string(s.collided[i]))
          << s.file << " run " << i;
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hocbf
