#pragma once
// A compiled expression: a flat postfix (RPN) program over a value stack,
// computed once by the parser (parser.hpp) and run by the evaluator
// (evaluator.hpp) for every scalar type. Flat rather than a tree: one
// contiguous array walked front to back, no pointer chasing and no recursion
// at evaluation.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "hocbf/errors.hpp"

namespace hocbf::expression {

// In three groups, in this order: pushes, unary operations, binary
// operations (is_push and is_binary below rely on it).
enum class Op : std::uint8_t {
  // Push a value.
  kConstant,   ///< Instruction::value
  kState,      ///< state[slot]
  kInput,      ///< input[slot]
  kParameter,  ///< parameters[slot] (a double the caller owns: see Variables)
  kTime,       ///< the time
  // Replace the top value.
  kNegate,
  kSin,
  kCos,
  kTan,
  kAsin,
  kAcos,
  kAtan,
  kSinh,
  kCosh,
  kTanh,
  kExp,
  kLog,
  kSqrt,
  kAbs,
  // Replace the two top values (a below b) by one.
  kAdd,
  kSubtract,
  kMultiply,
  kDivide,
  /// a^b with b varying: the general power (a > 0 for its derivative in b).
  kPower,
  /// a^b with b independent of the variables (a number or a parameter):
  /// pow(a, value of b), defined for a < 0 with an integer b.
  kPowerFixedExponent,
  kAtan2,  ///< atan2(a, b): the angle of the point (b, a)
  kHypot,
  kMin,
  kMax,
};

/// Pushes one value (kConstant ... kTime).
inline bool is_push(Op op) { return op <= Op::kTime; }
/// Replaces the two top values by one (kAdd ... kMax).
inline bool is_binary(Op op) { return op >= Op::kAdd; }

struct Instruction {
  Op op = Op::kConstant;
  std::int32_t slot = 0;  ///< for kState, kInput, kParameter
  double value = 0.0;     ///< for kConstant
};

/// A use of a function whose derivative jumps somewhere (abs, min, max, and
/// hypot at the origin): the barrier chain must not differentiate there.
struct NonSmoothSite {
  std::string function;
  int column = 0;  ///< of the function's name in the text
  int instruction = 0;
};

struct Program {
  std::vector<Instruction> code;
  /// The 0-based column in the text each instruction came from (the operator,
  /// the function's or variable's name, the number).
  std::vector<int> columns;
  /// The most values the program holds at once (<= kMaxStackDepth).
  int stack_depth = 0;
  std::vector<NonSmoothSite> non_smooth_sites;
  bool uses_time = false;
  bool uses_inputs = false;

  bool smooth() const { return non_smooth_sites.empty(); }
};

/// Bad expression text: what is wrong (what() and message()) and where, the
/// 0-based column inside the text. The scenario reader will report it as
/// FILE:LINE:COL with COL the column of the string plus this one.
class ParseError : public InputError {
 public:
  ParseError(int column, const std::string& message)
      : InputError(message), column_(column), message_(message) {}
  int column() const { return column_; }
  const std::string& message() const { return message_; }

 private:
  int column_;
  std::string message_;
};

/// Bad declared names: a duplicate, a name that clashes with a function or
/// constant, a string that is not a name, too many names. Names the list
/// ("states", "inputs", "parameters", "time") and the index in it.
class NameError : public InputError {
 public:
  NameError(std::string list, int index, const std::string& message)
      : InputError(message), list_(std::move(list)), index_(index) {}
  const std::string& list() const { return list_; }
  int index() const { return index_; }

 private:
  std::string list_;
  int index_;
};

}  // namespace hocbf::expression
