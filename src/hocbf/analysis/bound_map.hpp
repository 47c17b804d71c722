#pragma once
// The error-bound map (Figs. 4 and 5 of the paper): at every cell of the
// scenario's bound_map grid, the state (x, y, v, theta) and its two bounds,
// eps_prop2 and eps_feasible (error_bounds.hpp). Rows run over the second
// axis (outer) and the first (inner, fastest); the axes are two state
// components in state order (x and y for the unicycle). Cells are split over threads, each with its
// own FilterProblem; the result does not depend on the thread count.
#include <optional>
#include <string>
#include <vector>

#include "hocbf/config/scenario.hpp"

namespace hocbf::analysis {

struct BoundCell {
  double x = 0.0;                      ///< the first axis' value
  double y = 0.0;                      ///< the second axis' value
  std::optional<double> eps_prop2;     ///< empty inside an obstacle
  std::optional<double> eps_feasible;  ///< empty inside an obstacle
};

struct BoundMap {
  std::vector<BoundCell> cells;
  double wall_s = 0.0;
};

/// Evaluates the map on THREADS threads (>= 1). Interrupted when a stop is
/// requested (checked before each row of cells).
BoundMap compute_bound_map(const config::Scenario& scenario, int threads);

/// bound_map.csv: the two axes' state names, eps_prop2, eps_feasible (both
/// empty inside an obstacle); for the unicycle x,y,eps_prop2,eps_feasible.
std::string bound_map_csv(const BoundMap& map, const config::Scenario& scenario);
/// bound_map.yaml: the map's setting (v, theta, limits, obstacles, class-K,
/// Lipschitz mode, grid) and statistics of both bounds over the cells.
std::string bound_map_yaml(const BoundMap& map, const config::Scenario& scenario);

}  // namespace hocbf::analysis
