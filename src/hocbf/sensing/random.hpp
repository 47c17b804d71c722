#pragma once
// Platform-independent random draws for the sensing models. std::mt19937_64 is
// fully specified by the standard, but std::uniform_real_distribution and libm's
// sin/cos are not bit-identical across standard libraries; these helpers use
// only the raw engine output and IEEE-exact operations (+, *, /, sqrt), so a
// seed gives the same bytes on every conforming machine.
#include <random>

#include "hocbf/types.hpp"

namespace hocbf::sensing {

/// Uniform in [0, 1): the top 53 bits of one engine draw, times 2^-53.
double uniform01(std::mt19937_64& engine);

/// Uniform by area in the closed unit disk, by rejection from the square
/// [-1, 1)^2 (accepts pi/4 of the draws). Equivalent in law to r = sqrt(U),
/// phi = 2 pi U', without the trigonometry.
Vec2 uniform_in_unit_disk(std::mt19937_64& engine);

/// Uniform direction on the unit circle: a disk sample, normalised. Samples
/// closer than 1e-6 to the centre are rejected too, so the normalisation keeps
/// full precision.
Vec2 uniform_unit_direction(std::mt19937_64& engine);

}  // namespace hocbf::sensing
