#pragma once
// The MPC's finite-horizon optimal control problem in single-shooting form:
// the decision variables are the N inputs, the states follow by RK4 rollout
// from the estimate. evaluate() returns the cost and its exact gradient by a
// reverse (adjoint) sweep through the discretisation. docs/mpc.md writes the
// cost out. All storage is sized once in the constructor, so evaluate() never
// allocates.
#include <Eigen/Core>
#include <vector>

#include "hocbf/config/scenario.hpp"
#include "hocbf/control/rk4.hpp"
#include "hocbf/types.hpp"

namespace hocbf::control {

struct MpcCostParameters {
  Vec2 goal{20.0, 20.0};           ///< m
  double speed_ref = 2.0;          ///< m/s, far from the goal
  double approach_distance = 2.0;  ///< m, see goal_approach.hpp
  config::MpcWeights weights;
};

class MpcProblem {
 public:
  /// horizon >= 1 steps of step > 0 seconds.
  MpcProblem(int horizon, double step, const MpcCostParameters& parameters);

  int horizon() const { return horizon_; }
  double step() const { return step_; }
  /// 2 * horizon: [a_0, omega_0, a_1, omega_1, ...].
  int num_variables() const { return kInputDim * horizon_; }

  /// The state the prediction starts from (the estimate x_hat).
  void set_initial_state(const Eigen::Ref<const State>& x0) { states_[0] = x0; }
  /// The input applied before the horizon starts (the rate term's u_{-1}).
  void set_previous_input(const Eigen::Ref<const Input>& u_prev) { u_prev_ = u_prev; }

  /// Cost of the plan u (num_variables() values). When gradient is not null,
  /// writes dJ/du there (num_variables() values).
  double evaluate(const double* u, double* gradient) noexcept;

  /// The predicted states x_0..x_N of the last evaluate().
  const std::vector<State>& predicted_states() const { return states_; }

  /// Stage cost rate l(x) (per second) on a predicted state: goal and speed terms.
  template <class S>
  S state_cost_rate(const model::Unicycle::StateT<S>& x) const;
  /// Terminal cost on x_N.
  template <class S>
  S terminal_cost(const model::Unicycle::StateT<S>& x) const;

 private:
  double state_cost_rate_gradient(const State& x, State& gradient) const;
  double terminal_cost_gradient(const State& x, State& gradient) const;

  int horizon_;
  double step_;
  MpcCostParameters p_;
  Input u_prev_ = Input::Zero();
  std::vector<State> states_;         // x_0 .. x_N
  std::vector<StepStateJacobian> a_;  // d x_{k+1} / d x_k
  std::vector<StepInputJacobian> b_;  // d x_{k+1} / d u_k
};

}  // namespace hocbf::control
