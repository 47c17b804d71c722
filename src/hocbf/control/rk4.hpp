#pragma once
// The MPC's prediction model: one classical Runge-Kutta 4 step of the
// unicycle (eq. 17) over dt with the input held, the same zero-order hold the
// simulator applies. Written on Unicycle::dynamics, templated on the scalar,
// and differentiated by forward automatic differentiation with a fixed-size
// derivative vector (no heap allocation).
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "hocbf/model/unicycle.hpp"
#include "hocbf/types.hpp"

namespace hocbf::control {

using StepStateJacobian = Eigen::Matrix<double, kStateDim, kStateDim>;  ///< d x+ / d x
using StepInputJacobian = Eigen::Matrix<double, kStateDim, kInputDim>;  ///< d x+ / d u

/// x(t + dt) from x(t) under constant u, by one RK4 step.
template <class S>
model::Unicycle::StateT<S> rk4_step(const model::Unicycle::StateT<S>& x,
                                    const model::Unicycle::InputT<S>& u, double dt) {
  using M = model::Unicycle;
  using StateS = M::StateT<S>;
  const StateS k1 = M::dynamics<S>(x, u);
  const StateS x2 = x + k1 * (0.5 * dt);
  const StateS k2 = M::dynamics<S>(x2, u);
  const StateS x3 = x + k2 * (0.5 * dt);
  const StateS k3 = M::dynamics<S>(x3, u);
  const StateS x4 = x + k3 * dt;
  const StateS k4 = M::dynamics<S>(x4, u);
  return x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
}

/// One RK4 step and its Jacobians A = d x+/d x, B = d x+/d u.
inline State rk4_step_jacobian(const State& x, const Input& u, double dt, StepStateJacobian& a,
                               StepInputJacobian& b) {
  constexpr int kVars = kStateDim + kInputDim;
  using Derivatives = Eigen::Matrix<double, kVars, 1>;
  using Ad = Eigen::AutoDiffScalar<Derivatives>;
  model::Unicycle::StateT<Ad> xa;
  model::Unicycle::InputT<Ad> ua;
  for (int i = 0; i < kStateDim; ++i) xa(i) = Ad(x(i), kVars, i);
  for (int j = 0; j < kInputDim; ++j) ua(j) = Ad(u(j), kVars, kStateDim + j);
  const model::Unicycle::StateT<Ad> next = rk4_step<Ad>(xa, ua, dt);
  State out;
  for (int i = 0; i < kStateDim; ++i) {
    out(i) = next(i).value();
    a.row(i) = next(i).derivatives().template head<kStateDim>().transpose();
    b.row(i) = next(i).derivatives().template tail<kInputDim>().transpose();
  }
  return out;
}

}  // namespace hocbf::control
