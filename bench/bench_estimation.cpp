// Cost of one estimator step (estimator.type ekf, ukf; docs/estimation.md):
// the estimation pipeline's step as the closed loop calls it at every
// control period (prediction through RK4 with the applied input, the
// measurements with their noise, the detector's statistic, the correction,
// NEES and the covariance's eps), on each shipped system with its example
// measurements. The true states and inputs are those of a recorded run of
// the scenario with that estimator, replayed in order (cycling), so the
// estimator sees the beliefs of a real run. docs/performance.md has the
// measured numbers.
//
//   build/bin/bench_estimation --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "hocbf/sensing/chi_squared.hpp"
#include "hocbf/sensing/estimation_pipeline.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sim/scenario_loading.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace {

// One pipeline step of FILE (relative to the source tree) with OVERRIDES.
void estimator_step(benchmark::State& state, const char* file,
                    const std::vector<std::string>& overrides) {
  const hocbf::config::Scenario scenario =
      hocbf::sim::load_scenario(std::string(HOCBF_SOURCE_DIR) + "/" + file, overrides).scenario;
  std::vector<hocbf::sim::StepRecord> rows;
  {
    hocbf::sim::ClosedLoop loop(scenario);
    rows = loop.run().trajectory;
  }
  hocbf::sensing::EstimationSetup setup;
  setup.sensing = scenario.sensing;
  setup.estimator = scenario.estimator;
  setup.barriers = hocbf::systems::scenario_barriers(scenario);
  setup.initial_state = scenario.initial_state;
  setup.error_components = scenario.filter.error_components;
  setup.eps_sigma = 3.0;
  hocbf::sensing::EstimationPipeline pipeline(scenario.system_model(), setup);
  pipeline.reset();
  const double period = scenario.simulation.control_period;
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == rows.size()) {
      state.PauseTiming();
      pipeline.reset();
      k = 0;
      state.ResumeTiming();
    }
    const hocbf::InputVector& u_prev = k > 0 ? rows[k - 1].u : rows[0].u;
    const auto& out = pipeline.step(static_cast<int>(k), rows[k].t, rows[k].x, u_prev, period);
    benchmark::DoNotOptimize(out.x_hat.data());
    ++k;
  }
}

const char* kEstimation = "configs/examples/estimation_ekf.yaml";

// The detector's threshold chi2_m(1 - rate) as the pipeline computes it
// (chi_squared_quantile(1 - rate, m)), timed, and its relative error against
// an independent reference: for an even m the upper tail has the closed form
// Q(m/2, y) = e^-y sum_{k < m/2} y^k / k!, whose root y (x = 2y) Newton's
// method finds in long double from the rate itself (not from 1 - rate, whose
// rounding is part of what is measured). docs/estimation.md quotes the
// counter rel_error.
long double chi_squared_upper_quantile_even(int dof, long double rate) {
  const int a = dof / 2;
  long double y = static_cast<long double>(dof);
  for (int i = 0; i < 200; ++i) {
    long double term = 1.0L, sum = 1.0L, last = 1.0L;  // last: y^(a-1) / (a-1)!
    for (int k = 1; k < a; ++k) {
      term *= y / k;
      sum += term;
    }
    last = term;
    // f(y) = ln S(y) - y - ln rate, f'(y) = -last / S
    const long double f = std::log(sum) - y - std::log(rate);
    const long double step = f / (-last / sum);
    y -= step;
    if (std::fabs(step) <= 1e-18L * y) break;
  }
  return 2.0L * y;
}

void chi_squared_threshold(benchmark::State& state) {
  const int dof = static_cast<int>(state.range(0));
  const double rate = std::pow(10.0, -static_cast<double>(state.range(1)));
  double threshold = 0.0;
  for (auto _ : state) {
    threshold = hocbf::sensing::chi_squared_quantile(1.0 - rate, dof);
    benchmark::DoNotOptimize(threshold);
  }
  const long double reference =
      chi_squared_upper_quantile_even(dof, static_cast<long double>(rate));
  state.counters["threshold"] = threshold;
  state.counters["rel_error"] =
      static_cast<double>(std::fabs(static_cast<long double>(threshold) - reference) / reference);
}
// dof 2 and 4 (the shipped measurements' sizes), rates 1e-2, 1e-3, 1e-6, 1e-9
BENCHMARK(chi_squared_threshold)
    ->ArgsProduct({{2, 4}, {2, 3, 6, 9}})
    ->ArgNames({"dof", "rate_exp"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

// estimator.type none: the historical estimate (true state + the error model's error).
BENCHMARK_CAPTURE(estimator_step, none_fig2, "configs/paper/fig2_homrcbf.yaml",
                  std::vector<std::string>{});
// The paper's unicycle, position measured (sigma 0.1 m).
BENCHMARK_CAPTURE(estimator_step, ekf_unicycle_position, kEstimation, std::vector<std::string>{});
BENCHMARK_CAPTURE(estimator_step, ukf_unicycle_position, kEstimation,
                  std::vector<std::string>{"estimator.type=ukf"});
// Range and bearing to two landmarks and the heading (5 components).
BENCHMARK_CAPTURE(estimator_step, ekf_unicycle_range_bearing,
                  "configs/examples/estimation_landmarks.yaml", std::vector<std::string>{});
BENCHMARK_CAPTURE(estimator_step, ukf_unicycle_range_bearing,
                  "configs/examples/estimation_landmarks.yaml",
                  std::vector<std::string>{"estimator.type=ukf"});
// The other systems with their examples.
BENCHMARK_CAPTURE(estimator_step, ekf_double_integrator,
                  "configs/examples/estimation_double_integrator.yaml", std::vector<std::string>{});
BENCHMARK_CAPTURE(estimator_step, ukf_double_integrator,
                  "configs/examples/estimation_double_integrator.yaml",
                  std::vector<std::string>{"estimator.type=ukf"});
BENCHMARK_CAPTURE(estimator_step, ekf_dubins_car, "configs/examples/estimation_dubins_car.yaml",
                  std::vector<std::string>{});
BENCHMARK_CAPTURE(estimator_step, ukf_dubins_car, "configs/examples/estimation_dubins_car.yaml",
                  std::vector<std::string>{"estimator.type=ukf"});
BENCHMARK_CAPTURE(estimator_step, ekf_acc, "configs/examples/estimation_acc.yaml",
                  std::vector<std::string>{});
BENCHMARK_CAPTURE(estimator_step, ukf_acc, "configs/examples/estimation_acc.yaml",
                  std::vector<std::string>{"estimator.type=ukf"});
