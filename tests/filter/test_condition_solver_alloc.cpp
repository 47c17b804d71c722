// No C++ heap allocation in a solve of the filter's solver layer once it is
// constructed, for one input (exact closed forms) and three inputs (SLSQP,
// nonnegative least squares, active-set Newton: all fixed-size). NLopt's own
// C allocations inside nlopt_optimize (malloc) are outside this count. (The
// unicycle's NU = 2 path is covered by SafetyFilter.NoHeapAllocationInOurSolvePath.)
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "../support/counting_new.hpp"
#include "hocbf/filter/projection_cascade.hpp"

namespace hf = hocbf::filter;

namespace {

template <int NU>
struct Case {
  std::vector<hf::BarrierConditionT<NU>> c;
  double eps;
  hf::InputT<NU> u_perf;
};

template <int NU>
std::vector<Case<NU>> make_cases(int n, int barriers) {
  std::mt19937 rng(NU);
  std::uniform_real_distribution<double> U(-1.0, 1.0), P(0.0, 1.0);
  std::vector<Case<NU>> cases(static_cast<size_t>(n));
  for (auto& k : cases) {
    k.c.resize(static_cast<size_t>(barriers));
    for (auto& b : k.c) {
      b.F = 2 * U(rng);
      for (int a = 0; a < NU; ++a) b.G(a) = 3 * U(rng);
      b.l_sum = 0.5 * P(rng);
      b.l_g = 2 * P(rng);
    }
    k.eps = P(rng);
    for (int a = 0; a < NU; ++a) k.u_perf(a) = 4 * U(rng);
  }
  return cases;
}

/// Solves every case (warm-started from the previous answer, as in a run)
/// and the solver's other entry points; returns the number of allocations.
template <int NU>
long allocations_of_solves(int* solved_by_search) {
  constexpr int kBarriers = 3;
  const auto cases = make_cases<NU>(400, kBarriers);
  hf::ProjectionCascade<NU> cascade(kBarriers, hf::InputT<NU>::Constant(-2.0),
                                    hf::InputT<NU>::Constant(2.0), 1e-10, 200);
  hf::InputT<NU> previous = hf::InputT<NU>::Zero();
  *solved_by_search = 0;
  const long before = hocbf::testing::g_allocations.load();
  for (const auto& k : cases) {
    const auto r = cascade.solve(k.c.data(), k.eps, k.u_perf, &previous);
    previous = r.u;
    *solved_by_search +=
        r.status == hf::FilterStatus::kSolved && r.stage != hf::FilterStage::kFastPath;
    auto& s = cascade.solver();
    s.polish(k.c.data(), k.eps, k.u_perf, r.u);
    s.satisfies_kkt(k.c.data(), k.eps, k.u_perf, r.u);
    s.certainly_infeasible(k.c.data(), k.eps);
    s.maximize_min_margin(k.c.data(), k.eps, k.u_perf);
  }
  return hocbf::testing::g_allocations.load() - before;
}

TEST(SolverAllocation, OneInputSolveDoesNotAllocate) {
  int searched = 0;
  EXPECT_EQ(allocations_of_solves<1>(&searched), 0);
  EXPECT_GT(searched, 50);  // the exact projection ran, not only the fast path
}

TEST(SolverAllocation, ThreeInputSolveDoesNotAllocate) {
  int searched = 0;
  EXPECT_EQ(allocations_of_solves<3>(&searched), 0);
  EXPECT_GT(searched, 50);
}

}  // namespace
