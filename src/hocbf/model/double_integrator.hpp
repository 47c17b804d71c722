#pragma once
// A point mass in the plane, the double integrator: x = [x, y, vx, vy],
// u = [ax, ay], x' = [vx, vy, ax, ay]. A circle on the position has relative
// degree 2, as with the paper's unicycle, but the input reaches both
// acceleration components directly, so Lg Lf h = 2 (p - c) never loses rank
// away from the centre.
#include <Eigen/Core>
#include <vector>

#include "hocbf/model/variable_info.hpp"

namespace hocbf::model {

struct DoubleIntegrator {
  static constexpr const char* kType = "double_integrator";
  static constexpr int kStateDim = 4;
  static constexpr int kInputDim = 2;
  static constexpr int kPositionX = 0;
  static constexpr int kPositionY = 1;
  // Capabilities (asked by control/unread_states.hpp; checked bit for bit by
  // tests/control/test_unread_states.cpp): the state components f(x) + g(x) u
  // never reads (its costs read every component).
  static constexpr bool dynamics_ignore_state(int i) { return i == kPositionX || i == kPositionY; }
  /// No barrier has relative degree above 2: Lg h = [h_vx, h_vy] = 0 leaves
  /// h = h(x, y), and then Lg Lf h = [h_x, h_y] (derivative_chain.hpp:
  /// MaxRelativeDegreeOf).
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
            {"vx", "m/s", "velocity"},
            {"vy", "m/s", "velocity"}};
  }
  static std::vector<VariableInfo> input_info() {
    return {{"ax", "m/s^2", "acceleration"}, {"ay", "m/s^2", "acceleration"}};
  }
  static std::vector<ParameterInfo> parameter_info() { return {}; }

  DoubleIntegrator() = default;
  explicit DoubleIntegrator(const std::vector<double>& /*parameters: none*/) {}
  std::vector<double> parameters() const { return {}; }

  std::vector<double> default_initial_state() const { return {0.0, 0.0, 0.0, 0.0}; }
  std::vector<double> default_input_lower() const { return {-5.0, -5.0}; }
  std::vector<double> default_input_upper() const { return {5.0, 5.0}; }
  std::vector<int> default_error_components() const { return {0, 1}; }

  template <class S>
  static StateT<S> drift(const StateT<S>& x) {
    StateT<S> f;
    f(0) = x(2);
    f(1) = x(3);
    f(2) = S(0);
    f(3) = S(0);
    return f;
  }

  template <class S>
  static InputMatrixT<S> input_matrix(const StateT<S>& /*x*/) {
    InputMatrixT<S> g = InputMatrixT<S>::Zero();
    g(2, 0) = S(1);
    g(3, 1) = S(1);
    return g;
  }

  template <class S>
  static StateT<S> dynamics(const StateT<S>& x, const InputT<S>& u) {
    return drift<S>(x) + input_matrix<S>(x) * u;
  }

  /// |(vx, vy)|, smoothed at rest so that its derivative stays finite there
  /// (the MPC differentiates it): sqrt(vx^2 + vy^2 + eta^2) - eta.
  template <class S>
  static S speed(const StateT<S>& x) {
    using std::sqrt;
    constexpr double eta = 1e-3;
    return sqrt(x(2) * x(2) + x(3) * x(3) + S(eta * eta)) - S(eta);
  }
};

}  // namespace hocbf::model
