#include "hocbf/sensing/random.hpp"

#include <cmath>

namespace hocbf::sensing {

double uniform01(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

Vec2 uniform_in_unit_disk(std::mt19937_64& engine) {
  for (;;) {
    // 2u - 1 is exact: u is a multiple of 2^-53 in [0, 1).
    const double x = 2.0 * uniform01(engine) - 1.0;
    const double y = 2.0 * uniform01(engine) - 1.0;
    if (x * x + y * y <= 1.0) return Vec2(x, y);
  }
}

Vec2 uniform_unit_direction(std::mt19937_64& engine) {
  for (;;) {
    const Vec2 p = uniform_in_unit_disk(engine);
    const double r_sq = p.squaredNorm();
    if (r_sq >= 1e-12) return p / std::sqrt(r_sq);
  }
}

}  // namespace hocbf::sensing
