#pragma once
// Small control-affine models for chain tests, of relative degree 1 and 3 with
// the barriers below.
#include <Eigen/Core>

namespace hocbf::testing {

/// x' = u in the plane: state [x, y], input [ux, uy]. With a circle: m = 1.
struct SingleIntegrator {
  static constexpr int kStateDim = 2;
  static constexpr int kInputDim = 2;
  template <class S>
  using StateT = Eigen::Matrix<S, 2, 1>;
  template <class S>
  static StateT<S> drift(const StateT<S>& /*x*/) {
    return StateT<S>(S(0), S(0));
  }
  template <class S>
  static Eigen::Matrix<S, 2, 2> input_matrix(const StateT<S>& /*x*/) {
    Eigen::Matrix<S, 2, 2> g;
    g << S(1), S(0), S(0), S(1);
    return g;
  }
};

/// p''' = u: state [p, v, a], input [jerk]. With h = p - p_min: m = 3.
struct TripleIntegrator {
  static constexpr int kStateDim = 3;
  static constexpr int kInputDim = 1;
  template <class S>
  using StateT = Eigen::Matrix<S, 3, 1>;
  template <class S>
  static StateT<S> drift(const StateT<S>& x) {
    return StateT<S>(x(1), x(2), S(0));
  }
  template <class S>
  static Eigen::Matrix<S, 3, 1> input_matrix(const StateT<S>& /*x*/) {
    return Eigen::Matrix<S, 3, 1>(S(0), S(0), S(1));
  }
};

/// h = p - p_min (a wall behind the triple integrator).
struct WallBarrier {
  double p_min = -1.0;
  template <class S, class X>
  S value(const X& x) const {
    return x(0) - S(p_min);
  }
};

/// h = r^2 - |p|^2 on the plane's first two components (stay inside a disc).
struct DiscBarrier {
  double radius = 3.0;
  template <class S, class X>
  S value(const X& x) const {
    return S(radius * radius) - x(0) * x(0) - x(1) * x(1);
  }
};

}  // namespace hocbf::testing
