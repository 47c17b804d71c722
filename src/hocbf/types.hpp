#pragma once
// Fixed-size vector types shared by every concern.
#include <Eigen/Core>

namespace hocbf {

inline constexpr int kStateDim = 4;  // [x, y, v, theta]
inline constexpr int kInputDim = 2;  // [a, omega]

using State = Eigen::Matrix<double, kStateDim, 1>;
using Input = Eigen::Matrix<double, kInputDim, 1>;
using Vec2 = Eigen::Vector2d;

}  // namespace hocbf
