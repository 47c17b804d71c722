#pragma once
// A system written as expressions in the scenario (`model: {type: expression,
// states, inputs, parameters, f, g, position, speed}`, docs/extending.md,
// "Your own system"): x' = f(x) + g(x) u with every entry of f and g a text
// compiled once (expression/parser.hpp) and evaluated for every scalar the
// components use (double, nested Dual, MultiDual), so the chain's Lie
// derivatives and the MPC's Jacobians and Hessians are exact, as for a
// compiled system.
//
// The components are templated on a system struct of fixed dimensions
// (system.hpp); ExpressionSystemT<NX, NU> is that struct for up to NX states
// and exactly NU inputs, with the expressions in an immutable definition it
// shares. Compiling every component for every state count would cost the
// build minutes per count, so the registry instantiates it for the state
// capacities kExpressionStateCapacities and every NU, and a system of n <= NX
// states runs in the smallest capacity that holds it: the states n..NX-1 are
// padding, with f = 0 and g = 0, never read by a barrier, a cost or an
// error, so they stay 0 and change no value of the others (the components
// see them through systems/padded_components.hpp; the rest of the simulator
// sees the n states only, through ExpressionSystemModel).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "hocbf/expression/evaluator.hpp"
#include "hocbf/expression/joint_program.hpp"
#include "hocbf/expression/program.hpp"
#include "hocbf/model/variable_info.hpp"
#include "hocbf/types.hpp"

namespace hocbf::model {

/// The state capacities the expression systems are compiled for.
inline constexpr int kExpressionStateCapacities[] = {4, 8, kMaxStateDim};
/// The smallest capacity that holds n states (0 when none does).
constexpr int expression_state_capacity(int n) {
  for (int c : kExpressionStateCapacities) {
    if (n >= 1 && n <= c) return c;
  }
  return 0;
}

/// One entry of f, g or the speed: a constant (no evaluation at all) or a
/// program, and its text for messages.
struct ExpressionEntry {
  bool constant = true;
  double value = 0.0;  ///< when constant
  expression::Program program;
  std::string text;
};

/// The entries of f, or of g, that are not constants, as one program
/// (expression/joint_program.hpp: what they share computed once), and the
/// entry each of its values fills. No program when the join was refused:
/// the entries are then evaluated one by one, to the same values.
struct JointEntries {
  std::optional<expression::JointProgram> program;
  std::vector<std::int32_t> entries;
};

/// Everything an expression system is, checked and compiled
/// (build_expression_system in expression_system_builder.hpp makes it).
struct ExpressionSystemDefinition {
  std::vector<VariableInfo> states, inputs;
  std::vector<ParameterInfo> parameter_info;
  std::vector<double> parameters;  ///< parameter_info() order: the programs' slots
  std::vector<ExpressionEntry> f;  ///< one a state
  std::vector<ExpressionEntry> g;  ///< row-major: g[i * inputs + j] is g(x)_ij
  JointEntries f_joint, g_joint;
  int position_x = -1, position_y = -1;
  bool has_speed = false;
  ExpressionEntry speed;
  std::vector<double> initial_state;             ///< the default: 0 for every state
  std::vector<double> input_lower, input_upper;  ///< the default: none (the reader requires them)
  std::vector<int> error_components;             ///< the position when declared, else every state

  int state_dim() const { return static_cast<int>(states.size()); }
  int input_dim() const { return static_cast<int>(inputs.size()); }
};

namespace detail {
template <class S>
HOCBF_EXPRESSION_INLINE S evaluate_entry(const ExpressionEntry& e, const S* x,
                                         const double* parameters) {
  if (e.constant) return S(e.value);
  expression::Variables<S> v;
  v.state = x;
  v.parameters = parameters;
  return expression::evaluate(e.program, v);
}
}  // namespace detail

template <int NX, int NU>
struct ExpressionSystemT {
  static_assert(NX >= 1 && NX <= kMaxStateDim && NU >= 1 && NU <= kMaxInputDim,
                "an expression system holds 1..kMaxStateDim states and 1..kMaxInputDim inputs");
  static constexpr const char* kType = "expression";
  static constexpr int kStateDim = NX;
  static constexpr int kInputDim = NU;
  /// The position is the definition's (position_x() below); components ask
  /// model::position_x(sys) (system_traits.hpp), which reads either.
  static constexpr int kPositionX = -1;
  static constexpr int kPositionY = -1;
  template <class S>
  using StateT = Eigen::Matrix<S, kStateDim, 1>;
  template <class S>
  using InputT = Eigen::Matrix<S, kInputDim, 1>;
  template <class S>
  using InputMatrixT = Eigen::Matrix<S, kStateDim, kInputDim>;

  explicit ExpressionSystemT(std::shared_ptr<const ExpressionSystemDefinition> definition)
      : def_(std::move(definition)), n_(def_->state_dim()) {
    // Where each joint value of g goes in this capacity's column-major
    // InputMatrixT (the definition's entries are row-major over n states).
    const auto& entries = def_->g_joint.entries;
    for (std::size_t k = 0; k < entries.size() && k < g_target_.size(); ++k) {
      const int i = entries[k] / NU, j = entries[k] % NU;
      g_target_[k] = j * NX + i;
    }
  }

  const ExpressionSystemDefinition& definition() const { return *def_; }
  const std::shared_ptr<const ExpressionSystemDefinition>& shared_definition() const {
    return def_;
  }

  const std::vector<VariableInfo>& state_info() const { return def_->states; }
  const std::vector<VariableInfo>& input_info() const { return def_->inputs; }
  const std::vector<ParameterInfo>& parameter_info() const { return def_->parameter_info; }
  std::vector<double> parameters() const { return def_->parameters; }
  int position_x() const { return def_->position_x; }
  int position_y() const { return def_->position_y; }
  bool has_speed() const { return def_->has_speed; }

  std::vector<double> default_initial_state() const { return def_->initial_state; }
  std::vector<double> default_input_lower() const { return def_->input_lower; }
  std::vector<double> default_input_upper() const { return def_->input_upper; }
  std::vector<int> default_error_components() const { return def_->error_components; }

  template <class S>
  StateT<S> drift(const StateT<S>& x) const {
    StateT<S> f;
    const double* p = def_->parameters.data();
    for (int i = n_; i < NX; ++i) f(i) = S(0.0);  // padding
    if (const auto& joint = def_->f_joint; joint.program) {
      for (int i = 0; i < n_; ++i) {
        const ExpressionEntry& e = def_->f[static_cast<std::size_t>(i)];
        if (e.constant) f(i) = S(e.value);
      }
      expression::Variables<S> v;
      v.state = x.data();
      v.parameters = p;
      expression::evaluate_joint(*joint.program, v, f.data(), joint.entries.data());
      return f;
    }
    for (int i = 0; i < n_; ++i) {
      f(i) = detail::evaluate_entry<S>(def_->f[static_cast<std::size_t>(i)], x.data(), p);
    }
    return f;
  }

  template <class S>
  InputMatrixT<S> input_matrix(const StateT<S>& x) const {
    InputMatrixT<S> g;
    const double* p = def_->parameters.data();
    for (int i = n_; i < NX; ++i) {
      for (int j = 0; j < NU; ++j) g(i, j) = S(0.0);  // padding
    }
    if (const auto& joint = def_->g_joint; joint.program) {
      for (int i = 0; i < n_; ++i) {
        for (int j = 0; j < NU; ++j) {
          const ExpressionEntry& e = def_->g[static_cast<std::size_t>(i * NU + j)];
          if (e.constant) g(i, j) = S(e.value);
        }
      }
      expression::Variables<S> v;
      v.state = x.data();
      v.parameters = p;
      expression::evaluate_joint(*joint.program, v, g.data(), g_target_.data());
      return g;
    }
    for (int i = 0; i < n_; ++i) {
      for (int j = 0; j < NU; ++j) {
        g(i, j) =
            detail::evaluate_entry<S>(def_->g[static_cast<std::size_t>(i * NU + j)], x.data(), p);
      }
    }
    return g;
  }

  template <class S>
  StateT<S> dynamics(const StateT<S>& x, const InputT<S>& u) const {
    return drift<S>(x) + input_matrix<S>(x) * u;
  }

  /// The speed the MPC's speed term tracks (0 when the definition declares
  /// none: the components ask has_speed() first).
  template <class S>
  S speed(const StateT<S>& x) const {
    if (!def_->has_speed) return S(0.0);
    return detail::evaluate_entry<S>(def_->speed, x.data(), def_->parameters.data());
  }

 private:
  std::shared_ptr<const ExpressionSystemDefinition> def_;
  int n_;                                         ///< the definition's states; NX - n_ are padding
  std::array<std::int32_t, NX * NU> g_target_{};  ///< see the constructor
};

}  // namespace hocbf::model
