// The paper's claims (Section IV, Figs. 1 to 5) as regression tests, on the
// scenarios of configs/paper/. Each trajectory claim is checked on the
// scenario and on neighbours (start, radius and bias direction moved a
// little), so that it does not hinge on a knife-edge choice.
// docs/paper-reproduction.md reports the numbers behind these tests.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "hocbf/analysis/bound_map.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sim/scenario_loading.hpp"

namespace hocbf {
namespace {

std::string paper(const std::string& name) {
  return std::string(HOCBF_SOURCE_DIR) + "/configs/paper/" + name;
}

sim::RunSummary run(const std::string& file, const std::vector<std::string>& sets) {
  const sim::LoadedScenario loaded = sim::load_scenario(file, sets);
  sim::ClosedLoop loop(loaded.scenario);
  return loop.run().summary;
}

// The neighbours each trajectory claim must also hold on.
const std::vector<std::vector<std::string>> kNeighbours = {
    {},
    {"initial_state.y=9.7"},
    {"initial_state.y=10.3"},
    {"obstacles.0.radius=1.8"},
    {"obstacles.0.radius=2.2"},
    {"sensing.error.bias={x: 0.2588, y: -0.9659}"},   // bias direction turned by +15 deg
    {"sensing.error.bias={x: -0.2588, y: -0.9659}"},  // and by -15 deg
};

std::string describe(const std::vector<std::string>& sets) {
  std::string s = "scenario";
  for (const auto& x : sets) s += " --set " + x;
  return s;
}

TEST(PaperFig1, HocbfKeepsTheEstimateOutsideButTheTrueRobotEnters) {
  for (const auto& sets : kNeighbours) {
    const sim::RunSummary s = run(paper("fig1_hocbf.yaml"), sets);
    EXPECT_GT(s.min_distance_hat, 0.0) << describe(sets);
    EXPECT_TRUE(s.collided) << describe(sets) << ": min_distance " << s.min_distance;
    EXPECT_LT(s.min_distance, 0.0) << describe(sets);
    EXPECT_EQ(s.infeasible_steps, 0) << describe(sets);
  }
}

TEST(PaperFig2, HoMrCbfKeepsTheTrueRobotAndTheErrorSetOutside) {
  const double eps = 1.0;
  for (const auto& sets : kNeighbours) {
    const sim::RunSummary s = run(paper("fig2_homrcbf.yaml"), sets);
    EXPECT_FALSE(s.collided) << describe(sets);
    EXPECT_GT(s.min_distance, 0.0) << describe(sets);
    // The error set, the eps-disk around the estimate, stays outside too.
    EXPECT_GE(s.min_distance_hat, eps) << describe(sets);
    EXPECT_EQ(s.infeasible_steps, 0) << describe(sets);
  }
}

TEST(PaperFig3, EveryPenaltyIsSafeAndTheClosestApproachShrinksWithThePenalty) {
  // The paper says conservativeness grows with the penalty; here the closest
  // approach falls as p grows (docs/paper-reproduction.md explains why).
  double previous = std::numeric_limits<double>::infinity();
  for (const char* p : {"0.75", "1", "1.5", "2", "3", "5"}) {
    const sim::RunSummary s =
        run(paper("fig2_homrcbf.yaml"), {std::string("filter.class_k.penalty=") + p});
    EXPECT_FALSE(s.collided) << "p = " << p;
    EXPECT_GE(s.min_distance_hat, 1.0) << "p = " << p;
    EXPECT_LT(s.min_distance, previous) << "p = " << p;
    previous = s.min_distance;
  }
}

// Mean of a bound over the cells left (x < xo) and right (x > xo) of the
// obstacle's centre, within the obstacle's band of rows |y - yo| <= 4.
struct SideMeans {
  double left = 0.0, right = 0.0;
};
SideMeans side_means(const analysis::BoundMap& map, bool feasible_bound) {
  double sum[2] = {0, 0};
  int n[2] = {0, 0};
  for (const auto& c : map.cells) {
    const auto& b = feasible_bound ? c.eps_feasible : c.eps_prop2;
    if (!b || std::abs(c.y - 12.0) > 4.0 || c.x == 10.0) continue;
    const int side = c.x < 10.0 ? 0 : 1;
    sum[side] += *b;
    ++n[side];
  }
  return {sum[0] / n[0], sum[1] / n[1]};
}

analysis::BoundMap coarse_map(const std::string& file, const std::vector<std::string>& sets = {}) {
  std::vector<std::string> all = {"bound_map.x=[0, 20, 41]", "bound_map.y=[2, 22, 41]"};
  all.insert(all.end(), sets.begin(), sets.end());
  return analysis::compute_bound_map(sim::load_scenario(file, all).scenario, 2);
}

TEST(PaperFig4, TheBoundIsLowestOnTheSideTheRobotApproachesFrom) {
  const analysis::BoundMap right_moving = coarse_map(paper("fig4a_bound_map.yaml"));
  const analysis::BoundMap left_moving = coarse_map(paper("fig4b_bound_map.yaml"));
  for (bool feasible : {false, true}) {
    const SideMeans a = side_means(right_moving, feasible);
    const SideMeans b = side_means(left_moving, feasible);
    EXPECT_LT(a.left, a.right) << (feasible ? "eps_feasible" : "eps_prop2") << ", theta = 0";
    EXPECT_GT(b.left, b.right) << (feasible ? "eps_feasible" : "eps_prop2") << ", theta = pi";
  }
}

TEST(PaperFig5, LargerLimitsLowerProposition2OnlyDownstreamAndNeverTheExactBound) {
  // The paper: larger limits give a lower bound over most of the map. Here
  // (analytic Lipschitz constants) Proposition 2 falls with larger limits on
  // a minority of cells, mostly downstream of the obstacle (x > xo, where the
  // robot moves away), and rises on the approach side; the exact bound never
  // falls. docs/paper-reproduction.md explains it from A(r).
  const analysis::BoundMap low = coarse_map(paper("fig4a_bound_map.yaml"));
  const analysis::BoundMap high = coarse_map(paper("fig5_bound_map_high_limits.yaml"));
  ASSERT_EQ(low.cells.size(), high.cells.size());
  int cells[2] = {0, 0}, prop2_lower[2] = {0, 0}, feasible_lower = 0;
  for (std::size_t i = 0; i < low.cells.size(); ++i) {
    if (!low.cells[i].eps_prop2) continue;
    const int side = low.cells[i].x < 10.0 ? 0 : 1;
    ++cells[side];
    if (*high.cells[i].eps_prop2 < *low.cells[i].eps_prop2 - 1e-9) ++prop2_lower[side];
    // A larger box can only keep or enlarge the feasible set.
    if (*high.cells[i].eps_feasible < *low.cells[i].eps_feasible - 1e-5) ++feasible_lower;
  }
  const double left = double(prop2_lower[0]) / cells[0];
  const double right = double(prop2_lower[1]) / cells[1];
  const double all = double(prop2_lower[0] + prop2_lower[1]) / (cells[0] + cells[1]);
  EXPECT_LT(all, 0.5) << "Proposition 2 lower on " << all * 100 << "% of cells";
  EXPECT_LT(left, 0.2) << left;
  EXPECT_GT(right, 0.4) << right;
  EXPECT_EQ(feasible_lower, 0);
}

TEST(PaperMrCbf, CannotBeAppliedToThisBarrierAndValidateSaysWhy) {
  try {
    sim::load_scenario(paper("fig2_homrcbf.yaml"), {"filter.type=mr-cbf"});
    FAIL() << "mr-cbf accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("filter.type"), std::string::npos) << m;
    EXPECT_NE(m.find("relative degree 2"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace hocbf
