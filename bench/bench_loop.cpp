// Cost of one control period of the true-robot integration: advance() over
// 0.05 s with one obstacle (root finding on), as the closed loop calls it;
// of one whole closed-loop step (below: the paper's Fig. 2 and every
// benchmark scenario of configs/benchmarks/, closed_loop_step/<name>); and of
// one safety-filter solve on the states each benchmark run visits
// (filter_solve/<name>). docs/performance.md has the measured numbers.
//
//   build/bin/bench_loop --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "hocbf/control/performance_controller.hpp"
#include "hocbf/filter/safety_filter.hpp"
#include "hocbf/model/unicycle.hpp"
#include "hocbf/sensing/estimation_pipeline.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sim/cvode_integrator.hpp"
#include "hocbf/sim/scenario_loading.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace {

using hocbf::Input;
using hocbf::State;

const hocbf::model::System& unicycle() {
  static const hocbf::model::SystemModel<hocbf::model::Unicycle> system(std::vector<double>{});
  return system;
}

void BM_AdvanceOnePeriod(benchmark::State& state) {
  hocbf::sim::CvodeIntegrator integ(hocbf::config::SimulationConfig{}, unicycle(),
                                    {hocbf::barrier::CircleBarrier({10.0, 12.0}, 2.0)});
  const State x0(0.0, 0.0, 2.0, 0.7853981633974483);
  const Input u(0.5, 0.1);
  long steps = 0;
  for (auto _ : state) {
    const auto& r = integ.advance(0.0, 0.05, x0, u);
    benchmark::DoNotOptimize(r.x_end.data());
    steps += r.internal_steps;
  }
  state.counters["cvode_steps"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_AdvanceOnePeriod);

// The same period passing the obstacle's closest point, so a root return happens.
void BM_AdvanceOnePeriodWithRoot(benchmark::State& state) {
  hocbf::sim::CvodeIntegrator integ(hocbf::config::SimulationConfig{}, unicycle(),
                                    {hocbf::barrier::CircleBarrier({5.0, 3.0}, 2.0)});
  const State x0(4.95, 0.0, 2.0, 0.0);  // closest approach at t = 0.025
  const Input u = Input::Zero();
  for (auto _ : state) {
    const auto& r = integ.advance(0.0, 0.05, x0, u);
    benchmark::DoNotOptimize(r.min_distance);
  }
}
BENCHMARK(BM_AdvanceOnePeriodWithRoot);

}  // namespace

// One closed-loop step on the paper's Fig. 2 scenario (configs/paper/
// fig2_homrcbf.yaml: HO-MR-CBF, eps = 1, MPC, constant 1 m bias), warm: the
// components live across iterations and the steps follow one another as in
// a run (measure, estimate, MPC, filter, CVODE over one control period). At
// the end of the run's 240 steps the loop starts again from the initial
// state (the reset is not timed). The counters split the step into its
// parts, in microseconds per step.
namespace closed_loop_step {

using Clock = std::chrono::steady_clock;

double us(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

// One warm closed-loop step of the scenario FILE (relative to the source
// tree), as described above.
// OVERRIDES are --set lines.
void closed_loop_step(benchmark::State& state, const char* file,
                      const std::vector<std::string>& overrides = {}) {
  const hocbf::config::Scenario scenario =
      hocbf::sim::load_scenario(std::string(HOCBF_SOURCE_DIR) + "/" + file, overrides).scenario;
  hocbf::sensing::EstimationSetup setup;
  setup.sensing = scenario.sensing;
  setup.estimator = scenario.estimator;
  setup.barriers = hocbf::systems::scenario_barriers(scenario);
  setup.initial_state = scenario.initial_state;
  setup.error_components = scenario.filter.error_components;
  const bool eps_from_covariance = scenario.filter.epsilon_from_covariance;
  setup.eps_sigma = eps_from_covariance ? scenario.filter.epsilon_sigma : 0.0;
  hocbf::sensing::EstimationPipeline estimation(scenario.system_model(), setup);
  estimation.reset();
  auto controller = hocbf::systems::make_performance_controller(scenario);
  auto filter = hocbf::systems::make_safety_filter(scenario);
  hocbf::sim::CvodeIntegrator integrator(scenario.simulation, scenario.system_model(),
                                         hocbf::systems::scenario_barriers(scenario));
  const int steps = hocbf::sim::step_count(scenario.simulation);
  const double period = scenario.simulation.control_period;

  hocbf::StateVector x = scenario.initial_state;
  hocbf::InputVector u_applied = hocbf::InputVector::Zero(scenario.system_model().input_dim());
  int k = 0;
  double mpc = 0, safety = 0, integ = 0, other = 0;
  long n = 0;
  for (auto _ : state) {
    if (k == steps) {
      state.PauseTiming();
      estimation.reset();
      controller->reset();
      filter->reset();
      x = scenario.initial_state;
      k = 0;
      state.ResumeTiming();
    }
    const double t = k * period;
    const auto t0 = Clock::now();
    const auto& estimate = estimation.step(k, t, x, u_applied, period);
    if (eps_from_covariance) filter->set_epsilon(estimate.eps);
    const hocbf::StateVector& x_hat = estimate.x_hat;
    const auto t1 = Clock::now();
    const auto perf = controller->compute(t, x_hat);
    const auto t2 = Clock::now();
    const auto& filtered = filter->filter(x_hat, perf.u);
    const auto t3 = Clock::now();
    const auto& segment = integrator.advance(t, t + period, x, filtered.u);
    const auto t4 = Clock::now();
    x = segment.x_end;
    u_applied = filtered.u;
    benchmark::DoNotOptimize(x.data());
    ++k;
    other += us(t0, t1);
    mpc += us(t1, t2);
    safety += us(t2, t3);
    integ += us(t3, t4);
    ++n;
  }
  const auto avg = [&](double total) { return n ? total / static_cast<double>(n) : 0.0; };
  state.counters["sensing_us"] = avg(other);
  // The performance controller's time (the counter keeps its historical
  // name: it is the MPC's on the paper's scenario).
  state.counters["mpc_us"] = avg(mpc);
  state.counters["filter_us"] = avg(safety);
  state.counters["cvode_us"] = avg(integ);
}

void BM_ClosedLoopStepFig2(benchmark::State& state) {
  closed_loop_step(state, "configs/paper/fig2_homrcbf.yaml");
}
BENCHMARK(BM_ClosedLoopStepFig2);
// The same with the NLopt MPC that box_ddp replaced as the default.
void BM_ClosedLoopStepFig2Slsqp(benchmark::State& state) {
  closed_loop_step(state, "configs/paper/fig2_homrcbf.yaml", {"controller.algorithm=LD_SLSQP"});
}
BENCHMARK(BM_ClosedLoopStepFig2Slsqp);

// Issue 23's side by side: the unicycle written as an expression system
// (configs/examples/expression/unicycle.yaml: the Fig. 2 scenario with the
// compiled unicycle's MPC weights and sampled Lipschitz constants, which an
// expression system needs) against the compiled unicycle in the same scenario
// with the same sampled constants (target: expression / compiled <= 2).
void BM_ClosedLoopStepFig2Sampled(benchmark::State& state) {
  closed_loop_step(state, "configs/paper/fig2_homrcbf.yaml", {"filter.lipschitz.mode=sampled"});
}
BENCHMARK(BM_ClosedLoopStepFig2Sampled);
void BM_ClosedLoopStepFig2Expression(benchmark::State& state) {
  closed_loop_step(state, "configs/examples/expression/unicycle.yaml");
}
BENCHMARK(BM_ClosedLoopStepFig2Expression);

// The same step on each benchmark scenario of configs/benchmarks/
// (docs/benchmarks.md): per system, without and with its sensing error.
BENCHMARK_CAPTURE(closed_loop_step, unicycle, "configs/benchmarks/unicycle.yaml");
BENCHMARK_CAPTURE(closed_loop_step, double_integrator, "configs/benchmarks/double_integrator.yaml");
BENCHMARK_CAPTURE(closed_loop_step, double_integrator_bias,
                  "configs/benchmarks/double_integrator_bias.yaml");
BENCHMARK_CAPTURE(closed_loop_step, dubins_car, "configs/benchmarks/dubins_car.yaml");
BENCHMARK_CAPTURE(closed_loop_step, dubins_car_bias, "configs/benchmarks/dubins_car_bias.yaml");
BENCHMARK_CAPTURE(closed_loop_step, acc, "configs/benchmarks/acc.yaml");
BENCHMARK_CAPTURE(closed_loop_step, acc_gap_bias, "configs/benchmarks/acc_gap_bias.yaml");
// Fig. 2 with the position measured and an EKF / a UKF in the loop, eps from
// the covariance (configs/examples/estimation_ekf.yaml, docs/estimation.md).
BENCHMARK_CAPTURE(closed_loop_step, estimation_ekf, "configs/examples/estimation_ekf.yaml");
BENCHMARK_CAPTURE(closed_loop_step, estimation_ukf, "configs/examples/estimation_ekf.yaml",
                  {"estimator.type=ukf"});

// One safety-filter solve of the scenario FILE on the estimates and
// performance inputs its own run produced (recorded once by a whole run
// before timing, replayed in order, cycling): the filter's cost on the states
// the benchmark actually visits, binding and not. Each solve is timed on its
// own; the counters are the median, the 99th percentile and the maximum in
// microseconds, and the share of steps whose filter changed the input.
void filter_solve(benchmark::State& state, const char* file) {
  const hocbf::config::Scenario scenario =
      hocbf::sim::load_scenario(std::string(HOCBF_SOURCE_DIR) + "/" + file, {}).scenario;
  std::vector<hocbf::sim::StepRecord> rows;
  {
    hocbf::sim::ClosedLoop loop(scenario);
    rows = loop.run().trajectory;
  }
  auto filter = hocbf::systems::make_safety_filter(scenario);
  std::vector<double> times;
  times.reserve(
      std::size_t{1} << 20);  // the first 2^20 solves are kept (no allocation while timing)
  std::size_t k = 0;
  long changed = 0, n = 0;
  for (auto _ : state) {
    if (k == rows.size()) {
      state.PauseTiming();
      filter->reset();
      k = 0;
      state.ResumeTiming();
    }
    const auto& row = rows[k++];
    const auto t0 = Clock::now();
    const auto& r = filter->filter(row.x_hat, row.u_perf);
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(r.u.data());
    if (times.size() < times.capacity()) times.push_back(us(t0, t1));
    changed += (r.u - row.u_perf).norm() > 1e-12 ? 1 : 0;
    ++n;
  }
  std::sort(times.begin(), times.end());
  if (!times.empty()) {
    const auto pct = [&](double q) {
      return times[static_cast<std::size_t>(q * (times.size() - 1))];
    };
    state.counters["median_us"] = pct(0.5);
    state.counters["p99_us"] = pct(0.99);
    state.counters["max_us"] = times.back();
  }
  state.counters["binding_frac"] = n ? static_cast<double>(changed) / static_cast<double>(n) : 0.0;
}
BENCHMARK_CAPTURE(filter_solve, unicycle, "configs/benchmarks/unicycle.yaml");
BENCHMARK_CAPTURE(filter_solve, double_integrator, "configs/benchmarks/double_integrator.yaml");
BENCHMARK_CAPTURE(filter_solve, double_integrator_bias,
                  "configs/benchmarks/double_integrator_bias.yaml");
BENCHMARK_CAPTURE(filter_solve, dubins_car, "configs/benchmarks/dubins_car.yaml");
BENCHMARK_CAPTURE(filter_solve, dubins_car_bias, "configs/benchmarks/dubins_car_bias.yaml");
BENCHMARK_CAPTURE(filter_solve, acc, "configs/benchmarks/acc.yaml");
BENCHMARK_CAPTURE(filter_solve, acc_gap_bias, "configs/benchmarks/acc_gap_bias.yaml");

}  // namespace closed_loop_step
