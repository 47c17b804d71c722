#pragma once
// Several programs (program.hpp) evaluated together: the entries of an
// expression system's f, or of its g. Each entry alone is a program of its
// own, so `v*cos(theta)` and `v*sin(theta)` would load theta twice and
// evaluate the trigonometry twice; a compiled system's f is one function, in
// which the compiler shares that work. A JointProgram is the entries' union
// as one graph: a subexpression that occurs in several entries (or twice in
// one) is computed once, and the sine and cosine of one argument are one
// step (math::elementary::sin_cos: for a nested Dual, one libm sincos at the
// bottom instead of one sin and one cos at every level).
//
// The values are the entries' own: the same operations on the same operands
// in the same order, only not repeated, so each output is bit for bit what
// evaluate() gives for its program (tests/expression/test_random_expressions.cpp,
// ExpressionRandom.Joint*).
//
// The steps write to numbered slots, reused once a value's last reader has
// run; a join that would hold more than kMaxJointSlots values at once is
// refused (join_programs returns nothing) and the caller evaluates the
// programs one by one.
#include <cstdint>
#include <new>
#include <optional>
#include <type_traits>
#include <vector>

#include "hocbf/expression/evaluator.hpp"
#include "hocbf/expression/program.hpp"
#include "hocbf/math/elementary_functions.hpp"

namespace hocbf::expression {

/// The most values a joint program holds at once.
inline constexpr int kMaxJointSlots = 128;

struct JointStep {
  Op op = Op::kConstant;
  std::int32_t out = 0;         ///< the slot written
  std::int32_t out_cos = -1;    ///< for kSin: the slot of the same argument's cosine, or -1
  std::int32_t a = -1, b = -1;  ///< the operands' slots (a unary step reads a)
  std::int32_t index = 0;       ///< for kState, kInput, kParameter
  double value = 0.0;           ///< for kConstant
};

struct JointProgram {
  std::vector<JointStep> steps;
  std::vector<std::int32_t> outputs;  ///< the slot of each program's value, in the order given
  int slots = 0;                      ///< the most slots in use (<= kMaxJointSlots)
};

/// The programs as one; nothing when they would hold more than
/// kMaxJointSlots values at once.
std::optional<JointProgram> join_programs(const std::vector<const Program*>& programs);

namespace detail {

// Writes VALUE, already computed, to the slot TO. A step's result must not
// be constructed in its slot directly (`new (to) S(a + b)` elides the copy
// in C++17): the slot may be an operand's, which the operation still reads
// while it writes its result.
// (VALUE's type is not deduced: an Eigen AutoDiffScalar operation returns an
// expression type that converts to S.)
template <class S>
struct Exactly {
  using type = S;
};
template <class S>
HOCBF_EXPRESSION_INLINE void put(S* to, const typename Exactly<S>::type& value) {
  new (to) S(value);
}

// Not forced inline, as run() (evaluator.hpp): compiled once per scalar in
// the expression layer (scalar_instances.hpp).
template <class S>
void run_joint(const JointProgram& program, const Variables<S>& variables, S* out,
               const std::int32_t* target) {
  static_assert(std::is_trivially_destructible_v<S>, "the slots never destroy their values");
  namespace fn = math::elementary;
  using math::value_of;
  using math::elementary::value_of;
  alignas(S) unsigned char storage[sizeof(S) * kMaxJointSlots];
  S* x = reinterpret_cast<S*>(storage);
  for (const JointStep& s : program.steps) {
    S* to = x + s.out;
    switch (s.op) {
      case Op::kConstant:
        new (to) S(s.value);  // no operand: constructed in place
        break;
      case Op::kState:
        put(to, variables.state[s.index]);
        break;
      case Op::kInput:
        put(to, variables.input[s.index]);
        break;
      case Op::kParameter:
        new (to) S(variables.parameters[s.index]);
        break;
      case Op::kTime:
        put(to, variables.time);
        break;
      case Op::kNegate:
        put(to, -x[s.a]);
        break;
      case Op::kSin:
        if (s.out_cos >= 0) {
          S sine, cosine;
          fn::sin_cos(x[s.a], sine, cosine);
          put(to, sine);
          put(x + s.out_cos, cosine);
        } else {
          put(to, fn::sin(x[s.a]));
        }
        break;
      case Op::kCos:
        put(to, fn::cos(x[s.a]));
        break;
      case Op::kTan:
        put(to, fn::tan(x[s.a]));
        break;
      case Op::kAsin:
        put(to, fn::asin(x[s.a]));
        break;
      case Op::kAcos:
        put(to, fn::acos(x[s.a]));
        break;
      case Op::kAtan:
        put(to, fn::atan(x[s.a]));
        break;
      case Op::kSinh:
        put(to, fn::sinh(x[s.a]));
        break;
      case Op::kCosh:
        put(to, fn::cosh(x[s.a]));
        break;
      case Op::kTanh:
        put(to, fn::tanh(x[s.a]));
        break;
      case Op::kExp:
        put(to, fn::exp(x[s.a]));
        break;
      case Op::kLog:
        put(to, fn::log(x[s.a]));
        break;
      case Op::kSqrt:
        put(to, fn::sqrt(x[s.a]));
        break;
      case Op::kAbs:
        put(to, fn::abs(x[s.a]));
        break;
      case Op::kAdd:
        put(to, x[s.a] + x[s.b]);
        break;
      case Op::kSubtract:
        put(to, x[s.a] - x[s.b]);
        break;
      case Op::kMultiply:
        put(to, x[s.a] * x[s.b]);
        break;
      case Op::kDivide:
        put(to, x[s.a] / x[s.b]);
        break;
      case Op::kPower:
        put(to, fn::pow(x[s.a], x[s.b]));
        break;
      case Op::kPowerFixedExponent:
        put(to, fn::pow_number(x[s.a], value_of(x[s.b])));
        break;
      case Op::kAtan2:
        put(to, fn::atan2(x[s.a], x[s.b]));
        break;
      case Op::kHypot:
        put(to, fn::hypot(x[s.a], x[s.b]));
        break;
      case Op::kMin:
        put(to, minimum(x[s.a], x[s.b]));
        break;
      case Op::kMax:
        put(to, maximum(x[s.a], x[s.b]));
        break;
    }
  }
  const std::int32_t* o = program.outputs.data();
  for (std::size_t i = 0; i < program.outputs.size(); ++i) out[target[i]] = x[o[i]];
}

}  // namespace detail

/// Every program's value at the variables: the value of the I-th program
/// join_programs was given goes to OUT[TARGET[I]].
template <class S>
void evaluate_joint(const JointProgram& program, const Variables<S>& variables, S* out,
                    const std::int32_t* target) {
  detail::run_joint(program, variables, out, target);
}

}  // namespace hocbf::expression

#include "hocbf/expression/joint_scalar_instances.hpp"
