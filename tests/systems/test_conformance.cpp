// The conformance suite every registered system, barrier kind, sensing
// model, controller and filter must pass (the pattern of Crocoddyl's
// unittest factories): one list of cases, the same checks for each.
//   systems:  the runtime interface equals the typed struct; CVODE with a held
//             input agrees with a fine RK4 of the same field; the MPC's step
//             Jacobians (automatic differentiation) agree with finite differences
//   barriers: every kind on every system it applies to: the chain's F and G
//             against nested central finite differences of h along f and g,
//             and the relative degree found equals the one declared below
//   sensing:  every error model is reproducible, restarts on reset() and keeps
//             its error within its magnitude, on the system's error components
//   control:  every controller and filter the system supports keeps inputs in
//             the box, and a NaN estimate gives a finite input in the box with
//             a fallback / failed status
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "hocbf/config/scenario_reader.hpp"
#include "hocbf/config/yaml_document.hpp"
#include "hocbf/sim/cvode_integrator.hpp"
#include "hocbf/sim/scenario_loading.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace {

using hocbf::InputVector;
using hocbf::StateVector;
namespace cfg = hocbf::config;
namespace sys = hocbf::systems;

// A scenario of each system, with a start its barriers below accept.
struct SystemCase {
  std::string type;
  std::string base;  // YAML: model, initial_state, input bounds
  // One barrier a line, as a YAML map, with the relative degree it must have.
  std::vector<std::pair<std::string, int>> barriers;
  std::string error_components;  // for the robust filter and the sensing models
};

std::vector<SystemCase> cases() {
  return {
      {"unicycle",
       "model: {type: unicycle}\ninitial_state: {x: 0, y: 10, v: 2, theta: 0.1}\n",
       {{"{type: circle, center: [10, 12], radius: 2}", 2},
        {"{type: ellipse, center: [10, 14], semi_axes: [3, 1.5], angle: 0.4}", 2},
        {"{type: half_plane, normal: [0, 1], offset: 2}", 2},
        {"{type: state_bound, state: v, max: 6}", 1},
        {"{type: state_bound, state: theta, min: -1.2}", 1},
        {"{type: expression, h: \"(x - 10)^2/9 + sin(y/3) + (y - 14)^2/2.25 - 1\"}", 2},
        // (a time-varying h is checked against differences in t and x in
        // tests/barrier/test_expression_barrier.cpp; these checks hold t)
        {"{type: expression, h: \"vmax - v - 0.1*tanh(x)\", parameters: {vmax: 6}}", 1}},
       "[x, y]"},
      {"double_integrator",
       "model: {type: double_integrator}\ninitial_state: {x: 0, y: 10, vx: 2, vy: 0.3}\n",
       {{"{type: circle, center: [10, 12], radius: 2}", 2},
        {"{type: ellipse, center: [10, 14], semi_axes: [3, 1.5], angle: -0.3}", 2},
        {"{type: half_plane, normal: [1, -1], offset: -25}", 2},
        {"{type: state_bound, state: vx, max: 5}", 1},
        {"{type: expression, h: \"hypot(x - 10, y - 12) - 2\"}", 2}},
       "[x, y]"},
      {"dubins_car",
       "model: {type: dubins_car, speed: 1.2}\ninitial_state: {x: 0, y: 5, theta: 0.2}\n",
       {{"{type: circle, center: [5, 4], radius: 2}", 2},
        {"{type: half_plane, normal: [0, -1], offset: -9}", 2},
        {"{type: state_bound, state: theta, max: 2}", 1},
        {"{type: expression, h: \"(x - 5)^2 + (y - 4)^2 - 4\"}", 2}},
       "[x, y]"},
      {"acc",
       "model: {type: acc}\ninitial_state: {p: 0, v: 20, z: 100}\n",
       {{"{type: acc_headway, time_headway: 1.8, cd: 0.3}", 1},
        {"{type: state_bound, state: v, max: 30}", 1},
        {"{type: state_bound, state: z, min: 5}", 2},
        {"{type: expression, h: \"z - 1.8*v - 5\"}", 1}},
       "[z]"},
  };
}

cfg::Scenario load(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  cfg::YamlDocument doc = cfg::YamlDocument::from_string(yaml, "case.yaml");
  cfg::Diagnostics d;
  for (const auto& s : sets) doc.apply_override(s, d);
  return hocbf::sim::validate_document(doc, d).scenario;
}

std::string with_barriers(const SystemCase& c, const std::vector<std::string>& barriers,
                          const std::string& extra = "") {
  std::string y = c.base + "barriers:\n";
  for (const auto& b : barriers) y += "  - " + b + "\n";
  if (c.type != "unicycle") y += "";
  return y + extra;
}

// A state near the case's start, deterministic.
StateVector near(const StateVector& x0, std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  StateVector x = x0;
  for (int i = 0; i < x.size(); ++i) x(i) += u(rng);
  return x;
}

StateVector field(const hocbf::model::System& s, const StateVector& x, const InputVector& u) {
  return s.dynamics(x, u);
}

}  // namespace

TEST(Conformance, EverySystemIsCovered) {
  std::vector<std::string> covered;
  for (const auto& c : cases()) covered.push_back(c.type);
  for (const auto& e : sys::system_entries()) {
    EXPECT_NE(std::find(covered.begin(), covered.end(), e.type), covered.end())
        << "system " << e.type << " has no conformance case";
  }
}

TEST(Conformance, EveryBarrierKindIsCovered) {
  for (const auto& k : hocbf::barrier::barrier_kinds()) {
    bool found = false;
    for (const auto& c : cases())
      for (const auto& b : c.barriers)
        found = found || b.first.find("type: " + k.type) != std::string::npos;
    EXPECT_TRUE(found) << "barrier kind " << k.type << " has no conformance case";
  }
}

// f and g of every system against finite differences: x' = f + g u (one
// evaluation against the other), g = d x'/du, and the dual-number derivative
// along a direction (the MPC's adjoint and the integrator use it) against a
// central difference of x'.
TEST(Conformance, DynamicsMatchFiniteDifferencesOnEverySystem) {
  for (const auto& c : cases()) {
    const cfg::Scenario s = load(c.base + "obstacles: []\n");
    const hocbf::model::System& system = s.system_model();
    const int n = system.state_dim(), m = system.input_dim();
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> frac(0.0, 1.0), unit(-1.0, 1.0);
    for (int trial = 0; trial < 25; ++trial) {
      const StateVector x = near(s.initial_state, rng, 2.0);
      InputVector u(m);
      for (int j = 0; j < m; ++j) {
        u(j) = s.input_bounds.lo(j) + frac(rng) * (s.input_bounds.hi(j) - s.input_bounds.lo(j));
      }
      const StateVector xdot = field(system, x, u);
      StateVector f(n);
      system.drift(x.data(), f.data());
      std::vector<double> g(static_cast<size_t>(n * m));
      system.input_matrix(x.data(), g.data());
      for (int i = 0; i < n; ++i) {
        double fgu = f(i);
        for (int j = 0; j < m; ++j) fgu += g[static_cast<size_t>(j * n + i)] * u(j);
        EXPECT_NEAR(xdot(i), fgu, 1e-12 * (1.0 + std::abs(xdot(i)))) << c.type << " f + g u";
      }
      // The field is affine in u: a central difference in u_j is g's column j
      // up to rounding (step scaled to the input's range).
      for (int j = 0; j < m; ++j) {
        const double d = 1e-3 * (s.input_bounds.hi(j) - s.input_bounds.lo(j));
        InputVector up = u, dn = u;
        up(j) += d;
        dn(j) -= d;
        const StateVector col = (field(system, x, up) - field(system, x, dn)) / (2.0 * d);
        for (int i = 0; i < n; ++i) {
          const double gij = g[static_cast<size_t>(j * n + i)];
          EXPECT_NEAR(col(i), gij, 1e-7 * (1.0 + std::abs(gij))) << c.type << " g col " << j;
        }
      }
      StateVector v(n);
      for (int i = 0; i < n; ++i) v(i) = unit(rng);
      StateVector jvp(n);
      system.dynamics_jvp(x.data(), u.data(), v.data(), jvp.data());
      const double d = 1e-6;
      const StateVector fd =
          (field(system, StateVector(x + d * v), u) - field(system, StateVector(x - d * v), u)) /
          (2.0 * d);
      for (int i = 0; i < n; ++i) {
        EXPECT_NEAR(jvp(i), fd(i), 1e-6 * (1.0 + std::abs(fd(i)))) << c.type << " jvp " << i;
      }
    }
  }
}

TEST(Conformance, CvodeAgreesWithFineRk4OnEverySystem) {
  for (const auto& c : cases()) {
    const cfg::Scenario s = load(c.base + "obstacles: []\n");
    const hocbf::model::System& system = s.system_model();
    std::mt19937 rng(3);
    InputVector u(system.input_dim());
    std::uniform_real_distribution<double> frac(0.1, 0.9);
    for (int j = 0; j < u.size(); ++j) {
      u(j) = s.input_bounds.lo(j) + frac(rng) * (s.input_bounds.hi(j) - s.input_bounds.lo(j));
    }
    hocbf::sim::SimulationSettings settings;
    settings.rel_tol = 1e-11;
    settings.abs_tol = 1e-12;
    settings.max_internal_steps = 100000;
    hocbf::sim::CvodeIntegrator cvode(settings, system, {});
    const StateVector x_cvode = cvode.advance(0.0, 2.0, s.initial_state, u).x_end;
    StateVector x = s.initial_state;
    const int steps = 4000;
    const double h = 2.0 / steps;
    for (int k = 0; k < steps; ++k) {
      const StateVector k1 = field(system, x, u);
      const StateVector k2 = field(system, x + 0.5 * h * k1, u);
      const StateVector k3 = field(system, x + 0.5 * h * k2, u);
      const StateVector k4 = field(system, x + h * k3, u);
      x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    for (int i = 0; i < x.size(); ++i) {
      EXPECT_NEAR(x_cvode(i), x(i), 1e-7 * (1.0 + std::abs(x(i))))
          << c.type << " state " << system.states()[static_cast<size_t>(i)].name;
    }
  }
}

TEST(Conformance, ChainMatchesNestedFiniteDifferencesAndRelativeDegree) {
  const double p1 = 1.3, p2 = 0.8;
  for (const auto& c : cases()) {
    for (const auto& [barrier, declared] : c.barriers) {
      const cfg::Scenario s =
          load(with_barriers(c, {barrier}, (c.type == "unicycle" ? "obstacles: []\n" : "")),
               {"filter.type=hocbf",
                "filter.class_k.penalty=[" + std::to_string(p1) +
                    (declared == 2 ? ", " + std::to_string(p2) : "") + "]",
                "filter.allow_unsafe_start=true"});
      const std::string what = c.type + " " + barrier;
      ASSERT_EQ(sys::barrier_relative_degree(s, 0).degree, declared) << what;
      const auto problem = sys::make_filter_problem(s);
      const hocbf::model::System& system = s.system_model();
      const int n = system.state_dim(), m = system.input_dim();
      auto h = [&](const StateVector& x) { return problem->barrier_value(0, x); };
      auto g_col = [&](const StateVector& x, int j) {
        std::vector<double> g(static_cast<size_t>(n * m));
        system.input_matrix(x.data(), g.data());
        StateVector col(n);
        for (int i = 0; i < n; ++i) col(i) = g[static_cast<size_t>(j * n + i)];
        return col;
      };
      auto f = [&](const StateVector& x) {
        StateVector out(n);
        system.drift(x.data(), out.data());
        return out;
      };
      // Central difference of fn along dir at x.
      auto along = [](const auto& fn, const StateVector& x, const StateVector& dir, double d) {
        return (fn(StateVector(x + d * dir)) - fn(StateVector(x - d * dir))) / (2.0 * d);
      };
      auto psi1 = [&](const StateVector& x) { return along(h, x, f(x), 1e-5) + p1 * h(x); };
      std::mt19937 rng(11);
      for (int trial = 0; trial < 40; ++trial) {
        const StateVector x = near(s.initial_state, rng, 2.0);
        const auto cond = problem->condition(0, x);
        double F = 0.0;
        InputVector G(m);
        if (declared == 1) {
          F = along(h, x, f(x), 1e-5) + p1 * h(x);
          for (int j = 0; j < m; ++j) G(j) = along(h, x, g_col(x, j), 1e-5);
        } else {
          F = along(psi1, x, f(x), 1e-4) + p2 * psi1(x);
          for (int j = 0; j < m; ++j) G(j) = along(psi1, x, g_col(x, j), 1e-4);
        }
        const double tol = 2e-5 * (1.0 + std::abs(F));
        EXPECT_NEAR(cond.F, F, tol) << what << " trial " << trial;
        // The norm summed by hand: gcc 12 reports a false -Warray-bounds in
        // Eigen's vectorised norm of a vector with a fixed maximum size.
        double g_norm_sq = 0.0;
        for (int j = 0; j < m; ++j) g_norm_sq += G(j) * G(j);
        const double g_tol = 2e-5 * (1.0 + std::sqrt(g_norm_sq));
        for (int j = 0; j < m; ++j) {
          EXPECT_NEAR(cond.G(j), G(j), g_tol) << what << " G_" << j;
        }
        const auto terms = problem->terms(0, x, 0.0);
        EXPECT_NEAR(terms.psi[0], h(x), 1e-9 * (1.0 + std::abs(h(x)))) << what;
        if (declared == 2) {
          EXPECT_NEAR(terms.psi[1], psi1(x), 1e-5 * (1.0 + std::abs(psi1(x))));
        }
      }
    }
  }
}

// Issue 11: the condition F, G is computed in one pass of a multi-tangent
// dual number (math/multi_dual.hpp) instead of one Dual<double> per
// direction; terms() still seeds one Dual per direction. The two must be the
// same doubles (the SLSQP filter's answers, and so the goldens, rest on it),
// on every system and barrier kind, linear and power class-K.
TEST(Conformance, ConditionInOnePassIsBitForBitOneDualPerDirection) {
  int compared = 0, expected = 0;
  for (const auto& c : cases()) {
    // Two class-K forms, 200 states, every barrier of every case: the count
    // follows the cases, so a new system or barrier needs no edit here.
    expected += 2 * 200 * static_cast<int>(c.barriers.size());
    for (const auto& [barrier, declared] : c.barriers) {
      const std::string penalty = declared == 2 ? "[1.3, 0.8]" : "1.3";
      for (const std::string& class_k :
           {"{type: linear, penalty: " + penalty + "}",
            "{type: power, penalty: " + penalty + ", exponent: 1.7}"}) {
        const cfg::Scenario s = load(
            with_barriers(c, {barrier}, (c.type == "unicycle" ? "obstacles: []\n" : "")),
            {"filter.type=hocbf", "filter.class_k=" + class_k, "filter.allow_unsafe_start=true"});
        const std::string what = c.type + " " + barrier + " " + class_k;
        const auto problem = sys::make_filter_problem(s);
        std::mt19937 rng(5);
        for (int trial = 0; trial < 200; ++trial) {
          const StateVector x = near(s.initial_state, rng, 3.0);
          const auto cond = problem->condition(0, x);
          const auto terms = problem->terms(0, x, 0.0);
          ASSERT_EQ(std::memcmp(&cond.F, &terms.F, sizeof(double)), 0)
              << what << ": F " << cond.F << " vs " << terms.F;
          for (int j = 0; j < cond.G.size(); ++j) {
            ASSERT_EQ(std::memcmp(&cond.G(j), &terms.lg_lf_m1_h(j), sizeof(double)), 0)
                << what << ": G_" << j << " " << cond.G(j) << " vs " << terms.lg_lf_m1_h(j);
          }
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(expected, 0);
  EXPECT_EQ(compared, expected);
}

TEST(Conformance, SensingModelsAreReproducibleAndBounded) {
  for (const auto& c : cases()) {
    const std::string barrier = c.barriers.front().first;
    for (const char* type : {"random_bias", "uniform_ball", "worst_case"}) {
      const double magnitude = 0.7;
      const cfg::Scenario s =
          load(with_barriers(c, {barrier}, (c.type == "unicycle" ? "obstacles: []\n" : "")),
               {"sensing.seed=5", std::string("sensing.error={type: ") + type +
                                      ", magnitude: 0.7, components: " + c.error_components + "}"});
      auto a = sys::make_sensing_model(s);
      auto b = sys::make_sensing_model(s);
      std::mt19937 rng(2);
      std::vector<StateVector> first;
      for (int k = 0; k < 50; ++k) {
        const StateVector x = near(s.initial_state, rng, 3.0);
        const StateVector za = a->measure(x);
        EXPECT_EQ(za, b->measure(x)) << c.type << " " << type;
        const StateVector e = za - x;
        double norm_sq = 0.0;
        for (int i = 0; i < e.size(); ++i) {
          const bool touched = std::find(s.sensing.components.begin(), s.sensing.components.end(),
                                         i) != s.sensing.components.end();
          if (!touched) {
            EXPECT_EQ(e(i), 0.0) << c.type << " " << type << " component " << i;
          }
          norm_sq += e(i) * e(i);
        }
        const double norm = std::sqrt(norm_sq);
        EXPECT_LE(norm, magnitude * (1.0 + 1e-12)) << c.type << " " << type;
        if (std::string(type) != "uniform_ball") {
          EXPECT_NEAR(norm, magnitude, 1e-12);
        }
        first.push_back(za);
      }
      a->reset();
      std::mt19937 rng2(2);
      for (int k = 0; k < 50; ++k) {
        EXPECT_EQ(a->measure(near(s.initial_state, rng2, 3.0)), first[static_cast<size_t>(k)])
            << c.type << " " << type << " after reset";
      }
    }
  }
}

TEST(Conformance, ControllersAndFiltersKeepInputsInTheBoxAndReportNaN) {
  for (const auto& c : cases()) {
    const sys::SystemEntry* e = sys::find_system(c.type);
    ASSERT_NE(e, nullptr);
    std::vector<std::string> controllers{"mpc"};
    if (e->has_go_to_goal) controllers.push_back("go_to_goal");
    std::vector<double> defaults;
    for (const auto& p : e->parameters) defaults.push_back(p.default_value);
    if (e->make_model(defaults)->has_speed()) controllers.push_back("clf_qp");
    const int m = static_cast<int>(e->inputs.size());
    // the first barrier decides which filter types apply
    const int degree = c.barriers.front().second;
    const std::vector<std::string> filters =
        degree == 1 ? std::vector<std::string>{"none", "cbf", "mr-cbf"}
                    : std::vector<std::string>{"none", "hocbf", "ho-mr-cbf"};
    for (const auto& controller : controllers) {
      for (const auto& filter : filters) {
        const cfg::Scenario s =
            load(with_barriers(c, {c.barriers.front().first},
                               (c.type == "unicycle" ? "obstacles: []\n" : "")),
                 {"controller.type=" + controller, "filter.type=" + filter, "filter.epsilon=0.2",
                  "filter.lipschitz.mode=sampled", "filter.error_components=" + c.error_components,
                  "filter.allow_unsafe_start=true", "controller.max_iterations=60"});
        const std::string what = c.type + " " + controller + " " + filter;
        auto ctrl = sys::make_performance_controller(s);
        auto safety = sys::make_safety_filter(s);
        std::mt19937 rng(4);
        for (int k = 0; k < 8; ++k) {
          const StateVector x = near(s.initial_state, rng, 1.0);
          const auto out = ctrl->compute(0.05 * k, x);
          ASSERT_EQ(out.u.size(), m) << what;
          EXPECT_TRUE(s.input_bounds.contains(out.u)) << what << " controller";
          const auto& r = safety->filter(x, out.u);
          EXPECT_TRUE(r.u.allFinite()) << what;
          EXPECT_TRUE(s.input_bounds.contains(r.u)) << what << " filter";
        }
        StateVector bad = s.initial_state;
        bad(0) = std::numeric_limits<double>::quiet_NaN();
        ctrl->reset();
        const auto out = ctrl->compute(0.0, bad);
        EXPECT_TRUE(out.u.allFinite()) << what;
        EXPECT_TRUE(s.input_bounds.contains(out.u)) << what;
        if (controller != "clf_qp" || true) {
          // a NaN estimate cannot give a fresh solution
          EXPECT_EQ(out.status, hocbf::control::ControllerStatus::kFallback) << what;
        }
        safety->reset();
        const auto& r = safety->filter(bad, s.input_bounds.clip(InputVector::Zero(m)));
        EXPECT_TRUE(s.input_bounds.contains(r.u)) << what;
        if (filter != "none") {
          EXPECT_EQ(r.status, hocbf::filter::FilterStatus::kFailed) << what;
        }
      }
    }
  }
}
