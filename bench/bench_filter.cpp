// One safety-filter solve, one obstacle (the paper's: centre (10, 12), D = 2),
// over a fixed set of realistic estimates: outside the obstacle within 8 m of
// its centre, 0.5..10 m/s, heading roughly at it, so that many solves have an
// active constraint. Each solve is timed on its own; the counters report the
// median and the 99th percentile in microseconds, and the share of solves
// that needed SLSQP (slsqp_frac), had an active condition (active_frac) or
// were infeasible. The *Active variants keep only the estimates where SLSQP
// must run and a solution exists. The *Exact variants time filter.solver:
// exact on the same estimates (the active ones judged by the SLSQP filter).
// BM_CascadeOneInput times the one-input cascade (the adaptive cruise
// control's wheel force, |F| <= 4856 N) on fixed random conditions of that
// scale: closed forms only, no SLSQP.
//
//   build/bin/bench_filter --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "filter_bench_cases.hpp"
#include "hocbf/filter/projection_cascade.hpp"
#include "hocbf/filter/safety_filter.hpp"
#include "hocbf/sim/scenario_loading.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace cfg = hocbf::config;
namespace hf = hocbf::filter;

namespace {

using Case = hocbf::bench::FilterCase;

std::vector<Case> make_cases(int n) { return hocbf::bench::filter_bench_cases(n); }

enum class Subset { kAll, kActiveFeasible };

/// Median, 99th percentile and maximum of per-solve times into the counters.
void report_times(benchmark::State& state, std::vector<double>& us) {
  if (us.empty()) return;
  std::sort(us.begin(), us.end());
  auto pct = [&](double q) { return us[static_cast<size_t>(q * (us.size() - 1))]; };
  state.counters["median_us"] = pct(0.5);
  state.counters["p99_us"] = pct(0.99);
  state.counters["max_us"] = us.back();
}

void run_scenario(benchmark::State& state, cfg::Scenario s, Subset subset,
                  hf::FilterSolver solver = hf::FilterSolver::kSlsqp) {
  std::vector<Case> cases = make_cases(4096);
  if (subset == Subset::kActiveFeasible) {
    // keep the solves where SLSQP has to run and a solution exists (judged by
    // the SLSQP filter for either solver, so both time the same estimates)
    auto slsqp = hocbf::systems::make_safety_filter(s);
    std::vector<Case> kept;
    for (const Case& c : cases) {
      slsqp->reset();
      const auto& r = slsqp->filter(c.x, c.u_perf);
      if (r.status == hf::FilterStatus::kSolved && r.iterations > 0) kept.push_back(c);
    }
    cases.swap(kept);
  }
  s.filter.solver = solver;
  auto filter = hocbf::systems::make_safety_filter(s);
  std::vector<double> us;
  us.reserve(1 << 20);
  long slsqp = 0, active = 0, infeasible = 0, solves = 0;
  size_t k = 0;
  for (auto _ : state) {
    const Case& c = cases[k++ % cases.size()];
    if (k % cases.size() == 0) filter->reset();
    const auto t0 = std::chrono::steady_clock::now();
    const hf::FilterResult& r = filter->filter(c.x, c.u_perf);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(r.u.data());
    if (us.size() < us.capacity()) {
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    slsqp += r.status == hf::FilterStatus::kSolved && r.iterations > 0;
    active += r.status == hf::FilterStatus::kSolved && r.stage != hf::FilterStage::kFastPath;
    infeasible += r.status != hf::FilterStatus::kSolved;
    ++solves;
  }
  if (us.empty()) return;
  report_times(state, us);
  state.counters["slsqp_frac"] = static_cast<double>(slsqp) / solves;
  state.counters["active_frac"] = static_cast<double>(active) / solves;
  state.counters["infeasible_frac"] = static_cast<double>(infeasible) / solves;
}

void run(benchmark::State& state, cfg::FilterType type, double eps, Subset subset,
         hf::FilterSolver solver = hf::FilterSolver::kSlsqp) {
  cfg::Scenario s;
  s.filter.type = type;
  s.filter.epsilon = eps;
  run_scenario(state, std::move(s), subset, solver);
}

// Issue 23's side by side: the filter of the paper's Fig. 2 scenario with the
// compiled unicycle (configs/paper/fig2_homrcbf.yaml) and with the unicycle
// written as an expression system (configs/examples/expression/unicycle.yaml),
// both with sampled Lipschitz constants (the only automatic ones an
// expression system has), on the same estimates as above (target:
// expression / compiled <= 2 per solve). OVERRIDES are --set lines.
void run_file(benchmark::State& state, const char* file, std::vector<std::string> overrides) {
  overrides.push_back("filter.lipschitz.mode=sampled");
  run_scenario(
      state,
      hocbf::sim::load_scenario(std::string(HOCBF_SOURCE_DIR) + "/" + file, overrides).scenario,
      Subset::kAll);
}
constexpr const char* kFig2Compiled = "configs/paper/fig2_homrcbf.yaml";
constexpr const char* kFig2Expression = "configs/examples/expression/unicycle.yaml";
void BM_FilterFig2HocbfCompiled(benchmark::State& state) {
  run_file(state, kFig2Compiled, {"filter.type=hocbf"});
}
void BM_FilterFig2HocbfExpression(benchmark::State& state) {
  run_file(state, kFig2Expression, {"filter.type=hocbf"});
}
void BM_FilterFig2HoMrCbfCompiled(benchmark::State& state) { run_file(state, kFig2Compiled, {}); }
void BM_FilterFig2HoMrCbfExpression(benchmark::State& state) {
  run_file(state, kFig2Expression, {});
}

void BM_FilterHocbf(benchmark::State& state) {
  run(state, cfg::FilterType::kHocbf, 0.0, Subset::kAll);
}
void BM_FilterHocbfActive(benchmark::State& state) {
  run(state, cfg::FilterType::kHocbf, 0.0, Subset::kActiveFeasible);
}
void BM_FilterHoMrCbf(benchmark::State& state) {
  run(state, cfg::FilterType::kHoMrCbf, 1.0, Subset::kAll);
}
void BM_FilterHoMrCbfActive(benchmark::State& state) {
  run(state, cfg::FilterType::kHoMrCbf, 1.0, Subset::kActiveFeasible);
}
void BM_FilterHoMrCbfSmallEps(benchmark::State& state) {
  run(state, cfg::FilterType::kHoMrCbf, 0.2, Subset::kAll);
}
// filter.solver: exact on the same estimates.
void BM_FilterHocbfExact(benchmark::State& state) {
  run(state, cfg::FilterType::kHocbf, 0.0, Subset::kAll, hf::FilterSolver::kExact);
}
void BM_FilterHocbfActiveExact(benchmark::State& state) {
  run(state, cfg::FilterType::kHocbf, 0.0, Subset::kActiveFeasible, hf::FilterSolver::kExact);
}
void BM_FilterHoMrCbfExact(benchmark::State& state) {
  run(state, cfg::FilterType::kHoMrCbf, 1.0, Subset::kAll, hf::FilterSolver::kExact);
}
void BM_FilterHoMrCbfActiveExact(benchmark::State& state) {
  run(state, cfg::FilterType::kHoMrCbf, 1.0, Subset::kActiveFeasible, hf::FilterSolver::kExact);
}

void BM_CascadeOneInput(benchmark::State& state) {
  // Two barriers (say, a headway and a speed limit) at ACC scale.
  constexpr int kBarriers = 2;
  const double f_max = 0.3 * 1650.0 * 9.81;
  using Vec1 = hf::InputT<1>;
  struct Case1 {
    std::array<hf::BarrierConditionT<1>, kBarriers> c;
    Vec1 u_perf;
  };
  std::mt19937 rng(2025);
  std::uniform_real_distribution<double> U(-1.0, 1.0), P(0.0, 1.0);
  std::vector<Case1> cases(4096);
  for (Case1& k : cases) {
    for (auto& b : k.c) {
      b.F = 10.0 * U(rng);
      b.G(0) = 2e-3 * U(rng);
      b.l_sum = 2.0 * P(rng);
      b.l_g = 1e-3 * P(rng);
    }
    k.u_perf(0) = 1.2 * f_max * U(rng);
  }
  hf::ProjectionCascade<1> cascade(kBarriers, Vec1(-f_max), Vec1(f_max), 1e-10, 200);
  const double eps = 0.5;
  std::vector<double> us;
  us.reserve(1 << 20);
  long projected = 0, infeasible = 0, solves = 0;
  size_t k = 0;
  for (auto _ : state) {
    const Case1& c = cases[k++ % cases.size()];
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = cascade.solve(c.c.data(), eps, c.u_perf, nullptr);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(r.u.data());
    if (us.size() < us.capacity()) {
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    projected += r.stage == hf::FilterStage::kExactProjection;
    infeasible += r.status != hf::FilterStatus::kSolved;
    ++solves;
  }
  report_times(state, us);
  state.counters["projected_frac"] = static_cast<double>(projected) / solves;
  state.counters["infeasible_frac"] = static_cast<double>(infeasible) / solves;
}

}  // namespace

BENCHMARK(BM_FilterHocbf);
BENCHMARK(BM_FilterHocbfActive);
BENCHMARK(BM_FilterHoMrCbf);
BENCHMARK(BM_FilterHoMrCbfActive);
BENCHMARK(BM_FilterHoMrCbfSmallEps);
BENCHMARK(BM_FilterHocbfExact);
BENCHMARK(BM_FilterHocbfActiveExact);
BENCHMARK(BM_FilterHoMrCbfExact);
BENCHMARK(BM_FilterHoMrCbfActiveExact);
BENCHMARK(BM_CascadeOneInput);
BENCHMARK(BM_FilterFig2HocbfCompiled);
BENCHMARK(BM_FilterFig2HocbfExpression);
BENCHMARK(BM_FilterFig2HoMrCbfCompiled);
BENCHMARK(BM_FilterFig2HoMrCbfExpression);
