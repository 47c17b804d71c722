#include "hocbf/sensing/worst_case.hpp"

#include <limits>

namespace hocbf::sensing {

Vec2 worst_case_error(const Vec2& p, const std::vector<config::Obstacle>& obstacles,
                      double magnitude) {
  const config::Obstacle* nearest = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (const config::Obstacle& o : obstacles) {
    const double distance = (p - o.center).norm() - o.radius;
    if (distance < best) {
      best = distance;
      nearest = &o;
    }
  }
  if (nearest == nullptr) return Vec2::Zero();  // no obstacle: nothing to hide from
  const Vec2 away = p - nearest->center;
  const double norm = away.norm();
  if (norm == 0.0) return Vec2(magnitude, 0.0);
  return (magnitude / norm) * away;
}

}  // namespace hocbf::sensing
