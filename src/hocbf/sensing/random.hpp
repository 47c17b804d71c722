#pragma once
// Platform-independent random draws for the sensing models. std::mt19937_64 is
// fully specified by the standard, but std::uniform_real_distribution and libm's
// sin/cos are not bit-identical across standard libraries; these helpers use
// only the raw engine output and IEEE-exact operations (+, *, /, sqrt), so a
// seed gives the same bytes on every conforming machine.
#include <Eigen/Core>
#include <random>

#include "hocbf/types.hpp"

namespace hocbf::sensing {

/// Up to four error components.
inline constexpr int kMaxErrorDim = 4;
using ErrorVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxErrorDim, 1>;

/// Uniform in [0, 1): the top 53 bits of one engine draw, times 2^-53.
double uniform01(std::mt19937_64& engine);

/// Uniform by volume in the closed unit ball of DIM (1..4) dimensions, by
/// rejection from the cube [-1, 1)^dim. Equivalent in law to the polar
/// construction, without the trigonometry.
ErrorVector uniform_in_unit_ball(std::mt19937_64& engine, int dim);

/// Uniform direction on the unit sphere of DIM dimensions: a ball sample,
/// normalised. Samples closer than 1e-6 to the centre are rejected too, so
/// the normalisation keeps full precision.
ErrorVector uniform_unit_direction(std::mt19937_64& engine, int dim);

/// The plane's cases (dim 2), as the paper's studies use them.
Vec2 uniform_in_unit_disk(std::mt19937_64& engine);
Vec2 uniform_unit_direction(std::mt19937_64& engine);

/// The natural logarithm of X > 0 from +, -, *, / and frexp only (no libm):
/// X = m 2^k with m in [sqrt(1/2), sqrt(2)), log m = 2 atanh((m - 1) / (m + 1))
/// by its series to 1e-17 (|s| < 0.172). Within 2 ulp of std::log and the
/// same bytes on every IEEE machine, which libm's log does not promise.
double portable_log(double x);

/// A standard normal draw by Marsaglia's polar method on uniform01 (two
/// uniforms a candidate, accepted with probability pi / 4), with
/// portable_log and sqrt: the same bytes on every machine, which
/// std::normal_distribution does not promise. Each call consumes a whole
/// accepted pair and returns its first value (no state between calls).
double standard_normal(std::mt19937_64& engine);

}  // namespace hocbf::sensing
