#include "hocbf/sensing/random.hpp"

#include <cmath>

namespace hocbf::sensing {

double uniform01(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

ErrorVector uniform_in_unit_ball(std::mt19937_64& engine, int dim) {
  ErrorVector p(dim);
  for (;;) {
    // 2u - 1 is exact: u is a multiple of 2^-53 in [0, 1).
    double r_sq = 0.0;
    for (int i = 0; i < dim; ++i) {
      p(i) = 2.0 * uniform01(engine) - 1.0;
      r_sq = i == 0 ? p(i) * p(i) : r_sq + p(i) * p(i);
    }
    if (r_sq <= 1.0) return p;
  }
}

ErrorVector uniform_unit_direction(std::mt19937_64& engine, int dim) {
  for (;;) {
    const ErrorVector p = uniform_in_unit_ball(engine, dim);
    const double r_sq = p.squaredNorm();
    if (r_sq >= 1e-12) return p / std::sqrt(r_sq);
  }
}

Vec2 uniform_in_unit_disk(std::mt19937_64& engine) { return uniform_in_unit_ball(engine, 2); }

Vec2 uniform_unit_direction(std::mt19937_64& engine) { return uniform_unit_direction(engine, 2); }

}  // namespace hocbf::sensing
