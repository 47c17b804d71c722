#pragma once
// Barrier values and distances of a position to the circular obstacles, used
// for outputs, summaries and the integrator's root functions (the filter has
// its own barrier objects, differentiated by dual numbers).
//
// h = dx^2 + dy^2 - D^2 is evaluated without cancellation: near the boundary
// the naive formula loses every digit (on a line tangent to the circle,
// dx^2 + dy^2 rounds to D^2 and h is exactly 0 over a whole stretch), which
// made CVODE's root finding stop with "root found at and very near t" and
// could give a distance of -4e-16 where h = 0. Here h is the exactly rounded
// value for the given dx, dy, D (error-free products by fma, error-free sums),
// exactly 0 only on the boundary, and the distance has the sign of h.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "hocbf/config/scenario.hpp"

namespace hocbf::sim {

namespace detail {
/// a + b = s + err exactly (Knuth's TwoSum); returns s.
inline double two_sum(double a, double b, double& err) {
  const double s = a + b;
  const double b_virtual = s - a;
  err = (a - (s - b_virtual)) + (b - b_virtual);
  return s;
}
}  // namespace detail

/// h = dx^2 + dy^2 - radius^2 for the offset (dx, dy) from the centre,
/// accurate to about one rounding of the result (no cancellation).
inline double circle_barrier(double dx, double dy, double radius) {
  const double xx = dx * dx;
  const double yy = dy * dy;
  const double rr = radius * radius;
  const double xx_err = std::fma(dx, dx, -xx);  // xx + xx_err = dx^2 exactly
  const double yy_err = std::fma(dy, dy, -yy);
  const double rr_err = std::fma(radius, radius, -rr);
  double sum_err = 0.0, diff_err = 0.0;
  const double sum = detail::two_sum(xx, yy, sum_err);
  const double diff = detail::two_sum(sum, -rr, diff_err);
  return diff + (((sum_err + diff_err) + (xx_err + yy_err)) - rr_err);
}

/// |(dx, dy)| - radius, with the sign of circle_barrier (h = dist (|d| + D)).
inline double boundary_distance(double dx, double dy, double radius) {
  const double norm = std::hypot(dx, dy);
  const double h = circle_barrier(dx, dy, radius);
  return std::isfinite(h) ? h / (norm + radius) : norm - radius;
}

/// Smallest h_i = |p - c_i|^2 - D_i^2 over the obstacles (+inf without obstacles).
inline double min_barrier(const std::vector<config::Obstacle>& obstacles, const Vec2& p) {
  double h = std::numeric_limits<double>::infinity();
  for (const auto& o : obstacles)
    h = std::min(h, circle_barrier(p.x() - o.center.x(), p.y() - o.center.y(), o.radius));
  return h;
}

/// Smallest |p - c_i| - D_i over the obstacles (+inf without obstacles), in m.
inline double min_distance(const std::vector<config::Obstacle>& obstacles, const Vec2& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& o : obstacles)
    d = std::min(d, boundary_distance(p.x() - o.center.x(), p.y() - o.center.y(), o.radius));
  return d;
}

}  // namespace hocbf::sim
