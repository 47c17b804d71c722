#pragma once
// The wheeled robot of the paper, eq. 17: x' = f(x) + g(x) u with
// x = [x, y, v, theta] and u = [a, omega]. The g matrix is authoritative:
// u1 = a drives v, u2 = omega drives theta.
//
// Written once, templated on the scalar type, so that derivatives (Lie
// derivatives of barriers, MPC gradients) come from automatic differentiation.
#include <Eigen/Core>
#include <cmath>

namespace hocbf::model {

struct Unicycle {
  static constexpr int kStateDim = 4;
  static constexpr int kInputDim = 2;
  template <class S>
  using StateT = Eigen::Matrix<S, kStateDim, 1>;
  template <class S>
  using InputT = Eigen::Matrix<S, kInputDim, 1>;
  template <class S>
  using InputMatrixT = Eigen::Matrix<S, kStateDim, kInputDim>;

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
};

}  // namespace hocbf::model
