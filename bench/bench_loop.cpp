// Cost of one control period of the true-robot integration: advance() over
// 0.05 s with one obstacle (root finding on), as the closed loop calls it.
#include <benchmark/benchmark.h>

#include "hocbf/sim/cvode_integrator.hpp"

namespace {

using hocbf::Input;
using hocbf::State;

void BM_AdvanceOnePeriod(benchmark::State& state) {
  hocbf::sim::CvodeIntegrator integ(hocbf::config::SimulationConfig{},
                                    {hocbf::config::Obstacle{{10.0, 12.0}, 2.0}});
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
  hocbf::sim::CvodeIntegrator integ(hocbf::config::SimulationConfig{},
                                    {hocbf::config::Obstacle{{5.0, 3.0}, 2.0}});
  const State x0(4.95, 0.0, 2.0, 0.0);  // closest approach at t = 0.025
  const Input u = Input::Zero();
  for (auto _ : state) {
    const auto& r = integ.advance(0.0, 0.05, x0, u);
    benchmark::DoNotOptimize(r.min_distance);
  }
}
BENCHMARK(BM_AdvanceOnePeriodWithRoot);

}  // namespace
