#pragma once
// The wheeled robot of the paper, eq. 17: x' = f(x) + g(x) u with
// x = [x, y, v, theta] and u = [a, omega]. The g matrix is authoritative:
// u1 = a drives v, u2 = omega drives theta (the paper's prose swaps them).
//
// Written once, templated on the scalar type, so that derivatives (Lie
// derivatives of barriers, MPC gradients) come from automatic differentiation.
// The pattern every system follows is described in system.hpp.
#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "hocbf/model/variable_info.hpp"

namespace hocbf::model {

struct Unicycle {
  static constexpr const char* kType = "unicycle";
  static constexpr int kStateDim = 4;
  static constexpr int kInputDim = 2;
  static constexpr int kPositionX = 0;
  static constexpr int kPositionY = 1;
  // Capabilities (asked by control/unread_states.hpp; checked bit for bit by
  // tests/control/test_unread_states.cpp): the state components f(x) + g(x) u
  // never reads, and those the MPC's costs never read (they read x, y
  // and the speed v).
  static constexpr bool dynamics_ignore_state(int i) { return i == kPositionX || i == kPositionY; }
  static constexpr bool mpc_cost_ignore_state(int i) { return i == 3; }  // theta
  /// No barrier has relative degree above 2 along the unicycle: Lg h = 0
  /// leaves h = h(x, y), and then Lg Lf h = [cos(theta) h_x + sin(theta) h_y,
  /// v (cos(theta) h_y - sin(theta) h_x)] vanishes for every theta only where
  /// h_x = h_y = 0 (derivative_chain.hpp: MaxRelativeDegreeOf).
  static constexpr int kMaxRelativeDegree = 2;
  template <class S>
  using StateT = Eigen::Matrix<S, kStateDim, 1>;
  template <class S>
  using InputT = Eigen::Matrix<S, kInputDim, 1>;
  template <class S>
  using InputMatrixT = Eigen::Matrix<S, kStateDim, kInputDim>;

  static std::vector<VariableInfo> state_info() {
    return {{"x", "m", "position"},
            {"y", "m", "position"},
            {"v", "m/s", "speed along the heading"},
            {"theta", "rad", "heading"}};
  }
  static std::vector<VariableInfo> input_info() {
    return {{"a", "m/s^2", "acceleration"}, {"omega", "rad/s", "turn rate"}};
  }
  static std::vector<ParameterInfo> parameter_info() { return {}; }

  Unicycle() = default;
  explicit Unicycle(const std::vector<double>& /*parameters: none*/) {}
  std::vector<double> parameters() const { return {}; }

  /// The paper's set-up (the README's defaults): start at the origin at 2 m/s heading
  /// 45 degrees, |a| <= 5 m/s^2, |omega| <= 1 rad/s.
  std::vector<double> default_initial_state() const { return {0.0, 0.0, 2.0, 0.7853981633974483}; }
  std::vector<double> default_input_lower() const { return {-5.0, -1.0}; }
  std::vector<double> default_input_upper() const { return {5.0, 1.0}; }
  /// The paper's error: position only.
  std::vector<int> default_error_components() const { return {0, 1}; }
  /// The MPC weights of docs/mpc.md (effort_a, effort_omega; rate_a, rate_omega).
  std::vector<double> default_effort_weights() const { return {0.05, 0.1}; }
  std::vector<double> default_rate_weights() const { return {0.1, 0.5}; }

  /// Drift f(x).
  template <class S>
  static StateT<S> drift(const StateT<S>& x) {
    using std::cos;
    using std::sin;
    StateT<S> f;
    f(0) = x(2) * cos(x(3));
    f(1) = x(2) * sin(x(3));
    f(2) = S(0);
    f(3) = S(0);
    return f;
  }

  /// Input matrix g(x): constant for this robot.
  template <class S>
  static InputMatrixT<S> input_matrix(const StateT<S>& /*x*/) {
    InputMatrixT<S> g = InputMatrixT<S>::Zero();
    g(2, 0) = S(1);
    g(3, 1) = S(1);
    return g;
  }

  /// Full vector field f(x) + g(x) u.
  template <class S>
  static StateT<S> dynamics(const StateT<S>& x, const InputT<S>& u) {
    return drift<S>(x) + input_matrix<S>(x) * u;
  }

  /// The speed the MPC's speed term tracks.
  template <class S>
  static S speed(const StateT<S>& x) {
    return x(2);
  }
};

}  // namespace hocbf::model
