// One cell of the error-bound map (hocbf-sim bound-map): eps_prop2 and
// eps_feasible at a state, both bisections with the Lipschitz constants for
// each eps tried, on the paper's Fig. 4a scenario (configs/paper/
// fig4a_bound_map.yaml: v = 10 m/s, theta = 0, |a| <= 5, |omega| <= 1,
// p = 1.5, analytic constants, tolerance 1e-6 m). The cells cycle over the
// map's grid, coarsened to 41 x 41, skipping those inside the obstacle; the
// counters give the median and 99th percentile of a cell in microseconds.
// The *Bisection variants run the plain bisection (ThresholdSearch::kBisection)
// that the default search (Brent's bracket, then the bisection replayed)
// reproduces to the bit.
//
//   build/bin/bench_bound_map
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "hocbf/analysis/error_bounds.hpp"
#include "hocbf/filter/filter_problem.hpp"
#include "hocbf/sim/scenario_loading.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace {

namespace ha = hocbf::analysis;

enum class Part { kBoth, kProp2, kFeasible };

std::vector<hocbf::State> cells(const hocbf::config::Scenario& s, int count) {
  const auto& g = s.bound_map;
  std::vector<hocbf::State> out;
  for (int j = 0; j < count; ++j) {
    for (int i = 0; i < count; ++i) {
      const auto& gx = g.axes[0];
      const auto& gy = g.axes[1];
      const double x = gx.min + (gx.max - gx.min) * i / (count - 1);
      const double y = gy.min + (gy.max - gy.min) * j / (count - 1);
      bool inside = false;
      for (const auto& o : s.obstacles) {
        inside = inside || (hocbf::Vec2(x, y) - o.center).squaredNorm() < o.radius * o.radius;
      }
      if (inside) continue;
      out.emplace_back(x, y, g.fixed(2), g.fixed(3));
    }
  }
  return out;
}

void run(benchmark::State& state, Part part,
         ha::ThresholdSearch search = ha::ThresholdSearch::kBrent) {
  const hocbf::config::Scenario scenario =
      hocbf::sim::load_scenario(HOCBF_SOURCE_DIR "/configs/paper/fig4a_bound_map.yaml", {})
          .scenario;
  const auto problem_owner = hocbf::systems::make_filter_problem(scenario);
  hocbf::filter::FilterProblem& problem = *problem_owner;
  const ha::BisectionSettings settings{scenario.bound_map.eps_max, scenario.bound_map.eps_tolerance,
                                       search};
  const std::vector<hocbf::State> xs = cells(scenario, 41);
  std::vector<double> us;
  us.reserve(1 << 20);
  std::size_t k = 0;
  for (auto _ : state) {
    const hocbf::State& x = xs[k++ % xs.size()];
    const auto t0 = std::chrono::steady_clock::now();
    if (part != Part::kFeasible) benchmark::DoNotOptimize(ha::eps_prop2(problem, x, settings));
    if (part != Part::kProp2) benchmark::DoNotOptimize(ha::eps_feasible(problem, x, settings));
    const auto t1 = std::chrono::steady_clock::now();
    if (us.size() < us.capacity()) {
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
  }
  if (us.empty()) return;
  std::sort(us.begin(), us.end());
  const auto pct = [&](double q) { return us[static_cast<std::size_t>(q * (us.size() - 1))]; };
  state.counters["median_us"] = pct(0.5);
  state.counters["p99_us"] = pct(0.99);
  state.counters["cells"] = static_cast<double>(xs.size());
}

void BM_BoundMapCell(benchmark::State& state) { run(state, Part::kBoth); }
void BM_EpsProp2(benchmark::State& state) { run(state, Part::kProp2); }
void BM_EpsFeasible(benchmark::State& state) { run(state, Part::kFeasible); }
// The plain bisection the default search reproduces (the reference).
void BM_BoundMapCellBisection(benchmark::State& state) {
  run(state, Part::kBoth, ha::ThresholdSearch::kBisection);
}
void BM_EpsFeasibleBisection(benchmark::State& state) {
  run(state, Part::kFeasible, ha::ThresholdSearch::kBisection);
}

}  // namespace

BENCHMARK(BM_BoundMapCell);
BENCHMARK(BM_EpsProp2);
BENCHMARK(BM_EpsFeasible);
BENCHMARK(BM_BoundMapCellBisection);
BENCHMARK(BM_EpsFeasibleBisection);
