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
#include <cmath>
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

/// The `model.type` of an expression system (the one spelling: the struct's
/// kType, the runtime face's type() and the registry's name are this).
inline constexpr const char* kExpressionType = "expression";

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

  /// An entry that is not finite at a state.
  struct NonFinite {
    std::string key;  ///< under model: ("f.2", "g.1.0", "speed")
    const ExpressionEntry* entry = nullptr;
    double value = 0.0;  ///< the entry's value (for g with inputs: times the input)
    int input = -1;      ///< for g with inputs: the input it multiplies
  };
  /// The first entry of f, then g (row by row), then the speed when
  /// WITH_SPEED, that is not finite at X; with inputs U, a g entry counts
  /// when its product with its input is not finite. Nothing when all are.
  /// The reader's check at the initial state and the integrator's failure
  /// message (ExpressionSystemModel::explain_non_finite) both ask it.
  std::optional<NonFinite> first_non_finite(const double* x, const double* u,
                                            bool with_speed) const;

  /// f at X (state_dim() values), and g at X row-major (g[i * inputs + j]):
  /// through the joint programs when there are, else entry by entry (the
  /// same values either way).
  template <class S>
  void evaluate_f(const S* x, S* out) const;
  template <class S>
  void evaluate_g(const S* x, S* out) const;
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

namespace detail {
template <class S>
void evaluate_entries(const std::vector<ExpressionEntry>& entries, const JointEntries& joint,
                      const S* x, const double* parameters, S* out) {
  if (joint.program) {
    for (std::size_t k = 0; k < entries.size(); ++k) {
      if (entries[k].constant) out[k] = S(entries[k].value);
    }
    expression::Variables<S> v;
    v.state = x;
    v.parameters = parameters;
    expression::evaluate_joint(*joint.program, v, out, joint.entries.data());
    return;
  }
  for (std::size_t k = 0; k < entries.size(); ++k) {
    out[k] = evaluate_entry<S>(entries[k], x, parameters);
  }
}
}  // namespace detail

template <class S>
void ExpressionSystemDefinition::evaluate_f(const S* x, S* out) const {
  detail::evaluate_entries(f, f_joint, x, parameters.data(), out);
}
template <class S>
void ExpressionSystemDefinition::evaluate_g(const S* x, S* out) const {
  detail::evaluate_entries(g, g_joint, x, parameters.data(), out);
}

inline std::optional<ExpressionSystemDefinition::NonFinite>
ExpressionSystemDefinition::first_non_finite(const double* x, const double* u,
                                             bool with_speed) const {
  const int n = state_dim(), m = input_dim();
  const double* p = parameters.data();
  for (int i = 0; i < n; ++i) {
    const ExpressionEntry& e = f[static_cast<std::size_t>(i)];
    const double v = detail::evaluate_entry<double>(e, x, p);
    if (!std::isfinite(v)) return NonFinite{"f." + std::to_string(i), &e, v, -1};
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      const ExpressionEntry& e = g[static_cast<std::size_t>(i * m + j)];
      const double v = detail::evaluate_entry<double>(e, x, p);
      const std::string key = "g." + std::to_string(i) + "." + std::to_string(j);
      if (u == nullptr) {
        if (!std::isfinite(v)) return NonFinite{key, &e, v, -1};
      } else if (!std::isfinite(v) || !std::isfinite(v * u[j])) {
        return NonFinite{key, &e, v * u[j], j};
      }
    }
  }
  if (with_speed && has_speed) {
    const double v = detail::evaluate_entry<double>(speed, x, p);
    if (!std::isfinite(v)) return NonFinite{"speed", &speed, v, -1};
  }
  return std::nullopt;
}

template <int NX, int NU>
struct ExpressionSystemT {
  static_assert(NX >= 1 && NX <= kMaxStateDim && NU >= 1 && NU <= kMaxInputDim,
                "an expression system holds 1..kMaxStateDim states and 1..kMaxInputDim inputs");
  static constexpr const char* kType = kExpressionType;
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

  /// The definition it evaluates (the runtime face, ExpressionSystemModel,
  /// holds the same one: names, units, parameters and defaults are its).
  const std::shared_ptr<const ExpressionSystemDefinition>& shared_definition() const {
    return def_;
  }
  int position_x() const { return def_->position_x; }
  int position_y() const { return def_->position_y; }
  bool has_speed() const { return def_->has_speed; }

  template <class S>
  StateT<S> drift(const StateT<S>& x) const {
    StateT<S> f;
    for (int i = n_; i < NX; ++i) f(i) = S(0.0);  // padding
    def_->evaluate_f(x.data(), f.data());         // the first n_ entries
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
