// Fuzz target: the expression engine (src/hocbf/expression/) on any text,
// with the unicycle's names, a parameter L and the time t. Bad text is a
// ParseError and nothing else escapes; its column lies inside the text (or
// at its end) and its message is one line without control bytes. A text it
// accepts compiles within the limits and evaluates in double, nested Dual
// and MultiDual, whose tangents equal one Dual<double> per direction bit for
// bit (math/multi_dual.hpp), and nested Dual, whose value equals Dual's.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "hocbf/expression/evaluator.hpp"
#include "hocbf/expression/expression_limits.hpp"
#include "hocbf/expression/parser.hpp"
#include "hocbf/math/multi_dual.hpp"

namespace {

using namespace hocbf;
using namespace hocbf::expression;

bool same_bits(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

void check_program(const Program& p, const std::string& text) {
  if (p.code.empty() || p.code.size() > static_cast<std::size_t>(kMaxProgramLength) ||
      p.columns.size() != p.code.size() || p.stack_depth < 1 || p.stack_depth > kMaxStackDepth) {
    fuzz::fail("a program outside the limits", text);
  }
  for (int column : p.columns) {
    if (column < 0 || static_cast<std::size_t>(column) >= text.size()) {
      fuzz::fail("an instruction's column outside the text", text);
    }
  }
  for (const NonSmoothSite& site : p.non_smooth_sites) {
    const Op op = p.code.at(static_cast<std::size_t>(site.instruction)).op;
    if (op != Op::kAbs && op != Op::kMin && op != Op::kMax && op != Op::kHypot) {
      fuzz::fail("a non-smooth site on a smooth instruction", text);
    }
  }
  const double parameters[] = {0.5};
  const double x[] = {0.7, -1.3, 2.0, 0.4};
  const double u[] = {-0.2, 1.1};
  const double value = evaluate(p, Variables<double>{x, u, parameters, 1.5});
  static_cast<void>(value);
  static_cast<void>(find_non_smooth_point(p, Variables<double>{x, u, parameters, 1.5}));

  using D1 = math::Dual<double>;
  using M2 = math::MultiDual<2>;
  D1 along_first[4], along_second[4];
  M2 both[4];
  const D1 u_first[] = {D1(u[0], 0.3), D1(u[1], -0.4)};
  const D1 u_second[] = {D1(u[0], 2.0), D1(u[1], 0.0)};
  M2 u_both[] = {M2(u[0]), M2(u[1])};
  u_both[0].d = {0.3, 2.0};
  u_both[1].d = {-0.4, 0.0};
  for (int i = 0; i < 4; ++i) {
    along_first[i] = D1(x[i], 1.0 - i);
    along_second[i] = D1(x[i], 0.5 * i);
    both[i] = M2(x[i]);
    both[i].d = {1.0 - i, 0.5 * i};
  }
  const D1 first = evaluate(p, Variables<D1>{along_first, u_first, parameters, D1(1.5, 1.0)});
  const D1 second = evaluate(p, Variables<D1>{along_second, u_second, parameters, D1(1.5, 0.0)});
  M2 time(1.5);
  time.d = {1.0, 0.0};
  const M2 m = evaluate(p, Variables<M2>{both, u_both, parameters, time});
  if (!same_bits(m.v, first.v) || !same_bits(m.d[0], first.d) || !same_bits(m.d[1], second.d)) {
    fuzz::fail("MultiDual's tangents differ from Dual's", text);
  }
  using D2 = math::Dual<D1>;
  D2 nested[4];
  for (int i = 0; i < 4; ++i) nested[i] = D2(along_first[i], D1(1.0, 0.0));
  const D2 u_nested[] = {D2(u_first[0]), D2(u_first[1])};
  const D2 n = evaluate(p, Variables<D2>{nested, u_nested, parameters, D2(D1(1.5, 1.0))});
  // Only the value: a nested Dual's lower tangent comes from its own formulas
  // (a / b as a * (1 / b) one level up), not Dual<double>'s.
  if (!same_bits(n.v.v, first.v)) {
    fuzz::fail("a nested Dual's value differs from Dual's", text);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const SymbolTable symbols(
      Declarations{{"x", "y", "v", "theta"}, {"a", "omega"}, {"L"}, "t"});
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check_program(parse(text, symbols), text);
  } catch (const ParseError& e) {
    if (e.column() < 0 || static_cast<std::size_t>(e.column()) > text.size()) {
      fuzz::fail("a column outside the text", text + " -> " + std::to_string(e.column()));
    }
    for (unsigned char c : e.message()) {
      if (c < 0x20 || c == 0x7F) fuzz::fail("a control byte in the message", e.message());
    }
    if (e.message().empty()) fuzz::fail("an empty message", text);
  } catch (const std::exception& e) {
    fuzz::fail(std::string("an exception other than ParseError escaped: ") + typeid(e).name(),
               e.what());
  }
  return 0;
}
