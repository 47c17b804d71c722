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

double portable_log(double x) {
  int k = 0;
  double m = std::frexp(x, &k);  // x = m 2^k, m in [0.5, 1): exact
  if (m < 0.70710678118654752) {
    m *= 2.0;
    --k;
  }
  const double s = (m - 1.0) / (m + 1.0);
  const double s2 = s * s;
  // 2 (s + s^3/3 + ... + s^23/23): the next term is below 0.172^25 / 25.
  double series = 1.0 / 23.0;
  for (int j = 21; j >= 1; j -= 2) series = series * s2 + 1.0 / j;
  // ln 2 split as fdlibm's log does: k ln2_hi is exact for |k| < 2^11.
  constexpr double kLn2Hi = 0x1.62e42fee00000p-1;
  constexpr double kLn2Lo = 0x1.a39ef35793c76p-33;
  const double kd = static_cast<double>(k);
  return kd * kLn2Hi + (2.0 * s * series + kd * kLn2Lo);
}

double standard_normal(std::mt19937_64& engine) {
  for (;;) {
    const double u = 2.0 * uniform01(engine) - 1.0;
    const double v = 2.0 * uniform01(engine) - 1.0;
    const double r_sq = u * u + v * v;
    if (r_sq >= 1.0 || r_sq == 0.0) continue;
    return u * std::sqrt(-2.0 * portable_log(r_sq) / r_sq);
  }
}

Vec2 uniform_in_unit_disk(std::mt19937_64& engine) { return uniform_in_unit_ball(engine, 2); }

Vec2 uniform_unit_direction(std::mt19937_64& engine) { return uniform_unit_direction(engine, 2); }

}  // namespace hocbf::sensing
