#pragma once
// bound_map.*: the grid of the error-bound map over two state components; the
// other components are held at fixed values.
#include <array>
#include <string>
#include <vector>

#include "hocbf/types.hpp"

namespace hocbf::analysis {

struct GridAxis {
  double min = 0.0;
  double max = 20.0;
  int count = 101;
};

struct BoundMapSettings {
  /// The two state components the map spans (indices) and their grids. The
  /// unicycle's default: x in [0, 20] and y in [2, 22], 101 points each.
  std::array<int, 2> components{0, 1};
  std::array<GridAxis, 2> axes{GridAxis{0.0, 20.0, 101}, GridAxis{2.0, 22.0, 101}};
  /// The value of every state component at every cell (the axes' entries are
  /// overwritten per cell). The unicycle's default: v = 10 m/s, theta = 0.
  StateVector fixed = (StateVector(4) << 0.0, 0.0, 10.0, 0.0).finished();
  /// False until a scenario names two axes (the unicycle has the defaults above).
  bool configured = true;
  double eps_max = 10.0;        ///< upper end of the search for eps_feasible
  double eps_tolerance = 1e-6;  ///< the search stops when the bracket is this narrow
};

}  // namespace hocbf::analysis
