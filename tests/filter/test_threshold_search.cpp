// Issue 11: the error-bound searches by Brent's bracket and the replayed
// bisection give the same doubles as the plain bisection (kept as
// ThresholdSearch::kBisection, the reference), on the bound-map grids of the
// paper (Fig. 4a, 4b, 5; analytic constants), with sampled constants, with two
// obstacles (SLSQP's epigraph), and at tolerances from coarse to 0.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "hocbf/analysis/error_bounds.hpp"
#include "hocbf/filter/filter_problem.hpp"
#include "hocbf/sim/scenario_loading.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace ha = hocbf::analysis;
namespace hf = hocbf::filter;

namespace {

struct GridResult {
  int cells = 0, compared = 0;
  double max_difference = 0.0;
};

GridResult compare_on_grid(const std::string& file, const std::vector<std::string>& sets, int count,
                           double tolerance) {
  const auto s = hocbf::sim::load_scenario(file, sets).scenario;
  const auto owner = hocbf::systems::make_filter_problem(s);
  hf::FilterProblem& problem = *owner;
  const auto& g = s.bound_map;
  ha::BisectionSettings brent{g.eps_max, tolerance};
  ha::BisectionSettings bisection = brent;
  bisection.search = ha::ThresholdSearch::kBisection;
  GridResult out;
  hocbf::StateVector x = g.fixed;
  for (int j = 0; j < count; ++j) {
    for (int i = 0; i < count; ++i) {
      x(g.components[0]) = g.axes[0].min + (g.axes[0].max - g.axes[0].min) * i / (count - 1);
      x(g.components[1]) = g.axes[1].min + (g.axes[1].max - g.axes[1].min) * j / (count - 1);
      ++out.cells;
      const auto f_new = ha::eps_feasible(problem, x, brent);
      const auto f_old = ha::eps_feasible(problem, x, bisection);
      const auto p_new = ha::eps_prop2(problem, x, brent);
      const auto p_old = ha::eps_prop2(problem, x, bisection);
      EXPECT_EQ(f_new.has_value(), f_old.has_value());
      EXPECT_EQ(p_new.has_value(), p_old.has_value());
      if (!f_new || !f_old || !p_new || !p_old) continue;
      ++out.compared;
      const double d = std::max(std::abs(*f_new - *f_old), std::abs(*p_new - *p_old));
      out.max_difference = std::max(out.max_difference, d);
      EXPECT_LE(std::abs(*f_new - *f_old), 1e-9)
          << file << " cell " << x.transpose() << ": brent " << *f_new << ", bisection " << *f_old;
      EXPECT_LE(std::abs(*p_new - *p_old), 1e-9)
          << file << " cell " << x.transpose() << ": brent " << *p_new << ", bisection " << *p_old;
    }
  }
  std::cout << "  " << file.substr(file.rfind('/') + 1) << ": " << out.compared << " of "
            << out.cells << " cells compared, largest difference " << out.max_difference << "\n";
  return out;
}

const std::string kPaper = HOCBF_SOURCE_DIR "/configs/paper/";

}  // namespace

TEST(ThresholdSearch, PaperBoundMapsEqualTheBisection) {
  for (const char* file : {"fig4a_bound_map", "fig4b_bound_map", "fig5_bound_map_high_limits"}) {
    const auto r = compare_on_grid(kPaper + file + ".yaml", {}, 41, 1e-6);
    EXPECT_GT(r.compared, 1000) << file;
  }
}

TEST(ThresholdSearch, SampledConstantsAndTwoObstaclesEqualTheBisection) {
  compare_on_grid(kPaper + "fig4a_bound_map.yaml", {"filter.lipschitz.mode=sampled"}, 11, 1e-6);
  const auto r = compare_on_grid(
      kPaper + "fig4a_bound_map.yaml",
      {"obstacles=[{center: [10, 12], radius: 2}, {center: [14, 8], radius: 1.5}]"}, 21, 1e-6);
  EXPECT_GT(r.compared, 300);
}

TEST(ThresholdSearch, EveryToleranceEqualsTheBisection) {
  for (const double tol : {1e-2, 1e-4, 1e-9, 1e-13, 0.0}) {
    compare_on_grid(kPaper + "fig4a_bound_map.yaml", {}, 7, tol);
  }
}
