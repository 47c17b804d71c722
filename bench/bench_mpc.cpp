// One warm-started MPC solve in a realistic closed loop: the paper's start,
// goal and defaults, no obstacle term. Each benchmark iteration is the next
// control period of a closed-loop run: the state advanced one period (exact
// flow of the held input) and the solve warm-started from the previous one.
// The run restarts (reset, untimed cold solve) when it has been through
// kRunSteps periods. Per-solve wall and thread-CPU times give median and p99
// as counters (median_us, p99_us, median_cpu_us, p99_cpu_us). The CPU times
// are net of cpu_clock_overhead_us, the thread-CPU time of an empty timed
// interval (reading CLOCK_THREAD_CPUTIME_ID is a system call: 1.3 us on the
// project's VM, a quarter of a 5 us solve; the wall clock reads in 30 ns).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <vector>

#include "hocbf/config/scenario.hpp"
#include "hocbf/control/goal_approach.hpp"
#include "hocbf/control/mpc_controller.hpp"
#include "hocbf/control/mpc_problem.hpp"
#include "hocbf/control/rk4.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sim/scenario_loading.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace {

using hocbf::Input;
using hocbf::State;

constexpr int kRunSteps = 400;  // 20 s of 0.05 s periods: cruise, approach, settle

// The plant: the held input over one period, by many fine RK4 steps (accurate
// far beyond what the benchmark needs; it is not timed).
State advance(State x, const Input& u, double period) {
  constexpr int kSub = 20;
  for (int i = 0; i < kSub; ++i) x = hocbf::control::rk4_step<double>(x, u, period / kSub);
  return x;
}

// CPU time of this thread: unlike wall time it does not count the periods
// the scheduler gives the core to another process (this machine is shared).
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The median thread-CPU time (us) of an empty interval timed as a solve is:
// the two CPU-clock reads and the two wall-clock reads between them.
// Measured once per process, in the first benchmark's set-up.
double cpu_clock_overhead_us() {
  static const double overhead = [] {
    std::vector<double> empty(2001);
    for (double& e : empty) {
      const double cpu_start = thread_cpu_seconds();
      const auto start = std::chrono::steady_clock::now();
      const auto stop = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(stop - start);
      e = 1e6 * (thread_cpu_seconds() - cpu_start);
    }
    std::nth_element(empty.begin(), empty.begin() + 1000, empty.end());
    return empty[1000];
  }();
  return overhead;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const std::size_t k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

// The MPC weights tuned for the paper's scenario (docs/mpc.md), requested as
// the defaults of config::MpcWeights; until scenario.hpp has them, set here.
hocbf::config::Scenario paper_scenario() {
  hocbf::config::Scenario scenario;
  hocbf::config::MpcWeights& w = scenario.controller.weights;
  w.goal = 0.2;
  w.speed = 10.0;
  w.effort[0] = 0.05;
  w.effort[1] = 0.1;
  w.rate[0] = 0.1;
  w.rate[1] = 0.5;
  w.terminal = 1.0;
  return scenario;
}

void BM_MpcWarmSolve(benchmark::State& state, const char* algorithm) {
  hocbf::config::Scenario scenario = paper_scenario();
  scenario.controller.algorithm = algorithm;
  scenario.controller.horizon = static_cast<int>(state.range(0));
  const double period = scenario.simulation.control_period;
  hocbf::control::MpcController mpc(scenario.controller, scenario.input_bounds,
                                    hocbf::control::kDefaultApproachDistance);
  State x = scenario.initial_state;
  int step = 0;
  Input u = mpc.compute(0.0, x).u;  // cold start, untimed
  std::vector<double> solve_us, solve_cpu_us;
  solve_us.reserve(1 << 16);
  solve_cpu_us.reserve(1 << 16);
  const double cpu_overhead = cpu_clock_overhead_us();
  long evaluations = 0, fallbacks = 0, iterations = 0;
  int max_evaluations = 0;
  for (auto _ : state) {
    x = advance(x, u, period);
    ++step;
    const double cpu_start = thread_cpu_seconds();
    const auto start = std::chrono::steady_clock::now();
    const hocbf::control::ControllerOutput out = mpc.compute(step * period, x);
    const auto stop = std::chrono::steady_clock::now();
    solve_cpu_us.push_back(1e6 * (thread_cpu_seconds() - cpu_start) - cpu_overhead);
    const double seconds = std::chrono::duration<double>(stop - start).count();
    state.SetIterationTime(seconds);
    solve_us.push_back(1e6 * seconds);
    evaluations += out.iterations;
    max_evaluations = std::max(max_evaluations, out.iterations);
    iterations += mpc.last_summary().iterations;
    fallbacks += out.status == hocbf::control::ControllerStatus::kFallback;
    u = out.u;
    if (step == kRunSteps) {  // start the run again (untimed)
      mpc.reset();
      x = scenario.initial_state;
      step = 0;
      u = mpc.compute(0.0, x).u;
    }
  }
  state.counters["median_us"] = percentile(solve_us, 0.5);
  state.counters["p99_us"] = percentile(solve_us, 0.99);
  state.counters["median_cpu_us"] = percentile(solve_cpu_us, 0.5);
  state.counters["p99_cpu_us"] = percentile(solve_cpu_us, 0.99);
  state.counters["cpu_clock_overhead_us"] = cpu_overhead;
  state.counters["max_us"] = *std::max_element(solve_us.begin(), solve_us.end());
  state.counters["evals_per_solve"] =
      static_cast<double>(evaluations) / static_cast<double>(solve_us.size());
  state.counters["max_evals"] = max_evaluations;
  state.counters["ddp_iterations_per_solve"] =
      static_cast<double>(iterations) / static_cast<double>(solve_us.size());
  state.counters["fallback_fraction"] =
      static_cast<double>(fallbacks) / static_cast<double>(solve_us.size());
}

// Horizon 20 is the default and the 1 ms target; 10..80 show the growth.
// box_ddp is the default algorithm, LD_SLSQP the NLopt one it replaced;
// LD_LBFGS is shown for comparison.
BENCHMARK_CAPTURE(BM_MpcWarmSolve, slsqp, "LD_SLSQP")
    ->Arg(10)
    ->Arg(20)
    ->Arg(40)
    ->Arg(80)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(4 * kRunSteps);
BENCHMARK_CAPTURE(BM_MpcWarmSolve, box_ddp, "box_ddp")
    ->Arg(10)
    ->Arg(20)
    ->Arg(40)
    ->Arg(80)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(4 * kRunSteps);
BENCHMARK_CAPTURE(BM_MpcWarmSolve, lbfgs, "LD_LBFGS")
    ->Arg(10)
    ->Arg(20)
    ->Arg(40)
    ->Arg(80)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(4 * kRunSteps);

// One evaluation of the MPC's cost, with its adjoint gradient (the call an
// NLopt algorithm makes per iteration) or without it, on the unicycle of
// Fig. 2 at horizon N (the default step 0.1 s): from the paper's start, along
// a plan that turns and slows, so that every cost term is active. docs/mpc.md
// ("Gradient") quotes it.
void BM_MpcEvaluate(benchmark::State& state, bool with_gradient) {
  const hocbf::config::Scenario scenario = paper_scenario();
  const hocbf::control::MpcCostParameters parameters = hocbf::control::detail::cost_parameters(
      scenario.controller, hocbf::control::kDefaultApproachDistance);
  const int horizon = static_cast<int>(state.range(0));
  hocbf::control::MpcProblem problem(horizon, scenario.controller.step, parameters);
  const State x0 = scenario.initial_state;
  problem.set_initial_state(x0);
  problem.set_previous_input(Input(0.1, -0.05));
  std::vector<double> plan(static_cast<std::size_t>(problem.num_variables()));
  for (int k = 0; k < horizon; ++k) {
    plan[2 * static_cast<std::size_t>(k)] = 0.5 - 0.05 * k;               // a
    plan[2 * static_cast<std::size_t>(k) + 1] = 0.3 * std::sin(0.3 * k);  // omega
  }
  std::vector<double> gradient(plan.size());
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        problem.evaluate(plan.data(), with_gradient ? gradient.data() : nullptr));
    benchmark::ClobberMemory();
  }
}
BENCHMARK_CAPTURE(BM_MpcEvaluate, cost_and_gradient, true)->Arg(20)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MpcEvaluate, cost_only, false)->Arg(20)->Unit(benchmark::kMicrosecond);

// Every shipped system: the MPC solves of a whole run of scenario FILE
// (relative to the source tree) with ALGORITHM, the MPC as its controller.
// The run is made once (untimed) with that algorithm; its estimates are then
// fed in order to a fresh controller, which meets the run's problems with the
// run's warm starts, cycling (the reset and the cold first solve untimed).
void in_the_loop(benchmark::State& state, const char* file, const char* algorithm) {
  const hocbf::config::Scenario scenario =
      hocbf::sim::load_scenario(
          std::string(HOCBF_SOURCE_DIR) + "/" + file,
          {"controller.type=mpc", std::string("controller.algorithm=") + algorithm})
          .scenario;
  std::vector<hocbf::sim::StepRecord> rows;
  {
    hocbf::sim::ClosedLoop loop(scenario);
    rows = loop.run().trajectory;
  }
  auto mpc = hocbf::systems::make_performance_controller(scenario);
  std::vector<double> solve_us, solve_cpu_us;
  solve_us.reserve(1 << 16);
  solve_cpu_us.reserve(1 << 16);
  const double cpu_overhead = cpu_clock_overhead_us();
  std::size_t k = 0;
  long fallbacks = 0, evaluations = 0;
  for (auto _ : state) {
    if (k == rows.size() || k == 0) {
      mpc->reset();
      mpc->compute(rows[0].t, rows[0].x_hat);  // cold, untimed
      k = 1;
    }
    const auto& row = rows[k++];
    const double cpu_start = thread_cpu_seconds();
    const auto start = std::chrono::steady_clock::now();
    const hocbf::control::ControllerOutput out = mpc->compute(row.t, row.x_hat);
    const auto stop = std::chrono::steady_clock::now();
    solve_cpu_us.push_back(1e6 * (thread_cpu_seconds() - cpu_start) - cpu_overhead);
    const double seconds = std::chrono::duration<double>(stop - start).count();
    state.SetIterationTime(seconds);
    solve_us.push_back(1e6 * seconds);
    fallbacks += out.status == hocbf::control::ControllerStatus::kFallback;
    evaluations += out.iterations;
  }
  state.counters["median_us"] = percentile(solve_us, 0.5);
  state.counters["p99_us"] = percentile(solve_us, 0.99);
  state.counters["median_cpu_us"] = percentile(solve_cpu_us, 0.5);
  state.counters["p99_cpu_us"] = percentile(solve_cpu_us, 0.99);
  state.counters["cpu_clock_overhead_us"] = cpu_overhead;
  // box_ddp: rollouts per solve; NLopt: cost and gradient evaluations
  state.counters["evals_per_solve"] =
      static_cast<double>(evaluations) / static_cast<double>(solve_us.size());
  state.counters["fallback_fraction"] =
      static_cast<double>(fallbacks) / static_cast<double>(solve_us.size());
}

#define HOCBF_MPC_IN_THE_LOOP(name, file)                         \
  BENCHMARK_CAPTURE(in_the_loop, name##_box_ddp, file, "box_ddp") \
      ->UseManualTime()                                           \
      ->Unit(benchmark::kMicrosecond)                             \
      ->Iterations(2000);                                         \
  BENCHMARK_CAPTURE(in_the_loop, name##_slsqp, file, "LD_SLSQP")  \
      ->UseManualTime()                                           \
      ->Unit(benchmark::kMicrosecond)                             \
      ->Iterations(2000)
HOCBF_MPC_IN_THE_LOOP(fig2_unicycle, "configs/paper/fig2_homrcbf.yaml");
HOCBF_MPC_IN_THE_LOOP(double_integrator, "configs/benchmarks/double_integrator.yaml");
HOCBF_MPC_IN_THE_LOOP(double_integrator_bias, "configs/benchmarks/double_integrator_bias.yaml");
HOCBF_MPC_IN_THE_LOOP(dubins_car, "configs/benchmarks/dubins_car.yaml");
HOCBF_MPC_IN_THE_LOOP(dubins_car_bias, "configs/benchmarks/dubins_car_bias.yaml");
HOCBF_MPC_IN_THE_LOOP(acc, "configs/benchmarks/acc.yaml");
HOCBF_MPC_IN_THE_LOOP(acc_gap_bias, "configs/benchmarks/acc_gap_bias.yaml");

}  // namespace
