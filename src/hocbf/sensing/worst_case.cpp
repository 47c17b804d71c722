#include "hocbf/sensing/worst_case.hpp"

#include <cmath>
#include <limits>

#include "hocbf/math/dual.hpp"

namespace hocbf::sensing {

namespace {
// Straight away from the circle's centre (+x at the centre itself).
Vec2 away_from(const Vec2& p, const barrier::CircleBarrier& circle, double magnitude) {
  const Vec2 away = p - circle.center;
  const double norm = away.norm();
  if (norm == 0.0) return Vec2(magnitude, 0.0);
  return (magnitude / norm) * away;
}
}  // namespace

Vec2 worst_case_error(const Vec2& p, const std::vector<barrier::CircleBarrier>& circles,
                      double magnitude) {
  const barrier::CircleBarrier* nearest = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (const barrier::CircleBarrier& o : circles) {
    const double distance = (p - o.center).norm() - o.radius;
    if (distance < best) {
      best = distance;
      nearest = &o;
    }
  }
  if (nearest == nullptr) return Vec2::Zero();  // no obstacle: nothing to hide from
  return away_from(p, *nearest, magnitude);
}

namespace {

// Distance to a barrier's boundary; for circles the planar form's own
// arithmetic, so that the choice of the nearest matches it exactly.
double distance_of(const barrier::AnyBarrier& b, const StateVector& x) {
  if (const auto* c = b.get_if<barrier::CircleBarrier>()) {
    return (Vec2(x(c->ix), x(c->iy)) - c->center).norm() - c->radius;
  }
  return b.distance(x.data(), 0.0);  // static barriers only (the reader refuses moving ones)
}

}  // namespace

ErrorVector worst_case_error(const StateVector& x, const std::vector<barrier::AnyBarrier>& barriers,
                             const std::vector<int>& components, double magnitude) {
  const int dim = static_cast<int>(components.size());
  ErrorVector e = ErrorVector::Zero(dim);
  const barrier::AnyBarrier* nearest = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& b : barriers) {
    const double d = distance_of(b, x);
    if (d < best) {
      best = d;
      nearest = &b;
    }
  }
  if (nearest == nullptr || dim == 0) return e;
  const auto* circle = nearest->get_if<barrier::CircleBarrier>();
  if (circle != nullptr && dim == 2 && components[0] == circle->ix && components[1] == circle->iy) {
    const Vec2 w = away_from(Vec2(x(circle->ix), x(circle->iy)), *circle, magnitude);
    e(0) = w.x();
    e(1) = w.y();
    return e;
  }
  // The gradient of h over the components, one dual evaluation each.
  using D = barrier::Dual<double>;
  Eigen::Matrix<D, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStateDim, 1> xd(x.size());
  for (int c = 0; c < dim; ++c) {
    for (int i = 0; i < x.size(); ++i) xd(i) = D(x(i), i == components[c] ? 1.0 : 0.0);
    e(c) = nearest->value<D>(xd).d;
  }
  double norm_sq = 0.0;  // by hand: GCC 12 misreads Eigen's vectorised norm here
  for (int c = 0; c < dim; ++c) norm_sq += e(c) * e(c);
  const double norm = std::sqrt(norm_sq);
  if (!(norm > 0.0) || !std::isfinite(norm)) {
    e.setZero();
    e(0) = magnitude;
    return e;
  }
  return (magnitude / norm) * e;
}

}  // namespace hocbf::sensing
