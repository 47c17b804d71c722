#include "hocbf/expression/parser.hpp"

#include <charconv>
#include <cmath>
#include <string>
#include <utility>

#include "hocbf/expression/evaluator.hpp"
#include "hocbf/expression/expression_limits.hpp"

namespace hocbf::expression {

const std::vector<FunctionInfo>& functions() {
  static const std::vector<FunctionInfo> table = {
      {"sin", 1, Op::kSin, true},     {"cos", 1, Op::kCos, true},   {"tan", 1, Op::kTan, true},
      {"asin", 1, Op::kAsin, true},   {"acos", 1, Op::kAcos, true}, {"atan", 1, Op::kAtan, true},
      {"atan2", 2, Op::kAtan2, true}, {"sinh", 1, Op::kSinh, true}, {"cosh", 1, Op::kCosh, true},
      {"tanh", 1, Op::kTanh, true},   {"exp", 1, Op::kExp, true},   {"log", 1, Op::kLog, true},
      {"sqrt", 1, Op::kSqrt, true},   {"abs", 1, Op::kAbs, false},  {"min", 2, Op::kMin, false},
      {"max", 2, Op::kMax, false},    {"pow", 2, Op::kPower, true}, {"hypot", 2, Op::kHypot, false},
  };
  return table;
}

namespace {

constexpr const char* kPiName = "pi";
constexpr double kPi = 3.14159265358979323846;

const FunctionInfo* find_function(std::string_view name) {
  for (const FunctionInfo& f : functions()) {
    if (name == f.name) return &f;
  }
  return nullptr;
}

// ASCII only, whatever the locale (std::isalpha would take a Latin-1 letter
// under a Latin-1 locale, and the same text would parse differently).
bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_name_start(char c) { return is_letter(c) || c == '_'; }
bool is_name_char(char c) { return is_name_start(c) || is_digit(c); }

bool is_name(const std::string& s) {
  if (s.empty() || !is_name_start(s[0])) return false;
  for (char c : s) {
    if (!is_name_char(c)) return false;
  }
  return true;
}

std::string join(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// A character as the messages show it: itself when printable, \xNN otherwise.
std::string shown(char c) {
  if (c >= ' ' && c <= '~') return std::string(1, c);
  static const char* hex = "0123456789abcdef";
  const auto u = static_cast<unsigned char>(c);
  return std::string("\\x") + hex[u >> 4] + hex[u & 15];
}

std::string function_list() {
  std::string out;
  for (const FunctionInfo& f : functions()) out += (out.empty() ? "" : ", ") + std::string(f.name);
  return out;
}

struct Token {
  enum class Kind { kNumber, kName, kSymbol, kEnd };
  Kind kind = Kind::kEnd;
  std::string_view text;
  int column = 0;
  double number = 0.0;
};

// One value on the parser's compile-time stack: where its code starts, and
// what constant folding and the choice of power need to know about it.
struct Operand {
  int start = 0;
  bool constant = false;  ///< its code is one kConstant
  bool varies = false;    ///< it reads a state, input or the time
};

class Parser {
 public:
  Parser(std::string_view text, const SymbolTable& symbols) : text_(text), symbols_(symbols) {}

  Program run() {
    if (text_.size() > static_cast<std::size_t>(kMaxExpressionLength)) {
      throw ParseError(kMaxExpressionLength, "the expression has " + std::to_string(text_.size()) +
                                                 " characters, more than the limit " +
                                                 std::to_string(kMaxExpressionLength));
    }
    advance();
    expression();
    if (current_.kind != Token::Kind::kEnd) {
      if (current_.text == ")") throw ParseError(current_.column, "unmatched ')'");
      fail_expected("an operator or the end of the expression");
    }
    check_stack_depth();
    return std::move(program_);
  }

 private:
  // --- the tokens -------------------------------------------------------
  void advance() {
    std::size_t i = position_;
    // Line breaks too: a YAML block scalar may split a long expression.
    while (i < text_.size() &&
           (text_[i] == ' ' || text_[i] == '\t' || text_[i] == '\n' || text_[i] == '\r')) {
      ++i;
    }
    Token t;
    t.column = static_cast<int>(i);
    if (i == text_.size()) {
      t.kind = Token::Kind::kEnd;
    } else if (is_digit(text_[i]) ||
               (text_[i] == '.' && i + 1 < text_.size() && is_digit(text_[i + 1]))) {
      t = number_at(i);
    } else if (is_name_start(text_[i])) {
      std::size_t end = i;
      while (end < text_.size() && is_name_char(text_[end])) ++end;
      t.kind = Token::Kind::kName;
      t.text = text_.substr(i, end - i);
    } else if (std::string_view("+-*/^(),").find(text_[i]) != std::string_view::npos) {
      t.kind = Token::Kind::kSymbol;
      t.text = text_.substr(i, 1);
    } else {
      throw ParseError(t.column, "unexpected character '" + shown(text_[i]) + "'");
    }
    position_ = static_cast<std::size_t>(t.column) + t.text.size();
    current_ = t;
  }

  Token number_at(std::size_t start) const {
    std::size_t i = start;
    while (i < text_.size() && is_digit(text_[i])) ++i;
    if (i < text_.size() && text_[i] == '.') {
      ++i;
      while (i < text_.size() && is_digit(text_[i])) ++i;
    }
    if (i < text_.size() && (text_[i] == 'e' || text_[i] == 'E')) {
      std::size_t j = i + 1;
      if (j < text_.size() && (text_[j] == '+' || text_[j] == '-')) ++j;
      if (j == text_.size() || !is_digit(text_[j])) {
        throw ParseError(static_cast<int>(start), "malformed number '" +
                                                      std::string(text_.substr(start, j - start)) +
                                                      "': expected the digits of the exponent");
      }
      while (j < text_.size() && is_digit(text_[j])) ++j;
      i = j;
    }
    Token t;
    t.kind = Token::Kind::kNumber;
    t.column = static_cast<int>(start);
    t.text = text_.substr(start, i - start);
    // from_chars: the C locale whatever the process's (strtod would read
    // "1,5" under a German locale), and out of range reported, not inf.
    const auto [end, error] = std::from_chars(t.text.data(), t.text.data() + t.text.size(),
                                              t.number, std::chars_format::general);
    if (error != std::errc() || end != t.text.data() + t.text.size() || !std::isfinite(t.number)) {
      throw ParseError(t.column, "the number '" + std::string(t.text) +
                                     "' is out of the range of a double (magnitude 0 or "
                                     "about 4.9e-324 to 1.8e308)");
    }
    return t;
  }

  bool at_symbol(char c) const {
    return current_.kind == Token::Kind::kSymbol && current_.text[0] == c;
  }

  std::string describe_current() const {
    if (current_.kind == Token::Kind::kEnd) return "the end of the expression";
    return "'" + std::string(current_.text) + "'";
  }

  [[noreturn]] void fail_expected(const std::string& what) const {
    throw ParseError(current_.column, "expected " + what + ", found " + describe_current());
  }

  // --- nesting ----------------------------------------------------------
  void enter(int column) {
    if (++depth_ > kMaxNestingDepth) {
      throw ParseError(column, "nesting deeper than the limit of " +
                                   std::to_string(kMaxNestingDepth) +
                                   " levels (parentheses, calls, signs and exponents)");
    }
  }
  void leave() { --depth_; }

  // --- the grammar (parser.hpp) ------------------------------------------
  void expression() {
    term();
    while (at_symbol('+') || at_symbol('-')) {
      const Op op = at_symbol('+') ? Op::kAdd : Op::kSubtract;
      const int column = current_.column;
      advance();
      term();
      emit_binary(op, column);
    }
  }

  void term() {
    signed_power();
    while (at_symbol('*') || at_symbol('/')) {
      const Op op = at_symbol('*') ? Op::kMultiply : Op::kDivide;
      const int column = current_.column;
      advance();
      signed_power();
      emit_binary(op, column);
    }
  }

  void signed_power() {
    if (at_symbol('-') || at_symbol('+')) {
      const bool negate = at_symbol('-');
      const int column = current_.column;
      enter(column);
      advance();
      signed_power();
      if (negate) emit_unary(Op::kNegate, column, "-");
      leave();
      return;
    }
    power();
  }

  void power() {
    primary();
    if (at_symbol('^')) {
      const int column = current_.column;
      enter(column);
      advance();
      signed_power();
      emit_binary(Op::kPower, column);
      leave();
    }
  }

  void primary() {
    const Token t = current_;
    switch (t.kind) {
      case Token::Kind::kNumber:
        advance();
        push(Instruction{Op::kConstant, 0, t.number}, t.column, false);
        return;
      case Token::Kind::kName:
        advance();
        if (at_symbol('(')) {
          call(t);
        } else {
          variable(t);
        }
        return;
      case Token::Kind::kSymbol:
        if (t.text == "(") {
          enter(t.column);
          advance();
          expression();
          if (!at_symbol(')')) {
            fail_expected("')' to close the '(' at column " + std::to_string(t.column));
          }
          advance();
          leave();
          return;
        }
        break;
      case Token::Kind::kEnd:
        break;
    }
    fail_expected("a number, a name, '(' or a sign");
  }

  void variable(const Token& name) {
    if (name.text == kPiName) {
      push(Instruction{Op::kConstant, 0, kPi}, name.column, false);
      return;
    }
    if (const FunctionInfo* f = find_function(name.text)) {
      throw ParseError(name.column, "'" + std::string(f->name) + "' is a function: call it as " +
                                        f->name + "(...)");
    }
    const Instruction* v = symbols_.find(name.text);
    if (v == nullptr) {
      throw ParseError(name.column, "unknown name '" + std::string(name.text) +
                                        "' (known: " + symbols_.known_names() + ")");
    }
    program_.uses_time = program_.uses_time || v->op == Op::kTime;
    program_.uses_inputs = program_.uses_inputs || v->op == Op::kInput;
    push(*v, name.column, v->op != Op::kParameter);
  }

  void call(const Token& name) {
    const FunctionInfo* f = find_function(name.text);
    if (f == nullptr) {
      const std::string what = symbols_.find(name.text) != nullptr || name.text == kPiName
                                   ? "'" + std::string(name.text) + "' is not a function"
                                   : "unknown function '" + std::string(name.text) + "'";
      throw ParseError(name.column, what + " (functions: " + function_list() + ")");
    }
    const int open_column = current_.column;
    enter(name.column);
    advance();  // the '('
    int count = 0;
    if (!at_symbol(')')) {
      while (true) {
        expression();
        ++count;
        if (at_symbol(',')) {
          advance();
          continue;
        }
        if (at_symbol(')')) break;
        fail_expected("',' or ')' in the call of " + std::string(f->name) + " opened at column " +
                      std::to_string(open_column));
      }
    }
    advance();  // the ')'
    leave();
    if (count != f->arity) {
      throw ParseError(name.column, std::string(f->name) + " takes " + std::to_string(f->arity) +
                                        (f->arity == 1 ? " argument" : " arguments") + ", found " +
                                        std::to_string(count));
    }
    if (f->arity == 1) {
      emit_unary(f->op, name.column, f->name);
    } else {
      emit_binary(f->op, name.column, f->name);
    }
  }

  // --- the code, with constant folding -----------------------------------
  void push(const Instruction& in, int column, bool varies) {
    append(in, column);
    operands_.push_back(
        Operand{static_cast<int>(program_.code.size()) - 1, in.op == Op::kConstant, varies});
  }

  void append(const Instruction& in, int column) {
    if (program_.code.size() >= static_cast<std::size_t>(kMaxProgramLength)) {
      throw ParseError(column, "the expression compiles to more than the limit of " +
                                   std::to_string(kMaxProgramLength) + " instructions");
    }
    program_.code.push_back(in);
    program_.columns.push_back(column);
  }

  // The value of op on constants, by the evaluator itself: folding then gives
  // exactly the double the unfolded program would.
  static double fold(Op op, double a, double b, bool binary) {
    Program p;
    p.code.push_back(Instruction{Op::kConstant, 0, a});
    if (binary) p.code.push_back(Instruction{Op::kConstant, 0, b});
    p.code.push_back(Instruction{op, 0, 0.0});
    return evaluate(p, Variables<double>{});
  }

  void record_non_smooth(Op op, int column, const char* function) {
    if (op == Op::kAbs || op == Op::kMin || op == Op::kMax || op == Op::kHypot) {
      program_.non_smooth_sites.push_back(
          NonSmoothSite{function, column, static_cast<int>(program_.code.size()) - 1});
    }
  }

  void emit_unary(Op op, int column, const char* function) {
    Operand& x = operands_.back();
    if (x.constant) {
      Instruction& c = program_.code[x.start];
      c.value = fold(op, c.value, 0.0, false);
      return;
    }
    append(Instruction{op, 0, 0.0}, column);
    record_non_smooth(op, column, function);
  }

  void emit_binary(Op op, int column, const char* function = "") {
    const Operand b = operands_.back();
    operands_.pop_back();
    Operand& a = operands_.back();
    if (a.constant && b.constant) {
      Instruction& c = program_.code[a.start];
      c.value = fold(op, c.value, program_.code[b.start].value, true);
      program_.code.resize(a.start + 1);
      program_.columns.resize(a.start + 1);
      return;
    }
    // An exponent that cannot vary (a number, a parameter) carries no
    // derivative: pow(a, k), defined for a < 0 where a^b's log(a) term is not.
    if (op == Op::kPower && !b.varies) op = Op::kPowerFixedExponent;
    append(Instruction{op, 0, 0.0}, column);
    record_non_smooth(op, column, function);
    a.constant = false;
    a.varies = a.varies || b.varies;
  }

  void check_stack_depth() {
    int depth = 0;
    for (std::size_t i = 0; i < program_.code.size(); ++i) {
      const Op op = program_.code[i].op;
      if (is_push(op)) {
        ++depth;
      } else if (is_binary(op)) {
        --depth;
      }
      if (depth > kMaxStackDepth) {
        throw ParseError(program_.columns[i],
                         "evaluating the expression needs more than the limit of " +
                             std::to_string(kMaxStackDepth) +
                             " values at once (nest less to the right: (a + b) + c needs "
                             "fewer than a + (b + c))");
      }
      program_.stack_depth = std::max(program_.stack_depth, depth);
    }
  }

  std::string_view text_;
  const SymbolTable& symbols_;
  std::size_t position_ = 0;  // just after current_
  Token current_;
  int depth_ = 0;
  std::vector<Operand> operands_;
  Program program_;
};

}  // namespace

SymbolTable::SymbolTable(Declarations declarations) : declarations_(std::move(declarations)) {
  // Where each declared name was first seen, for the duplicate's message.
  std::unordered_map<std::string, std::string> declared_at;
  auto declare = [&](const std::string& list, int index, const std::string& name, Instruction in) {
    const std::string where = list == "time" ? list : list + "[" + std::to_string(index) + "]";
    if (!is_name(name)) {
      throw NameError(
          list, index,
          where + ": '" + name + "' is not a name (a letter or '_', then letters, digits or '_')");
    }
    if (find_function(name) != nullptr) {
      throw NameError(list, index,
                      where + ": '" + name + "' clashes with the function " + name + "()");
    }
    if (name == kPiName) {
      throw NameError(list, index, where + ": 'pi' clashes with the constant pi");
    }
    const auto [it, inserted] = declared_at.emplace(name, where);
    if (!inserted) {
      throw NameError(list, index,
                      where + ": '" + name + "' is already declared (" + it->second + ")");
    }
    variables_.emplace(name, in);
  };
  auto declare_all = [&](const std::string& list, const std::vector<std::string>& names, Op op,
                         int limit) {
    if (static_cast<int>(names.size()) > limit) {
      throw NameError(list, limit,
                      list + ": " + std::to_string(names.size()) + " names, more than the limit " +
                          std::to_string(limit));
    }
    for (std::size_t i = 0; i < names.size(); ++i) {
      declare(list, static_cast<int>(i), names[i],
              Instruction{op, static_cast<std::int32_t>(i), 0.0});
    }
  };
  declare_all("states", declarations_.states, Op::kState, kMaxStates);
  declare_all("inputs", declarations_.inputs, Op::kInput, kMaxInputs);
  declare_all("parameters", declarations_.parameters, Op::kParameter, kMaxParameters);
  if (!declarations_.time.empty()) {
    declare("time", 0, declarations_.time, Instruction{Op::kTime, 0, 0.0});
  }
}

const Instruction* SymbolTable::find(std::string_view name) const {
  const auto it = variables_.find(std::string(name));
  return it == variables_.end() ? nullptr : &it->second;
}

std::string SymbolTable::known_names() const {
  return "states: " + join(declarations_.states) + "; inputs: " + join(declarations_.inputs) +
         "; parameters: " + join(declarations_.parameters) +
         "; time: " + (declarations_.time.empty() ? std::string("none") : declarations_.time) +
         "; constants: pi; functions: " + function_list();
}

Program parse(std::string_view text, const SymbolTable& symbols) {
  return Parser(text, symbols).run();
}

std::optional<NonSmoothSite> find_non_smooth_point(const Program& program,
                                                   const Variables<double>& variables) {
  if (program.smooth()) return std::nullopt;
  int hit = -1;
  detail::run(program, variables, [&](int instruction, Op op, const double* arguments) {
    if (hit >= 0) return;
    const bool at_kink = op == Op::kAbs     ? arguments[0] == 0.0
                         : op == Op::kHypot ? arguments[0] == 0.0 && arguments[1] == 0.0
                                            : arguments[0] == arguments[1];  // min, max
    if (at_kink) hit = instruction;
  });
  if (hit < 0) return std::nullopt;
  for (const NonSmoothSite& site : program.non_smooth_sites) {
    if (site.instruction == hit) return site;
  }
  return std::nullopt;  // unreachable: every non-smooth instruction has its site
}

}  // namespace hocbf::expression
