#pragma once
// Every limit of the expression engine, in one place (docs/extending.md,
// "Expressions (the engine)"). Each is enforced with an error that names it:
// the text's length and nesting by the parser (ParseError, with the column),
// the program's length and evaluation stack by the compiler (ParseError), the
// numbers of declared names by SymbolTable (NameError).
namespace hocbf::expression {

/// Characters of one expression's text.
inline constexpr int kMaxExpressionLength = 4096;
/// Open parentheses, function calls, signs and exponents enclosing a point of
/// the text: the parser's recursion depth, so it also bounds the C++ stack.
inline constexpr int kMaxNestingDepth = 64;
/// Instructions of one compiled program (after constant folding).
inline constexpr int kMaxProgramLength = 2048;
/// Values the evaluator holds at once. The evaluator's stack is a fixed
/// array of this size (no allocation per evaluation); a program that would
/// need more is refused when it is compiled. Nesting alone can need up to
/// 2 values a level (a + b * (c + d * (...))), so this is not implied by
/// kMaxNestingDepth.
inline constexpr int kMaxStackDepth = 96;
/// Declared names of each kind (the issue asks for at least 12 states and 4
/// inputs).
inline constexpr int kMaxStates = 32;
inline constexpr int kMaxInputs = 16;
inline constexpr int kMaxParameters = 256;

}  // namespace hocbf::expression
