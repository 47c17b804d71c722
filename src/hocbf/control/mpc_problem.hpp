#pragma once
// The MPC's finite-horizon optimal control problem in single-shooting form:
// the decision variables are the N inputs, the states follow by RK4 rollout
// from the estimate. evaluate() returns the cost and its exact gradient by a
// reverse (adjoint) sweep through the discretisation. docs/mpc.md writes the
// cost out for every kind of system:
//   planar with a speed (unicycle, double integrator): goal and speed terms;
//   planar without one (Dubins car): the goal term;
//   not planar, with a speed (acc): speed tracking, speed - speed_ref;
// plus effort and rate terms on every input. All storage is sized once in the
// constructor, so evaluate() never allocates.
#include <Eigen/Core>
#include <array>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

#include "hocbf/control/controller_settings.hpp"
#include "hocbf/control/goal_approach.hpp"
#include "hocbf/control/rk4.hpp"
#include "hocbf/control/unread_states.hpp"
#include "hocbf/model/system_traits.hpp"
#include "hocbf/model/unicycle.hpp"
#include "hocbf/types.hpp"

namespace hocbf::control {

struct MpcCostParameters {
  Vec2 goal{20.0, 20.0};           ///< m (planar systems)
  double speed_ref = 2.0;          ///< m/s, far from the goal
  double approach_distance = 2.0;  ///< m, see goal_approach.hpp
  MpcWeights weights;
};

template <class Sys>
class MpcProblemT {
 public:
  static constexpr int kN = Sys::kStateDim;
  static constexpr int kU = Sys::kInputDim;
  using StateFixed = typename Sys::template StateT<double>;
  using InputFixed = typename Sys::template InputT<double>;

  /// horizon >= 1 steps of step > 0 seconds; weights.effort and weights.rate
  /// have one entry per input.
  MpcProblemT(const Sys& sys, int horizon, double step, const MpcCostParameters& parameters)
      : sys_(sys),
        horizon_(horizon),
        step_(step),
        p_(parameters),
        states_(static_cast<std::size_t>(horizon) + 1, StateFixed::Zero()),
        a_(static_cast<std::size_t>(horizon)),
        b_(static_cast<std::size_t>(horizon)) {
    for (int j = 0; j < kU; ++j) {
      effort_[j] = j < static_cast<int>(p_.weights.effort.size()) ? p_.weights.effort[j] : 0.0;
      rate_weight_[j] = j < static_cast<int>(p_.weights.rate.size()) ? p_.weights.rate[j] : 0.0;
    }
  }
  /// For systems without parameters.
  MpcProblemT(int horizon, double step, const MpcCostParameters& parameters)
      : MpcProblemT(Sys{}, horizon, step, parameters) {}

  int horizon() const { return horizon_; }
  double step() const { return step_; }
  /// kU * horizon: [u_0, u_1, ...], each u_k its kU inputs.
  int num_variables() const { return kU * horizon_; }

  /// The state the prediction starts from (the estimate x_hat).
  void set_initial_state(const Eigen::Ref<const StateFixed>& x0) { states_[0] = x0; }
  /// The input applied before the horizon starts (the rate term's u_{-1}).
  void set_previous_input(const Eigen::Ref<const InputFixed>& u_prev) { u_prev_ = u_prev; }

  /// Cost of the plan u (num_variables() values). When gradient is not null,
  /// writes dJ/du there (num_variables() values).
  double evaluate(const double* u, double* gradient) noexcept;

  /// The effort and rate terms of the plan u: the part of the cost that does
  /// not depend on the states (evaluate() adds the state terms to it).
  double input_cost(const double* u) const noexcept;

  /// The predicted states x_0..x_N of the last evaluate().
  const std::vector<StateFixed>& predicted_states() const { return states_; }

  /// Stage cost rate l(x) (per second) on a predicted state.
  template <class S>
  S state_cost_rate(const typename Sys::template StateT<S>& x) const;
  /// Terminal cost on x_N.
  template <class S>
  S terminal_cost(const typename Sys::template StateT<S>& x) const;
  /// The system's speed (0 for a system without one: never called then).
  template <class S>
  S speed_of(const typename Sys::template StateT<S>& x) const;

  // What a second-order solver (box_ddp.hpp) needs beyond evaluate().
  using StateMatrix = Eigen::Matrix<double, kN, kN>;
  const Sys& system() const { return sys_; }
  const StateFixed& initial_state() const { return states_[0]; }
  const InputFixed& previous_input() const { return u_prev_; }
  /// Weights of the input terms: dt * effort_j * u_j^2 and rate_j * dt * (du_j / dt)^2.
  const std::array<double, kU>& effort_weights() const { return effort_; }
  const std::array<double, kU>& rate_weights() const { return rate_weight_; }
  /// l(x) with its gradient and Hessian, by nested forward AD with respect to
  /// the components the cost reads (mpc_cost_ignore_state); the entries of
  /// the others are 0. Every other entry is the all-components AD's (AD
  /// derivatives are computed componentwise), bit for bit; that AD gives the
  /// unread entries as +-0 (products of +0 seeds), this gives +0
  /// (UnreadStates.CostHessianOnReadComponentsIsTheFullAd).
  double state_cost_rate_hessian(const StateFixed& x, StateFixed& gradient,
                                 StateMatrix& hessian) const {
    const ReadAd2 l = state_cost_rate<ReadAd2>(seeded_read2(x));
    return unpack_read(l, gradient, hessian);
  }
  /// The terminal cost with its gradient and Hessian (as above).
  double terminal_cost_hessian(const StateFixed& x, StateFixed& gradient,
                               StateMatrix& hessian) const {
    const ReadAd2 l = terminal_cost<ReadAd2>(seeded_read2(x));
    return unpack_read(l, gradient, hessian);
  }
  /// The same by AD with respect to every component: the reference of the tests.
  double state_cost_rate_hessian_all_components(const StateFixed& x, StateFixed& gradient,
                                                StateMatrix& hessian) const {
    const StateAd2 l = state_cost_rate<StateAd2>(seeded2(x));
    return unpack(l, gradient, hessian);
  }
  double terminal_cost_hessian_all_components(const StateFixed& x, StateFixed& gradient,
                                              StateMatrix& hessian) const {
    const StateAd2 l = terminal_cost<StateAd2>(seeded2(x));
    return unpack(l, gradient, hessian);
  }

 private:
  using StateAd = Eigen::AutoDiffScalar<StateFixed>;  // derivatives with respect to the state

  static typename Sys::template StateT<StateAd> seeded(const StateFixed& x) {
    typename Sys::template StateT<StateAd> xa;
    for (int i = 0; i < kN; ++i) xa(i) = StateAd(x(i), kN, i);
    return xa;
  }
  // Second order: derivatives of derivatives (Eigen's AutoDiffScalar nests).
  using StateAd2 = Eigen::AutoDiffScalar<Eigen::Matrix<StateAd, kN, 1>>;
  static typename Sys::template StateT<StateAd2> seeded2(const StateFixed& x) {
    typename Sys::template StateT<StateAd2> xa;
    for (int i = 0; i < kN; ++i) {
      xa(i).value() = StateAd(x(i), kN, i);
      xa(i).derivatives().setConstant(StateAd(0.0, StateFixed::Zero()));
      xa(i).derivatives()(i) = StateAd(1.0, StateFixed::Zero());
    }
    return xa;
  }
  static double unpack(const StateAd2& l, StateFixed& gradient, StateMatrix& hessian) {
    gradient = l.value().derivatives();
    for (int i = 0; i < kN; ++i) hessian.row(i) = l.derivatives()(i).derivatives().transpose();
    hessian = 0.5 * (hessian + hessian.transpose()).eval();
    return l.value().value();
  }
  // The same over the components the cost reads (at least one: a system
  // whose cost reads nothing has no planar position and no speed).
  static constexpr int kCostRead = read_count<Sys, mpc_cost_ignore_state<Sys>>();
  static_assert(kCostRead >= 1, "the MPC cost reads no state component");
  static constexpr std::array<int, kN> kCostSlot = read_slots<Sys, mpc_cost_ignore_state<Sys>>();
  using ReadDerivatives = Eigen::Matrix<double, kCostRead, 1>;
  using ReadAd = Eigen::AutoDiffScalar<ReadDerivatives>;
  using ReadAd2 = Eigen::AutoDiffScalar<Eigen::Matrix<ReadAd, kCostRead, 1>>;
  static typename Sys::template StateT<ReadAd2> seeded_read2(const StateFixed& x) {
    typename Sys::template StateT<ReadAd2> xa;
    for (int i = 0; i < kN; ++i) {
      const int s = kCostSlot[i];
      xa(i).value() = s >= 0 ? ReadAd(x(i), kCostRead, s) : ReadAd(x(i), ReadDerivatives::Zero());
      xa(i).derivatives().setConstant(ReadAd(0.0, ReadDerivatives::Zero()));
      if (s >= 0) xa(i).derivatives()(s) = ReadAd(1.0, ReadDerivatives::Zero());
    }
    return xa;
  }
  static double unpack_read(const ReadAd2& l, StateFixed& gradient, StateMatrix& hessian) {
    gradient.setZero();
    hessian.setZero();
    for (int i = 0; i < kN; ++i) {
      if (kCostSlot[i] < 0) continue;
      gradient(i) = l.value().derivatives()(kCostSlot[i]);
      for (int j = 0; j < kN; ++j) {
        if (kCostSlot[j] >= 0)
          hessian(i, j) = l.derivatives()(kCostSlot[i]).derivatives()(kCostSlot[j]);
      }
    }
    hessian = 0.5 * (hessian + hessian.transpose()).eval();
    return l.value().value();
  }
  double state_cost_rate_gradient(const StateFixed& x, StateFixed& gradient) const {
    const StateAd l = state_cost_rate<StateAd>(seeded(x));
    gradient = l.derivatives();
    return l.value();
  }
  double terminal_cost_gradient(const StateFixed& x, StateFixed& gradient) const {
    const StateAd l = terminal_cost<StateAd>(seeded(x));
    gradient = l.derivatives();
    return l.value();
  }
  InputFixed input(const double* u, int k) const {
    return Eigen::Map<const InputFixed>(u + kU * k);
  }

  Sys sys_;
  int horizon_;
  double step_;
  MpcCostParameters p_;
  std::array<double, kU> effort_{};
  std::array<double, kU> rate_weight_{};
  InputFixed u_prev_ = InputFixed::Zero();
  std::vector<StateFixed> states_;          // x_0 .. x_N
  std::vector<StepStateJacobianT<Sys>> a_;  // d x_{k+1} / d x_k
  std::vector<StepInputJacobianT<Sys>> b_;  // d x_{k+1} / d u_k
};

/// The paper's robot.
using MpcProblem = MpcProblemT<model::Unicycle>;

template <class Sys>
template <class S>
S MpcProblemT<Sys>::speed_of(const typename Sys::template StateT<S>& x) const {
  if constexpr (model::kHasSpeed<Sys>) {
    return sys_.template speed<S>(x);
  } else {
    (void)x;
    return S(0.0);
  }
}

// model::planar(sys_) and model::has_speed(sys_) are constants for a compiled
// system (system_traits.hpp), so its cost is the branch it always was; an
// expression system says at run time.
template <class Sys>
template <class S>
S MpcProblemT<Sys>::state_cost_rate(const typename Sys::template StateT<S>& x) const {
  if constexpr (model::kPlanar<Sys>) {
    if (model::planar(sys_)) {
      const S dx = x(model::position_x(sys_)) - p_.goal.x();
      const S dy = x(model::position_y(sys_)) - p_.goal.y();
      const S d2 = dx * dx + dy * dy;
      if (model::has_speed(sys_)) {
        // The cost sees a heading only through the dynamics: no wrapping problem.
        const S speed_error =
            speed_of<S>(x) - reference_speed<S>(d2, p_.speed_ref, p_.approach_distance);
        return p_.weights.goal * goal_penalty<S>(d2, p_.approach_distance) +
               p_.weights.speed * speed_error * speed_error;
      }
      return p_.weights.goal * goal_penalty<S>(d2, p_.approach_distance);
    }
  }
  if (model::has_speed(sys_)) {
    const S speed_error = speed_of<S>(x) - p_.speed_ref;
    return p_.weights.speed * speed_error * speed_error;
  }
  return S(0.0);
}

template <class Sys>
template <class S>
S MpcProblemT<Sys>::terminal_cost(const typename Sys::template StateT<S>& x) const {
  if constexpr (model::kPlanar<Sys>) {
    if (model::planar(sys_)) {
      const S dx = x(model::position_x(sys_)) - p_.goal.x();
      const S dy = x(model::position_y(sys_)) - p_.goal.y();
      return p_.weights.terminal * goal_penalty<S>(dx * dx + dy * dy, p_.approach_distance);
    }
  }
  if (model::has_speed(sys_)) {
    const S speed_error = speed_of<S>(x) - p_.speed_ref;
    return p_.weights.terminal * speed_error * speed_error;
  }
  return S(0.0);
}

template <class Sys>
double MpcProblemT<Sys>::input_cost(const double* u) const noexcept {
  const double dt = step_;
  double cost = 0.0;
  InputFixed previous = u_prev_;
  for (int k = 0; k < horizon_; ++k) {
    const InputFixed uk = input(u, k);
    const InputFixed du = uk - previous;
    double effort = effort_[0] * uk(0) * uk(0);
    for (int j = 1; j < kU; ++j) effort += effort_[j] * uk(j) * uk(j);
    double term = dt * effort;
    for (int j = 0; j < kU; ++j) term += (rate_weight_[j] / dt) * du(j) * du(j);
    cost += term;
    previous = uk;
  }
  return cost;
}

// Flattened like box_ddp's sweeps (box_ddp.hpp): the NLopt algorithms'
// cost and gradient, inlined, with the same doubles.
template <class Sys>
[[gnu::flatten]] double MpcProblemT<Sys>::evaluate(const double* u, double* gradient) noexcept {
  const double dt = step_;
  // Input rate as a time derivative: dt * w_rate * ((u_k - u_{k-1}) / dt)^2.
  std::array<double, kU> rate{};
  for (int j = 0; j < kU; ++j) rate[j] = rate_weight_[j] / dt;

  // The input terms first, then the state terms: every system's cost is
  // summed the same way (and the unicycle's exactly as it always was).
  double cost = input_cost(u);
  InputFixed previous = u_prev_;

  if (gradient == nullptr) {
    for (int k = 0; k < horizon_; ++k) {
      states_[k + 1] = rk4_step<double>(sys_, states_[k], input(u, k), dt);
      cost += dt * state_cost_rate<double>(states_[k + 1]);
    }
    return cost + terminal_cost<double>(states_[horizon_]);
  }

  // Forward sweep: states and step Jacobians.
  for (int k = 0; k < horizon_; ++k) {
    states_[k + 1] = rk4_step_jacobian(sys_, states_[k], input(u, k), dt, a_[k], b_[k]);
  }
  // Reverse sweep: lambda_k = dJ/dx_k, propagated back through each RK4 step.
  StateFixed lambda;
  cost += terminal_cost_gradient(states_[horizon_], lambda);
  StateFixed stage_gradient;
  for (int k = horizon_ - 1; k >= 0; --k) {
    cost += dt * state_cost_rate_gradient(states_[k + 1], stage_gradient);
    lambda += dt * stage_gradient;  // now dJ/dx_{k+1} in full
    const InputFixed g = b_[k].transpose() * lambda;
    for (int j = 0; j < kU; ++j) gradient[kU * k + j] = g(j);
    lambda = a_[k].transpose() * lambda;  // dJ/dx_k without x_k's own stage term
  }
  // Gradient of the input terms (effort and rate).
  previous = u_prev_;
  for (int k = 0; k < horizon_; ++k) {
    const InputFixed uk = input(u, k);
    const InputFixed du = uk - previous;
    for (int j = 0; j < kU; ++j) {
      gradient[kU * k + j] += 2.0 * dt * effort_[j] * uk(j) + 2.0 * rate[j] * du(j);
      if (k > 0) gradient[kU * (k - 1) + j] -= 2.0 * rate[j] * du(j);
    }
    previous = uk;
  }
  return cost;
}

}  // namespace hocbf::control
