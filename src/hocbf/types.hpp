#pragma once
// Vector types shared by every concern.
//
// A system's own code works on fixed-size vectors of its dimensions (see
// model/system.hpp). Where a value crosses from one component to another at
// run time (estimates, inputs, rows of outputs) it is a StateVector or an
// InputVector: dynamically sized, but with a fixed maximum, so Eigen keeps
// them on the stack and the per-step loop never allocates.
#include <Eigen/Core>

namespace hocbf {

/// The largest state and input dimensions a registered system may have
/// (filter::ConditionSolverT<NU> is instantiated for NU = 1..kMaxInputDim).
inline constexpr int kMaxStateDim = 12;
inline constexpr int kMaxInputDim = 4;

using StateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStateDim, 1>;
using InputVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxInputDim, 1>;

// The paper's unicycle, x = [x, y, v, theta] and u = [a, omega], in fixed
// size: its analytic Lipschitz constants and the tests of its math use them.
inline constexpr int kStateDim = 4;
inline constexpr int kInputDim = 2;
using State = Eigen::Matrix<double, kStateDim, 1>;
using Input = Eigen::Matrix<double, kInputDim, 1>;
using Vec2 = Eigen::Vector2d;

}  // namespace hocbf
