// The estimators in the closed loop (docs/estimation.md): the EKF's
// consistency on the paper's unicycle (time-averaged NEES over seeded runs
// inside the chi-squared band), the detector's false-alarm rate against its
// key (binomial interval), and the stealthy attacker staying under the
// detector while its bias reaches its magnitude. Short versions of the
// study's runs, so that the suite stays fast; the full figures are in
// docs/estimation.md with the commands that printed them.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "hocbf/model/double_integrator.hpp"
#include "hocbf/sensing/chi_squared.hpp"
#include "hocbf/sensing/estimation_pipeline.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sim/scenario_loading.hpp"

namespace hocbf::sim {
namespace {

std::string example(const char* name) {
  return std::string(HOCBF_SOURCE_DIR) + "/configs/examples/" + name;
}

RunResult run(const char* file, const std::vector<std::string>& sets) {
  ClosedLoop loop(load_scenario(example(file), sets).scenario);
  return loop.run();
}

// Wilson's 95 % interval of K successes in N.
std::pair<double, double> wilson(double k, double n) {
  const double z = 1.959963984540054;
  const double p = k / n;
  const double denom = 1.0 + z * z / n;
  const double centre = (p + z * z / (2.0 * n)) / denom;
  const double half = z / denom * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n));
  return {centre - half, centre + half};
}

TEST(EstimationLoop, EkfNeesIsInsideTheChiSquaredBand) {
  // N runs of the unicycle with its position measured (sigma 0.1 m), prior
  // error drawn from the prior. At each step the run-average NEES is
  // chi^2(N n) / N; its time average has the same mean and no larger spread,
  // so the per-step two-sided 95 % band holds it (docs/estimation.md).
  const int runs = 24;
  const int n = 4;
  double total = 0.0;
  long steps = 0;
  for (int seed = 1; seed <= runs; ++seed) {
    const RunResult r = run("estimation_ekf.yaml",
                            {"sensing.seed=" + std::to_string(seed), "simulation.duration=6"});
    for (const StepRecord& row : r.trajectory) total += row.nees;
    steps += static_cast<long>(r.trajectory.size());
    EXPECT_TRUE(r.summary.estimation.active);
  }
  const double mean_nees = total / static_cast<double>(steps);
  const double lo = sensing::chi_squared_quantile(0.025, runs * n) / runs;
  const double hi = sensing::chi_squared_quantile(0.975, runs * n) / runs;
  std::cout << "time-averaged NEES over " << runs << " runs: " << mean_nees << " (band [" << lo
            << ", " << hi << "])\n";
  EXPECT_GT(mean_nees, lo);
  EXPECT_LT(mean_nees, hi);
}

TEST(EstimationLoop, UkfNeesIsInsideTheChiSquaredBand) {
  const int runs = 24;
  double total = 0.0;
  long steps = 0;
  for (int seed = 1; seed <= runs; ++seed) {
    const RunResult r = run("estimation_ekf.yaml", {"sensing.seed=" + std::to_string(seed),
                                                    "simulation.duration=6", "estimator.type=ukf"});
    for (const StepRecord& row : r.trajectory) total += row.nees;
    steps += static_cast<long>(r.trajectory.size());
  }
  const double mean_nees = total / static_cast<double>(steps);
  EXPECT_GT(mean_nees, sensing::chi_squared_quantile(0.025, runs * 4) / runs);
  EXPECT_LT(mean_nees, sensing::chi_squared_quantile(0.975, runs * 4) / runs);
}

TEST(EstimationLoop, DetectorFalseAlarmRateMatchesItsKey) {
  // The linear double integrator with its position measured: the normalised
  // innovation squared is exactly chi^2(2) there, so the alarm count over
  // seeded steps is binomial(N, rate).
  const model::SystemModel<model::DoubleIntegrator> sys(std::vector<double>{});
  for (double rate : {0.01, 0.05}) {
    long alarms = 0, tests = 0;
    for (std::uint64_t seed = 1; seed <= 80; ++seed) {
      sensing::EstimationSetup setup;
      setup.sensing.seed = seed;
      setup.sensing.type = sensing::SensingErrorType::kNone;
      sensing::MeasurementSpec position;
      position.states = {0, 1};
      position.noise_std = {0.1, 0.1};
      setup.sensing.measurements = {position};
      setup.estimator.type = sensing::EstimatorType::kEkf;
      setup.estimator.false_alarm_rate = rate;
      setup.estimator.initial_std = {0.1, 0.1, 0.1, 0.1};
      setup.estimator.draw_initial_error = true;
      setup.estimator.process_noise_std = {0.0, 0.0, 0.0, 0.0};
      setup.initial_state = StateVector::Zero(4);
      setup.error_components = {0, 1};
      sensing::EstimationPipeline pipeline(sys, setup);
      pipeline.reset();
      StateVector x = setup.initial_state;
      InputVector u = InputVector::Zero(2);
      for (int k = 0; k < 2500; ++k) {
        const auto& out = pipeline.step(k, 0.05 * k, x, u, 0.05);
        alarms += out.alarm;
        ++tests;
        u << std::sin(0.01 * k), std::cos(0.013 * k);
        x = sensing::rk4_predict(sys, x, u, 0.05);  // exact for this system
      }
    }
    const auto [lo, hi] = wilson(static_cast<double>(alarms), static_cast<double>(tests));
    std::cout << "false alarms at rate " << rate << ": " << alarms << " / " << tests << " = "
              << static_cast<double>(alarms) / tests << " (95 % Wilson [" << lo << ", " << hi
              << "])\n";
    EXPECT_LE(lo, rate);
    EXPECT_GE(hi, rate);
  }
}

TEST(EstimationLoop, StealthyAttackerStaysUnderTheDetector) {
  // The attacker keeps the statistic under the 5 % threshold while the
  // detector flags at 1 %: in each of the seeded runs of the test scenario
  // it raises no alarm (it even hides the noise's: the same runs with a
  // zero-magnitude attacker have some), while its bias reaches the 1 m it
  // aims at, a little past it where the estimate runs past the bias, and
  // drags the estimate by as much (docs/estimation.md).
  long with_attack = 0, without_attack = 0, loud = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    const std::string s = "sensing.seed=" + std::to_string(seed);
    const RunResult attacked = run("estimation_attack.yaml", {s});
    const EstimationSummary& e = attacked.summary.estimation;
    ASSERT_TRUE(e.attacked);
    double reached_at = -1.0, largest_error = 0.0;
    for (const StepRecord& row : attacked.trajectory) {
      if (reached_at < 0.0 && row.attack_bias >= 1.0) reached_at = row.t;
      largest_error = std::max(largest_error, std::abs(row.x_hat(1) - row.x(1)));
    }
    const RunResult clean = run("estimation_attack.yaml", {s, "sensing.attack.magnitude=0"});
    std::cout << "seed " << seed << ": bias " << e.max_attack_bias
              << " m reached at t = " << reached_at << " s, largest |y_hat - y| " << largest_error
              << " m, alarms " << e.alarms << " (without the attack "
              << clean.summary.estimation.alarms << ") in " << e.tested_steps << " tests\n";
    EXPECT_GE(e.max_attack_bias, 1.0);
    EXPECT_LT(e.max_attack_bias, 1.5);
    EXPECT_EQ(e.alarms, 0);
    EXPECT_GT(reached_at, 0.0);
    EXPECT_GT(largest_error, 0.9);
    with_attack += e.alarms;
    without_attack += clean.summary.estimation.alarms;
    // The same attacker aiming under a threshold above the detector's is seen.
    loud += run("estimation_attack.yaml", {s, "sensing.attack.false_alarm_rate=1e-6"})
                .summary.estimation.alarms;
  }
  std::cout << "alarms over 10 runs: " << with_attack << " with the stealthy attack, "
            << without_attack << " without, " << loud << " with the attacker aiming at 1e-6\n";
  EXPECT_EQ(with_attack, 0);
  EXPECT_GT(without_attack, 0);
  EXPECT_GT(loud, without_attack);
}

}  // namespace
}  // namespace hocbf::sim
