#pragma once
// The worst-case error (sensing.error.worst_case): of all errors of a given
// norm on the error components, the one that makes the estimate look
// farthest from the nearest barrier's boundary. For a circle it pushes the
// estimated position straight away from the centre; for any other kind it
// follows the gradient of h over the error components (to first order the
// direction that raises h the most).
#include <vector>

#include "hocbf/barrier/barrier_kinds.hpp"
#include "hocbf/sensing/random.hpp"
#include "hocbf/types.hpp"

namespace hocbf::sensing {

/// Error e with |e| = magnitude on COMPONENTS, for the barrier with the
/// smallest distance() at x (the first one on ties). For a circle, along
/// (p - c) / |p - c| (+x of the components when p is exactly at the centre, so
/// the result stays deterministic); otherwise along the gradient of h over the
/// components (the first component when that gradient is zero). Without
/// barriers the error is zero (make_sensing_model refuses worst_case without
/// barriers, so a run never relies on that).
ErrorVector worst_case_error(const StateVector& x, const std::vector<barrier::AnyBarrier>& barriers,
                             const std::vector<int>& components, double magnitude);

/// The paper's planar form: position p and circles only.
Vec2 worst_case_error(const Vec2& p, const std::vector<barrier::CircleBarrier>& circles,
                      double magnitude);

}  // namespace hocbf::sensing
