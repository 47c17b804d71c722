#pragma once
// Adaptive cruise control (Ames, Grizzle, Tabuada, CDC 2014, Table 1; the
// CBF-CLF-Helper ACC demo): a follower car behind a lead car driving at the
// constant speed v0. State x = [p, v, z] (follower position, follower speed,
// gap to the lead car), input u = [F] (wheel force, N):
//   p' = v,   v' = (F - Fr(v)) / m,   z' = v0 - v,
//   Fr(v) = f0 + f1 v + f2 v^2   (rolling resistance and aerodynamic drag).
// The headway barrier (barrier/acc_headway_barrier.hpp) has relative degree 1.
#include <Eigen/Core>
#include <vector>

#include "hocbf/model/variable_info.hpp"

namespace hocbf::model {

struct AdaptiveCruise {
  static constexpr const char* kType = "acc";
  static constexpr int kStateDim = 3;
  static constexpr int kInputDim = 1;
  static constexpr int kPositionX = -1;  // not a planar system
  static constexpr int kPositionY = -1;
  // Capabilities (asked by control/unread_states.hpp; checked bit for bit by
  // tests/control/test_unread_states.cpp): the state components f(x) + g(x) u
  // never reads (p and z: f reads the follower speed v only), and those the MPC's
  // costs never read (they read the speed v).
  static constexpr bool dynamics_ignore_state(int i) { return i == 0 || i == 2; }
  static constexpr bool mpc_cost_ignore_state(int i) { return i == 0 || i == 2; }
  /// No barrier has relative degree above 2: Lg h = h_v / m = 0 leaves
  /// h = h(p, z), and Lg Lf h = (h_p - h_z) / m; where that vanishes too,
  /// h = phi(p + z), and d/dt (p + z) = lead_speed, which no input changes:
  /// then no Lg Lf^k h is nonzero (derivative_chain.hpp: MaxRelativeDegreeOf).
  static constexpr int kMaxRelativeDegree = 2;
  template <class S>
  using StateT = Eigen::Matrix<S, kStateDim, 1>;
  template <class S>
  using InputT = Eigen::Matrix<S, kInputDim, 1>;
  template <class S>
  using InputMatrixT = Eigen::Matrix<S, kStateDim, kInputDim>;

  static std::vector<VariableInfo> state_info() {
    return {{"p", "m", "follower position"},
            {"v", "m/s", "follower speed"},
            {"z", "m", "gap to the lead car"}};
  }
  static std::vector<VariableInfo> input_info() { return {{"F", "N", "wheel force"}}; }
  static std::vector<ParameterInfo> parameter_info() {
    return {{"mass", "kg", 1650.0, ParameterRule::kPositive, "follower mass m"},
            {"gravity", "m/s^2", 9.81, ParameterRule::kPositive, "gravitational acceleration g"},
            {"f0", "N", 0.1, ParameterRule::kNonNegative, "rolling resistance, constant term"},
            {"f1", "N s/m", 5.0, ParameterRule::kNonNegative, "rolling resistance, linear term"},
            {"f2", "N s^2/m^2", 0.25, ParameterRule::kNonNegative, "aerodynamic drag"},
            {"lead_speed", "m/s", 14.0, ParameterRule::kNonNegative, "lead car speed v0"}};
  }

  double mass = 1650.0;
  double gravity = 9.81;
  double f0 = 0.1;
  double f1 = 5.0;
  double f2 = 0.25;
  double lead_speed = 14.0;

  AdaptiveCruise() = default;
  explicit AdaptiveCruise(const std::vector<double>& p)
      : mass(p.at(0)),
        gravity(p.at(1)),
        f0(p.at(2)),
        f1(p.at(3)),
        f2(p.at(4)),
        lead_speed(p.at(5)) {}
  std::vector<double> parameters() const { return {mass, gravity, f0, f1, f2, lead_speed}; }

  /// Ames et al.: start at 20 m/s, 100 m behind the lead car; |F| <= 0.3 m g.
  std::vector<double> default_initial_state() const { return {0.0, 20.0, 100.0}; }
  std::vector<double> default_input_lower() const { return {-0.3 * mass * gravity}; }
  std::vector<double> default_input_upper() const { return {0.3 * mass * gravity}; }
  /// The radar's gap measurement is what an error corrupts.
  std::vector<int> default_error_components() const { return {2}; }
  /// The force is in N: weights per N^2 that make 1000 N cost what 0.1 m/s^2 of
  /// the point-mass systems does (docs/mpc.md).
  std::vector<double> default_effort_weights() const { return {1e-8}; }
  std::vector<double> default_rate_weights() const { return {1e-8}; }
  /// clf_qp's input weight w = 2 / m^2 (the CBF-CLF-Helper demo): the force
  /// weighed in units of the acceleration it gives.
  double default_clf_input_weight() const { return 2.0 / (mass * mass); }

  /// Fr(v) in N.
  template <class S>
  S rolling_resistance(const S& v) const {
    return S(f0) + S(f1) * v + S(f2) * v * v;
  }

  template <class S>
  StateT<S> drift(const StateT<S>& x) const {
    StateT<S> f;
    f(0) = x(1);
    f(1) = -rolling_resistance<S>(x(1)) / S(mass);
    f(2) = S(lead_speed) - x(1);
    return f;
  }

  template <class S>
  InputMatrixT<S> input_matrix(const StateT<S>& /*x*/) const {
    InputMatrixT<S> g = InputMatrixT<S>::Zero();
    g(1, 0) = S(1.0 / mass);
    return g;
  }

  template <class S>
  StateT<S> dynamics(const StateT<S>& x, const InputT<S>& u) const {
    return drift<S>(x) + input_matrix<S>(x) * u;
  }

  template <class S>
  static S speed(const StateT<S>& x) {
    return x(1);
  }
};

}  // namespace hocbf::model
