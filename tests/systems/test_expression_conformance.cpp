// The conformance checks of tests/systems/test_conformance.cpp over
// expression systems (issue 23, Tests): the expression twins of the compiled
// systems (configs/examples/expression/), the other examples there, and
// randomly generated smooth systems and barriers (a small generator with a
// fixed seed).
//   f and g:   the runtime face (ExpressionSystemModel) equals the compiled
//              struct's f, g and speed at random states; the padded struct
//              ExpressionSystemT<NX, NU> equals the runtime face for every
//              capacity NX, with f = g = 0 on the padding; its Dual
//              derivatives and the runtime face's jvp against central
//              finite differences
//   chain:     the relative degree found is the one the system's structure
//              gives, and the condition F, G against nested central finite
//              differences of h along f and g
//   padding:   the components built for every larger capacity (the
//              registry's entries of 8 and 12 states) give the filter
//              problem's F and G, the safety filter's input and the MPC's
//              input of the smallest one, within stated tolerances
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <iomanip>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "hocbf/config/yaml_document.hpp"
#include "hocbf/expression/evaluator.hpp"
#include "hocbf/expression/parser.hpp"
#include "hocbf/math/dual.hpp"
#include "hocbf/model/expression_system.hpp"
#include "hocbf/model/expression_system_model.hpp"
#include "hocbf/sim/scenario_loading.hpp"
#include "hocbf/systems/expression_entries.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace hocbf {
namespace {

namespace cfg = config;
namespace sys = systems;
const std::string kExamples = std::string(HOCBF_SOURCE_DIR) + "/configs/examples/expression/";

cfg::Scenario load_text(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  return sim::load_scenario_text(yaml, "case.yaml", sets).scenario;
}
cfg::Scenario load_example(const std::string& name, const std::vector<std::string>& sets = {}) {
  return sim::load_scenario(kExamples + name + ".yaml", sets).scenario;
}

const model::ExpressionSystemModel& expression_model(const cfg::Scenario& s) {
  const auto* m = dynamic_cast<const model::ExpressionSystemModel*>(s.system.get());
  if (m == nullptr) throw std::invalid_argument("not an expression system");
  return *m;
}

StateVector near_state(const StateVector& x0, std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  StateVector x = x0;
  for (int i = 0; i < x.size(); ++i) x(i) += u(rng);
  return x;
}

StateVector drift_of(const model::System& s, const StateVector& x) {
  StateVector f(s.state_dim());
  s.drift(x.data(), f.data());
  return f;
}
StateVector g_column(const model::System& s, const StateVector& x, int j) {
  const int n = s.state_dim(), m = s.input_dim();
  std::vector<double> g(static_cast<std::size_t>(n * m));
  s.input_matrix(x.data(), g.data());
  StateVector col(n);
  for (int i = 0; i < n; ++i) col(i) = g[static_cast<std::size_t>(j * n + i)];
  return col;
}

// ---------------------------------------------------------------------------
// The padded struct at capacity NX against the runtime face.

template <int NX, int NU>
void expect_padded_struct_matches(const cfg::Scenario& s, const std::string& what) {
  const model::ExpressionSystemModel& face = expression_model(s);
  const int n = face.state_dim();
  ASSERT_EQ(face.input_dim(), NU) << what;
  ASSERT_LE(n, NX) << what;
  const model::ExpressionSystemT<NX, NU> padded(face.shared_definition());
  using D = math::Dual<double>;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const StateVector x = near_state(s.initial_state, rng, 1.5);
    typename model::ExpressionSystemT<NX, NU>::template StateT<double> xp;
    // The padding gets values that must change nothing (f and g never read it).
    for (int i = 0; i < NX; ++i) xp(i) = i < n ? x(i) : unit(rng);
    const auto fp = padded.template drift<double>(xp);
    const auto gp = padded.template input_matrix<double>(xp);
    const StateVector f = drift_of(face, x);
    for (int i = 0; i < NX; ++i) {
      if (i < n) {
        EXPECT_EQ(fp(i), f(i)) << what << " f_" << i << " at capacity " << NX;
      } else {
        EXPECT_EQ(fp(i), 0.0) << what << " padding f_" << i;
      }
      for (int j = 0; j < NU; ++j) {
        const double expected = i < n ? g_column(face, x, j)(i) : 0.0;
        EXPECT_EQ(gp(i, j), expected) << what << " g_" << i << j << " at capacity " << NX;
      }
    }
    // Dual derivatives of f and g along a random direction (on the true
    // states) against central differences of the runtime face.
    StateVector dir(n);
    for (int i = 0; i < n; ++i) dir(i) = unit(rng);
    typename model::ExpressionSystemT<NX, NU>::template StateT<D> xd;
    for (int i = 0; i < NX; ++i) xd(i) = D(xp(i), i < n ? dir(i) : 0.0);
    const auto fd = padded.template drift<D>(xd);
    const auto gd = padded.template input_matrix<D>(xd);
    const double h = 1e-6;
    const StateVector xa = x + h * dir, xb = x - h * dir;
    const StateVector df = (drift_of(face, xa) - drift_of(face, xb)) / (2.0 * h);
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(fd(i).d, df(i), 1e-6 * (1.0 + std::abs(df(i)))) << what << " df_" << i;
      for (int j = 0; j < NU; ++j) {
        const double dg = (g_column(face, xa, j)(i) - g_column(face, xb, j)(i)) / (2.0 * h);
        EXPECT_NEAR(gd(i, j).d, dg, 1e-6 * (1.0 + std::abs(dg))) << what << " dg_" << i << j;
      }
    }
    // The runtime face's jvp (the integrator's and the MPC's) against the
    // same differences of x' = f + g u.
    InputVector u(NU);
    for (int j = 0; j < NU; ++j) u(j) = unit(rng);
    StateVector jvp(n);
    face.dynamics_jvp(x.data(), u.data(), dir.data(), jvp.data());
    const model::System& plant = face;  // the base's Eigen overload (hidden by the override)
    const StateVector dxdot = (plant.dynamics(xa, u) - plant.dynamics(xb, u)) / (2.0 * h);
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(jvp(i), dxdot(i), 1e-6 * (1.0 + std::abs(dxdot(i)))) << what << " jvp_" << i;
    }
    if (face.has_speed()) {
      auto unpadded = xp;
      for (int i = n; i < NX; ++i) unpadded(i) = 0.0;
      EXPECT_EQ(padded.template speed<double>(xp), padded.template speed<double>(unpadded))
          << what << " speed reads the padding";
    }
  }
}

template <int NU>
void expect_every_capacity_matches(const cfg::Scenario& s, const std::string& what) {
  const int n = s.system_model().state_dim();
  if (n <= 4) expect_padded_struct_matches<4, NU>(s, what);
  if (n <= 8) expect_padded_struct_matches<8, NU>(s, what);
  expect_padded_struct_matches<12, NU>(s, what);
}

// The twins: the compiled system's scenario text and the example's.
struct TwinCase {
  std::string example;
  std::string compiled;  // YAML of the compiled system with the example's parameters
};

const TwinCase kTwins[] = {
    {"unicycle", "model: {type: unicycle}\ninitial_state: {x: 0, y: 10, v: 2.5, theta: 0}\n"},
    {"double_integrator",
     "model: {type: double_integrator}\ninitial_state: {x: 0, y: 10, vx: 2.5, vy: 0}\n"},
    {"dubins_car",
     "model: {type: dubins_car, speed: 1.0}\ninitial_state: {x: 0, y: 5, theta: 0}\n"},
    {"acc", "model: {type: acc}\ninitial_state: {p: 0, v: 20, z: 100}\n"},
};

}  // namespace

TEST(ExpressionConformance, TwinsHaveTheCompiledSystemsFieldAndSpeed) {
  for (const auto& c : kTwins) {
    const cfg::Scenario e = load_example(c.example);
    const cfg::Scenario k = load_text(c.compiled + "obstacles: []\nfilter: {type: none}\n");
    const model::System& a = k.system_model();
    const model::System& b = e.system_model();
    ASSERT_EQ(a.state_dim(), b.state_dim()) << c.example;
    ASSERT_EQ(a.input_dim(), b.input_dim()) << c.example;
    ASSERT_EQ(a.has_speed(), b.has_speed()) << c.example;
    EXPECT_EQ(a.position_x(), b.position_x()) << c.example;
    EXPECT_EQ(a.position_y(), b.position_y()) << c.example;
    for (int i = 0; i < a.state_dim(); ++i) {
      EXPECT_EQ(a.states()[static_cast<std::size_t>(i)].name,
                b.states()[static_cast<std::size_t>(i)].name);
    }
    // The twin writes out the compiled system's defaults.
    EXPECT_EQ(e.input_bounds.lo, k.input_bounds.lo) << c.example;
    EXPECT_EQ(e.input_bounds.hi, k.input_bounds.hi) << c.example;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int trial = 0; trial < 50; ++trial) {
      const StateVector x = near_state(k.initial_state, rng, 3.0);
      InputVector u(a.input_dim());
      for (int j = 0; j < u.size(); ++j) u(j) = 0.5 * (k.input_bounds.hi(j) * (1.0 + unit(rng)));
      // The same formulas: the same doubles up to an ulp or so where the
      // text's order of operations is the compiled code's (tested to 1e-15).
      const StateVector fa = drift_of(a, x), fb = drift_of(b, x);
      const StateVector da = a.dynamics(x, u), db = b.dynamics(x, u);
      for (int i = 0; i < x.size(); ++i) {
        EXPECT_NEAR(fa(i), fb(i), 1e-15 * (1.0 + std::abs(fa(i)))) << c.example << " f_" << i;
        EXPECT_NEAR(da(i), db(i), 1e-15 * (1.0 + std::abs(da(i)))) << c.example << " x'_" << i;
        for (int j = 0; j < u.size(); ++j) {
          EXPECT_NEAR(g_column(a, x, j)(i), g_column(b, x, j)(i), 1e-15) << c.example;
        }
      }
    }
  }
}

TEST(ExpressionConformance, PaddedStructsMatchTheRuntimeFaceAndFiniteDifferences) {
  for (const char* name :
       {"unicycle", "double_integrator", "bicycle", "planar_quadrotor", "moving_obstacle"}) {
    expect_every_capacity_matches<2>(load_example(name), name);
  }
  for (const char* name : {"dubins_car", "acc", "cart_pole"}) {
    expect_every_capacity_matches<1>(load_example(name), name);
  }
}

}  // namespace hocbf

// ---------------------------------------------------------------------------
// The chain against nested finite differences.
namespace hocbf {
namespace {

// F and G of barrier 0's condition at x by nested central differences of h
// along f and g (psi_0 = h, psi_k = Lf psi_{k-1} + p_k psi_{k-1}; the
// condition is F + G u with F = Lf psi_{m-1} + p_m psi_{m-1} and
// G = Lg psi_{m-1}), the steps growing with the depth so that the rounding of
// the inner differences stays below the outer one's truncation.
struct Nested {
  double F = 0.0;
  InputVector G;
  double psi_top = 0.0;
};

Nested nested_condition(const filter::FilterProblem& problem, const model::System& system,
                        const std::vector<double>& penalty, int degree, const StateVector& x) {
  std::function<double(const StateVector&)> psi = [&](const StateVector& y) {
    return problem.barrier_value(0, y);
  };
  // Fourth-order central differences (error d^4 f^(5) / 30): the second-order
  // ones' truncation at depth 3 reached 1e-3 on the steeper random systems.
  const double steps[] = {2e-4, 2e-3, 6e-3, 1e-2};
  auto along = [](const std::function<double(const StateVector&)>& fn, const StateVector& y,
                  const StateVector& dir, double d) {
    return (fn(StateVector(y - 2.0 * d * dir)) - 8.0 * fn(StateVector(y - d * dir)) +
            8.0 * fn(StateVector(y + d * dir)) - fn(StateVector(y + 2.0 * d * dir))) /
           (12.0 * d);
  };
  for (int k = 0; k + 1 < degree; ++k) {
    const auto inner = psi;
    const double d = steps[k];
    const double p = penalty[static_cast<std::size_t>(k)];
    psi = [&system, inner, d, p, along](const StateVector& y) {
      return along(inner, y, drift_of(system, y), d) + p * inner(y);
    };
  }
  Nested out;
  const double d = steps[degree - 1];
  out.psi_top = psi(x);
  out.F = along(psi, x, drift_of(system, x), d) +
          penalty[static_cast<std::size_t>(degree - 1)] * out.psi_top;
  out.G = InputVector(system.input_dim());
  for (int j = 0; j < system.input_dim(); ++j) out.G(j) = along(psi, x, g_column(system, x, j), d);
  return out;
}

std::string penalty_list(const std::vector<double>& p, int degree) {
  std::string s = "[";
  for (int k = 0; k < degree; ++k) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%.3g", k ? ", " : "", p[static_cast<std::size_t>(k)]);
    s += buf;
  }
  return s + "]";
}

const std::vector<double> kPenalty{1.3, 0.8, 0.6, 0.9};

// Barrier 0 of S (loaded with filter hocbf and kPenalty): degree as declared,
// F and G against nested differences at states around x0, and the problem
// through every larger capacity equal to the smallest one's.
void expect_chain_matches(const cfg::Scenario& s, int declared, const std::string& what,
                          double spread, double tol) {
  ASSERT_EQ(sys::barrier_relative_degree(s, 0).degree, declared) << what;
  const auto problem = sys::make_filter_problem(s);
  const model::System& system = s.system_model();
  // The same problem compiled for the larger capacities (padded states).
  std::vector<std::unique_ptr<filter::FilterProblem>> padded;
  const int n = system.state_dim(), m = system.input_dim();
  const auto& entries = sys::expression_system_entries();
  const int capacity = model::expression_state_capacity(n);
  int k = 0;
  for (int c : model::kExpressionStateCapacities) {
    const auto& entry = entries[static_cast<std::size_t>(k * kMaxInputDim + m - 1)];
    ++k;
    if (c <= capacity) continue;
    padded.push_back(entry.make_filter_problem(s));
  }
  std::mt19937 rng(11);
  for (int trial = 0; trial < 25; ++trial) {
    const StateVector x = near_state(s.initial_state, rng, spread);
    const auto cond = problem->condition(0, x);
    const Nested fd = nested_condition(*problem, system, kPenalty, declared, x);
    if (!std::isfinite(fd.F) || !std::isfinite(cond.F)) continue;
    double g_norm = 0.0;
    for (int j = 0; j < m; ++j) g_norm = std::max(g_norm, std::abs(fd.G(j)));
    EXPECT_NEAR(cond.F, fd.F, tol * (1.0 + std::abs(fd.F)))
        << what << " trial " << trial << " at x = " << std::setprecision(17) << x.transpose();
    for (int j = 0; j < m; ++j) {
      EXPECT_NEAR(cond.G(j), fd.G(j), tol * (1.0 + g_norm)) << what << " G_" << j;
    }
    const auto terms = problem->terms(0, x, 0.0);
    EXPECT_NEAR(terms.psi[static_cast<std::size_t>(declared - 1)], fd.psi_top,
                tol * (1.0 + std::abs(fd.psi_top)))
        << what;
    // Padding: the chain reads the padded states nowhere, but Eigen sums the
    // products of a longer vector in another order (vectorised), so the
    // doubles may differ in the last bits.
    for (const auto& p : padded) {
      const auto pc = p->condition(0, x);
      EXPECT_NEAR(pc.F, cond.F, 1e-12 * (1.0 + std::abs(cond.F))) << what << " padded F";
      for (int j = 0; j < m; ++j) {
        EXPECT_NEAR(pc.G(j), cond.G(j), 1e-12 * (1.0 + g_norm)) << what << " padded G";
      }
      EXPECT_EQ(p->relative_degree(0), declared) << what;
    }
  }
}

}  // namespace

TEST(ExpressionConformance, ChainOfTheExamplesMatchesNestedFiniteDifferences) {
  const struct {
    std::string example;
    std::string barrier;  // the --set of barriers (obstacles cleared)
    int degree;
    double spread;
  } cases[] = {
      {"unicycle", "[{type: circle, center: [10, 12], radius: 2}]", 2, 2.0},
      {"unicycle", "[{type: expression, h: \"v*cos(theta) - 0.5 + 0.1*y\"}]", 1, 2.0},
      {"double_integrator", "[{type: expression, h: \"hypot(x - 10, y - 12) - 2\"}]", 2, 2.0},
      {"dubins_car", "[{type: circle, center: [5, 4], radius: 2}]", 2, 2.0},
      {"acc", "[{type: acc_headway, time_headway: 1.8, cd: 0.3}]", 1, 2.0},
      {"acc", "[{type: state_bound, state: z, min: 5}]", 2, 2.0},
      {"bicycle", "[{type: circle, center: [10, 12], radius: 2}]", 2, 1.0},
      // the look-ahead point of the bicycle: the steering reaches it at degree 2 too
      {"bicycle",
       "[{type: expression, h: \"(x + 2*cos(theta) - 10)^2 + (y + 2*sin(theta) - 12)^2 - 4\"}]", 2,
       0.5},
      // the heading alone: both the speed and the steering angle enter at degree 2
      {"bicycle", "[{type: expression, h: \"1 - theta^2\"}]", 2, 0.5},
      {"cart_pole", "[{type: expression, h: \"0.3 - theta\"}]", 2, 0.2},
      {"cart_pole", "[{type: expression, h: \"0.09 - theta^2\"}]", 2, 0.2},
      {"cart_pole", "[{type: expression, h: \"2 - x^2\"}]", 2, 0.5},
      {"planar_quadrotor", "[{type: expression, h: \"0.35 + theta\"}]", 2, 0.3},
      // the altitude: thrust enters at degree 2
      {"planar_quadrotor", "[{type: expression, h: \"z - 0.5\"}]", 2, 0.3},
      // the horizontal position: thrust at degree 2 when tilted (sin(theta) != 0)
      {"planar_quadrotor", "[{type: expression, h: \"8 - x\"}]", 2, 0.3},
  };
  for (const auto& c : cases) {
    const std::string what = c.example + " " + c.barrier;
    const cfg::Scenario s = load_example(
        c.example,
        {"obstacles=[]", "barriers=" + c.barrier, "filter.type=hocbf",
         "filter.class_k={type: linear, penalty: " + penalty_list(kPenalty, c.degree) + "}",
         "filter.allow_unsafe_start=true", "sensing.error={type: none}"});
    expect_chain_matches(s, c.degree, what, c.spread, 2e-5);
  }
}

}  // namespace hocbf

// ---------------------------------------------------------------------------
// Random smooth systems and barriers of a known relative degree.
namespace hocbf {
namespace {

// Smooth (infinitely differentiable everywhere) random expressions of a set
// of variables: sums, products, quotients by 1 + b^2, sin, cos, tanh, atan,
// exp of a bounded argument, sqrt(1 + a^2), log(2 + cos a), atan2(a, 2 + b^2),
// hypot(a, 1.5) and small powers. No abs, min or max: the chain's derivative
// at a kink is one-sided (the reader refuses it at the start).
class SmoothGenerator {
 public:
  explicit SmoothGenerator(std::uint32_t seed) : rng_(seed) {}

  std::string expression(const std::vector<std::string>& vars, int depth) {
    if (depth <= 0 || pick(5) == 0) return leaf(vars);
    const std::string a = expression(vars, depth - 1);
    switch (pick(14)) {
      case 0:
        return a + " + " + expression(vars, depth - 1);
      case 1:
        return a + " - " + expression(vars, depth - 1);
      case 2:
        return "(" + a + ")*(" + expression(vars, depth - 1) + ")";
      case 3:
        return "(" + a + ")/(1 + (" + expression(vars, depth - 1) + ")^2)";
      case 4:
        return "sin(" + a + ")";
      case 5:
        return "cos(" + a + ")";
      case 6:
        return "tanh(" + a + ")";
      case 7:
        return "atan(" + a + ")";
      case 8:
        return "exp(sin(" + a + "))";
      case 9:
        return "sqrt(1 + (" + a + ")^2)";
      case 10:
        return "log(2 + cos(" + a + "))";
      case 11:
        return "atan2(" + a + ", 2 + (" + expression(vars, depth - 1) + ")^2)";
      case 12:
        return "hypot(" + a + ", 1.5)";
      default:
        return "(" + a + ")^" + std::to_string(2 + pick(2));
    }
  }
  std::string number() {
    std::uniform_real_distribution<double> u(0.2, 1.5);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", u(rng_));
    return buf;
  }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

 private:
  std::string leaf(const std::vector<std::string>& vars) {
    if (pick(3) == 0) return number();
    return number() + "*" + vars[static_cast<std::size_t>(pick(static_cast<int>(vars.size())))];
  }
  std::mt19937 rng_;
};

// A random system of n states and m inputs in which the barrier has
// relative degree r by construction (1 <= r <= n): with states q0..q_{n-1},
//   q_i' = a_i(q_0..q_i) + b_i(q_0..q_i) q_{i+1}, no input,   for i < r - 1,
//   q_{r-1}' = f(q) + g(q) u, with g's first entry 1.5 + tanh(...) != 0,
//   the other states: random f and g,
// and h = q0 + 0.2 P(q0), shifted to 1 at the start (b_i = 1.5 + sin(...)
// != 0). Then Lf^k h depends on q_0..q_k only, with d(Lf^k h)/dq_k =
// h'(q0) b_0 ... b_{k-1}, so Lg Lf^k h = 0 exactly for k < r - 1 and
// Lg Lf^{r-1} h = h'(q0) b_0 ... b_{r-2} g_{r-1}, nonzero wherever h' is
// (the degree is judged at generic probe states).
struct RandomSystem {
  std::string yaml;
  int degree = 0;
};

RandomSystem random_system(SmoothGenerator& gen, int n, int m, int r) {
  std::vector<std::string> states, inputs;
  for (int i = 0; i < n; ++i) states.push_back("q" + std::to_string(i));
  for (int j = 0; j < m; ++j) inputs.push_back("u" + std::to_string(j));
  std::vector<std::string> f(static_cast<std::size_t>(n));
  std::vector<std::vector<std::string>> g(static_cast<std::size_t>(n),
                                          std::vector<std::string>(static_cast<std::size_t>(m)));
  for (int i = 0; i < n; ++i) {
    const std::vector<std::string> lower(states.begin(), states.begin() + i + 1);
    auto& row = g[static_cast<std::size_t>(i)];
    if (i + 1 < r) {
      f[static_cast<std::size_t>(i)] = gen.expression(lower, 2) + " + (1.5 + sin(" +
                                       gen.expression(lower, 1) + "))*" + states[i + 1];
      for (auto& e : row) e = "0";
    } else {
      f[static_cast<std::size_t>(i)] = gen.expression(states, 3);
      for (int j = 0; j < m; ++j) {
        row[static_cast<std::size_t>(j)] = (i + 1 == r && j == 0)
                                               ? "1.5 + tanh(" + gen.expression(states, 2) + ")"
                                               : gen.expression(states, 2);
      }
    }
  }
  std::string h = "q0 + 0.2*(" + gen.expression({"q0"}, 2) + ")";
  std::vector<double> x0(static_cast<std::size_t>(n));
  std::uniform_real_distribution<double> start(-0.8, 0.8);
  std::mt19937 rng(static_cast<std::uint32_t>(n * 100 + m * 10 + r));
  for (auto& v : x0) v = start(rng);
  // Shift h to 1 at the start (the reader refuses a start with h < 0).
  const expression::SymbolTable symbols(expression::Declarations{states, inputs, {}, "t"});
  const expression::Program program = expression::parse(h, symbols);
  expression::Variables<double> vars;
  vars.state = x0.data();
  const double h0 = expression::evaluate(program, vars);
  char shift[64];
  std::snprintf(shift, sizeof shift, " - (%.17g) + 1", h0);
  h += shift;

  auto list = [](const std::vector<std::string>& v, bool quote) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) {
      s += (i ? ", " : "") + (quote ? "\"" + v[i] + "\"" : v[i]);
    }
    return s + "]";
  };
  std::string y = "model:\n  type: expression\n  states: " + list(states, false) +
                  "\n  inputs: " + list(inputs, false) + "\n  f: " + list(f, true) + "\n  g:\n";
  for (const auto& row : g) y += "    - " + list(row, true) + "\n";
  y += "initial_state: {";
  for (int i = 0; i < n; ++i) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%s: %.17g", i ? ", " : "", states[i].c_str(),
                  x0[static_cast<std::size_t>(i)]);
    y += buf;
  }
  y += "}\ninput_bounds: {";
  for (int j = 0; j < m; ++j) y += (j ? ", " : "") + inputs[j] + ": [-2, 2]";
  y += "}\nbarriers:\n  - {type: expression, h: \"" + h + "\"}\n";
  y += "filter: {type: hocbf, allow_unsafe_start: true, class_k: {type: linear, penalty: " +
       penalty_list(kPenalty, r) + "}}\n";
  return {y, r};
}

}  // namespace

TEST(ExpressionConformance, ChainOfRandomSmoothSystemsMatchesNestedFiniteDifferences) {
  SmoothGenerator gen(20261224);
  int checked = 0;
  // Every capacity (3, 5 and 9 states are padded to 4, 8 and 12), 1 to 4
  // inputs, relative degrees 1 to 3.
  const struct {
    int n, m, r;
  } shapes[] = {{3, 1, 1}, {3, 2, 2}, {4, 1, 3}, {4, 2, 2}, {5, 3, 2},
                {5, 1, 3}, {7, 4, 1}, {9, 2, 3}, {12, 1, 2}};
  for (const auto& shape : shapes) {
    for (int draw = 0; draw < 3; ++draw) {
      const RandomSystem rs = random_system(gen, shape.n, shape.m, shape.r);
      cfg::Scenario s;
      try {
        s = load_text(rs.yaml);
      } catch (const std::exception& e) {
        ADD_FAILURE() << e.what() << "\n" << rs.yaml;
        continue;
      }
      SCOPED_TRACE(rs.yaml);
      // Nested differences of depth 3 lose digits: a looser tolerance there.
      expect_chain_matches(s, rs.degree, "random", 0.5, rs.degree == 3 ? 2e-4 : 2e-5);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 27);
}

}  // namespace hocbf

namespace hocbf {

// ---------------------------------------------------------------------------
// The components of every larger capacity against the smallest.
TEST(ExpressionConformance, PaddedFilterAndMpcGiveTheSmallestCapacitysInputs) {
  const struct {
    std::string example;
    std::vector<std::string> sets;
    // The MPC's tolerance on the input, relative to the box. The quadrotor's
    // 6-state problem is flat along the thrust-against-pitch trade-off: the
    // two solves take different iterations (72 against 90 at step 1) and
    // stop at points 4e-4 of the box apart, both within the solver's
    // tolerance on the cost.
    double mpc_tol = 1e-5;
  } cases[] = {
      {"unicycle", {}},
      {"unicycle", {"filter.type=hocbf"}},
      {"dubins_car", {}},
      {"dubins_car", {"filter.type=ho-mr-cbf", "filter.epsilon=0.3"}},
      {"bicycle", {}},
      {"planar_quadrotor", {}, 2e-3},
      {"planar_quadrotor", {"filter.type=hocbf"}, 2e-3},
      {"moving_obstacle", {}},
  };
  double worst_filter = 0.0, worst_mpc = 0.0;
  for (const auto& c : cases) {
    const cfg::Scenario s = load_example(c.example, c.sets);
    const int n = s.system_model().state_dim(), m = s.system_model().input_dim();
    const int smallest = model::expression_state_capacity(n);
    const auto& entries = sys::expression_system_entries();
    std::vector<const sys::SystemEntry*> larger;
    int k = 0;
    for (int cap : model::kExpressionStateCapacities) {
      if (cap > smallest)
        larger.push_back(&entries[static_cast<std::size_t>(k * kMaxInputDim + m - 1)]);
      ++k;
    }
    ASSERT_FALSE(larger.empty());
    const std::string what = c.example + (c.sets.empty() ? "" : " " + c.sets[0]);
    auto safety = sys::make_safety_filter(s);
    auto mpc = sys::make_performance_controller(s);
    for (const auto* e : larger) {
      auto padded_filter = e->make_safety_filter(s);
      auto padded_mpc = e->make_controller(s);
      safety->reset();
      mpc->reset();
      std::mt19937 rng(9);
      std::uniform_real_distribution<double> frac(0.0, 1.0);
      // A short sequence of estimates, so the MPC's warm starts and the
      // filter's state (the moving obstacle's time) are exercised too.
      for (int step = 0; step < 6; ++step) {
        const double t = 0.05 * step;
        const StateVector x = near_state(s.initial_state, rng, 0.3);
        safety->set_time(t);
        padded_filter->set_time(t);
        const control::ControllerOutput out = mpc->compute(t, x);
        const control::ControllerOutput out_padded = padded_mpc->compute(t, x);
        const InputVector& u_mpc = out.u;
        const InputVector& u_mpc_padded = out_padded.u;
        InputVector u_perf(m);
        for (int j = 0; j < m; ++j) {
          u_perf(j) =
              s.input_bounds.lo(j) + frac(rng) * (s.input_bounds.hi(j) - s.input_bounds.lo(j));
        }
        const filter::FilterResult a = safety->filter(x, u_perf);
        const filter::FilterResult b = padded_filter->filter(x, u_perf);
        EXPECT_EQ(a.status, b.status) << what;
        for (int j = 0; j < m; ++j) {
          const double scale = 1.0 + s.input_bounds.hi(j) - s.input_bounds.lo(j);
          worst_filter = std::max(worst_filter, std::abs(a.u(j) - b.u(j)) / scale);
          worst_mpc = std::max(worst_mpc, std::abs(u_mpc(j) - u_mpc_padded(j)) / scale);
          // The filter solves a QP of the same numbers up to the summation
          // order: its answer moves by rounding only.
          EXPECT_NEAR(a.u(j), b.u(j), 1e-9 * scale) << what << " filter, step " << step;
          // The MPC iterates to its tolerance from the same start; rounding
          // differences in its gradients move the answer within it.
          EXPECT_NEAR(u_mpc(j), u_mpc_padded(j), c.mpc_tol * scale)
              << what << " mpc, step " << step << ", iterations " << out.iterations << " and "
              << out_padded.iterations;
        }
      }
    }
  }
  std::printf("padded against smallest capacity: filter %.2g, mpc %.2g (relative to the box)\n",
              worst_filter, worst_mpc);
}

}  // namespace hocbf
