#pragma once
// The constant-speed kinematic unicycle (Dubins car) of the CBF-CLF-Helper
// demo: x = [x, y, theta], u = [omega], x' = [v cos theta, v sin theta, omega]
// with the speed v a parameter. A circle on the position has relative degree 2
// (omega turns the velocity, it does not move the position).
#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "hocbf/model/variable_info.hpp"

namespace hocbf::model {

struct DubinsCar {
  static constexpr const char* kType = "dubins_car";
  static constexpr int kStateDim = 3;
  static constexpr int kInputDim = 1;
  static constexpr int kPositionX = 0;
  static constexpr int kPositionY = 1;
  // Capabilities (asked by control/unread_states.hpp; checked bit for bit by
  // tests/control/test_unread_states.cpp): the state components f(x) + g(x) u
  // never reads, and those the MPC's costs never read (they read x, y).
  static constexpr bool dynamics_ignore_state(int i) { return i == kPositionX || i == kPositionY; }
  static constexpr bool mpc_cost_ignore_state(int i) { return i == 2; }  // theta
  /// No barrier has relative degree above 2: Lg h = h_theta = 0 leaves
  /// h = h(x, y), and then Lg Lf h = v (cos(theta) h_y - sin(theta) h_x)
  /// vanishes for every theta only where h_x = h_y = 0 (or v = 0, where no
  /// barrier on the position has a degree) (derivative_chain.hpp:
  /// MaxRelativeDegreeOf).
  static constexpr int kMaxRelativeDegree = 2;
  template <class S>
  using StateT = Eigen::Matrix<S, kStateDim, 1>;
  template <class S>
  using InputT = Eigen::Matrix<S, kInputDim, 1>;
  template <class S>
  using InputMatrixT = Eigen::Matrix<S, kStateDim, kInputDim>;

  static std::vector<VariableInfo> state_info() {
    return {{"x", "m", "position"}, {"y", "m", "position"}, {"theta", "rad", "heading"}};
  }
  static std::vector<VariableInfo> input_info() { return {{"omega", "rad/s", "turn rate"}}; }
  static std::vector<ParameterInfo> parameter_info() {
    return {{"speed", "m/s", 1.0, ParameterRule::kPositive, "constant forward speed v"}};
  }

  double v = 1.0;  ///< m/s

  DubinsCar() = default;
  explicit DubinsCar(const std::vector<double>& parameters) : v(parameters.at(0)) {}
  std::vector<double> parameters() const { return {v}; }

  /// The CBF-CLF-Helper demo: start (0, 5) heading +x, |omega| <= 3 rad/s.
  std::vector<double> default_initial_state() const { return {0.0, 5.0, 0.0}; }
  std::vector<double> default_input_lower() const { return {-3.0}; }
  std::vector<double> default_input_upper() const { return {3.0}; }
  std::vector<int> default_error_components() const { return {0, 1}; }

  template <class S>
  StateT<S> drift(const StateT<S>& x) const {
    using std::cos;
    using std::sin;
    StateT<S> f;
    f(0) = S(v) * cos(x(2));
    f(1) = S(v) * sin(x(2));
    f(2) = S(0);
    return f;
  }

  template <class S>
  InputMatrixT<S> input_matrix(const StateT<S>& /*x*/) const {
    InputMatrixT<S> g = InputMatrixT<S>::Zero();
    g(2, 0) = S(1);
    return g;
  }

  template <class S>
  StateT<S> dynamics(const StateT<S>& x, const InputT<S>& u) const {
    return drift<S>(x) + input_matrix<S>(x) * u;
  }
};

}  // namespace hocbf::model
