#include "hocbf/robust/ball_samples.hpp"

#include <stdexcept>

namespace hocbf::robust {
namespace {

double halton(int index, int base) {
  double f = 1.0, r = 0.0;
  for (int i = index; i > 0; i /= base) {
    f /= base;
    r += f * (i % base);
  }
  return r;
}

}  // namespace

BallSamples::BallSamples(int dim, int count) : dim_(dim) {
  if (dim < 1 || dim > 4 || count < 1) throw std::invalid_argument("BallSamples: bad size");
  constexpr int kBases[] = {2, 3, 5, 7};
  points_.reserve(static_cast<std::size_t>(count));
  points_.push_back(Eigen::Vector4d::Zero());
  bool on_sphere = true;
  for (int k = 1; static_cast<int>(points_.size()) < count; ++k) {
    Eigen::Vector4d p = Eigen::Vector4d::Zero();
    for (int j = 0; j < dim; ++j) p(j) = 2.0 * halton(k, kBases[j]) - 1.0;
    const double r = p.norm();
    if (on_sphere) {
      if (r < 1e-9) continue;
      points_.push_back(p / r);
      on_sphere = false;
    } else {
      if (r > 1.0) continue;  // rejection keeps the interior points uniform
      points_.push_back(p);
      on_sphere = true;
    }
  }
}

}  // namespace hocbf::robust
