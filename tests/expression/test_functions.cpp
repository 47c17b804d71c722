// Every function of the language: its value against std:: at random points,
// its first and second derivatives through Dual against closed forms and
// central finite differences, and MultiDual's tangents bit for bit against
// one Dual<double> per direction (math/dual.hpp, math/multi_dual.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "hocbf/expression/evaluator.hpp"
#include "hocbf/expression/parser.hpp"
#include "hocbf/math/multi_dual.hpp"

namespace hocbf::expression {
namespace {

using D1 = math::Dual<double>;
using D2 = math::Dual<math::Dual<double>>;

const SymbolTable& xy_symbols() {
  static const SymbolTable table(Declarations{{"x", "y"}, {}, {}, ""});
  return table;
}

template <class S>
S run_at(const Program& p, const S& x, const S& y) {
  const S state[2] = {x, y};
  return evaluate(p, Variables<S>{state});
}

// A function of one argument: the text, std::'s value, its derivative and
// second derivative in closed form, and the interval to sample.
struct Unary {
  const char* text;
  std::function<double(double)> value, first, second;
  double low, high;
};

const std::vector<Unary>& unary_functions() {
  static const std::vector<Unary> table = {
      {"sin(x)", [](double x) { return std::sin(x); }, [](double x) { return std::cos(x); },
       [](double x) { return -std::sin(x); }, -4.0, 4.0},
      {"cos(x)", [](double x) { return std::cos(x); }, [](double x) { return -std::sin(x); },
       [](double x) { return -std::cos(x); }, -4.0, 4.0},
      {"tan(x)", [](double x) { return std::tan(x); },
       [](double x) { return 1.0 / (std::cos(x) * std::cos(x)); },
       [](double x) { return 2.0 * std::tan(x) / (std::cos(x) * std::cos(x)); }, -1.2, 1.2},
      {"asin(x)", [](double x) { return std::asin(x); },
       [](double x) { return 1.0 / std::sqrt(1.0 - x * x); },
       [](double x) { return x / std::pow(1.0 - x * x, 1.5); }, -0.9, 0.9},
      {"acos(x)", [](double x) { return std::acos(x); },
       [](double x) { return -1.0 / std::sqrt(1.0 - x * x); },
       [](double x) { return -x / std::pow(1.0 - x * x, 1.5); }, -0.9, 0.9},
      {"atan(x)", [](double x) { return std::atan(x); },
       [](double x) { return 1.0 / (1.0 + x * x); },
       [](double x) { return -2.0 * x / ((1.0 + x * x) * (1.0 + x * x)); }, -3.0, 3.0},
      {"sinh(x)", [](double x) { return std::sinh(x); }, [](double x) { return std::cosh(x); },
       [](double x) { return std::sinh(x); }, -3.0, 3.0},
      {"cosh(x)", [](double x) { return std::cosh(x); }, [](double x) { return std::sinh(x); },
       [](double x) { return std::cosh(x); }, -3.0, 3.0},
      {"tanh(x)", [](double x) { return std::tanh(x); },
       [](double x) { return 1.0 / (std::cosh(x) * std::cosh(x)); },
       [](double x) { return -2.0 * std::tanh(x) / (std::cosh(x) * std::cosh(x)); }, -3.0, 3.0},
      {"exp(x)", [](double x) { return std::exp(x); }, [](double x) { return std::exp(x); },
       [](double x) { return std::exp(x); }, -3.0, 3.0},
      {"log(x)", [](double x) { return std::log(x); }, [](double x) { return 1.0 / x; },
       [](double x) { return -1.0 / (x * x); }, 0.2, 5.0},
      {"sqrt(x)", [](double x) { return std::sqrt(x); },
       [](double x) { return 0.5 / std::sqrt(x); },
       [](double x) { return -0.25 / (x * std::sqrt(x)); }, 0.2, 5.0},
      {"abs(x)", [](double x) { return std::abs(x); }, [](double x) { return x > 0 ? 1.0 : -1.0; },
       [](double) { return 0.0; }, -3.0, 3.0},
      {"x^3", [](double x) { return std::pow(x, 3.0); }, [](double x) { return 3.0 * x * x; },
       [](double x) { return 6.0 * x; }, -3.0, 3.0},
      {"x^-0.5", [](double x) { return std::pow(x, -0.5); },
       [](double x) { return -0.5 * std::pow(x, -1.5); },
       [](double x) { return 0.75 * std::pow(x, -2.5); }, 0.2, 5.0},
      {"-x", [](double x) { return -x; }, [](double) { return -1.0; }, [](double) { return 0.0; },
       -3.0, 3.0},
  };
  return table;
}

// Relative closeness with a floor of 1 on the scale.
void expect_close(double actual, double expected, double tolerance, const std::string& what) {
  EXPECT_LE(std::abs(actual - expected), tolerance * std::max(1.0, std::abs(expected)))
      << what << ": " << actual << " against " << expected;
}

TEST(ExpressionFunctions, UnaryValuesAndDerivativesMatchStdClosedFormsAndDifferences) {
  std::mt19937_64 rng(23);
  for (const Unary& f : unary_functions()) {
    const Program p = parse(f.text, xy_symbols());
    std::uniform_real_distribution<double> point(f.low, f.high);
    for (int k = 0; k < 200; ++k) {
      const double x = point(rng);
      const std::string at = std::string(f.text) + " at x = " + std::to_string(x);
      EXPECT_EQ(run_at(p, x, 0.0), f.value(x)) << at;  // the same std:: call, the same bits
      const D1 first = run_at(p, D1(x, 1.0), D1(0.0));
      EXPECT_EQ(first.v, f.value(x)) << at;
      expect_close(first.d, f.first(x), 1e-13, at + ", first derivative");
      const double h = 1e-6;
      expect_close(first.d, (f.value(x + h) - f.value(x - h)) / (2 * h), 1e-6,
                   at + ", first derivative against differences");
      const D2 second = run_at(p, D2(D1(x, 1.0), D1(1.0, 0.0)), D2(D1(0.0)));
      EXPECT_EQ(second.v.v, f.value(x)) << at;
      EXPECT_EQ(second.v.d, first.d) << at;
      EXPECT_EQ(second.d.v, first.d) << at;
      expect_close(second.d.d, f.second(x), 1e-12, at + ", second derivative");
      const double h2 = 1e-4;
      expect_close(second.d.d, (f.value(x + h2) - 2 * f.value(x) + f.value(x - h2)) / (h2 * h2),
                   1e-5, at + ", second derivative against differences");
    }
  }
}

// A function of two arguments: the text, std::'s value and its gradient.
struct Binary {
  const char* text;
  std::function<double(double, double)> value, dx, dy;
  double low, high;
};

TEST(ExpressionFunctions, BinaryValuesAndGradientsMatchStdClosedFormsAndDifferences) {
  const std::vector<Binary> table = {
      {"atan2(y, x)", [](double x, double y) { return std::atan2(y, x); },
       [](double x, double y) { return -y / (x * x + y * y); },
       [](double x, double y) { return x / (x * x + y * y); }, -3.0, 3.0},
      {"hypot(x, y)", [](double x, double y) { return std::hypot(x, y); },
       [](double x, double y) { return x / std::hypot(x, y); },
       [](double x, double y) { return y / std::hypot(x, y); }, -3.0, 3.0},
      {"pow(x, y)", [](double x, double y) { return std::pow(x, y); },
       [](double x, double y) { return y * std::pow(x, y - 1); },
       [](double x, double y) { return std::pow(x, y) * std::log(x); }, 0.2, 3.0},
      {"x^y", [](double x, double y) { return std::pow(x, y); },
       [](double x, double y) { return y * std::pow(x, y - 1); },
       [](double x, double y) { return std::pow(x, y) * std::log(x); }, 0.2, 3.0},
      {"min(x, y)", [](double x, double y) { return std::min(x, y); },
       [](double x, double y) { return x < y ? 1.0 : 0.0; },
       [](double x, double y) { return x < y ? 0.0 : 1.0; }, -3.0, 3.0},
      {"max(x, y)", [](double x, double y) { return std::max(x, y); },
       [](double x, double y) { return x > y ? 1.0 : 0.0; },
       [](double x, double y) { return x > y ? 0.0 : 1.0; }, -3.0, 3.0},
      {"x*y", [](double x, double y) { return x * y; }, [](double, double y) { return y; },
       [](double x, double) { return x; }, -3.0, 3.0},
      {"x/y", [](double x, double y) { return x / y; }, [](double, double y) { return 1.0 / y; },
       [](double x, double y) { return -x / (y * y); }, 0.5, 3.0},
      {"x-y", [](double x, double y) { return x - y; }, [](double, double) { return 1.0; },
       [](double, double) { return -1.0; }, -3.0, 3.0},
  };
  std::mt19937_64 rng(2323);
  for (const Binary& f : table) {
    const Program p = parse(f.text, xy_symbols());
    std::uniform_real_distribution<double> point(f.low, f.high);
    for (int k = 0; k < 200; ++k) {
      const double x = point(rng), y = point(rng);
      const std::string at =
          std::string(f.text) + " at (" + std::to_string(x) + ", " + std::to_string(y) + ")";
      EXPECT_EQ(run_at(p, x, y), f.value(x, y)) << at;
      const D1 along_x = run_at(p, D1(x, 1.0), D1(y, 0.0));
      const D1 along_y = run_at(p, D1(x, 0.0), D1(y, 1.0));
      expect_close(along_x.d, f.dx(x, y), 1e-13, at + ", d/dx");
      expect_close(along_y.d, f.dy(x, y), 1e-13, at + ", d/dy");
      const double h = 1e-6;
      expect_close(along_x.d, (f.value(x + h, y) - f.value(x - h, y)) / (2 * h), 1e-6,
                   at + ", d/dx against differences");
      expect_close(along_y.d, (f.value(x, y + h) - f.value(x, y - h)) / (2 * h), 1e-6,
                   at + ", d/dy against differences");
      // The mixed second derivative against differences of the first.
      const D2 mixed = run_at(p, D2(D1(x, 1.0), D1(0.0)), D2(D1(y, 0.0), D1(1.0, 0.0)));
      const double h2 = 1e-5;
      const double dx_up = run_at(p, D1(x, 1.0), D1(y + h2, 0.0)).d;
      const double dx_down = run_at(p, D1(x, 1.0), D1(y - h2, 0.0)).d;
      expect_close(mixed.d.d, (dx_up - dx_down) / (2 * h2), 1e-5, at + ", d2/dxdy");
    }
  }
}

// Every function through MultiDual<2> gives, tangent by tangent, the same
// double as a Dual<double> seeded with that direction (the contract of
// multi_dual.hpp).
TEST(ExpressionFunctions, MultiDualTangentsAreDualsBitForBit) {
  const char* texts[] = {"sin(x)*cos(y)",
                         "tan(x/4) + asin(y/4) - acos(x/5)",
                         "atan(x*y)",
                         "atan2(y, x)",
                         "sinh(x) + cosh(y)*tanh(x)",
                         "exp(x)*log(y + 4)",
                         "sqrt(y + 4)",
                         "abs(x - y)",
                         "min(x, y)*max(x, y)",
                         "pow(y + 4, x)",
                         "(y + 4)^x",
                         "x^3 + y^-2",
                         "hypot(x, y)",
                         "x/y - y*x"};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> point(-2.5, 2.5);
  for (const char* text : texts) {
    const Program p = parse(text, xy_symbols());
    for (int k = 0; k < 100; ++k) {
      const double x = point(rng), y = point(rng);
      math::MultiDual<2> mx(x), my(y);
      mx.d = {1.0, 0.3};
      my.d = {-0.7, 1.0};
      const math::MultiDual<2> m = run_at(p, mx, my);
      const D1 first = run_at(p, D1(x, 1.0), D1(y, -0.7));
      const D1 second = run_at(p, D1(x, 0.3), D1(y, 1.0));
      auto same = [](double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; };
      EXPECT_TRUE(same(m.v, first.v)) << text;
      EXPECT_TRUE(same(m.d[0], first.d)) << text << ": " << m.d[0] << " " << first.d;
      EXPECT_TRUE(same(m.d[1], second.d)) << text << ": " << m.d[1] << " " << second.d;
    }
  }
}

}  // namespace
}  // namespace hocbf::expression
