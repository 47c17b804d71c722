// barriers: [{type: expression, h: ..., parameters: ...}] in the reader: every
// bad input is one line FILE:LINE:COL: barriers.N.h: what (expected), COL
// pointing inside the expression's text (plain, single- and double-quoted
// scalars, with their escapes), and the kind's values reach the scenario.
#include <gtest/gtest.h>

#include <string>

#include "hocbf/config/scenario_reader.hpp"
#include "hocbf/config/yaml_document.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace hocbf::config {
namespace {

struct Outcome {
  Scenario scenario;
  std::string errors;
  bool ok = false;
};

Outcome read_text(const std::string& text) {
  YamlDocument doc = YamlDocument::from_string(text, "x.yaml");
  Diagnostics diagnostics;
  Outcome out;
  out.scenario = read_scenario(doc, diagnostics);
  out.errors = format_errors(doc, diagnostics);
  out.ok = diagnostics.ok();
  return out;
}

const std::string kExpected = " (an expression of the system's states, t, pi and the parameters)";
const std::string kKnown =
    "(known: states: x, y, v, theta; inputs: none; parameters: k; time: t; constants: pi; "
    "functions: sin, cos, tan, asin, acos, atan, atan2, sinh, cosh, tanh, exp, log, sqrt, abs, "
    "min, max, pow, hypot)";

}  // namespace

TEST(ExpressionBarrierReader, ReadsTheTextAndTheParameters) {
  const Outcome r = read_text(
      "obstacles: []\nbarriers: [{type: expression, h: \"(x - 10)^2 + (y - 12)^2 - r^2\", "
      "parameters: {r: 2}}]");
  ASSERT_TRUE(r.ok) << r.errors;
  ASSERT_EQ(r.scenario.barriers.size(), 1u);
  EXPECT_EQ(r.scenario.barriers[0].type, "expression");
  EXPECT_EQ(r.scenario.barriers[0].values.name("h"), "(x - 10)^2 + (y - 12)^2 - r^2");
  const auto p = r.scenario.barriers[0].values.table("parameters");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].first, "r");
  EXPECT_EQ(p[0].second, 2.0);
}

TEST(ExpressionBarrierReader, ASyntaxErrorPointsInsideAPlainScalar) {
  // "    h: " is 7 characters: the text starts at column 8, the '*' is its
  // 14th character.
  const Outcome r =
      read_text("obstacles: []\nbarriers:\n  - type: expression\n    h: (x - 10)^2 + * 3");
  EXPECT_EQ(r.errors,
            "x.yaml:4:21: barriers.0.h: expected a number, a name, '(' or a sign, "
            "found '*'" +
                kExpected);
}

TEST(ExpressionBarrierReader, AnUnknownNameListsTheKnownOnes) {
  // The double quote is column 34, the text starts at 35.
  const Outcome r = read_text(
      "obstacles: []\nbarriers: [{type: expression, h: \"x + zeta\", parameters: {k: 1}}]");
  EXPECT_EQ(r.errors, "x.yaml:2:39: barriers.0.h: unknown name 'zeta' " + kKnown + kExpected + "");
}

TEST(ExpressionBarrierReader, SingleQuotedEscapesMapExactly) {
  // 'x + '' ' is the text "x + ' ": the bad character is the first quote of
  // the '' (column 39).
  const Outcome r = read_text("obstacles: []\nbarriers: [{type: expression, h: 'x + '' '}]");
  EXPECT_EQ(r.errors, "x.yaml:2:39: barriers.0.h: unexpected character '''" + kExpected);
  // 'x ''''' is "x ''": the first decoded quote (offset 2) is source column
  // 37.
  const Outcome s = read_text("obstacles: []\nbarriers: [{type: expression, h: 'x '''''}]");
  EXPECT_EQ(s.errors, "x.yaml:2:37: barriers.0.h: unexpected character '''" + kExpected);
}

TEST(ExpressionBarrierReader, DoubleQuotedOneCharacterEscapesMapExactly) {
  // "x + \t* 2": the escape \t is two source characters for one of the text.
  const Outcome r = read_text("obstacles: []\nbarriers: [{type: expression, h: \"x + \\t* 2\"}]");
  EXPECT_EQ(r.errors,
            "x.yaml:2:41: barriers.0.h: expected a number, a name, '(' or a sign, "
            "found '*'" +
                kExpected);
}

TEST(ExpressionBarrierReader, ANameClashingWithAFunction) {
  const Outcome r = read_text("obstacles: []\nbarriers: [{type: expression, h: \"sin + x\"}]");
  EXPECT_EQ(r.errors,
            "x.yaml:2:35: barriers.0.h: 'sin' is a function: call it as sin(...)" + kExpected);
  const Outcome p = read_text(
      "obstacles: []\nbarriers: [{type: expression, h: \"x + 1\", parameters: {k: 1, sin: 2}}]");
  EXPECT_EQ(p.errors,
            "x.yaml:2:62: barriers.0.parameters.sin: parameters[1]: 'sin' clashes with the "
            "function sin() (names distinct from the states, t, pi and the functions)");
}

TEST(ExpressionBarrierReader, ANonFiniteHAtTheInitialState) {
  // The default start has x = 0: log(0) = -inf.
  const Outcome r = read_text("obstacles: []\nbarriers: [{type: expression, h: \"log(x) + 5\"}]");
  EXPECT_EQ(r.errors,
            "x.yaml:2:34: barriers.0.h: h is not finite at the initial state (an h that is a "
            "finite number at initial_state)");
}

TEST(ExpressionBarrierReader, AKinkAtTheInitialStateIsRefusedAtItsFunction) {
  // y = 0 at the default start... set explicitly: abs(y) at y = 0.
  const Outcome r = read_text(
      "initial_state: {x: 0, y: 0}\nobstacles: []\n"
      "barriers: [{type: expression, h: \"5 + abs(y)\"}]");
  EXPECT_EQ(r.errors,
            "x.yaml:3:39: barriers.0.h: abs is at its kink at the initial state: the chain's "
            "derivative there is one-sided (an initial_state where every abs, min, max and "
            "hypot of h is smooth)");
  // Away from the kink it is accepted (its derivative there is two-sided).
  EXPECT_TRUE(read_text("initial_state: {x: 0, y: 1}\nobstacles: []\n"
                        "barriers: [{type: expression, h: \"5 + abs(y)\"}]")
                  .ok);
}

TEST(ExpressionBarrierReader, BadParametersAndAMissingH) {
  EXPECT_EQ(read_text("obstacles: []\nbarriers: [{type: expression, h: \"1 + x\", parameters: "
                      "{k: big}}]")
                .errors,
            "x.yaml:2:56: barriers.0.parameters.k: expected a number, found 'big' (a finite "
            "number)");
  EXPECT_EQ(read_text("obstacles: []\nbarriers: [{type: expression}]\n").errors,
            "x.yaml:2:12: barriers.0.h: missing (an expression of the system's states, t, pi and "
            "the parameters, safe where >= 0)");
  // h cannot read an input: to it, the input's name is unknown.
  EXPECT_EQ(read_text("obstacles: []\nbarriers: [{type: expression, h: \"a + 1\"}]\n").ok, false);
}

TEST(ExpressionBarrierReader, HReadsTheSystemsParametersByName) {
  // The Dubins car's constant speed (model.speed):
  // h = x + speed + 9 is 12 at x = 1 with the scenario's speed 2.
  const std::string dubins =
      "model: {type: dubins_car, speed: 2.0}\nobstacles: []\n"
      "controller: {type: mpc}\n";
  const Outcome r = read_text(dubins + "barriers: [{type: expression, h: \"x + speed + 9\"}]\n");
  ASSERT_TRUE(r.ok) << r.errors;
  const auto problem = systems::make_filter_problem(r.scenario);
  StateVector x(3);
  x << 1.0, 0.0, 0.0;
  EXPECT_EQ(problem->barrier_value(0, x), 12.0);
  // A barrier parameter of the same name would shadow it: refused at the key.
  EXPECT_EQ(read_text(dubins +
                      "barriers: [{type: expression, h: \"x + speed\", parameters: {speed: 3}}]\n")
                .errors,
            "x.yaml:4:60: barriers.0.parameters.speed: 'speed' is already a parameter of the "
            "system (a name distinct from the system's parameters (speed), which h reads as "
            "they are)");
}

}  // namespace hocbf::config
