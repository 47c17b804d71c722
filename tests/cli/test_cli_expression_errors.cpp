// Bad expression systems on the command line (issue 23, item 7): each fault
// of a `model: {type: expression, ...}` block is exit 2, nothing written, and
// exactly one line `FILE:LINE:COL: model.KEY: what (expected)`, with COL
// inside the expression's text where the fault is in a text (the column of
// the offending character or name, counted from the file's line start).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace hocbf::testing {
namespace {

// A good expression unicycle, one key a line so that a case can replace one
// line. Line numbers (1-based) in the comments.
const std::vector<std::string> kLines = {
    "model:",                                                        // 1
    "  type: expression",                                            // 2
    "  states: [x, y, v, theta]",                                    // 3
    "  inputs: [a, omega]",                                          // 4
    "  parameters: {k: 1.0}",                                        // 5
    "  f: [\"v*cos(theta)\", \"v*sin(theta)\", \"0\", \"0\"]",       // 6
    "  g: [[0, 0], [0, 0], [k, 0], [0, 1]]",                         // 7
    "  position: [x, y]",                                            // 8
    "  speed: v",                                                    // 9
    "initial_state: {x: 0.0, y: 10.0, v: 2.5, theta: 0.0}",          // 10
    "input_bounds: {a: [-5.0, 5.0], omega: [-1.0, 1.0]}",            // 11
    "simulation: {duration: 0.5, control_period: 0.05}",             // 12
    "obstacles:",                                                    // 13
    "  - {center: [10.0, 12.0], radius: 2.0}",                       // 14
    "controller: {type: mpc, goal: [20.0, 13.0]}",                   // 15
    "filter: {type: hocbf, class_k: {type: linear, penalty: 1.5}}",  // 16
};

std::string scenario(int line = 0, const std::string& replacement = "") {
  std::string text;
  for (int i = 0; i < static_cast<int>(kLines.size()); ++i) {
    if (i + 1 == line) {
      if (!replacement.empty()) text += replacement + "\n";
    } else {
      text += kLines[static_cast<std::size_t>(i)] + "\n";
    }
  }
  return text;
}

// The 1-based column of the first NEEDLE after the first AFTER in LINE.
int column_of(const std::string& line, const std::string& needle, const std::string& after = "") {
  const std::size_t start = after.empty() ? 0 : line.find(after);
  return static_cast<int>(line.find(needle, start == std::string::npos ? 0 : start)) + 1;
}

}  // namespace

class CliExpressionSystemErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir(std::string("xsyserr-") +
                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // Writes TEXT as bad.yaml, runs it, checks the contract; returns stderr.
  std::string bad(const std::string& text, const std::string& command = "run") {
    write_text(dir_ / "bad.yaml", text);
    const CliResult r = run_cli(command + " bad.yaml" + (command == "run" ? " -o out" : ""), dir_);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out")) << "a failed command left output";
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    return r.err;
  }
  std::filesystem::path dir_;
};

// Each case: the line replaced, its new text, and the line the error must
// start with ("bad.yaml:LINE:COL: KEY: what"), plus a piece of its expected.
namespace {
struct BadCase {
  std::string name;
  int line;
  std::string text;
  std::string prefix;    // "LINE:COL: key: what" (bad.yaml: prepended)
  std::string expected;  // a piece of the "(expected)" part
};
}  // namespace

TEST_F(CliExpressionSystemErrors, TheGoodScenarioRuns) {
  write_text(dir_ / "good.yaml", scenario());
  const CliResult r = run_cli("run good.yaml -o out", dir_);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(read_text(dir_ / "out/summary.yaml").find("collided: false"), std::string::npos);
}

TEST_F(CliExpressionSystemErrors, EveryFaultIsOneLineAtItsKeyInsideTheText) {
  const std::string f_syntax = "  f: [\"v*cos(theta)\", \"v*sin(theta)\", \"0 + * v\", \"0\"]";
  const std::string f_unknown = "  f: [\"v*cos(theta)\", \"v*sin(thetta)\", \"0\", \"0\"]";
  const std::string f_time = "  f: [\"v*cos(theta)\", \"v*sin(theta)\", \"0\", \"0.1*t\"]";
  const std::string f_input = "  f: [\"v*cos(theta)\", \"v*sin(theta)\", \"2*a\", \"0\"]";
  const std::string speed_bad = "  speed: \"v*(1 + \"";
  const std::string f_pole = "  f: [\"v*cos(theta)\", \"v*sin(theta)\", \"1/x\", \"0\"]";
  const std::vector<BadCase> cases = {
      {"syntax error in f.2", 6, f_syntax,
       "6:" + std::to_string(column_of(f_syntax, "*", "0 + ")) + ": model.f.2: ",
       "an expression of the states"},
      {"unknown name in f.1", 6, f_unknown,
       "6:" + std::to_string(column_of(f_unknown, "thetta")) +
           ": model.f.1: unknown name 'thetta' (known: states: x, y, v, theta; inputs: a, omega; "
           "parameters: k; time: t; constants: pi; functions: sin",
       ""},
      {"t in f", 6, f_time,
       "6:" + std::to_string(column_of(f_time, "t\"", "0.1*")) +
           ": model.f.3: the dynamics cannot depend on the time t",
       "an expression of the states and parameters"},
      {"an input in f", 6, f_input,
       "6:" + std::to_string(column_of(f_input, "a\"", "2*")) +
           ": model.f.2: f and g cannot use the inputs",
       "an expression of the states and parameters"},
      {"unknown name in g", 7, "  g: [[0, 0], [0, 0], [kk, 0], [0, 1]]",
       "7:" + std::to_string(column_of("  g: [[0, 0], [0, 0], [kk, 0], [0, 1]]", "kk")) +
           ": model.g.2.0: unknown name 'kk'",
       ""},
      {"syntax error in the speed", 9, speed_bad,
       "9:" + std::to_string(column_of(speed_bad, "\"", "(1 + ")) + ": model.speed: ", ""},
      {"a state named sin", 3, "  states: [x, y, v, sin]",
       "3:21: model.states.3: states[3]: 'sin' clashes with the function sin()",
       "a name distinct from the others, t, pi and the functions"},
      {"a state named pi", 3, "  states: [x, y, pi, theta]",
       "3:18: model.states.2: states[2]: 'pi' clashes with the constant pi", ""},
      {"a state named t", 3, "  states: [x, y, v, t]",
       "3:21: model.states.3: 't' clashes with the time t",
       "a name distinct from the others, t, pi and the functions"},
      {"a parameter named t", 5, "  parameters: {t: 1.0}",
       "5:16: model.parameters.t: 't' clashes with the time t", ""},
      {"duplicate states", 3, "  states: [x, y, x, theta]",
       "3:18: model.states.2: states[2]: 'x' is already declared (states[0])", ""},
      {"an input named like a state", 4, "  inputs: [a, v]",
       "4:15: model.inputs.1: inputs[1]: 'v' is already declared (states[2])", ""},
      {"a parameter named like an input", 5, "  parameters: {omega: 1.0}",
       "5:16: model.parameters.omega: parameters[0]: 'omega' is already declared (inputs[1])",
       "a name distinct from the states, inputs, t, pi and the functions"},
      {"f of the wrong length", 6, "  f: [\"v*cos(theta)\", \"v*sin(theta)\", \"0\"]",
       "6:6: model.f: a list of 3 expressions for 4 states",
       "one expression a state, in the order of states"},
      {"g of the wrong length", 7, "  g: [[0, 0], [0, 0], [k, 0]]",
       "7:6: model.g: a list of 3 rows for 4 states", "one row a state"},
      {"a g row of the wrong length", 7, "  g: [[0, 0], [0, 0], [k], [0, 1]]",
       "7:23: model.g.2: a row of 1 expressions for 2 inputs",
       "one expression an input, in the order of inputs"},
      {"position naming a non-state", 8, "  position: [x, a]",
       "8:17: model.position.1: 'a' is not a state", "a state name (x, y, v, theta)"},
      {"position of one name", 8, "  position: [x]", "8:13: model.position: a list of 1 names",
       "[X, Y]: two distinct state names"},
      {"an empty expression", 6, "  f: [\"v*cos(theta)\", \"\", \"0\", \"0\"]",
       "6:23: model.f.1: expected an expression, found", ""},
      {"missing input bounds", 11, "input_bounds: {a: [-5.0, 5.0]}", "",
       "input_bounds.omega: missing ([lo, hi]"},
      {"a missing f", 6, "", "", "model.f: missing (the drift"},
      {"f not finite at the start", 6, f_pole,
       "6:" + std::to_string(column_of(f_pole, "\"1/x")) +
           ": model.f.2: '1/x' is not finite at the initial state",
       "an expression finite at initial_state"},
      {"no relative degree", 14,
       "  - {center: [10.0, 12.0], radius: 2.0}\n"
       "barriers:\n  - {type: expression, h: \"k + 0*x\"}",
       "", "the input never reaches this barrier"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string err = bad(scenario(c.line, c.text));
    if (!c.prefix.empty()) {
      EXPECT_EQ(err.rfind("bad.yaml:" + c.prefix, 0), 0u) << c.name << "\n" << err;
    }
    EXPECT_NE(err.find(c.expected), std::string::npos) << c.name << "\n" << err;
  }
}

TEST_F(CliExpressionSystemErrors, TooManyStatesOrInputsAreRefusedWithTheLimit) {
  std::string states = "  states: [", f = "  f: [", g = "  g: [", init = "initial_state: {";
  for (int i = 0; i < 13; ++i) {
    states += (i ? ", s" : "s") + std::to_string(i);
    f += std::string(i ? ", " : "") + "\"0\"";
    g += std::string(i ? ", " : "") + "[1, 0]";
  }
  states += "]";
  std::string text = scenario(3, states);
  // (f, g and the rest need not fit: the states are checked first)
  const std::string err = bad(text);
  EXPECT_EQ(err.rfind("bad.yaml:3:11: model.states: 13 states, outside the limits 1..12", 0), 0u)
      << err;
  EXPECT_NE(err.find("(a list of 1 to 12 state names)"), std::string::npos) << err;
  const std::string err_inputs = bad(scenario(4, "  inputs: [a, b, c, d, e]"));
  EXPECT_EQ(err_inputs.rfind("bad.yaml:4:11: model.inputs: 5 inputs, outside the limits 1..4", 0),
            0u)
      << err_inputs;
}

TEST_F(CliExpressionSystemErrors, AChainOutsideItsDomainNearTheStartIsNotCalledAnOverflow) {
  // h = log(x) + 5 from x = 3: the relative-degree probes near the start
  // reach x <= 0, where log is NaN. The message says what may be at fault.
  const std::string text =
      "model:\n  type: expression\n  states: [x]\n  inputs: [u]\n  f: [\"1/x\"]\n"
      "  g: [[1]]\ninitial_state: {x: 3.0}\ninput_bounds: {u: [-1.0, 1.0]}\n"
      "barriers:\n  - {type: expression, h: \"log(x) + 5\"}\n"
      "controller: {type: mpc}\nfilter: {type: hocbf}\n";
  const std::string err = bad(text, "validate");
  EXPECT_NE(err.find("barriers.0: the barrier's derivatives are not finite near the initial state "
                     "(an overflow, or h or f outside a function's domain there: log or sqrt of "
                     "a negative, a division by 0): the largest start component is 3"),
            std::string::npos)
      << err;
}

}  // namespace hocbf::testing
