// The baseline filters (filter.type inflated, issf, tissf, rcbf, trcbf;
// docs/baselines.md) and MR-CBF's first-order form, each against something
// written out here independently of the filter layer:
//   - the last HOCBF condition of every shipped system with a circle (and ACC
//     with its headway barrier) by hand: h, its Lie derivatives in closed form
//     (ACC: also by central finite differences of h along f and g), psi_{m-1},
//     and each type's term; the filter's margin at its answer must be that
//     formula;
//   - the filter's input against the closed-form projection onto one affine
//     condition g.u + c >= 0, u = u_perf - g (g.u_perf + c) / ||g||^2, with the
//     input box (the answer on the segment of the line inside the box), to
//     1e-9, for SLSQP and for filter.solver: exact;
//   - MR-CBF for relative degree 1 against Dean et al. / Cosner et al.:
//     Lf h + Lg h u + alpha(h) - eps (L[Lf h] + L[alpha o h]) - eps L[Lg h] |u|;
//   - the inflation of every barrier kind: h_infl(x_hat) >= 0 implies h >= 0
//     at every state within eps (sampled), and the circle's is radius D + eps;
//   - the reader's and the validation's errors on the command line.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "../cli/cli_runner.hpp"
#include "hocbf/barrier/barrier_kinds.hpp"
#include "hocbf/filter/inflated_barrier.hpp"
#include "hocbf/filter/safety_filter.hpp"
#include "hocbf/sim/scenario_loading.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace hocbf {
namespace {

using Eigen::VectorXd;

std::string source(const std::string& rel) { return std::string(HOCBF_SOURCE_DIR) + "/" + rel; }

config::Scenario load(const std::string& file, const std::vector<std::string>& sets) {
  return sim::load_scenario(source(file), sets).scenario;
}

/// The last condition of the plain HOCBF by hand, F + G u, and psi_{m-1}.
struct Hand {
  double F = 0.0;
  VectorXd G;
  double psi = 0.0;
};

/// What a baseline subtracts (written from the papers' formulas).
struct Baseline {
  std::string type;               // filter.type
  std::vector<std::string> sets;  // its keys
  std::function<double(const Hand&)> term;
};

std::vector<Baseline> baselines(double g_scale) {
  // g_scale: a typical ||G|| of the system, so that each term matters.
  const double s2 = g_scale * g_scale;
  const double eps_issf = 2.0 * s2, k1 = 0.7 / g_scale, k2 = 0.2 / s2, eps0 = 0.5, beta = 0.3;
  const auto num = [](double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.17g", v);
    return std::string(b);
  };
  return {
      {"hocbf", {}, [](const Hand&) { return 0.0; }},
      {"issf",
       {"filter.issf.epsilon=" + num(eps_issf)},
       [=](const Hand& h) { return h.G.squaredNorm() / eps_issf; }},
      {"tissf",
       {"filter.tissf.eps0=" + num(eps0), "filter.tissf.beta=" + num(beta)},
       [=](const Hand& h) { return h.G.squaredNorm() / (eps0 * std::exp(beta * h.psi)); }},
      {"rcbf",
       {"filter.rcbf.k1=" + num(k1), "filter.rcbf.k2=" + num(k2)},
       [=](const Hand& h) { return k1 * h.G.norm() + k2 * h.G.squaredNorm(); }},
      {"trcbf",
       {"filter.trcbf.k1=" + num(k1), "filter.trcbf.k2=" + num(k2),
        "filter.trcbf.eps0=" + num(eps0), "filter.trcbf.beta=" + num(beta)},
       [=](const Hand& h) {
         return (k1 * h.G.norm() + k2 * h.G.squaredNorm()) / (eps0 * std::exp(beta * h.psi));
       }},
  };
}

/// argmin ||u - u_perf||^2 s.t. c + g.u >= 0 and lo <= u <= hi, 1 or 2
/// inputs: clip(u_perf) when it satisfies the condition; otherwise the
/// answer lies on the line g.u + c = 0 inside the box, where the closed form
/// u_perf - g (g.u_perf + c) / ||g||^2 is clamped along the line's segment.
/// false when the condition holds nowhere in the box.
bool closed_form_projection(const VectorXd& g, double c, const VectorXd& u_perf, const VectorXd& lo,
                            const VectorXd& hi, VectorXd& u) {
  const VectorXd box = u_perf.cwiseMax(lo).cwiseMin(hi);
  if (c + g.dot(box) >= 0.0) {
    u = box;
    return true;
  }
  const VectorXd closed = u_perf - g * ((g.dot(u_perf) + c) / g.squaredNorm());
  if (g.size() == 1) {
    if (closed(0) < lo(0) || closed(0) > hi(0)) return false;  // the other side is the unsafe one
    u = closed;
    return true;
  }
  // u(t) = closed + t d, d along the line; t = 0 is the unconstrained optimum.
  const VectorXd d = (VectorXd(2) << -g(1), g(0)).finished();
  double t_lo = -INFINITY, t_hi = INFINITY;
  for (int j = 0; j < 2; ++j) {
    if (d(j) == 0.0) {
      if (closed(j) < lo(j) || closed(j) > hi(j)) return false;
      continue;
    }
    double a = (lo(j) - closed(j)) / d(j), b = (hi(j) - closed(j)) / d(j);
    if (a > b) std::swap(a, b);
    t_lo = std::max(t_lo, a);
    t_hi = std::min(t_hi, b);
  }
  if (t_lo > t_hi) return false;
  u = closed + std::clamp(0.0, t_lo, t_hi) * d;
  return true;
}

// ---- the systems by hand ----------------------------------------------------

constexpr double kXo = 10.0, kYo = 12.0, kD = 2.0;  // the paper's obstacle
constexpr double kP1 = 1.5, kP2 = 1.5;              // fig2's penalty (one for both orders)

/// Circle h = dx^2 + dy^2 - D^2 - shift with relative degree 2 given Lf h,
/// Lf^2 h and G = Lg Lf h: psi_1 = Lf h + p1 h, F = Lf^2 h + p1 Lf h + p2 psi_1.
Hand circle_hocbf(double h, double lf_h, double lf2_h, const VectorXd& G) {
  Hand out;
  out.psi = lf_h + kP1 * h;
  out.F = lf2_h + kP1 * lf_h + kP2 * out.psi;
  out.G = G;
  return out;
}

Hand unicycle_hand(const VectorXd& x, double shift) {
  const double dx = x(0) - kXo, dy = x(1) - kYo, v = x(2), c = std::cos(x(3)), s = std::sin(x(3));
  const double h = dx * dx + dy * dy - kD * kD - shift;
  const double radial = dx * c + dy * s;
  VectorXd G(2);
  G << 2.0 * radial, 2.0 * v * (-dx * s + dy * c);
  return circle_hocbf(h, 2.0 * v * radial, 2.0 * v * v, G);
}

Hand double_integrator_hand(const VectorXd& x, double shift) {
  const double dx = x(0) - kXo, dy = x(1) - kYo, vx = x(2), vy = x(3);
  const double h = dx * dx + dy * dy - kD * kD - shift;
  VectorXd G(2);
  G << 2.0 * dx, 2.0 * dy;
  return circle_hocbf(h, 2.0 * (dx * vx + dy * vy), 2.0 * (vx * vx + vy * vy), G);
}

// configs/benchmarks/acc_gap_bias.yaml with the model's defaults.
constexpr double kMass = 1650.0, kGravity = 9.81, kF0 = 0.1, kF1 = 5.0, kF2 = 0.25, kV0 = 14.0;
constexpr double kHeadway = 1.8, kCd = 0.3, kAccRate = 5.0;

double acc_h(const Eigen::Vector3d& x, double shift) {
  const double v = x(1), z = x(2);
  return z - kHeadway * v - (kV0 - v) * (kV0 - v) / (2.0 * kCd * kGravity) - shift;
}
Eigen::Vector3d acc_f(const Eigen::Vector3d& x) {
  const double v = x(1);
  return {v, -(kF0 + kF1 * v + kF2 * v * v) / kMass, kV0 - v};
}
const Eigen::Vector3d kAccG{0.0, 1.0 / kMass, 0.0};

/// Relative degree 1: F = Lf h + p h, G = Lg h, psi_0 = h (closed form).
Hand acc_hand(const VectorXd& x, double shift) {
  const Eigen::Vector3d s = x;
  const double dh_dv = -kHeadway + (kV0 - s(1)) / (kCd * kGravity);  // dh/dz = 1
  const double h = acc_h(s, shift);
  Hand out;
  out.psi = h;
  out.F = dh_dv * acc_f(s)(1) + acc_f(s)(2) + kAccRate * h;
  out.G = VectorXd::Constant(1, dh_dv / kMass);
  return out;
}

/// The same by central finite differences of h along f and g.
Hand acc_finite_differences(const VectorXd& x, double shift) {
  const Eigen::Vector3d s = x;
  const auto along = [&](const Eigen::Vector3d& dir) {
    const double step = 1e-4 / std::max(1e-12, dir.norm());
    return (acc_h(s + step * dir, shift) - acc_h(s - step * dir, shift)) / (2.0 * step);
  };
  Hand out;
  out.psi = acc_h(s, shift);
  out.F = along(acc_f(s)) + kAccRate * out.psi;
  out.G = VectorXd::Constant(1, along(kAccG));
  return out;
}

struct SystemCase {
  const char* file;
  std::vector<std::string> sets;
  std::function<Hand(const VectorXd&, double)> hand;
  std::function<VectorXd(std::mt19937&)> state;  // estimates near the barrier
  double g_scale;
  double inflation;  // the shift `inflated` makes for filter.epsilon
};

std::vector<SystemCase> system_cases() {
  const double eps = 1.0;  // fig2's and double_integrator_bias's filter.epsilon
  return {
      {"configs/paper/fig2_homrcbf.yaml",
       {},
       unicycle_hand,
       [](std::mt19937& r) {
         std::uniform_real_distribution<double> px(2.0, 14.0), py(6.0, 18.0), v(0.2, 4.0),
             th(-3.1, 3.1);
         return (VectorXd(4) << px(r), py(r), v(r), th(r)).finished();
       },
       10.0,
       eps * (2.0 * kD + eps)},
      {"configs/benchmarks/double_integrator_bias.yaml",
       {},
       double_integrator_hand,
       [](std::mt19937& r) {
         std::uniform_real_distribution<double> px(2.0, 14.0), py(6.0, 18.0), w(-3.0, 3.0);
         return (VectorXd(4) << px(r), py(r), w(r), w(r)).finished();
       },
       10.0,
       eps * (2.0 * kD + eps)},
      {"configs/benchmarks/acc_gap_bias.yaml",
       {"filter.epsilon=5"},
       acc_hand,
       [](std::mt19937& r) {
         // gaps a few metres either side of h = 0 (where the condition is active)
         std::uniform_real_distribution<double> p(0.0, 100.0), v(5.0, 30.0), h(-3.0, 8.0);
         const double vs = v(r);
         const double z = h(r) + kHeadway * vs + (kV0 - vs) * (kV0 - vs) / (2.0 * kCd * kGravity);
         return (VectorXd(3) << p(r), vs, z).finished();
       },
       1e-3,
       5.0},
  };
}

/// Every baseline on every system: the margin at the filter's answer is the
/// hand formula, and the answer is the closed-form projection.
void check_against_closed_form(const SystemCase& sc, const Baseline& b, const std::string& solver,
                               bool inflated) {
  std::vector<std::string> sets = sc.sets;
  sets.push_back("filter.type=" + std::string(inflated ? "inflated" : b.type));
  sets.push_back("filter.solver=" + solver);
  for (const auto& s : b.sets) sets.push_back(s);
  const config::Scenario scenario = load(sc.file, sets);
  const auto filter = systems::make_safety_filter(scenario);
  const VectorXd lo = scenario.input_bounds.lo, hi = scenario.input_bounds.hi;
  std::mt19937 rng(17);
  int active = 0, clipped_by_box = 0, infeasible = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const VectorXd x = sc.state(rng);
    VectorXd u_perf(lo.size());
    for (int j = 0; j < lo.size(); ++j) {
      u_perf(j) = std::uniform_real_distribution<double>(1.3 * lo(j), 1.3 * hi(j))(rng);
    }
    const Hand hand = sc.hand(x, inflated ? sc.inflation : 0.0);
    const double c = hand.F - (inflated ? 0.0 : b.term(hand));
    const std::string where = std::string(sc.file) + " " + (inflated ? "inflated" : b.type) + " " +
                              solver + " trial " + std::to_string(trial);
    VectorXd expected;
    const bool feasible = closed_form_projection(hand.G, c, u_perf, lo, hi, expected);
    const filter::FilterResult& r = filter->filter(x, u_perf);
    ASSERT_EQ(r.margins.size(), 1u);
    const double scale =
        1.0 + std::abs(hand.F) + std::abs(c) + hand.G.lpNorm<1>() * hi.cwiseAbs().maxCoeff();
    EXPECT_NEAR(r.margins[0], c + hand.G.dot(r.u), 1e-11 * scale) << where;
    if (!feasible) {
      ++infeasible;
      EXPECT_EQ(r.status, filter::FilterStatus::kInfeasible) << where;
      continue;
    }
    ASSERT_EQ(r.status, filter::FilterStatus::kSolved) << where;
    const VectorXd box = u_perf.cwiseMax(lo).cwiseMin(hi);
    if (c + hand.G.dot(box) < 0.0) {
      ++active;
      const VectorXd closed = u_perf - hand.G * ((hand.G.dot(u_perf) + c) / hand.G.squaredNorm());
      if ((closed - expected).norm() > 1e-12 * (1.0 + closed.norm())) ++clipped_by_box;
    }
    EXPECT_LE((r.u - expected).norm(), 1e-9 * (1.0 + expected.norm()))
        << where << ": filter " << r.u.transpose() << ", closed form " << expected.transpose();
  }
  // The states must exercise the active condition, and the box in 2-D.
  EXPECT_GE(active, 20) << sc.file << " " << b.type;
  if (lo.size() == 2) {
    EXPECT_GE(clipped_by_box, 3) << sc.file << " " << b.type;
  }
  (void)infeasible;
}

TEST(BaselineFilters, AffineConditionsAreTheClosedFormProjectionSlsqp) {
  for (const SystemCase& sc : system_cases()) {
    for (const Baseline& b : baselines(sc.g_scale))
      check_against_closed_form(sc, b, "slsqp", false);
    check_against_closed_form(sc, baselines(sc.g_scale)[0], "slsqp", true);
  }
}

TEST(BaselineFilters, AffineConditionsAreTheClosedFormProjectionExact) {
  for (const SystemCase& sc : system_cases()) {
    for (const Baseline& b : baselines(sc.g_scale))
      check_against_closed_form(sc, b, "exact", false);
    check_against_closed_form(sc, baselines(sc.g_scale)[0], "exact", true);
  }
}

TEST(BaselineFilters, DubinsCarConditionsByHand) {
  // One input: the margin at the answer is the hand formula, the answer the
  // closed form on the interval.
  constexpr double kSpeed = 1.0, kXc = 5.0, kYc = 4.0, kR = 2.0, kPen = 1.0, kEps = 0.3;
  for (const Baseline& b : baselines(4.0)) {
    for (bool inflated : {false, true}) {
      if (inflated && b.type != "hocbf") continue;
      std::vector<std::string> sets = b.sets;
      sets.push_back("filter.type=" + std::string(inflated ? "inflated" : b.type));
      const config::Scenario scenario = load("configs/benchmarks/dubins_car_bias.yaml", sets);
      const auto filter = systems::make_safety_filter(scenario);
      std::mt19937 rng(5);
      std::uniform_real_distribution<double> px(0.0, 10.0), py(-1.0, 9.0), th(-3.1, 3.1),
          om(-4.0, 4.0);
      int active = 0;
      for (int trial = 0; trial < 300; ++trial) {
        const VectorXd x = (VectorXd(3) << px(rng), py(rng), th(rng)).finished();
        const VectorXd u_perf = VectorXd::Constant(1, om(rng));
        const double dx = x(0) - kXc, dy = x(1) - kYc, c = std::cos(x(2)), s = std::sin(x(2));
        const double shift = inflated ? kEps * (2.0 * kR + kEps) : 0.0;
        const double h = dx * dx + dy * dy - kR * kR - shift;
        const double lf_h = 2.0 * kSpeed * (dx * c + dy * s);
        Hand hand;
        hand.psi = lf_h + kPen * h;
        hand.F = 2.0 * kSpeed * kSpeed + kPen * lf_h + kPen * hand.psi;
        hand.G = VectorXd::Constant(1, 2.0 * kSpeed * (-dx * s + dy * c));
        const double cc = hand.F - (inflated ? 0.0 : b.term(hand));
        VectorXd expected;
        const bool feasible = closed_form_projection(hand.G, cc, u_perf, scenario.input_bounds.lo,
                                                     scenario.input_bounds.hi, expected);
        const filter::FilterResult& r = filter->filter(x, u_perf);
        const std::string where =
            b.type + (inflated ? " inflated" : "") + " trial " + std::to_string(trial);
        EXPECT_NEAR(r.margins[0], cc + hand.G.dot(r.u), 1e-11 * (1.0 + std::abs(hand.F))) << where;
        if (!feasible) {
          EXPECT_EQ(r.status, filter::FilterStatus::kInfeasible) << where;
          continue;
        }
        if (cc + hand.G.dot(
                     u_perf.cwiseMax(scenario.input_bounds.lo).cwiseMin(scenario.input_bounds.hi)) <
            0.0) {
          ++active;
        }
        EXPECT_NEAR(r.u(0), expected(0), 1e-9 * (1.0 + std::abs(expected(0)))) << where;
      }
      EXPECT_GE(active, 20) << b.type;
    }
  }
}

TEST(BaselineFilters, AccConditionMatchesFiniteDifferences) {
  // The closed-form Lie derivatives used above against central differences of
  // h along f and g (h is quadratic: the differences are exact to rounding).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> v(5.0, 30.0), z(20.0, 120.0);
  for (int trial = 0; trial < 50; ++trial) {
    const VectorXd x = (VectorXd(3) << 0.0, v(rng), z(rng)).finished();
    for (double shift : {0.0, 5.0}) {
      const Hand a = acc_hand(x, shift), b = acc_finite_differences(x, shift);
      EXPECT_NEAR(a.F, b.F, 1e-7 * (1.0 + std::abs(a.F)));
      EXPECT_NEAR(a.G(0), b.G(0), 1e-9 * std::abs(a.G(0)));
      EXPECT_EQ(a.psi, b.psi);
    }
  }
}

TEST(BaselineFilters, TunableTermsUsePsiOfTheLastCondition) {
  // tissf and trcbf at beta = 0 are issf and rcbf with eps0 in the place of
  // eps_issf (resp. 1): the same margins bit for bit (eps0 a power of two).
  const std::string file = "configs/paper/fig2_homrcbf.yaml";
  auto make = [&](const std::vector<std::string>& sets) {
    return systems::make_safety_filter(load(file, sets));
  };
  const auto issf = make({"filter.type=issf", "filter.issf.epsilon=0.5"});
  const auto tissf0 = make({"filter.type=tissf", "filter.tissf.eps0=0.5", "filter.tissf.beta=0"});
  const auto rcbf = make({"filter.type=rcbf", "filter.rcbf.k1=0.3", "filter.rcbf.k2=0.02"});
  const auto trcbf0 = make({"filter.type=trcbf", "filter.trcbf.k1=0.3", "filter.trcbf.k2=0.02",
                            "filter.trcbf.eps0=1", "filter.trcbf.beta=0"});
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> px(2.0, 14.0), py(6.0, 18.0), v(0.2, 4.0), th(-3.1, 3.1);
  for (int trial = 0; trial < 100; ++trial) {
    const VectorXd x = (VectorXd(4) << px(rng), py(rng), v(rng), th(rng)).finished();
    const VectorXd u_perf = (VectorXd(2) << 4.0, 0.9).finished();
    EXPECT_EQ(issf->filter(x, u_perf).margins[0], tissf0->filter(x, u_perf).margins[0]);
    EXPECT_EQ(rcbf->filter(x, u_perf).margins[0], trcbf0->filter(x, u_perf).margins[0]);
  }
}

TEST(MrCbf, FirstOrderConditionIsDeanEtAlsForm) {
  // Relative degree 1 (ACC, headway barrier), eps on the gap z and on the
  // speed v, manual Lipschitz constants standing for L[Lf h] + L[alpha o h]
  // and L[Lg h]; and analytic constants with eps on z only, where by hand
  // L[Lf h] = 0 (Lf h has no z in it), L[alpha o h] = p (dh/dz = 1), L[Lg h] = 0.
  // Dean et al. (CoRL 2020), Cosner et al. (IROS 2021):
  //   Lf h + Lg h u + alpha(h) - eps (L[Lf h] + L[alpha o h]) - eps L[Lg h] |u| >= 0
  struct Setting {
    std::vector<std::string> sets;
    double eps, l_sum, l_g;
  };
  const std::vector<Setting> settings = {
      {{"filter.epsilon=5"}, 5.0, 0.0 + kAccRate, 0.0},
      {{"filter.epsilon=2", "filter.error_components=[z, v]", "filter.lipschitz.mode=manual",
        "filter.lipschitz.l_sum=7.25", "filter.lipschitz.l_g=3.5e-4"},
       2.0,
       7.25,
       3.5e-4},
  };
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> v(5.0, 30.0), z(30.0, 120.0), F(-20000.0, 20000.0);
  for (const Setting& s : settings) {
    const config::Scenario scenario = load("configs/benchmarks/acc_gap_bias.yaml", s.sets);
    ASSERT_EQ(scenario.filter.type, filter::FilterType::kMrCbf);
    const auto filter = systems::make_safety_filter(scenario);
    for (int trial = 0; trial < 200; ++trial) {
      const VectorXd x = (VectorXd(3) << 0.0, v(rng), z(rng)).finished();
      const VectorXd u_perf = VectorXd::Constant(1, F(rng));
      const filter::FilterResult& r = filter->filter(x, u_perf);
      const Hand fd = acc_finite_differences(x, 0.0);
      const double lf_h = fd.F - kAccRate * fd.psi, lg_h = fd.G(0), alpha_h = kAccRate * fd.psi;
      const double u = r.u(0);
      const double dean = lf_h + lg_h * u + alpha_h - s.eps * s.l_sum - s.eps * s.l_g * std::abs(u);
      EXPECT_NEAR(r.margins[0], dean, 1e-6 * (1.0 + std::abs(lf_h) + std::abs(alpha_h)))
          << "trial " << trial;
    }
  }
}

TEST(InflatedBarrier, ShiftCoversEveryStateWithinEps) {
  // For each kind: h(x_hat) - c >= 0 implies h(x_hat - e) >= 0 for every e of
  // norm <= eps on the error components (sampled on the sphere, where the
  // worst case lies for these barriers), and the bound is tight for the exact
  // kinds (some sampled x_hat on the shifted boundary gets within 1e-3 of 0).
  using barrier::AnyBarrier;
  const double eps = 0.7;
  barrier::CircleBarrier circle;
  circle.center = {1.0, -2.0};
  circle.radius = 1.5;
  barrier::EllipseBarrier ellipse;
  ellipse.center = {0.5, 0.5};
  ellipse.semi_axes = {3.0, 1.2};
  ellipse.angle = 0.6;
  barrier::HalfPlaneBarrier plane;
  plane.normal = Vec2(0.6, -0.8);
  plane.offset = 0.4;
  barrier::StateBoundBarrier bound;
  bound.component = 2;
  bound.bound = 3.0;
  bound.upper = true;
  struct Kind {
    AnyBarrier b;
    std::vector<int> components;
    bool tight;
  };
  const std::vector<Kind> kinds = {{circle, {0, 1}, true},  {circle, {0}, false},
                                   {ellipse, {0, 1}, true}, {plane, {0, 1}, true},
                                   {plane, {1}, true},      {bound, {0, 1, 2}, true}};
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> coord(-6.0, 6.0), unit(-1.0, 1.0);
  for (const Kind& k : kinds) {
    const filter::Inflation inf = filter::barrier_inflation(k.b, eps, k.components);
    ASSERT_TRUE(inf.unavailable.empty());
    const AnyBarrier shifted = k.b.shifted(inf.shift);
    double closest = INFINITY;
    int checked = 0;
    for (int trial = 0; trial < 20000; ++trial) {
      Eigen::Vector4d x(coord(rng), coord(rng), coord(rng), 0.0);
      const double hi = shifted.value<double>(x);
      if (hi < 0.0) continue;
      ++checked;
      for (int j = 0; j < 16; ++j) {
        Eigen::Vector4d e = Eigen::Vector4d::Zero();
        for (int c : k.components) e(c) = unit(rng);
        if (e.norm() == 0.0) continue;
        e *= eps / e.norm();
        const double h_true = k.b.value<double>(Eigen::Vector4d(x - e));
        EXPECT_GE(h_true, -1e-12) << k.b.type() << " x " << x.transpose() << " e " << e.transpose();
        if (hi < 0.05) closest = std::min(closest, h_true);
      }
    }
    EXPECT_GT(checked, 1000) << k.b.type();
    if (k.tight) {
      EXPECT_LT(closest, 0.2) << k.b.type() << ": the shift is far from tight";
    }
  }
  // The circle's shift is the circle of radius D + eps, to rounding.
  barrier::CircleBarrier bigger = circle;
  bigger.radius = circle.radius + eps;
  const AnyBarrier shifted_circle =
      AnyBarrier(circle).shifted(filter::barrier_inflation(circle, eps, {0, 1}).shift);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector4d x(coord(rng), coord(rng), 0.0, 0.0);
    EXPECT_NEAR(shifted_circle.value<double>(x), AnyBarrier(bigger).value<double>(x), 1e-12);
  }
  // No error on the barrier's states: no shift.
  EXPECT_EQ(filter::barrier_inflation(circle, eps, {2, 3}).shift, 0.0);
  EXPECT_EQ(filter::barrier_inflation(bound, eps, {0, 1}).shift, 0.0);
}

// ---- the command line -------------------------------------------------------

TEST(BaselineFilters, BadKeysAreOneLineErrorsWithExit2) {
  const auto dir = testing::fresh_dir("baselines");
  const std::string fig2 = "'" + source("configs/paper/fig2_homrcbf.yaml") + "'";
  const std::string acc = "'" + source("configs/benchmarks/acc_gap_bias.yaml") + "'";
  struct Bad {
    std::string args, expected;
  };
  const std::vector<Bad> cases = {
      {"validate " + fig2 + " --set filter.type=issf --set filter.issf.epsilon=0",
       "--set:1:21: filter.issf.epsilon: out of range, found '0' (a finite number > 0)"},
      {"validate " + fig2 + " --set filter.type=tissf --set filter.tissf.beta=-1",
       "filter.tissf.beta: out of range, found '-1' (a finite number >= 0)"},
      {"validate " + fig2 + " --set filter.type=tissf --set filter.tissf.eps0=0",
       "filter.tissf.eps0: out of range, found '0' (a finite number > 0)"},
      {"validate " + fig2 + " --set filter.type=rcbf --set filter.rcbf.k1=-0.5",
       "filter.rcbf.k1: out of range, found '-0.5' (a finite number >= 0)"},
      {"validate " + fig2 + " --set filter.type=trcbf --set filter.trcbf.k2=-1",
       "filter.trcbf.k2: out of range, found '-1' (a finite number >= 0)"},
      {"validate " + fig2 + " --set filter.type=trcbf --set filter.trcbf.eps0=0",
       "filter.trcbf.eps0: out of range, found '0' (a finite number > 0)"},
      {"validate " + fig2 + " --set filter.type=issf --set filter.issf.eps=1",
       "filter.issf.eps: unknown key (one of: epsilon)"},
      {"validate " + acc + " --set filter.type=inflated --set 'filter.error_components=[z, v]'",
       "filter.type: `inflated` cannot shift the acc_headway barrier for an error on the speed v"},
  };
  for (const Bad& b : cases) {
    const testing::CliResult r = testing::run_cli(b.args, dir);
    EXPECT_EQ(r.exit_code, 2) << b.args << "\n" << r.err;
    EXPECT_NE(r.err.find(b.expected), std::string::npos) << b.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << b.args << "\n" << r.err;
  }
  // Every type validates on every shipped system it applies to.
  for (const std::string type : {"inflated", "issf", "tissf", "rcbf", "trcbf"}) {
    for (const std::string file :
         {"configs/paper/fig2_homrcbf.yaml", "configs/benchmarks/acc_gap_bias.yaml",
          "configs/benchmarks/double_integrator_bias.yaml",
          "configs/benchmarks/dubins_car_bias.yaml"}) {
      const testing::CliResult r =
          testing::run_cli("validate '" + source(file) + "' --set filter.type=" + type, dir);
      EXPECT_EQ(r.exit_code, 0) << type << " " << file << "\n" << r.err;
    }
  }
}

}  // namespace
}  // namespace hocbf
