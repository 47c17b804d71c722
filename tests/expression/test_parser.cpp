// The parser: precedence and associativity against hand-computed values,
// constant folding, parameters, the non-smooth sites, and every error with
// its exact column and message (src/hocbf/expression/parser.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "expression_test_support.hpp"
#include "hocbf/expression/expression_limits.hpp"

namespace hocbf::expression {
namespace {

using testing::unicycle_symbols;
using testing::value_at;

const std::vector<double> kState = {3.0, 2.0, 1.5, 0.25};  // x, y, v, theta

TEST(ExpressionParser, PrecedenceAndAssociativityGiveTheHandComputedValues) {
  struct Case {
    const char* text;
    double expected;
  };
  const Case cases[] = {
      {"2+3*4", 14.0},
      {"2*3^2", 18.0},
      {"-2^2", -4.0},  // ^ binds tighter than the sign
      {"-x^2", -9.0},
      {"(-x)^2", 9.0},
      {"2^3^2", 512.0},  // right-associative
      {"(2^3)^2", 64.0},
      {"2^-1", 0.5},
      {"2^-1^2", 0.5},  // 2^(-(1^2))
      {"8/2/2", 2.0},   // left-associative
      {"8-2-2", 4.0},
      {"2*-3", -6.0},
      {"x - -y", 5.0},
      {"--2", 2.0},
      {"+-+2", -2.0},
      {"1e3", 1000.0},
      {"1.5E-1", 0.15},
      {"1.e1", 10.0},
      {"2e+2", 200.0},
      {".5", 0.5},
      {"3.", 3.0},
      {"  x *\ty ", 6.0},
      {"x *\r\n  y\n", 6.0},
      {"x*y^2/v", 3.0 * 4.0 / 1.5},
      {"x - y*v + theta", 3.0 - 3.0 + 0.25},
      {"(x - y)*(v + theta)", 1.0 * 1.75},
      {"L*x", 1.5},
      {"t + 1", 8.0},
      {"a*omega", -6.0},
      {"atan2(y, x)", std::atan2(2.0, 3.0)},
      {"min(x, y) + max(x, y)", 5.0},
      {"pow(y, 3)", 8.0},
      {"hypot(x, 4)", 5.0},
      {"sqrt(x^2 + 16)", 5.0},
      {"pi", 3.14159265358979323846},
      {"cos(pi)", -1.0},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(value_at(c.text, kState, {2.0, -3.0}, {0.5}, 7.0), c.expected) << c.text;
  }
}

TEST(ExpressionParser, ConstantSubexpressionsFoldToOneConstantWithTheSameDouble) {
  const Program folded = parse("0.1 + 0.2 + x", unicycle_symbols());
  ASSERT_EQ(folded.code.size(), 3u);  // (0.1 + 0.2), x, +
  EXPECT_EQ(folded.code[0].op, Op::kConstant);
  EXPECT_EQ(folded.code[0].value, 0.1 + 0.2);
  // Left to right, x * 2 * 3 is (x * 2) * 3: nothing to fold, nothing reordered.
  EXPECT_EQ(parse("x*2*3", unicycle_symbols()).code.size(), 5u);
  EXPECT_EQ(parse("-(2^0.5)*sin(1/3)", unicycle_symbols()).code.size(), 1u);
  EXPECT_EQ(value_at("-(2^0.5)*sin(1/3) + x", kState),
            -std::pow(2.0, 0.5) * std::sin(1.0 / 3.0) + 3.0);
}

TEST(ExpressionParser, ParametersStaySlotsSoANewValueNeedsNoReparse) {
  const Program program = parse("x*L", unicycle_symbols());
  ASSERT_EQ(program.code.size(), 3u);
  EXPECT_EQ(program.code[1].op, Op::kParameter);
  std::vector<double> parameters = {0.5};
  const Variables<double> at{kState.data(), nullptr, parameters.data(), 0.0};
  EXPECT_EQ(evaluate(program, at), 1.5);
  parameters[0] = 0.3;  // what --set will do
  EXPECT_EQ(evaluate(program, at), value_at("x*0.3", kState));
}

TEST(ExpressionParser, AnExponentThatCannotVaryIsAFixedPower) {
  EXPECT_EQ(parse("x^2", unicycle_symbols()).code.back().op, Op::kPowerFixedExponent);
  EXPECT_EQ(parse("x^L", unicycle_symbols()).code.back().op, Op::kPowerFixedExponent);
  EXPECT_EQ(parse("pow(x, 2*L)", unicycle_symbols()).code.back().op, Op::kPowerFixedExponent);
  EXPECT_EQ(parse("x^y", unicycle_symbols()).code.back().op, Op::kPower);
  EXPECT_EQ(parse("x^t", unicycle_symbols()).code.back().op, Op::kPower);
  // Its derivative at a negative base is finite (the general a^b's log(a) is not).
  const Program square = parse("x^2", unicycle_symbols());
  const math::Dual<double> x(-3.0, 1.0);
  const std::vector<math::Dual<double>> state = {x, 0.0, 0.0, 0.0};
  const math::Dual<double> r = evaluate(square, Variables<math::Dual<double>>{state.data()});
  EXPECT_EQ(r.v, 9.0);
  EXPECT_EQ(r.d, -6.0);
}

TEST(ExpressionParser, ReportsWhatItUses) {
  const Program p = parse("x + t", unicycle_symbols());
  EXPECT_TRUE(p.uses_time);
  EXPECT_FALSE(p.uses_inputs);
  EXPECT_TRUE(parse("a*omega", unicycle_symbols()).uses_inputs);
  EXPECT_EQ(parse("x + (y + (v + theta))", unicycle_symbols()).stack_depth, 4);
  EXPECT_EQ(parse("((x + y) + v) + theta", unicycle_symbols()).stack_depth, 2);
}

TEST(ExpressionNonSmooth, SitesCarryTheFunctionAndItsColumn) {
  const Program p = parse("abs(x - 1) + min(y, 2) + hypot(v, theta)", unicycle_symbols());
  EXPECT_FALSE(p.smooth());
  ASSERT_EQ(p.non_smooth_sites.size(), 3u);
  EXPECT_EQ(p.non_smooth_sites[0].function, "abs");
  EXPECT_EQ(p.non_smooth_sites[0].column, 0);
  EXPECT_EQ(p.non_smooth_sites[1].function, "min");
  EXPECT_EQ(p.non_smooth_sites[1].column, 13);
  EXPECT_EQ(p.non_smooth_sites[2].function, "hypot");
  EXPECT_EQ(p.non_smooth_sites[2].column, 25);
  EXPECT_TRUE(parse("sin(x) + abs(-2) + max(1, 3)", unicycle_symbols()).smooth());  // folded

  auto hit = [&](std::vector<double> state) {
    const auto site = find_non_smooth_point(p, Variables<double>{state.data()});
    return site ? site->function + "@" + std::to_string(site->column) : std::string("none");
  };
  EXPECT_EQ(hit({0.0, 0.0, 1.0, 1.0}), "none");
  EXPECT_EQ(hit({1.0, 0.0, 1.0, 1.0}), "abs@0");
  EXPECT_EQ(hit({0.0, 2.0, 1.0, 1.0}), "min@13");
  EXPECT_EQ(hit({0.0, 0.0, 0.0, 0.0}), "hypot@25");
  EXPECT_EQ(hit({1.0, 2.0, 0.0, 0.0}), "abs@0");  // the first one in evaluation order
  EXPECT_EQ(hit({1.0 + 1e-15, 0.0, 0.0, 1e-300}), "none");
  const Program smooth = parse("sin(x)", unicycle_symbols());
  EXPECT_FALSE(find_non_smooth_point(smooth, Variables<double>{kState.data()}).has_value());
}

struct ErrorCase {
  std::string text;
  int column;
  std::string message;
};

const std::string kKnown =
    "states: x, y, v, theta; inputs: a, omega; parameters: L; time: t; constants: pi; "
    "functions: sin, cos, tan, asin, acos, atan, atan2, sinh, cosh, tanh, exp, log, sqrt, abs, "
    "min, max, pow, hypot";
const std::string kFunctions =
    "functions: sin, cos, tan, asin, acos, atan, atan2, sinh, cosh, tanh, exp, log, sqrt, abs, "
    "min, max, pow, hypot";

TEST(ExpressionErrors, EveryMessageWithItsColumn) {
  const std::vector<ErrorCase> cases = {
      {"", 0, "expected a number, a name, '(' or a sign, found the end of the expression"},
      {"   ", 3, "expected a number, a name, '(' or a sign, found the end of the expression"},
      {"x +", 3, "expected a number, a name, '(' or a sign, found the end of the expression"},
      {"x * * y", 4, "expected a number, a name, '(' or a sign, found '*'"},
      {"x y", 2, "expected an operator or the end of the expression, found 'y'"},
      {"2x", 1, "expected an operator or the end of the expression, found 'x'"},
      {"1.5.2", 3, "expected an operator or the end of the expression, found '.2'"},
      {"x)", 1, "unmatched ')'"},
      {"(x + y", 6, "expected ')' to close the '(' at column 0, found the end of the expression"},
      {"2*(x + (y)", 10,
       "expected ')' to close the '(' at column 2, found the end of the expression"},
      {"x # y", 2, "unexpected character '#'"},
      {"x \x01", 2, "unexpected character '\\x01'"},
      {"1e", 0, "malformed number '1e': expected the digits of the exponent"},
      {"x + 2e+", 4, "malformed number '2e+': expected the digits of the exponent"},
      {"1e999", 0,
       "the number '1e999' is out of the range of a double (magnitude 0 or about 4.9e-324 to "
       "1.8e308)"},
      {"x*1e-400", 2,
       "the number '1e-400' is out of the range of a double (magnitude 0 or about 4.9e-324 to "
       "1.8e308)"},
      {"x \xe9", 2, "unexpected character '\\xe9'"},
      {"x + caf\xe9", 7, "unexpected character '\\xe9'"},  // a name is ASCII
      {"x + q", 4, "unknown name 'q' (known: " + kKnown + ")"},
      {"sin", 0, "'sin' is a function: call it as sin(...)"},
      {"2*cos + 1", 2, "'cos' is a function: call it as cos(...)"},
      {"foo(x)", 0, "unknown function 'foo' (" + kFunctions + ")"},
      {"x(1)", 0, "'x' is not a function (" + kFunctions + ")"},
      {"1 + pi(2)", 4, "'pi' is not a function (" + kFunctions + ")"},
      {"sin(x, y)", 0, "sin takes 1 argument, found 2"},
      {"1 + atan2(y)", 4, "atan2 takes 2 arguments, found 1"},
      {"exp()", 0, "exp takes 1 argument, found 0"},
      {"min(x, y, v)", 0, "min takes 2 arguments, found 3"},
      {"max(x y)", 6, "expected ',' or ')' in the call of max opened at column 3, found 'y'"},
      {"hypot(x,", 8, "expected a number, a name, '(' or a sign, found the end of the expression"},
      {"sin(x", 5,
       "expected ',' or ')' in the call of sin opened at column 3, found the end of the "
       "expression"},
  };
  for (const ErrorCase& c : cases) {
    try {
      parse(c.text, unicycle_symbols());
      ADD_FAILURE() << "no error for '" << c.text << "'";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.column(), c.column) << c.text;
      EXPECT_EQ(e.message(), c.message) << c.text;
      EXPECT_EQ(std::string(e.what()), c.message) << c.text;
    }
  }
}

void expect_parse_error(const std::string& text, int column, const std::string& message) {
  try {
    parse(text, unicycle_symbols());
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.column(), column);
    EXPECT_EQ(e.message(), message);
  }
}

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

TEST(ExpressionLimits, TheTextsLength) {
  EXPECT_NO_THROW(parse("x" + std::string(kMaxExpressionLength - 1, ' '), unicycle_symbols()));
  expect_parse_error("x" + std::string(kMaxExpressionLength, ' '), kMaxExpressionLength,
                     "the expression has 4097 characters, more than the limit 4096");
}

TEST(ExpressionLimits, TheNestingDepth) {
  const int n = kMaxNestingDepth;
  EXPECT_NO_THROW(parse(repeat("(", n) + "x" + repeat(")", n), unicycle_symbols()));
  EXPECT_NO_THROW(parse(repeat("-", n) + "x", unicycle_symbols()));
  EXPECT_NO_THROW(parse(repeat("sin(", n) + "x" + repeat(")", n), unicycle_symbols()));
  const std::string message =
      "nesting deeper than the limit of 64 levels (parentheses, calls, signs and exponents)";
  expect_parse_error(repeat("(", n + 1) + "x" + repeat(")", n + 1), n, message);
  expect_parse_error("1 + " + repeat("-", n + 1) + "x", 4 + n, message);
  expect_parse_error(repeat("sin(", n + 1) + "x" + repeat(")", n + 1), 4 * n, message);
  expect_parse_error(repeat("2^", n + 1) + "x", 2 * n + 1, message);  // the 65th '^'
}

TEST(ExpressionLimits, TheProgramsLength) {
  // x+x+...: instruction 2j is the j-th '+', at column 2j - 1 of the text.
  const int terms = kMaxProgramLength / 2;  // 2 terms - 1 instructions
  EXPECT_NO_THROW(parse("x" + repeat("+x", terms - 1), unicycle_symbols()));
  expect_parse_error("x" + repeat("+x", terms), kMaxProgramLength - 1,
                     "the expression compiles to more than the limit of 2048 instructions");
  // Folded constants do not count: 1+1+...+1 is one instruction.
  EXPECT_EQ(parse("1" + repeat("+1", 1500), unicycle_symbols()).code.size(), 1u);
}

TEST(ExpressionLimits, TheEvaluationStack) {
  // x+x*(x+x*(...)) holds two values a level: level k's first x is at column
  // 5k and makes 2k + 1 values.
  const int fits = (kMaxStackDepth - 1) / 2;  // 47 levels: at most 95 values
  EXPECT_EQ(parse(repeat("x+x*(", fits) + "x" + repeat(")", fits), unicycle_symbols()).stack_depth,
            2 * fits + 1);
  expect_parse_error(repeat("x+x*(", fits + 1) + "x" + repeat(")", fits + 1), 5 * (fits + 1),
                     "evaluating the expression needs more than the limit of 96 values at once "
                     "(nest less to the right: (a + b) + c needs fewer than a + (b + c))");
}

void expect_name_error(const Declarations& d, const std::string& list, int index,
                       const std::string& message) {
  try {
    SymbolTable table(d);
    ADD_FAILURE() << "no error";
  } catch (const NameError& e) {
    EXPECT_EQ(e.list(), list);
    EXPECT_EQ(e.index(), index);
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(ExpressionNames, DeclaredNamesAreChecked) {
  expect_name_error({{"x", "y", "x"}, {}, {}, ""}, "states", 2,
                    "states[2]: 'x' is already declared (states[0])");
  expect_name_error({{"x"}, {"u", "x"}, {}, ""}, "inputs", 1,
                    "inputs[1]: 'x' is already declared (states[0])");
  expect_name_error({{"x"}, {}, {"k"}, "k"}, "time", 0,
                    "time: 'k' is already declared (parameters[0])");
  expect_name_error({{"x", "sin"}, {}, {}, ""}, "states", 1,
                    "states[1]: 'sin' clashes with the function sin()");
  expect_name_error({{}, {}, {"hypot"}, ""}, "parameters", 0,
                    "parameters[0]: 'hypot' clashes with the function hypot()");
  expect_name_error({{"pi"}, {}, {}, ""}, "states", 0,
                    "states[0]: 'pi' clashes with the constant pi");
  expect_name_error({{"2x"}, {}, {}, ""}, "states", 0,
                    "states[0]: '2x' is not a name (a letter or '_', then letters, digits or '_')");
  expect_name_error(
      {{"x y"}, {}, {}, ""}, "states", 0,
      "states[0]: 'x y' is not a name (a letter or '_', then letters, digits or '_')");
  expect_name_error({{""}, {}, {}, ""}, "states", 0,
                    "states[0]: '' is not a name (a letter or '_', then letters, digits or '_')");
  std::vector<std::string> many;
  for (int i = 0; i <= kMaxStates; ++i) many.push_back("x" + std::to_string(i));
  expect_name_error({many, {}, {}, ""}, "states", kMaxStates,
                    "states: 33 names, more than the limit 32");
  std::vector<std::string> inputs;
  for (int i = 0; i <= kMaxInputs; ++i) inputs.push_back("u" + std::to_string(i));
  expect_name_error({{}, inputs, {}, ""}, "inputs", kMaxInputs,
                    "inputs: 17 names, more than the limit 16");
  many.pop_back();
  EXPECT_NO_THROW(SymbolTable({many, {"u_1", "_u"}, {}, "time"}));
}

TEST(ExpressionNames, NoTimeUnlessDeclared) {
  const SymbolTable no_time(Declarations{{"x"}, {}, {}, ""});
  try {
    parse("x + t", no_time);
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.column(), 4);
    EXPECT_EQ(e.message(),
              "unknown name 't' (known: states: x; inputs: none; parameters: none; "
              "time: none; constants: pi; " +
                  kFunctions + ")");
  }
}

}  // namespace
}  // namespace hocbf::expression
