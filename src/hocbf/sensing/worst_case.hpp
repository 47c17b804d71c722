#pragma once
// The worst-case position error (DESIGN.md section 3, sensing.error.worst_case):
// of all errors of a given norm, the one that makes the estimate look farthest
// from the nearest obstacle's boundary, i.e. that pushes the estimated position
// straight away from that obstacle's centre.
#include <vector>

#include "hocbf/config/scenario.hpp"
#include "hocbf/types.hpp"

namespace hocbf::sensing {

/// Error e with |e| = magnitude along (p - c) / |p - c|, c the centre of the
/// obstacle with the smallest |p - c| - D (the first one on ties). When p is
/// exactly at that centre every direction is equally far from the boundary;
/// the error then points along +x, so the result stays deterministic.
/// Without obstacles the error is zero (make_sensing_model rejects worst_case
/// without obstacles, so a run never relies on that).
Vec2 worst_case_error(const Vec2& p, const std::vector<config::Obstacle>& obstacles,
                      double magnitude);

}  // namespace hocbf::sensing
