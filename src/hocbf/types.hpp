#pragma once
// Fixed-size vector types shared by every concern.
#include <Eigen/Core>

namespace hocbf {

inline constexpr int kStateDim = 4;  // [x, y, v, theta]
inline constexpr int kInputDim = 2;  // [a, omega]
/// The largest input dimension the filter's solver layer is built for
/// (filter::ConditionSolverT<NU> is instantiated for NU = 1..kMaxInputDim).
inline constexpr int kMaxInputDim = 4;

using State = Eigen::Matrix<double, kStateDim, 1>;
using Input = Eigen::Matrix<double, kInputDim, 1>;
using Vec2 = Eigen::Vector2d;

}  // namespace hocbf
