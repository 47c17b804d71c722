#pragma once
// The MPC's prediction model: one classical Runge-Kutta 4 step of a system
// over dt with the input held, the same zero-order hold the simulator applies.
// Written on the system's dynamics, templated on the scalar, and
// differentiated by forward automatic differentiation with a fixed-size
// derivative vector (no heap allocation).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <cstring>
#include <unsupported/Eigen/AutoDiff>

#include "hocbf/control/unread_states.hpp"
#include "hocbf/model/unicycle.hpp"
#include "hocbf/types.hpp"

namespace hocbf::control {

template <class Sys>
using StepStateJacobianT = Eigen::Matrix<double, Sys::kStateDim, Sys::kStateDim>;  ///< d x+ / d x
template <class Sys>
using StepInputJacobianT = Eigen::Matrix<double, Sys::kStateDim, Sys::kInputDim>;  ///< d x+ / d u

using StepStateJacobian = StepStateJacobianT<model::Unicycle>;
using StepInputJacobian = StepInputJacobianT<model::Unicycle>;

namespace detail {
inline bool same_bits(double a, double b) {
  std::uint64_t ia, ib;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  return ia == ib;
}
template <class D>
bool same_bits(const Eigen::AutoDiffScalar<D>& a, const Eigen::AutoDiffScalar<D>& b) {
  if (!same_bits(a.value(), b.value())) return false;
  for (int i = 0; i < a.derivatives().size(); ++i) {
    if (!same_bits(a.derivatives()(i), b.derivatives()(i))) return false;
  }
  return true;
}
/// k1 and k2 agree, bit for bit, on every component the dynamics read.
template <class Sys, class StateS>
bool same_where_read(const StateS& k1, const StateS& k2) {
  for (int i = 0; i < Sys::kStateDim; ++i) {
    if (!dynamics_ignore_state<Sys>(i) && !same_bits(k1(i), k2(i))) return false;
  }
  return true;
}
}  // namespace detail

/// x(t + dt) from x(t) under constant u, by one RK4 step of SYS.
template <class S, class Sys>
typename Sys::template StateT<S> rk4_step(const Sys& sys, const typename Sys::template StateT<S>& x,
                                          const typename Sys::template InputT<S>& u, double dt) {
  using StateS = typename Sys::template StateT<S>;
  const StateS k1 = sys.template dynamics<S>(x, u);
  const StateS x2 = x + k1 * (0.5 * dt);
  const StateS k2 = sys.template dynamics<S>(x2, u);
  const StateS x3 = x + k2 * (0.5 * dt);
  // x3 = x + k2 dt/2 and x2 = x + k1 dt/2 agree wherever k1 and k2 do; where
  // that covers every component the dynamics read, k3 = f(x3) is f(x2) = k2,
  // the same doubles, without evaluating it. That holds for every shipped
  // system but acc: their dynamics read only components whose rates are
  // inputs or constants (the heading, the speed), the same at x and at x2.
  // (It saves one of the four evaluations, and one sin/cos of the heading.)
  const StateS k3 =
      detail::same_where_read<Sys>(k1, k2) ? k2 : StateS(sys.template dynamics<S>(x3, u));
  const StateS x4 = x + k3 * dt;
  const StateS k4 = sys.template dynamics<S>(x4, u);
  return x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
}

/// The unicycle's step (the paper's robot).
template <class S>
model::Unicycle::StateT<S> rk4_step(const model::Unicycle::StateT<S>& x,
                                    const model::Unicycle::InputT<S>& u, double dt) {
  return rk4_step<S>(model::Unicycle{}, x, u, dt);
}

/// One RK4 step and its Jacobians A = d x+/d x, B = d x+/d u, by forward AD
/// with respect to every state and input component: the reference that
/// rk4_step_jacobian is tested against (tests/control/test_unread_states.cpp).
template <class Sys>
typename Sys::template StateT<double> rk4_step_jacobian_all_components(
    const Sys& sys, const typename Sys::template StateT<double>& x,
    const typename Sys::template InputT<double>& u, double dt, StepStateJacobianT<Sys>& a,
    StepInputJacobianT<Sys>& b) {
  constexpr int kN = Sys::kStateDim;
  constexpr int kU = Sys::kInputDim;
  constexpr int kVars = kN + kU;
  using Derivatives = Eigen::Matrix<double, kVars, 1>;
  using Ad = Eigen::AutoDiffScalar<Derivatives>;
  typename Sys::template StateT<Ad> xa;
  typename Sys::template InputT<Ad> ua;
  for (int i = 0; i < kN; ++i) xa(i) = Ad(x(i), kVars, i);
  for (int j = 0; j < kU; ++j) ua(j) = Ad(u(j), kVars, kN + j);
  const typename Sys::template StateT<Ad> next = rk4_step<Ad>(sys, xa, ua, dt);
  typename Sys::template StateT<double> out;
  for (int i = 0; i < kN; ++i) {
    out(i) = next(i).value();
    a.row(i) = next(i).derivatives().template head<kN>().transpose();
    b.row(i) = next(i).derivatives().template tail<kU>().transpose();
  }
  return out;
}

/// One RK4 step and its Jacobians A = d x+/d x, B = d x+/d u. The AD carries
/// derivatives only with respect to the inputs and the state components the
/// dynamics read (dynamics_ignore_state): the Dubins car's 2 of 4, the
/// unicycle's and the double integrator's 4 of 6, acc's 2 of 4. The column
/// of A for an unread component c is the unit vector e_c exactly: in the
/// all-components AD its entries are x(i)'s seed ([i == c], with +0) plus
/// (dt / 6) times a sum of derivatives built only from +0 seeds, which are
/// +-0, and 1 + -0 = 1, +0 + -0 = +0. Every other entry is computed by the
/// same operations on the same doubles (AD derivatives are componentwise).
/// So A, B and x+ are the bits of rk4_step_jacobian_all_components, which
/// UnreadStates.StepJacobianOnReadComponentsIsTheFullAdBitForBit checks,
/// whenever every intermediate value of the step is finite. Where one is not
/// (a non-finite input or read component, an overflow), the full AD's unread
/// columns can hold 0 * inf = NaN where these hold 0; the step is then
/// non-finite in x+, B or a read column too, which box_ddp's finiteness
/// checks (of the cost, of A and B, of the stage QP's step and gain) reject
/// either way. Flattened (every call inlined, the same operations): GCC left
/// Eigen's AutoDiff operators out of line here.
template <class Sys>
[[gnu::flatten]] typename Sys::template StateT<double> rk4_step_jacobian(
    const Sys& sys, const typename Sys::template StateT<double>& x,
    const typename Sys::template InputT<double>& u, double dt, StepStateJacobianT<Sys>& a,
    StepInputJacobianT<Sys>& b) {
  constexpr int kN = Sys::kStateDim;
  constexpr int kU = Sys::kInputDim;
  constexpr int kRead = read_count<Sys, dynamics_ignore_state<Sys>>();
  if constexpr (kRead == kN) {
    return rk4_step_jacobian_all_components(sys, x, u, dt, a, b);
  } else {
    constexpr int kVars = kRead + kU;
    constexpr std::array<int, kN> slot = read_slots<Sys, dynamics_ignore_state<Sys>>();
    using Derivatives = Eigen::Matrix<double, kVars, 1>;
    using Ad = Eigen::AutoDiffScalar<Derivatives>;
    typename Sys::template StateT<Ad> xa;
    typename Sys::template InputT<Ad> ua;
    for (int i = 0; i < kN; ++i) {
      xa(i) = slot[i] >= 0 ? Ad(x(i), kVars, slot[i]) : Ad(x(i), Derivatives::Zero());
    }
    for (int j = 0; j < kU; ++j) ua(j) = Ad(u(j), kVars, kRead + j);
    const typename Sys::template StateT<Ad> next = rk4_step<Ad>(sys, xa, ua, dt);
    typename Sys::template StateT<double> out;
    for (int i = 0; i < kN; ++i) {
      out(i) = next(i).value();
      for (int c = 0; c < kN; ++c) {
        a(i, c) = slot[c] >= 0 ? next(i).derivatives()(slot[c]) : (i == c ? 1.0 : 0.0);
      }
      b.row(i) = next(i).derivatives().template tail<kU>().transpose();
    }
    return out;
  }
}

inline State rk4_step_jacobian(const State& x, const Input& u, double dt, StepStateJacobian& a,
                               StepInputJacobian& b) {
  return rk4_step_jacobian(model::Unicycle{}, x, u, dt, a, b);
}

}  // namespace hocbf::control

namespace hocbf::control {

template <class Sys>
using StepHessianT = Eigen::Matrix<double, Sys::kStateDim + Sys::kInputDim,
                                   Sys::kStateDim + Sys::kInputDim>;  ///< over w = (x, u)

}  // namespace hocbf::control
