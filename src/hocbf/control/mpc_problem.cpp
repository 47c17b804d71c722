#include "hocbf/control/mpc_problem.hpp"

#include <unsupported/Eigen/AutoDiff>

#include "hocbf/control/goal_approach.hpp"

namespace hocbf::control {

namespace {
using StateAd = Eigen::AutoDiffScalar<State>;  // derivatives with respect to the state

model::Unicycle::StateT<StateAd> seeded(const State& x) {
  model::Unicycle::StateT<StateAd> xa;
  for (int i = 0; i < kStateDim; ++i) xa(i) = StateAd(x(i), kStateDim, i);
  return xa;
}
}  // namespace

MpcProblem::MpcProblem(int horizon, double step, const MpcCostParameters& parameters)
    : horizon_(horizon),
      step_(step),
      p_(parameters),
      states_(static_cast<std::size_t>(horizon) + 1, State::Zero()),
      a_(static_cast<std::size_t>(horizon)),
      b_(static_cast<std::size_t>(horizon)) {}

template <class S>
S MpcProblem::state_cost_rate(const model::Unicycle::StateT<S>& x) const {
  const S dx = x(0) - p_.goal.x();
  const S dy = x(1) - p_.goal.y();
  const S d2 = dx * dx + dy * dy;
  // The cost sees theta only through the dynamics: no wrapping problem.
  const S speed_error = x(2) - reference_speed<S>(d2, p_.speed_ref, p_.approach_distance);
  return p_.weights.goal * goal_penalty<S>(d2, p_.approach_distance) +
         p_.weights.speed * speed_error * speed_error;
}

template <class S>
S MpcProblem::terminal_cost(const model::Unicycle::StateT<S>& x) const {
  const S dx = x(0) - p_.goal.x();
  const S dy = x(1) - p_.goal.y();
  return p_.weights.terminal * goal_penalty<S>(dx * dx + dy * dy, p_.approach_distance);
}

template double MpcProblem::state_cost_rate<double>(const State&) const;
template double MpcProblem::terminal_cost<double>(const State&) const;

double MpcProblem::state_cost_rate_gradient(const State& x, State& gradient) const {
  const StateAd l = state_cost_rate<StateAd>(seeded(x));
  gradient = l.derivatives();
  return l.value();
}

double MpcProblem::terminal_cost_gradient(const State& x, State& gradient) const {
  const StateAd l = terminal_cost<StateAd>(seeded(x));
  gradient = l.derivatives();
  return l.value();
}

double MpcProblem::evaluate(const double* u, double* gradient) noexcept {
  const double dt = step_;
  const config::MpcWeights& w = p_.weights;
  // Input rate as a time derivative: dt * w_rate * ((u_k - u_{k-1}) / dt)^2.
  const double rate_a = w.rate_a / dt;
  const double rate_omega = w.rate_omega / dt;
  const auto input = [u](int k) { return Input(u[2 * k], u[2 * k + 1]); };

  double cost = 0.0;
  Input previous = u_prev_;
  for (int k = 0; k < horizon_; ++k) {
    const Input uk = input(k);
    const Input du = uk - previous;
    cost += dt * (w.effort_a * uk(0) * uk(0) + w.effort_omega * uk(1) * uk(1)) +
            rate_a * du(0) * du(0) + rate_omega * du(1) * du(1);
    previous = uk;
  }

  if (gradient == nullptr) {
    for (int k = 0; k < horizon_; ++k) {
      states_[k + 1] = rk4_step<double>(states_[k], input(k), dt);
      cost += dt * state_cost_rate<double>(states_[k + 1]);
    }
    return cost + terminal_cost<double>(states_[horizon_]);
  }

  // Forward sweep: states and step Jacobians.
  for (int k = 0; k < horizon_; ++k) {
    states_[k + 1] = rk4_step_jacobian(states_[k], input(k), dt, a_[k], b_[k]);
  }
  // Reverse sweep: lambda_k = dJ/dx_k, propagated back through each RK4 step.
  State lambda;
  cost += terminal_cost_gradient(states_[horizon_], lambda);
  State stage_gradient;
  for (int k = horizon_ - 1; k >= 0; --k) {
    cost += dt * state_cost_rate_gradient(states_[k + 1], stage_gradient);
    lambda += dt * stage_gradient;  // now dJ/dx_{k+1} in full
    const Input g = b_[k].transpose() * lambda;
    gradient[2 * k] = g(0);
    gradient[2 * k + 1] = g(1);
    lambda = a_[k].transpose() * lambda;  // dJ/dx_k without x_k's own stage term
  }
  // Gradient of the input terms (effort and rate).
  previous = u_prev_;
  for (int k = 0; k < horizon_; ++k) {
    const Input uk = input(k);
    const Input du = uk - previous;
    gradient[2 * k] += 2.0 * dt * w.effort_a * uk(0) + 2.0 * rate_a * du(0);
    gradient[2 * k + 1] += 2.0 * dt * w.effort_omega * uk(1) + 2.0 * rate_omega * du(1);
    if (k > 0) {
      gradient[2 * (k - 1)] -= 2.0 * rate_a * du(0);
      gradient[2 * (k - 1) + 1] -= 2.0 * rate_omega * du(1);
    }
    previous = uk;
  }
  return cost;
}

}  // namespace hocbf::control
