#pragma once
// A system: a control-affine model x' = f(x) + g(x) u.
//
// Each system is written once as a struct templated on the scalar (see
// unicycle.hpp for the pattern), so that every derivative the simulator needs
// (the barrier chain's Lie derivatives, the MPC's Jacobians, the estimators'
// Jacobians) comes from automatic differentiation of the same code. A system
// struct provides:
//
//   static constexpr const char* kType;        // model.type in a scenario
//   static constexpr int kStateDim, kInputDim; // at most kMaxStateDim / kMaxInputDim
//   static constexpr int kPositionX, kPositionY; // planar position components, or -1
//   template <class S> using StateT / InputT / InputMatrixT;
//   static std::vector<VariableInfo> state_info(), input_info();
//   static std::vector<ParameterInfo> parameter_info();
//   explicit Sys(const std::vector<double>& parameters);  // parameter_info() order
//   template <class S> StateT<S> drift(const StateT<S>& x) const;
//   template <class S> InputMatrixT<S> input_matrix(const StateT<S>& x) const;
//   (state_info(), input_info() and parameter_info() may be members instead:
//   an expression system's names are its definition's, expression_system.hpp)
//   std::vector<double> default_initial_state() const;       // state_info() order
//   std::vector<double> default_input_lower() const, default_input_upper() const;
//   std::vector<int> default_error_components() const;       // what sensing errors touch
//   std::vector<double> parameters() const;                  // as given
//
// and optionally
//   template <class S> S speed(const StateT<S>& x) const;  // the MPC's speed term, clf_qp
//   std::vector<double> default_effort_weights() const;    // the MPC's, one per input
//   std::vector<double> default_rate_weights() const;      //   (default 0.05 and 0.1)
//   double default_clf_input_weight() const;               // clf_qp's w (default 1)
//   static constexpr int kMaxRelativeDegree;  // no barrier has a higher degree along f, g
//                                             // (default 4; the chain compiles 1..it only)
//
// Everything else in the simulator reaches a system through the runtime
// interface below, which SystemModel<Sys> implements once for every
// registered system (systems/system_registry.cpp).
#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "hocbf/math/dual.hpp"
#include "hocbf/model/system_traits.hpp"
#include "hocbf/model/variable_info.hpp"
#include "hocbf/types.hpp"

namespace hocbf::model {

/// The runtime face of a system: immutable once built.
class System {
 public:
  virtual ~System() = default;

  virtual const char* type() const = 0;
  virtual int state_dim() const = 0;
  virtual int input_dim() const = 0;
  virtual const std::vector<VariableInfo>& states() const = 0;
  virtual const std::vector<VariableInfo>& inputs() const = 0;
  virtual const std::vector<ParameterInfo>& parameter_info() const = 0;
  /// The parameter values the system was built with (parameter_info() order).
  virtual const std::vector<double>& parameters() const = 0;
  /// The value of the parameter NAME; throws std::out_of_range for no such name.
  double parameter(const std::string& name) const;

  /// Planar position components [x, y], or -1 when the system has none.
  virtual int position_x() const = 0;
  virtual int position_y() const = 0;
  bool planar() const { return position_x() >= 0 && position_y() >= 0; }
  /// Whether the MPC's speed term and clf_qp have a speed to track.
  virtual bool has_speed() const = 0;

  /// x' = f(x) + g(x) u at (x, u); arrays of state_dim() and input_dim() values.
  virtual void dynamics(const double* x, const double* u, double* x_dot) const = 0;
  /// f(x) (state_dim() values) and g(x) (state_dim() x input_dim(), column-major).
  virtual void drift(const double* x, double* f) const = 0;
  virtual void input_matrix(const double* x, double* g) const = 0;
  /// The derivative of the vector field along v at (x, u): d/ds (f + g u)(x + s v)
  /// at s = 0 (exact, by dual numbers).
  virtual void dynamics_jvp(const double* x, const double* u, const double* v,
                            double* out) const = 0;

  /// Which term of f(x) + g(x) u is not finite at (x, u), for the
  /// integrator's failure message ("model.f.2 'log(x - 3)' is NaN"); empty
  /// when the system cannot say (a compiled system's f and g have no names).
  virtual std::string explain_non_finite(const double* x, const double* u) const {
    (void)x;
    (void)u;
    return {};
  }

  virtual StateVector default_initial_state() const = 0;
  virtual InputVector default_input_lower() const = 0;
  virtual InputVector default_input_upper() const = 0;
  virtual std::vector<int> default_error_components() const = 0;
  /// The MPC's effort and rate weights when the scenario gives none.
  virtual std::vector<double> default_effort_weights() const = 0;
  virtual std::vector<double> default_rate_weights() const = 0;

  int state_index(const std::string& name) const { return index_of(states(), name); }
  int input_index(const std::string& name) const { return index_of(inputs(), name); }

  StateVector dynamics(const StateVector& x, const InputVector& u) const {
    StateVector dx(state_dim());
    dynamics(x.data(), u.data(), dx.data());
    return dx;
  }
};

namespace detail {
template <class Sys, class = void>
struct HasEffortWeights : std::false_type {};
template <class Sys>
struct HasEffortWeights<Sys,
                        std::void_t<decltype(std::declval<const Sys&>().default_effort_weights())>>
    : std::true_type {};
template <class Sys, class = void>
struct HasRateWeights : std::false_type {};
template <class Sys>
struct HasRateWeights<Sys, std::void_t<decltype(std::declval<const Sys&>().default_rate_weights())>>
    : std::true_type {};
}  // namespace detail

/// System for one registered system struct Sys.
template <class Sys>
class SystemModel final : public System {
 public:
  using StateFixed = typename Sys::template StateT<double>;
  using InputFixed = typename Sys::template InputT<double>;

  explicit SystemModel(const std::vector<double>& parameters) : SystemModel(Sys(parameters)) {}
  /// A system struct already built (an expression system, from its definition).
  explicit SystemModel(Sys sys)
      : sys_(std::move(sys)),
        states_(sys_.state_info()),
        inputs_(sys_.input_info()),
        parameter_info_(sys_.parameter_info()),
        parameters_(sys_.parameters()) {}

  /// The typed system, for the components templated on it.
  const Sys& typed() const { return sys_; }

  const char* type() const override { return Sys::kType; }
  int state_dim() const override { return Sys::kStateDim; }
  int input_dim() const override { return Sys::kInputDim; }
  const std::vector<VariableInfo>& states() const override { return states_; }
  const std::vector<VariableInfo>& inputs() const override { return inputs_; }
  const std::vector<ParameterInfo>& parameter_info() const override { return parameter_info_; }
  const std::vector<double>& parameters() const override { return parameters_; }
  int position_x() const override { return model::position_x(sys_); }
  int position_y() const override { return model::position_y(sys_); }
  bool has_speed() const override { return model::has_speed(sys_); }

  void dynamics(const double* x, const double* u, double* x_dot) const override {
    const Eigen::Map<const StateFixed> xs(x);
    const Eigen::Map<const InputFixed> us(u);
    Eigen::Map<StateFixed> out(x_dot);
    out = sys_.template dynamics<double>(xs, us);
  }
  void drift(const double* x, double* f) const override {
    const Eigen::Map<const StateFixed> xs(x);
    Eigen::Map<StateFixed> out(f);
    out = sys_.template drift<double>(xs);
  }
  void input_matrix(const double* x, double* g) const override {
    const Eigen::Map<const StateFixed> xs(x);
    Eigen::Map<typename Sys::template InputMatrixT<double>> out(g);
    out = sys_.template input_matrix<double>(xs);
  }

  void dynamics_jvp(const double* x, const double* u, const double* v, double* out) const override {
    using D = math::Dual<double>;
    typename Sys::template StateT<D> xd;
    typename Sys::template InputT<D> ud;
    for (int i = 0; i < Sys::kStateDim; ++i) xd(i) = D(x[i], v[i]);
    for (int j = 0; j < Sys::kInputDim; ++j) ud(j) = D(u[j], 0.0);
    const auto fd = sys_.template dynamics<D>(xd, ud);
    for (int i = 0; i < Sys::kStateDim; ++i) out[i] = fd(i).d;
  }

  StateVector default_initial_state() const override {
    return to_vector<StateVector>(sys_.default_initial_state());
  }
  InputVector default_input_lower() const override {
    return to_vector<InputVector>(sys_.default_input_lower());
  }
  InputVector default_input_upper() const override {
    return to_vector<InputVector>(sys_.default_input_upper());
  }
  std::vector<int> default_error_components() const override {
    return sys_.default_error_components();
  }
  std::vector<double> default_effort_weights() const override {
    if constexpr (detail::HasEffortWeights<Sys>::value) {
      return sys_.default_effort_weights();
    } else {
      return std::vector<double>(static_cast<std::size_t>(Sys::kInputDim), 0.05);
    }
  }
  std::vector<double> default_rate_weights() const override {
    if constexpr (detail::HasRateWeights<Sys>::value) {
      return sys_.default_rate_weights();
    } else {
      return std::vector<double>(static_cast<std::size_t>(Sys::kInputDim), 0.1);
    }
  }

 private:
  template <class V>
  static V to_vector(const std::vector<double>& values) {
    V v(static_cast<Eigen::Index>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i) v(static_cast<Eigen::Index>(i)) = values[i];
    return v;
  }

  Sys sys_;
  std::vector<VariableInfo> states_;
  std::vector<VariableInfo> inputs_;
  std::vector<ParameterInfo> parameter_info_;
  std::vector<double> parameters_;
};

inline double System::parameter(const std::string& name) const {
  const auto& info = parameter_info();
  for (std::size_t i = 0; i < info.size(); ++i) {
    if (info[i].name == name) return parameters()[i];
  }
  throw std::out_of_range("system " + std::string(type()) + " has no parameter " + name);
}

}  // namespace hocbf::model
