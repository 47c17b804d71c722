// Random expressions of the grammar: random trees, printed to text with the
// fewest parentheses the precedence allows (plus random extra ones, signs
// and spaces), parsed, and evaluated both by the engine and by a direct
// recursive evaluation of the tree here. The two must agree bit for bit in
// double, in nested Dual and in MultiDual: the engine evaluates in the
// tree's order, and constant folding computes with the evaluator's own
// operations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

#include "hocbf/expression/evaluator.hpp"
#include "hocbf/expression/joint_program.hpp"
#include "hocbf/expression/parser.hpp"
#include "hocbf/math/multi_dual.hpp"

namespace hocbf::expression {
namespace {

struct Node {
  enum class Kind { kNumber, kVariable, kNegate, kPlus, kBinary, kCall1, kCall2 };
  Kind kind = Kind::kNumber;
  double number = 0.0;
  int variable = 0;  // 0..3 the states, 4 the time, 5 the parameter
  char op = '+';     // kBinary: + - * / ^
  std::string function;
  std::vector<std::unique_ptr<Node>> children;
};

const char* const kVariableNames[] = {"x", "y", "v", "theta", "t", "L"};
const char* const kUnaryFunctions[] = {"sin",  "cos",  "tan", "asin", "acos", "atan", "sinh",
                                       "cosh", "tanh", "exp", "log",  "sqrt", "abs"};
const char* const kBinaryFunctions[] = {"atan2", "hypot", "min", "max", "pow"};

class Generator {
 public:
  explicit Generator(std::uint64_t seed) : rng_(seed) {}

  std::unique_ptr<Node> tree(int depth) {
    auto n = std::make_unique<Node>();
    const int choice = depth <= 0 ? pick(2) : pick(9);
    if (choice == 0) {
      n->kind = Node::Kind::kNumber;
      n->number = number();
    } else if (choice == 1) {
      n->kind = Node::Kind::kVariable;
      n->variable = pick(6);
    } else if (choice == 2) {
      n->kind = pick(4) == 0 ? Node::Kind::kPlus : Node::Kind::kNegate;
      n->children.push_back(tree(depth - 1));
    } else if (choice <= 5) {
      n->kind = Node::Kind::kBinary;
      n->op = "+-*/^"[pick(5)];
      n->children.push_back(tree(depth - 1));
      n->children.push_back(tree(depth - 1));
    } else if (choice <= 7) {
      n->kind = Node::Kind::kCall1;
      n->function = kUnaryFunctions[pick(13)];
      n->children.push_back(tree(depth - 1));
    } else {
      n->kind = Node::Kind::kCall2;
      n->function = kBinaryFunctions[pick(5)];
      n->children.push_back(tree(depth - 1));
      n->children.push_back(tree(depth - 1));
    }
    return n;
  }

  // Precedence of what print returns: 1 sum, 2 product, 3 sign, 4 power, 5 primary.
  std::string print(const Node& n, int* precedence) {
    std::string text = print_bare(n, precedence);
    if (pick(10) == 0) {  // redundant parentheses
      text = "(" + space() + text + space() + ")";
      *precedence = 5;
    }
    return text;
  }

  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }

 private:
  double number() {
    switch (pick(3)) {
      case 0:
        return pick(4);  // 0, 1, 2, 3: integer exponents, exact zeros
      case 1:
        return uniform(0.0, 3.0);
      default:
        return uniform(0.0, 1.0) * std::pow(10.0, pick(7) - 3);
    }
  }
  std::string space() { return pick(3) == 0 ? " " : ""; }
  std::string number_text(double x) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, pick(2) ? "%.17g" : "%.17e", x);
    return buffer;
  }
  std::string wrap_below(const Node& child, int minimum) {
    int p = 0;
    const std::string text = print(child, &p);
    return p < minimum ? "(" + text + ")" : text;
  }

  std::string print_bare(const Node& n, int* precedence) {
    switch (n.kind) {
      case Node::Kind::kNumber:
        *precedence = 5;
        return number_text(n.number);
      case Node::Kind::kVariable:
        *precedence = 5;
        return kVariableNames[n.variable];
      case Node::Kind::kNegate:
      case Node::Kind::kPlus:
        *precedence = 3;
        // The operand of a sign is a signed term: a sign, a power or a primary.
        return std::string(n.kind == Node::Kind::kNegate ? "-" : "+") + space() +
               wrap_below(*n.children[0], 3);
      case Node::Kind::kCall1:
      case Node::Kind::kCall2: {
        *precedence = 5;
        int p = 0;
        std::string text = n.function + "(" + space() + print(*n.children[0], &p);
        if (n.kind == Node::Kind::kCall2)
          text += space() + "," + space() + print(*n.children[1], &p);
        return text + space() + ")";
      }
      case Node::Kind::kBinary:
        break;
    }
    const std::string op = space() + std::string(1, n.op) + space();
    if (n.op == '^') {
      // Right-associative, tighter than a sign: the base must be a primary,
      // the exponent a signed term.
      *precedence = 4;
      return wrap_below(*n.children[0], 5) + op + wrap_below(*n.children[1], 3);
    }
    const int p = (n.op == '+' || n.op == '-') ? 1 : 2;
    *precedence = p;
    // Left-associative: the right operand of the same level needs parentheses.
    // A sign binds tighter than * and /, so a * -b needs none.
    return wrap_below(*n.children[0], p) + op + wrap_below(*n.children[1], p + 1);
  }

  std::mt19937_64 rng_;
};

bool varies(const Node& n) {
  if (n.kind == Node::Kind::kVariable) return n.variable <= 4;  // the parameter does not
  for (const auto& c : n.children) {
    if (varies(*c)) return true;
  }
  return false;
}
bool literal_only(const Node& n) {
  if (n.kind == Node::Kind::kVariable) return false;
  for (const auto& c : n.children) {
    if (!literal_only(*c)) return false;
  }
  return true;
}

template <class S>
struct Point {
  S state[4];
  S time;
  double parameter;
};

// The tree's value, straight from its definition. A subtree of numbers only
// is a constant (no derivative), as the language defines it; an exponent
// that cannot vary is a fixed power.
template <class S>
S reference(const Node& n, const Point<S>& at) {
  using math::value_of;
  using std::abs;
  using std::acos;
  using std::asin;
  using std::atan;
  using std::atan2;
  using std::cos;
  using std::cosh;
  using std::exp;
  using std::hypot;
  using std::log;
  using std::pow;
  using std::sin;
  using std::sinh;
  using std::sqrt;
  using std::tan;
  using std::tanh;
  if (!std::is_same_v<S, double> && literal_only(n)) {
    const Point<double> none{};
    return S(reference(n, none));
  }
  auto power = [&](const S& a, const Node& exponent) {
    const S b = reference(exponent, at);
    return varies(exponent) ? pow(a, b) : pow(a, value_of(b));
  };
  switch (n.kind) {
    case Node::Kind::kNumber:
      return S(n.number);
    case Node::Kind::kVariable:
      return n.variable < 4 ? at.state[n.variable] : n.variable == 4 ? at.time : S(at.parameter);
    case Node::Kind::kNegate:
      return -reference(*n.children[0], at);
    case Node::Kind::kPlus:
      return reference(*n.children[0], at);
    case Node::Kind::kBinary: {
      const S a = reference(*n.children[0], at);
      if (n.op == '^') return power(a, *n.children[1]);
      const S b = reference(*n.children[1], at);
      switch (n.op) {
        case '+':
          return a + b;
        case '-':
          return a - b;
        case '*':
          return a * b;
        default:
          return a / b;
      }
    }
    case Node::Kind::kCall1: {
      const S a = reference(*n.children[0], at);
      const std::string& f = n.function;
      if (f == "sin") return sin(a);
      if (f == "cos") return cos(a);
      if (f == "tan") return tan(a);
      if (f == "asin") return asin(a);
      if (f == "acos") return acos(a);
      if (f == "atan") return atan(a);
      if (f == "sinh") return sinh(a);
      if (f == "cosh") return cosh(a);
      if (f == "tanh") return tanh(a);
      if (f == "exp") return exp(a);
      if (f == "log") return log(a);
      if (f == "sqrt") return sqrt(a);
      return abs(a);
    }
    case Node::Kind::kCall2: {
      const S a = reference(*n.children[0], at);
      const std::string& f = n.function;
      if (f == "pow") return power(a, *n.children[1]);
      const S b = reference(*n.children[1], at);
      if (f == "atan2") return atan2(a, b);
      if (f == "hypot") return hypot(a, b);
      if (f == "min") return b < a ? b : a;  // std::min's choice
      return a < b ? b : a;                  // std::max's
    }
  }
  return S(0.0);
}

template <class S>
S engine(const Program& p, const Point<S>& at) {
  return evaluate(p, Variables<S>{at.state, nullptr, &at.parameter, at.time});
}

bool same_bits(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

const SymbolTable& symbols() {
  static const SymbolTable table(Declarations{{"x", "y", "v", "theta"}, {}, {"L"}, "t"});
  return table;
}

TEST(ExpressionRandom, EngineAndTreeAgreeBitForBitInDoubleDualAndMultiDual) {
  using TreeDual1 = math::Dual<double>;
  using TreeDual2 = math::Dual<TreeDual1>;
  using M3 = math::MultiDual<3>;
  Generator gen(20261224);
  int finite = 0;
  const int cases = 20000;
  for (int k = 0; k < cases; ++k) {
    const auto tree = gen.tree(1 + gen.pick(6));
    int precedence = 0;
    const std::string text = gen.print(*tree, &precedence);
    SCOPED_TRACE(text);
    const Program program = parse(text, symbols());

    Point<double> at;
    for (double& s : at.state) s = gen.uniform(-2.0, 2.0);
    at.time = gen.uniform(0.0, 3.0);
    at.parameter = gen.uniform(0.1, 2.0);
    const double expected = reference(*tree, at);
    ASSERT_TRUE(same_bits(engine(program, at), expected)) << engine(program, at) << " " << expected;
    finite += std::isfinite(expected) ? 1 : 0;

    // One tangent per level: d along a direction, nested along another.
    Point<TreeDual2> at2;
    Point<M3> at3;
    for (int i = 0; i < 4; ++i) {
      at2.state[i] = TreeDual2(TreeDual1(at.state[i], 0.5 - i), TreeDual1(i % 2, 0.0));
      at3.state[i] = M3(at.state[i]);
      at3.state[i].d = {1.0 * (i == 0), 0.25 * i, -1.0 * (i == 3)};
    }
    at2.time = TreeDual2(TreeDual1(at.time, 1.0), TreeDual1(1.0, 0.0));
    at3.time = M3(at.time);
    at3.time.d = {0.0, 0.0, 1.0};
    at2.parameter = at3.parameter = at.parameter;
    const TreeDual2 e2 = engine(program, at2), r2 = reference(*tree, at2);
    ASSERT_TRUE(same_bits(e2.v.v, r2.v.v) && same_bits(e2.v.d, r2.v.d) &&
                same_bits(e2.d.v, r2.d.v) && same_bits(e2.d.d, r2.d.d))
        << e2.v.d << " " << r2.v.d << " " << e2.d.d << " " << r2.d.d;
    const M3 e3 = engine(program, at3), r3 = reference(*tree, at3);
    // (The value part is compared with the reference in the same type, not
    // with the double: Dual's and MultiDual's a / b is a * (1 / b), which may
    // differ from the double's a / b in the last bit.)
    ASSERT_TRUE(same_bits(e3.v, r3.v));
    for (int j = 0; j < 3; ++j) ASSERT_TRUE(same_bits(e3.d[j], r3.d[j])) << j;
    // MultiDual nested under Dual, as the chain's condition uses it.
    using Mixed = math::Dual<math::MultiDual<2>>;
    Point<Mixed> at4;
    for (int i = 0; i < 4; ++i) {
      math::MultiDual<2> value(at.state[i]);
      value.d = {1.0 * (i == 1), 0.5 * (i == 2)};
      at4.state[i] = Mixed(value, math::MultiDual<2>(0.25 * i));
    }
    at4.time = Mixed(math::MultiDual<2>(at.time), math::MultiDual<2>(1.0));
    at4.parameter = at.parameter;
    const Mixed e4 = engine(program, at4), r4 = reference(*tree, at4);
    ASSERT_TRUE(same_bits(e4.v.v, r4.v.v) && same_bits(e4.d.v, r4.d.v));
    for (int j = 0; j < 2; ++j) {
      ASSERT_TRUE(same_bits(e4.v.d[j], r4.v.d[j]) && same_bits(e4.d.d[j], r4.d.d[j])) << j;
    }
  }
  // The comparison means something only if most cases have a value.
  EXPECT_GT(finite, cases / 3);
}

// Joint programs (joint_program.hpp): groups of random texts joined into
// one program give, for every text, the bits its own program gives, in
// double, nested Dual and MultiDual (alone and under a Dual). The texts
// share subexpressions on purpose (a pool of sin, cos and products of the
// states, and whole texts repeated), so that the sharing and the fused sine
// and cosine are exercised.
template <class S>
std::vector<S> joint_values(const JointProgram& joint, const Point<S>& at, std::size_t count) {
  std::vector<S> out(count);
  std::vector<std::int32_t> target(count);
  for (std::size_t i = 0; i < count; ++i) target[i] = static_cast<std::int32_t>(count - 1 - i);
  evaluate_joint(joint, Variables<S>{at.state, nullptr, &at.parameter, at.time}, out.data(),
                 target.data());
  std::reverse(out.begin(), out.end());  // the targets wrote them in reverse
  return out;
}

TEST(ExpressionRandom, JointProgramsGiveEachProgramsBitsInDoubleDualAndMultiDual) {
  using JointDual1 = math::Dual<double>;
  using JointDual2 = math::Dual<JointDual1>;
  using M3 = math::MultiDual<3>;
  using Mixed = math::Dual<math::MultiDual<2>>;
  const char* const pool[] = {"sin(theta)", "cos(theta)", "v*cos(theta)", "sin(x*y)",
                              "cos(x*y)",   "x*y",        "exp(-v)",      "cos(2*theta + L)"};
  Generator gen(1224);
  int joined = 0;
  for (int k = 0; k < 1500; ++k) {
    const int count = 1 + gen.pick(12);
    std::vector<std::string> texts;
    for (int i = 0; i < count; ++i) {
      const int kind = gen.pick(4);
      if (kind == 0 && !texts.empty()) {
        texts.push_back(texts[static_cast<std::size_t>(gen.pick(static_cast<int>(texts.size())))]);
      } else {
        int precedence = 0;
        std::string text = gen.print(*gen.tree(1 + gen.pick(4)), &precedence);
        if (kind <= 2) text = "(" + text + ") * " + pool[gen.pick(8)] + " - " + pool[gen.pick(8)];
        texts.push_back(text);
      }
    }
    std::vector<Program> programs;
    for (const auto& t : texts) programs.push_back(parse(t, symbols()));
    std::vector<const Program*> pointers;
    std::size_t separate_length = 0;
    for (const auto& p : programs) {
      pointers.push_back(&p);
      separate_length += p.code.size();
    }
    const std::optional<JointProgram> joint = join_programs(pointers);
    ASSERT_TRUE(joint.has_value());
    ASSERT_LE(joint->steps.size(), separate_length);
    ASSERT_LE(joint->slots, kMaxJointSlots);
    ++joined;

    Point<double> at;
    for (double& v : at.state) v = gen.uniform(-2.0, 2.0);
    at.time = gen.uniform(0.0, 3.0);
    at.parameter = gen.uniform(0.1, 2.0);
    Point<JointDual2> at2;
    Point<M3> at3;
    Point<Mixed> at4;
    for (int i = 0; i < 4; ++i) {
      at2.state[i] = JointDual2(JointDual1(at.state[i], 0.5 - i), JointDual1(i % 2, 0.25));
      at3.state[i] = M3(at.state[i]);
      at3.state[i].d = {1.0 * (i == 0), 0.25 * i, -1.0 * (i == 3)};
      math::MultiDual<2> value(at.state[i]);
      value.d = {1.0 * (i == 1), 0.5 * (i == 2)};
      at4.state[i] = Mixed(value, math::MultiDual<2>(0.25 * i));
    }
    at2.time = JointDual2(JointDual1(at.time, 1.0), JointDual1(1.0, 0.0));
    at3.time = M3(at.time);
    at4.time = Mixed(math::MultiDual<2>(at.time), math::MultiDual<2>(1.0));
    at2.parameter = at3.parameter = at4.parameter = at.parameter;
    const auto v1 = joint_values(*joint, at, texts.size());
    const auto v2 = joint_values(*joint, at2, texts.size());
    const auto v3 = joint_values(*joint, at3, texts.size());
    const auto v4 = joint_values(*joint, at4, texts.size());
    // Eigen's AutoDiffScalar, as the MPC's Jacobians use it.
    using Ad = Eigen::AutoDiffScalar<Eigen::Vector2d>;
    Point<Ad> at5;
    for (int i = 0; i < 4; ++i) {
      at5.state[i] = Ad(at.state[i], Eigen::Vector2d(1.0 * (i == 2), 0.5 - i));
    }
    at5.time = Ad(at.time, Eigen::Vector2d(0.0, 1.0));
    at5.parameter = at.parameter;
    const auto v5 = joint_values(*joint, at5, texts.size());
    for (std::size_t i = 0; i < texts.size(); ++i) {
      SCOPED_TRACE(texts[i]);
      ASSERT_TRUE(same_bits(v1[i], engine(programs[i], at))) << v1[i];
      const JointDual2 e2 = engine(programs[i], at2);
      ASSERT_TRUE(same_bits(v2[i].v.v, e2.v.v) && same_bits(v2[i].v.d, e2.v.d) &&
                  same_bits(v2[i].d.v, e2.d.v) && same_bits(v2[i].d.d, e2.d.d));
      const M3 e3 = engine(programs[i], at3);
      ASSERT_TRUE(same_bits(v3[i].v, e3.v));
      for (int j = 0; j < 3; ++j) ASSERT_TRUE(same_bits(v3[i].d[j], e3.d[j])) << j;
      const Mixed e4 = engine(programs[i], at4);
      ASSERT_TRUE(same_bits(v4[i].v.v, e4.v.v) && same_bits(v4[i].d.v, e4.d.v));
      for (int j = 0; j < 2; ++j) {
        ASSERT_TRUE(same_bits(v4[i].v.d[j], e4.v.d[j]) && same_bits(v4[i].d.d[j], e4.d.d[j]));
      }
      const Ad e5 = engine(programs[i], at5);
      ASSERT_TRUE(same_bits(v5[i].value(), e5.value()));
      for (int j = 0; j < 2; ++j) {
        ASSERT_TRUE(same_bits(v5[i].derivatives()(j), e5.derivatives()(j))) << j;
      }
    }
  }
  EXPECT_EQ(joined, 1500);
}

TEST(ExpressionRandom, AJointProgramSharesWhatItsProgramsShare) {
  // The unicycle's f: v and theta loaded once, their sine and cosine one
  // step, the two products: 5 steps for 2 programs of 4 instructions.
  const Program a = parse("v*cos(theta)", symbols()), b = parse("v*sin(theta)", symbols());
  const std::optional<JointProgram> joint = join_programs({&a, &b});
  ASSERT_TRUE(joint.has_value());
  EXPECT_EQ(joint->steps.size(), 5u);
  int fused = 0;
  for (const JointStep& s : joint->steps) fused += s.out_cos >= 0 ? 1 : 0;
  EXPECT_EQ(fused, 1);
  // Too many values held at once: refused, and the caller evaluates the
  // programs one by one. kMaxJointSlots + 1 distinct states... only 4 here:
  // distinct constants held until the sum at the end, as one program each.
  std::vector<Program> many;
  for (int i = 0; i <= kMaxJointSlots; ++i) {
    many.push_back(parse("x + " + std::to_string(i + 1) + ".5", symbols()));
  }
  std::vector<const Program*> pointers;
  for (const auto& p : many) pointers.push_back(&p);
  EXPECT_FALSE(join_programs(pointers).has_value());
}

}  // namespace
}  // namespace hocbf::expression
