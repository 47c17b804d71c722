// Issue 9, finding 2: the error-bound bisection ends whatever the tolerance.
// It used to loop while hi - lo > tolerance, which never becomes false when
// the tolerance is below the spacing of doubles at the bound (1e-16 with
// eps_max = 10: `bound-map` spun forever). Each computation runs in a child
// process so that a regression fails the test after a few seconds instead of
// hanging the suite.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <thread>

#include "hocbf/analysis/error_bounds.hpp"
#include "hocbf/config/scenario.hpp"
#include "hocbf/filter/filter_problem.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace ha = hocbf::analysis;
namespace hf = hocbf::filter;
namespace cfg = hocbf::config;
using hocbf::State;

namespace {

// True when FN returns within SECONDS (run in a forked child, killed after).
bool finishes_within(double seconds, const std::function<void()>& fn) {
  const pid_t child = ::fork();
  if (child == 0) {
    fn();
    std::_Exit(0);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (::waitpid(child, &status, WNOHANG) == child)
      return WIFEXITED(status) && WEXITSTATUS(status) == 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  return false;
}

cfg::Scenario paper_map() {
  cfg::Scenario s;  // Fig. 4a: HO-MR-CBF, analytic constants, obstacle (10, 12) r = 2
  s.filter.type = cfg::FilterType::kHoMrCbf;
  s.filter.epsilon = 1.0;
  return s;
}

const State kCell(5.0, 5.0, 10.0, 0.0);  // a cell with 0 < eps_feasible < eps_max

}  // namespace

TEST(BisectionEnds, ToleranceBelowTheSpacingOfDoublesStillEnds) {
  for (double tolerance : {1e-16, 1e-300, 0.0}) {
    SCOPED_TRACE(tolerance);
    const ha::BisectionSettings fine{10.0, tolerance};
    EXPECT_TRUE(finishes_within(20.0, [&] {
      const auto p_owner = hocbf::systems::make_filter_problem(paper_map());
      hf::FilterProblem& p = *p_owner;
      (void)ha::eps_feasible(p, kCell, fine);
      (void)ha::eps_prop2(p, kCell, fine);
    })) << "the bisection did not end";
  }
}

TEST(BisectionEnds, TheFinestBracketIsTwoAdjacentDoubles) {
  const auto problem_owner = hocbf::systems::make_filter_problem(paper_map());
  hf::FilterProblem& problem = *problem_owner;
  const ha::BisectionSettings finest{10.0, 0.0};
  ASSERT_TRUE(finishes_within(20.0, [&] { (void)ha::eps_feasible(problem, kCell, finest); }));
  const double lo = *ha::eps_feasible(problem, kCell, finest);
  ASSERT_GT(lo, 0.0);
  ASSERT_LT(lo, 10.0);
  // lo is feasible and the next double is not: nothing between them to try.
  const double hi = std::nextafter(lo, 11.0);
  EXPECT_TRUE(problem.feasibility(kCell, lo).feasible);
  EXPECT_FALSE(problem.feasibility(kCell, hi).feasible);
  // The default tolerance's answer is within its tolerance of it, from below.
  const double coarse = *ha::eps_feasible(problem, kCell, ha::BisectionSettings{10.0, 1e-6});
  EXPECT_LE(coarse, lo);
  EXPECT_GT(coarse, lo - 1e-6);
}
