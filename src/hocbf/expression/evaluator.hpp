#pragma once
// Runs a compiled Program (program.hpp) for any scalar S: double, nested
// math::Dual, math::MultiDual. Written once, so the barrier chain's Lie
// derivatives and the MPC's Jacobians come from automatic differentiation
// through it, exactly as through a compiled system's templated f and g.
//
// No allocation per evaluation: the values live in a fixed array of
// kMaxStackDepth on the C++ stack (the parser refuses a program that needs
// more), and the program is computed once.
#include <cmath>
#include <new>
#include <optional>
#include <type_traits>

#include "hocbf/expression/expression_limits.hpp"
#include "hocbf/expression/program.hpp"
#include "hocbf/math/dual.hpp"
#include "hocbf/math/elementary_functions.hpp"

#if defined(__GNUC__)
#define HOCBF_EXPRESSION_INLINE __attribute__((always_inline)) inline
#else
#define HOCBF_EXPRESSION_INLINE inline
#endif

namespace hocbf::expression {

/// What a program's variables read. Each pointer may be null when the
/// program does not use that kind (a barrier has no inputs). Parameters stay
/// doubles whatever S is: they carry no derivative.
template <class S>
struct Variables {
  const S* state = nullptr;
  const S* input = nullptr;
  const double* parameters = nullptr;
  S time = S(0.0);
};

namespace detail {

// min and max by comparison, which every scalar has (on the value: Dual's
// comparisons look at the value only); the same choice of argument as
// std::min and std::max, so min(a, a + 0) and ties pick a.
template <class S>
HOCBF_EXPRESSION_INLINE S minimum(const S& a, const S& b) {
  return b < a ? b : a;
}
template <class S>
HOCBF_EXPRESSION_INLINE S maximum(const S& a, const S& b) {
  return a < b ? b : a;
}

/// No check at the non-smooth functions (evaluate).
struct NoCheck {
  template <class S>
  HOCBF_EXPRESSION_INLINE void operator()(int /*instruction*/, Op /*op*/, const S* /*arguments*/) {}
};

// Not forced inline: the scalars every component uses are compiled once, in
// the expression layer (scalar_instances.hpp), not in every file that
// evaluates a program; a call is nothing beside a program's instructions.
template <class S, class Check>
S run(const Program& program, const Variables<S>& variables, Check&& check) {
  static_assert(std::is_trivially_destructible_v<S>, "the value stack never destroys its values");
  // The functions of every scalar, Eigen's AutoDiffScalar included
  // (elementary_functions.hpp).
  namespace fn = math::elementary;
  using math::value_of;
  using math::elementary::value_of;
  // Raw storage: an array of S would value-initialize all kMaxStackDepth
  // values (for a nested Dual, kilobytes) on every call. Every value is
  // constructed by a push before it is read.
  alignas(S) unsigned char storage[sizeof(S) * kMaxStackDepth];
  S* stack = reinterpret_cast<S*>(storage);
  int top = -1;  // index of the top value
  const Instruction* code = program.code.data();
  const int length = static_cast<int>(program.code.size());
  for (int i = 0; i < length; ++i) {
    const Instruction& in = code[i];
    switch (in.op) {
      case Op::kConstant:
        new (stack + ++top) S(in.value);
        break;
      case Op::kState:
        new (stack + ++top) S(variables.state[in.slot]);
        break;
      case Op::kInput:
        new (stack + ++top) S(variables.input[in.slot]);
        break;
      case Op::kParameter:
        new (stack + ++top) S(variables.parameters[in.slot]);
        break;
      case Op::kTime:
        new (stack + ++top) S(variables.time);
        break;
      case Op::kNegate:
        stack[top] = -stack[top];
        break;
      case Op::kSin:
        stack[top] = fn::sin(stack[top]);
        break;
      case Op::kCos:
        stack[top] = fn::cos(stack[top]);
        break;
      case Op::kTan:
        stack[top] = fn::tan(stack[top]);
        break;
      case Op::kAsin:
        stack[top] = fn::asin(stack[top]);
        break;
      case Op::kAcos:
        stack[top] = fn::acos(stack[top]);
        break;
      case Op::kAtan:
        stack[top] = fn::atan(stack[top]);
        break;
      case Op::kSinh:
        stack[top] = fn::sinh(stack[top]);
        break;
      case Op::kCosh:
        stack[top] = fn::cosh(stack[top]);
        break;
      case Op::kTanh:
        stack[top] = fn::tanh(stack[top]);
        break;
      case Op::kExp:
        stack[top] = fn::exp(stack[top]);
        break;
      case Op::kLog:
        stack[top] = fn::log(stack[top]);
        break;
      case Op::kSqrt:
        stack[top] = fn::sqrt(stack[top]);
        break;
      case Op::kAbs:
        check(i, in.op, stack + top);
        stack[top] = fn::abs(stack[top]);
        break;
      default: {
        // The binary operations: a below b, the result replaces a.
        S& lhs = stack[top - 1];
        const S& rhs = stack[top];
        switch (in.op) {
          case Op::kAdd:
            lhs = lhs + rhs;
            break;
          case Op::kSubtract:
            lhs = lhs - rhs;
            break;
          case Op::kMultiply:
            lhs = lhs * rhs;
            break;
          case Op::kDivide:
            lhs = lhs / rhs;
            break;
          case Op::kPower:
            lhs = fn::pow(lhs, rhs);
            break;
          case Op::kPowerFixedExponent:
            lhs = fn::pow_number(lhs, value_of(rhs));
            break;
          case Op::kAtan2:
            lhs = fn::atan2(lhs, rhs);
            break;
          case Op::kHypot:
            check(i, in.op, stack + top - 1);
            lhs = fn::hypot(lhs, rhs);
            break;
          case Op::kMin:
            check(i, in.op, stack + top - 1);
            lhs = minimum(lhs, rhs);
            break;
          case Op::kMax:
            check(i, in.op, stack + top - 1);
            lhs = maximum(lhs, rhs);
            break;
          default:
            break;  // every push and unary operation is handled above
        }
        --top;
      }
    }
  }
  return stack[0];
}

}  // namespace detail

/// The program's value at the variables.
template <class S>
S evaluate(const Program& program, const Variables<S>& variables) {
  return detail::run(program, variables, detail::NoCheck{});
}

/// The first non-smooth site (program.hpp) the variables hit exactly: abs at
/// 0, min or max of two equal values, hypot at (0, 0). There the derivative
/// the evaluator gives is one one-sided choice, which the barrier chain must
/// refuse at validation. Empty when none is hit (always for a smooth program).
std::optional<NonSmoothSite> find_non_smooth_point(const Program& program,
                                                   const Variables<double>& variables);

}  // namespace hocbf::expression

#include "hocbf/expression/scalar_instances.hpp"
