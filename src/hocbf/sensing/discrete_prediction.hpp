#pragma once
// The estimators' prediction: one classical RK4 step of a system over the
// control period with the input that was applied over it held (the
// simulator's zero-order hold), and the step's Jacobian d x+ / d x by forward
// differentiation through the four stages, each stage's directional
// derivative from the system's dual-number JVP (model::System::dynamics_jvp).
#include <Eigen/Core>

#include "hocbf/model/system.hpp"
#include "hocbf/types.hpp"

namespace hocbf::sensing {

using StateMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                  kMaxStateDim, kMaxStateDim>;

/// x(t + dt) from x(t) under the constant input U, by one RK4 step.
StateVector rk4_predict(const model::System& system, const StateVector& x, const InputVector& u,
                        double dt);

/// The same step and its Jacobian F = d x+ / d x (state_dim x state_dim).
StateVector rk4_predict(const model::System& system, const StateVector& x, const InputVector& u,
                        double dt, StateMatrix& f);

}  // namespace hocbf::sensing
