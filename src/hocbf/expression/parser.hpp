#pragma once
// Expression text -> a compiled Program (program.hpp). The grammar, lowest
// precedence first (docs/extending.md, "Expressions (the engine)"):
//
//   expression := term (("+" | "-") term)*
//   term       := signed (("*" | "/") signed)*
//   signed     := ("-" | "+") signed | power
//   power      := primary ("^" signed)?        right-associative; -x^2 = -(x^2)
//   primary    := number | name | name "(" expression ("," expression)* ")"
//               | "(" expression ")"
//   number     := digits ["." digits] | "." digits, then [("e" | "E") ["+" | "-"] digits]
//
// Names resolve against a SymbolTable: the caller's states, inputs,
// parameters and (optionally) time, and the constant pi.
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "hocbf/expression/program.hpp"

namespace hocbf::expression {

/// A function of the language: its name, argument count and instruction.
struct FunctionInfo {
  const char* name;
  int arity;
  Op op;
  bool smooth;  ///< false: abs, min, max, hypot (NonSmoothSite)
};
/// Every function, in the order the error messages list them.
const std::vector<FunctionInfo>& functions();

/// What an expression may refer to. Parameters are named here; their values
/// stay with the caller (Variables::parameters), so overriding one (--set)
/// needs no reparse and gives the same doubles as a reparse would.
struct Declarations {
  std::vector<std::string> states;
  std::vector<std::string> inputs;
  std::vector<std::string> parameters;
  std::string time;  ///< the time's name ("t"), or empty for none
};

/// Declarations checked once (NameError) and indexed for the parser.
class SymbolTable {
 public:
  explicit SymbolTable(Declarations declarations);

  const Declarations& declarations() const { return declarations_; }
  /// The variable called name (nullptr when none).
  const Instruction* find(std::string_view name) const;
  /// "states: x, y; inputs: a; parameters: none; time: t; constants: pi;
  /// functions: sin, ..." for the unknown-name error.
  std::string known_names() const;

 private:
  Declarations declarations_;
  std::unordered_map<std::string, Instruction> variables_;
};

/// Compiles text (ParseError with the column on any fault; limits in
/// expression_limits.hpp). Subexpressions made of numbers only are folded to
/// one constant, computed by the evaluator's own double operations in the
/// same order, so folding changes no result.
Program parse(std::string_view text, const SymbolTable& symbols);

}  // namespace hocbf::expression
