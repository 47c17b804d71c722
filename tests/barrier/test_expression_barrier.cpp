// The expression barrier (barrier/expression_barrier.hpp): h written as text
// over the system's state names, t, pi and parameters. Its chain is checked
// against the compiled kinds it re-writes (the circle, the moving circle) and,
// for random expressions, against nested central finite differences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "hocbf/barrier/barrier_kinds.hpp"
#include "hocbf/barrier/derivative_chain.hpp"
#include "hocbf/model/double_integrator.hpp"
#include "hocbf/model/dubins_car.hpp"
#include "hocbf/model/unicycle.hpp"
#include "unicycle_differences.hpp"

namespace hb = hocbf::barrier;
namespace hm = hocbf::model;
using hm::Unicycle;
using ExprChain = hb::DerivativeChain<Unicycle, hb::AnyBarrier>;

namespace {

const hm::System& unicycle_system() {
  static const hm::SystemModel<Unicycle> system(std::vector<double>{});
  return system;
}

hb::ExpressionBarrier expression_barrier(const std::string& h, const hm::System& sys,
                                         std::vector<std::pair<std::string, double>> p = {}) {
  hb::FieldValues v;
  v.names["h"] = h;
  if (!p.empty()) v.tables["parameters"] = std::move(p);
  hb::ExpressionBarrier out;
  const auto error = hb::ExpressionBarrier::make(v, sys, out);
  EXPECT_FALSE(error.has_value()) << (error ? error->what : "");
  return out;
}

Eigen::Vector4d random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-5.0, 25.0), v(-3.0, 12.0), th(-3.5, 3.5);
  return {pos(rng), pos(rng), v(rng), th(rng)};
}

// A random smooth expression of x, y (and t when with_time) from a small
// grammar: bounded functions only, so every value and derivative is finite.
std::string random_expression(std::mt19937& rng, int depth, bool with_time) {
  std::uniform_int_distribution<int> pick(0, depth <= 0 ? 2 : 9);
  std::uniform_real_distribution<double> num(0.2, 2.0);
  auto sub = [&] { return random_expression(rng, depth - 1, with_time); };
  auto number = [&] {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", num(rng));
    return std::string(buf);
  };
  switch (pick(rng)) {
    case 0:
      return "(x/" + number() + ")";
    case 1:
      return with_time ? "(y - " + number() + "*t)" : "(y/" + number() + ")";
    case 2:
      return number();
    case 3:
      return "sin(" + sub() + ")";
    case 4:
      return "cos(" + sub() + ")";
    case 5:
      return "atan(" + sub() + ")";
    case 6:
      return "tanh(" + sub() + ")";
    case 7:
      return "(" + sub() + " + " + sub() + ")";
    case 8:
      return "(" + sub() + " * " + sub() + ")";
    default:
      return "exp(sin(" + sub() + "))";
  }
}

}  // namespace

TEST(ExpressionBarrier, CircleMatchesTheCompiledCircle) {
  // The same h: (x - 10)^2 compiles to pow(x - 10, 2), whose double value and
  // derivatives 2 (x - 10) x' equal dx * dx's in exact arithmetic; the
  // evaluation order differs, so the chain agrees to rounding (1e-12
  // relative), not bit for bit by construction.
  const hb::AnyBarrier expr(expression_barrier("(x - 10)^2 + (y - 12)^2 - 4", unicycle_system()));
  const hb::AnyBarrier circle(hb::CircleBarrier({10.0, 12.0}, 2.0));
  EXPECT_STREQ(expr.type(), "expression");
  EXPECT_FALSE(expr.time_varying());
  const hb::ClassK k = hb::ClassK::linear({1.5, 0.7, 1.0, 1.0});
  const ExprChain a(expr, k, 2), b(circle, k, 2);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector4d x = random_state(rng);
    const auto ta = a.terms(x), tb = b.terms(x);
    const double tol = 1e-12 * (1 + std::abs(tb.F) + std::abs(tb.psi[0]));
    EXPECT_NEAR(ta.psi[0], tb.psi[0], tol);
    EXPECT_NEAR(ta.psi[1], tb.psi[1], tol);
    EXPECT_NEAR(ta.F, tb.F, tol);
    EXPECT_NEAR(ta.lf_m_h, tb.lf_m_h, tol);
    EXPECT_NEAR((ta.lg_lf_m1_h - tb.lg_lf_m1_h).norm(), 0.0, tol);
    const auto ca = a.condition(x), cb = b.condition(x);
    EXPECT_NEAR(ca.F, cb.F, tol);
    EXPECT_NEAR((ca.G - cb.G).norm(), 0.0, tol);
    // The accurate h: the circle rounds the offset x - 10 once, the
    // double-double evaluation does not, so they agree to about an ulp.
    EXPECT_NEAR(expr.value_at(x.data(), 0.0), circle.value_at(x.data(), 0.0),
                4e-16 * (1 + std::abs(tb.psi[0])));
  }
  const auto probes = ExprChain::default_probes(Eigen::Vector4d(0, 10, 2.5, 0));
  EXPECT_EQ(ExprChain::find_relative_degree(expr, k, probes), 2);
}

TEST(ExpressionBarrier, ParametersAndPiAreUsable) {
  const auto e = expression_barrier("(x - cx)^2 + (y - cy)^2 - r^2 + 0*pi", unicycle_system(),
                                    {{"cx", 10.0}, {"cy", 12.0}, {"r", 2.0}});
  const Eigen::Vector4d x(3.0, 4.0, 1.0, 0.2);
  EXPECT_DOUBLE_EQ(e.value<double>(x), 49.0 + 64.0 - 4.0);
  // Copies share the compiled program (AnyBarrier is copied into every
  // filter and integrator).
  const hb::AnyBarrier a(e);
  const hb::AnyBarrier b = a;
  EXPECT_EQ(b.get_if<hb::ExpressionBarrier>()->program.get(), e.program.get());
}

TEST(ExpressionBarrier, RandomExpressionsMatchNestedFiniteDifferences) {
  // psi_1 = Lf h + alpha_1(h) (plus dh/dt with t), Lf^2 h and Lg Lf h of
  // random expressions in x, y (and t), against nested central differences
  // along (f, 1) and along the columns of g.
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> time(-3.0, 6.0);
  const hb::ClassK k = hb::ClassK::linear({0.9, 1.4, 1.0, 1.0});
  const double s = 1e-4;
  int checked = 0;
  for (int expr_index = 0; expr_index < 24; ++expr_index) {
    const bool with_time = expr_index % 2 == 1;
    const std::string text = random_expression(rng, 4, with_time) + " + " +
                             random_expression(rng, 3, with_time) + " - 0.5";
    SCOPED_TRACE(text);
    const hb::ExpressionBarrier e = expression_barrier(text, unicycle_system());
    const hb::AnyBarrier any(e);
    const ExprChain chain(any, k, 2);
    auto h = [&](const Eigen::Vector4d& x, double t) { return e.value<double>(x, t); };
    auto along_f = [&](auto fn, const Eigen::Vector4d& x, double t) {
      return hocbf::testing::along_unicycle_drift(fn, x, t, s);
    };
    auto psi1 = [&](const Eigen::Vector4d& x, double t) {
      return along_f(h, x, t) + k.apply(1, h(x, t));
    };
    for (int trial = 0; trial < 10; ++trial) {
      Eigen::Vector4d x = random_state(rng);
      x(2) = std::clamp(x(2), -2.0, 2.0);  // moderate speeds: smaller differences' error
      const double t = with_time ? time(rng) : 0.0;
      const double lf2h_fd =
          along_f([&](const Eigen::Vector4d& y, double ty) { return along_f(h, y, ty); }, x, t);
      // Lg Lf h: the input directions of Lf h (= psi_1 - alpha_1(h); g
      // moves v and theta, on which h does not depend).
      const Eigen::Vector2d G_fd = hocbf::testing::along_unicycle_inputs(psi1, x, t, s);
      const auto terms = chain.terms(x, t);
      const double scale = 1 + std::abs(lf2h_fd) + std::abs(terms.psi[1]);
      EXPECT_NEAR(terms.psi[0], h(x, t), 1e-12 * scale);
      EXPECT_NEAR(terms.psi[1], psi1(x, t), 1e-6 * scale);
      EXPECT_NEAR(terms.lf_m_h, lf2h_fd, 1e-4 * scale);
      EXPECT_NEAR(terms.lg_lf_m1_h(0), G_fd(0), 1e-6 * scale);
      EXPECT_NEAR(terms.lg_lf_m1_h(1), G_fd(1), 1e-6 * scale);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 240);
}

TEST(ExpressionBarrier, MovingCircleMatchesTheCompiledMovingObstacle) {
  // (x - 2 - 0.5 t)^2 + (y - 5)^2 - 1 is the circle of centre (2, 5),
  // radius 1, velocity (0.5, 0): the chain's time terms agree.
  const hb::ExpressionBarrier e =
      expression_barrier("(x - 2 - 0.5*t)^2 + (y - 5)^2 - 1", unicycle_system());
  EXPECT_TRUE(e.time_varying());
  hb::CircleBarrier c({2.0, 5.0}, 1.0);
  c.velocity = Eigen::Vector2d(0.5, 0.0);
  const hb::ClassK k = hb::ClassK::linear({1.5, 0.7, 1.0, 1.0});
  const ExprChain a(hb::AnyBarrier(e), k, 2), b(hb::AnyBarrier(c), k, 2);
  ASSERT_TRUE(hb::AnyBarrier(e).time_varying());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> time(-3.0, 9.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector4d x = random_state(rng);
    const double t = time(rng);
    const auto ta = a.terms(x, t), tb = b.terms(x, t);
    const double tol = 1e-11 * (1 + std::abs(tb.F) + std::abs(tb.psi[0]));
    EXPECT_NEAR(ta.psi[1], tb.psi[1], tol);
    EXPECT_NEAR(ta.F, tb.F, tol);
    EXPECT_NEAR((ta.lg_lf_m1_h - tb.lg_lf_m1_h).norm(), 0.0, tol);
    EXPECT_NEAR(hb::AnyBarrier(e).value_at(x.data(), t), c.value_at(x.data(), t),
                1e-12 * (1 + std::abs(tb.psi[0])));
  }
}

TEST(ExpressionBarrier, RelativeDegreeOnEveryCompiledSystem) {
  const hb::ClassK k = hb::ClassK::linear({1.0, 1.0, 1.0, 1.0});
  {
    // The unicycle: a position barrier has degree 2, a speed barrier 1.
    const auto probes = ExprChain::default_probes(Eigen::Vector4d(0, 10, 2.5, 0.1));
    EXPECT_EQ(ExprChain::find_relative_degree(
                  hb::AnyBarrier(expression_barrier("4 - v", unicycle_system())), k, probes),
              1);
    EXPECT_EQ(
        ExprChain::find_relative_degree(
            hb::AnyBarrier(expression_barrier("10 - x - sin(y)", unicycle_system())), k, probes),
        2);
  }
  {
    static const hm::SystemModel<hm::DoubleIntegrator> di(std::vector<double>{});
    using Chain = hb::DerivativeChain<hm::DoubleIntegrator, hb::AnyBarrier>;
    const auto probes = Chain::default_probes(Eigen::Vector4d(0, 0, 1, 1));
    EXPECT_EQ(Chain::find_relative_degree(
                  hb::AnyBarrier(expression_barrier("(x - 3)^2 + (y - 3)^2 - 1", di)), k, probes),
              2);
  }
  {
    static const hm::SystemModel<hm::DubinsCar> dubins(std::vector<double>{1.0});
    using Chain = hb::DerivativeChain<hm::DubinsCar, hb::AnyBarrier>;
    const auto probes = Chain::default_probes(Eigen::Vector3d(0, 0, 0.3));
    EXPECT_EQ(
        Chain::find_relative_degree(
            hb::AnyBarrier(expression_barrier("(x - 3)^2 + (y - 3)^2 - 1", dubins)), k, probes),
        2);
  }
}

TEST(ExpressionBarrier, KinksAreFoundAndRefusedByNameAndColumn) {
  const hb::ExpressionBarrier e =
      expression_barrier("min(x - 1, y - 2) + abs(theta)", unicycle_system());
  const double at_tie[4] = {3.0, 4.0, 1.0, 0.5};  // x - 1 = y - 2
  const auto site = e.non_smooth_point(at_tie, 0.0);
  ASSERT_TRUE(site.has_value());
  EXPECT_EQ(site->function, "min");
  EXPECT_EQ(site->column, 0);
  const double at_zero_angle[4] = {3.0, 5.0, 1.0, 0.0};
  const auto site2 = e.non_smooth_point(at_zero_angle, 0.0);
  ASSERT_TRUE(site2.has_value());
  EXPECT_EQ(site2->function, "abs");
  EXPECT_EQ(site2->column, 20);
  const double smooth[4] = {3.0, 5.0, 1.0, 0.5};
  EXPECT_FALSE(e.non_smooth_point(smooth, 0.0).has_value());
}

TEST(ExpressionBarrier, BadTextIsABuildErrorWithItsColumn) {
  auto error_of = [](const std::string& h, std::vector<std::pair<std::string, double>> p = {}) {
    hb::FieldValues v;
    v.names["h"] = h;
    if (!p.empty()) v.tables["parameters"] = std::move(p);
    hb::ExpressionBarrier out;
    return hb::ExpressionBarrier::make(v, unicycle_system(), out);
  };
  const auto syntax = error_of("(x - 10)^2 + * 3");
  ASSERT_TRUE(syntax);
  EXPECT_EQ(syntax->field, "h");
  EXPECT_EQ(syntax->column, 13);
  const auto unknown = error_of("x + zeta");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->column, 4);
  EXPECT_NE(unknown->what.find("states: x, y, v, theta"), std::string::npos) << unknown->what;
  const auto clash = error_of("x + 1", {{"sin", 1.0}});
  ASSERT_TRUE(clash);
  EXPECT_EQ(clash->field, "parameters");
  EXPECT_EQ(clash->column, 0);
}
