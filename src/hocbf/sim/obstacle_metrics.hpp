#pragma once
// Distances from a position to the obstacles, used for outputs and summaries
// (the filter has its own barrier objects).
#include <algorithm>
#include <limits>
#include <vector>

#include "hocbf/config/scenario.hpp"

namespace hocbf::sim {

/// Smallest h_i = |p - c_i|^2 - D_i^2 over the obstacles (+inf without obstacles).
inline double min_barrier(const std::vector<config::Obstacle>& obstacles, const Vec2& p) {
  double h = std::numeric_limits<double>::infinity();
  for (const auto& o : obstacles)
    h = std::min(h, (p - o.center).squaredNorm() - o.radius * o.radius);
  return h;
}

/// Smallest |p - c_i| - D_i over the obstacles (+inf without obstacles), in m.
inline double min_distance(const std::vector<config::Obstacle>& obstacles, const Vec2& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& o : obstacles) d = std::min(d, (p - o.center).norm() - o.radius);
  return d;
}

}  // namespace hocbf::sim
