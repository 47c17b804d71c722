// filter.solver: exact against the SLSQP cascade (the default) on the golden
// filter states (tests/regression/fixtures/filter_states.csv), the 4096
// benchmark estimates of bench_filter, and random estimates of every shipped
// system under every filter type that applies: where SLSQP solves, both
// answers agree to 1e-9; the exact answer satisfies the KKT conditions,
// checked here by a brute-force multiplier search of its own; and it is
// infeasible exactly where SLSQP is.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "../../bench/filter_bench_cases.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/filter/exact_projection.hpp"
#include "hocbf/filter/filter_problem.hpp"
#include "hocbf/filter/projection_cascade.hpp"
#include "hocbf/filter/safety_filter.hpp"
#include "hocbf/io/filter_states.hpp"
#include "hocbf/sim/scenario_loading.hpp"
#include "hocbf/systems/system_registry.hpp"
#include "reference_projection.hpp"

namespace hf = hocbf::filter;
namespace cfg = hocbf::config;
using hocbf::InputVector;
using hocbf::StateVector;

namespace {

/// The smallest residual of b = sum of nonnegative multiples of the columns,
/// by enumeration of every subset of at most `dim` of them (Caratheodory).
double kkt_residual(const std::vector<Eigen::VectorXd>& cols, const Eigen::VectorXd& b) {
  double best = b.norm();
  const int n = static_cast<int>(cols.size());
  const int dim = static_cast<int>(b.size());
  for (int mask = 1; mask < (1 << n); ++mask) {
    std::vector<int> idx;
    for (int i = 0; i < n; ++i)
      if (mask & (1 << i)) idx.push_back(i);
    if (static_cast<int>(idx.size()) > dim) continue;
    Eigen::MatrixXd A(dim, static_cast<Eigen::Index>(idx.size()));
    for (size_t k = 0; k < idx.size(); ++k) A.col(static_cast<Eigen::Index>(k)) = cols[idx[k]];
    const Eigen::VectorXd lambda = A.colPivHouseholderQr().solve(b);
    if ((lambda.array() < -1e-9).any()) continue;
    best = std::min(best, (A * lambda - b).norm());
  }
  return best;
}

/// The margins of every barrier of PROBLEM at x_hat for eps, from the public
/// interface (F, G and the Lipschitz constants), with their gradients.
struct Margins {
  std::vector<double> F, l_sum, l_g;
  std::vector<Eigen::VectorXd> G;
  double eps = 0.0;
  Margins(const hf::FilterProblem& problem, const StateVector& x, double e) : eps(e) {
    for (int i = 0; i < problem.barrier_count(); ++i) {
      const auto c = problem.condition(i, x);
      F.push_back(c.F);
      G.push_back(c.G);
      const auto l = e > 0.0 ? problem.lipschitz(i, x, e) : hocbf::robust::LipschitzBounds{};
      l_sum.push_back(l.l_sum);
      l_g.push_back(l.l_g);
    }
  }
  double margin(size_t i, const Eigen::VectorXd& u) const {
    return F[i] + G[i].dot(u) - eps * (l_sum[i] + l_g[i] * u.norm());
  }
  Eigen::VectorXd gradient(size_t i, const Eigen::VectorXd& u) const {
    const double r = u.norm();
    if (r == 0.0 || eps * l_g[i] == 0.0) return G[i];
    return G[i] - (eps * l_g[i] / r) * u;
  }
};

/// KKT of the projection at u (this file's own check): stationarity with
/// nonnegative multipliers on the active margins and bounds.
bool kkt_holds(const Margins& m, const Eigen::VectorXd& u, const Eigen::VectorXd& u_perf,
               const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  std::vector<Eigen::VectorXd> cols;
  const int nu = static_cast<int>(u.size());
  for (size_t i = 0; i < m.F.size(); ++i) {
    if (m.margin(i, u) <= 1e-7) cols.push_back(m.gradient(i, u));
    if (nu == 1 && u(0) == 0.0 && m.eps * m.l_g[i] > 0.0 && m.margin(i, u) <= 1e-7) {
      // the kink of |u|: both one-sided slopes are supergradients
      cols.push_back(Eigen::VectorXd::Constant(1, m.G[i](0) - m.eps * m.l_g[i]));
      cols.push_back(Eigen::VectorXd::Constant(1, m.G[i](0) + m.eps * m.l_g[i]));
    }
  }
  for (int a = 0; a < nu; ++a) {
    if (u(a) <= lo(a) + 1e-12) cols.push_back(Eigen::VectorXd::Unit(nu, a));
    if (u(a) >= hi(a) - 1e-12) cols.push_back(-Eigen::VectorXd::Unit(nu, a));
  }
  const Eigen::VectorXd b = u - u_perf;
  return kkt_residual(cols, b) <= 1e-7 * (1.0 + b.norm());
}

struct Tally {
  int solved = 0, active = 0, infeasible = 0, differing = 0;
  double max_difference = 0.0;
};

/// One estimate solved both ways (fresh filters unless `warm`), compared.
void compare(hf::SafetyFilter& slsqp, hf::SafetyFilter& exact, const hf::FilterProblem& problem,
             const cfg::Scenario& s, const StateVector& x, const InputVector& up,
             const std::string& where, Tally& t, bool warm = false) {
  if (!warm) {
    slsqp.reset();
    exact.reset();
  }
  const hf::FilterResult rs = slsqp.filter(x, up);
  const hf::FilterResult& re = exact.filter(x, up);
  ASSERT_NE(rs.status, hf::FilterStatus::kFailed) << where;
  ASSERT_EQ(re.status, rs.status) << where << ": exact " << hf::to_string(re.stage) << ", slsqp "
                                  << hf::to_string(rs.stage);
  if (rs.status != hf::FilterStatus::kSolved) {
    ++t.infeasible;
    EXPECT_EQ(re.stage, hf::FilterStage::kProvenInfeasible) << where;
    return;
  }
  ++t.solved;
  const double diff = (re.u - rs.u).norm();
  t.max_difference = std::max(t.max_difference, diff);
  EXPECT_LE(diff, 1e-9) << where << ": exact " << re.u.transpose() << " ("
                        << hf::to_string(re.stage) << "), slsqp " << rs.u.transpose() << " ("
                        << hf::to_string(rs.stage) << ")";
  if (rs.stage != hf::FilterStage::kFastPath) {
    ++t.active;
    if (s.input_bounds.lo.size() == 2) {
      // two inputs: the active-set solve answered, not SLSQP
      EXPECT_TRUE(re.stage == hf::FilterStage::kExactProjection ||
                  re.stage == hf::FilterStage::kLeastViolation)
          << where << ": " << hf::to_string(re.stage);
      EXPECT_EQ(re.iterations, 0) << where;
    }
  }
  const Margins m(problem, x, problem.filter_epsilon());
  for (size_t i = 0; i < m.F.size(); ++i) EXPECT_GE(m.margin(i, re.u), -1e-8) << where;
  EXPECT_TRUE((re.u.array() >= s.input_bounds.lo.array()).all()) << where;
  EXPECT_TRUE((re.u.array() <= s.input_bounds.hi.array()).all()) << where;
  EXPECT_TRUE(kkt_holds(m, re.u, up, s.input_bounds.lo, s.input_bounds.hi))
      << where << ": u " << re.u.transpose() << ", u_perf " << up.transpose();
}

cfg::Scenario with_solver(cfg::Scenario s, hf::FilterSolver solver) {
  s.filter.solver = solver;
  return s;
}

void print(const std::string& what, const Tally& t) {
  std::cout << "  " << what << ": " << t.solved << " solved (" << t.active << " active), "
            << t.infeasible << " infeasible, largest |u_exact - u_slsqp| " << t.max_difference
            << "\n";
}

}  // namespace

TEST(ExactProjection, GoldenFilterStatesAgreeWithSlsqp) {
  const auto rows = hocbf::io::read_filter_states(HOCBF_SOURCE_DIR
                                                  "/tests/regression/fixtures/filter_states.csv");
  ASSERT_EQ(rows.size(), 80u);
  for (const char* file : {"fig1_hocbf", "fig2_homrcbf"}) {
    const cfg::Scenario s =
        hocbf::sim::load_scenario(std::string(HOCBF_SOURCE_DIR "/configs/paper/") + file + ".yaml",
                                  {})
            .scenario;
    const auto slsqp = hocbf::systems::make_safety_filter(s);
    const auto exact = hocbf::systems::make_safety_filter(with_solver(s, hf::FilterSolver::kExact));
    const auto problem = hocbf::systems::make_filter_problem(s);
    Tally t;
    // in sequence with warm starts, as `hocbf-sim filter` runs them
    for (size_t k = 0; k < rows.size(); ++k) {
      compare(*slsqp, *exact, *problem, s, rows[k].x_hat, rows[k].u_perf,
              std::string(file) + " row " + std::to_string(k), t, /*warm=*/true);
    }
    print(file, t);
    EXPECT_GT(t.active, 10) << file;
  }
}

TEST(ExactProjection, BenchmarkStatesAgreeWithSlsqp) {
  const auto cases = hocbf::bench::filter_bench_cases(4096);
  for (const auto& [type, eps] :
       std::vector<std::pair<cfg::FilterType, double>>{{cfg::FilterType::kHocbf, 0.0},
                                                       {cfg::FilterType::kHoMrCbf, 1.0},
                                                       {cfg::FilterType::kHoMrCbf, 0.2}}) {
    cfg::Scenario s;
    s.filter.type = type;
    s.filter.epsilon = eps;
    const auto slsqp = hocbf::systems::make_safety_filter(s);
    const auto exact = hocbf::systems::make_safety_filter(with_solver(s, hf::FilterSolver::kExact));
    const auto problem = hocbf::systems::make_filter_problem(s);
    Tally t;
    for (size_t k = 0; k < cases.size(); ++k) {
      compare(*slsqp, *exact, *problem, s, cases[k].x, cases[k].u_perf,
              std::string(hf::filter_type_name(type)) + " eps " + std::to_string(eps) + " case " +
                  std::to_string(k),
              t);
      if (HasFatalFailure()) return;
    }
    print(std::string(hf::filter_type_name(type)) + " eps " + std::to_string(eps), t);
    EXPECT_GT(t.active, 500);
  }
}

namespace {

/// A random estimate for the scenario's system, near its barriers: positions
/// within three radii of the first obstacle, speeds and headings over their
/// ranges, other components around the start.
StateVector random_state(const cfg::Scenario& s, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const auto& states = s.system_model().states();
  StateVector x = s.initial_state;
  for (size_t i = 0; i < states.size(); ++i) {
    const std::string& name = states[i].name;
    const auto k = static_cast<Eigen::Index>(i);
    if ((name == "x" || name == "y") && !s.obstacles.empty()) {
      const auto& o = s.obstacles.front();
      x(k) = (name == "x" ? o.center.x() : o.center.y()) + 3.0 * o.radius * U(rng);
    } else if (name == "theta") {
      x(k) = M_PI * U(rng);
    } else if (name == "v" && s.obstacles.empty()) {  // the cruise control's speed
      x(k) = 20.0 + 10.0 * U(rng);
    } else if (name == "v") {
      x(k) = 5.0 + 5.0 * U(rng);
    } else if (name == "vx" || name == "vy") {
      x(k) = 4.0 * U(rng);
    } else if (name == "z") {
      x(k) = 30.0 + 25.0 * U(rng);  // the headway of 1.8 s at 20 m/s is 36 m
    } else {
      x(k) += std::max(1.0, std::abs(x(k))) * U(rng);
    }
  }
  return x;
}

}  // namespace

TEST(ExactProjection, EveryShippedSystemAndFilterTypeAgreesWithSlsqp) {
  std::map<std::string, int> ran;
  for (const char* system : {"unicycle", "double_integrator", "dubins_car", "acc"}) {
    for (const char* type : {"cbf", "hocbf", "mr-cbf", "ho-mr-cbf"}) {
      const std::string file =
          std::string(HOCBF_SOURCE_DIR "/configs/benchmarks/") + system + ".yaml";
      std::vector<std::string> sets = {std::string("filter.type=") + type,
                                       "filter.allow_unsafe_start=true"};
      const bool robust = std::string(type).find("mr") != std::string::npos;
      if (robust) sets.push_back("filter.epsilon=0.3");
      cfg::Scenario s;
      bool loaded = false;
      // analytic constants where they exist, else sampled; cbf and mr-cbf
      // apply only to barriers of relative degree 1
      for (const char* mode : {"analytic", "sampled"}) {
        std::vector<std::string> with_mode = sets;
        if (robust) with_mode.push_back(std::string("filter.lipschitz.mode=") + mode);
        try {
          s = hocbf::sim::load_scenario(file, with_mode).scenario;
          loaded = true;
          break;
        } catch (const hocbf::InputError&) {
        }
      }
      if (!loaded) continue;
      const auto slsqp = hocbf::systems::make_safety_filter(s);
      const auto exact =
          hocbf::systems::make_safety_filter(with_solver(s, hf::FilterSolver::kExact));
      const auto problem = hocbf::systems::make_filter_problem(s);
      std::mt19937 rng(77);
      const InputVector lo = s.input_bounds.lo, hi = s.input_bounds.hi;
      std::uniform_real_distribution<double> U(0.0, 1.0);
      Tally t;
      for (int k = 0, used = 0; used < 400 && k < 4000; ++k) {
        const StateVector x = random_state(s, rng);
        bool outside = true;
        for (int i = 0; i < problem->barrier_count(); ++i) {
          outside = outside && problem->barrier_value(i, x) >= 0.0;
        }
        InputVector up = lo;
        for (int a = 0; a < lo.size(); ++a) up(a) = lo(a) + (hi(a) - lo(a)) * (1.2 * U(rng) - 0.1);
        if (!outside) continue;
        ++used;
        compare(*slsqp, *exact, *problem, s, x, up,
                std::string(system) + " " + type + " sample " + std::to_string(k), t);
        if (HasFatalFailure()) return;
      }
      print(std::string(system) + " " + type, t);
      EXPECT_EQ(t.solved + t.infeasible, 400) << system << " " << type;
      EXPECT_GE(t.active, 10) << system << " " << type;
      ran[system] += 1;
    }
  }
  // every system ran at least a plain and a robust filter
  for (const char* system : {"unicycle", "double_integrator", "dubins_car", "acc"}) {
    EXPECT_GE(ran[system], 2) << system;
  }
}

// Two barriers that exclude each other in part of the box, random conditions:
// the exact solve against the SLSQP cascade and the independent log-barrier
// reference (reference_projection.hpp), including infeasible problems.
TEST(ExactProjection, RandomConditionsMatchSlsqpAndReference) {
  using Vec = hf::InputT<2>;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0), P(0.0, 1.0);
  const Vec lo(-5.0, -1.0), hi(5.0, 1.0);
  hf::ProjectionCascade<2> slsqp(3, lo, hi, 1e-10, 200);
  hf::ProjectionCascade<2> exact(3, lo, hi, 1e-10, 200, hf::FilterSolver::kExact);
  int active = 0, infeasible = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<hf::BarrierCondition> c(3);
    for (auto& b : c) {
      b.F = 4.0 * U(rng);
      b.G = Vec(3.0 * U(rng), 3.0 * U(rng));
      b.l_sum = P(rng);
      b.l_g = P(rng);
    }
    const double eps = trial % 4 == 0 ? 0.0 : 0.8 * P(rng);
    const Vec up(8.0 * U(rng), 2.0 * U(rng));
    const auto rs = slsqp.solve(c.data(), eps, up, nullptr);
    const auto re = exact.solve(c.data(), eps, up, nullptr);
    ASSERT_EQ(re.status, rs.status) << "trial " << trial << " exact " << hf::to_string(re.stage)
                                    << " slsqp " << hf::to_string(rs.stage);
    if (rs.status != hf::FilterStatus::kSolved) {
      ++infeasible;
      continue;
    }
    active += rs.stage != hf::FilterStage::kFastPath;
    EXPECT_LE((re.u - rs.u).norm(), 1e-9) << "trial " << trial;
    if (trial % 10 == 0) {  // the grid reference costs 10^5 margins a solve
      const hocbf::testing::ReferenceProjection ref(c, eps, lo, hi);
      const auto rr = ref.solve(up);
      if (rr.verdict == hocbf::testing::ReferenceResult::Verdict::kFeasible) {
        EXPECT_LE((re.u - rr.u).norm(), 1e-6) << "trial " << trial;
      }
    }
  }
  std::cout << "  " << active << " active, " << infeasible << " infeasible of 300\n";
  EXPECT_GT(active, 100);
  EXPECT_GT(infeasible, 10);
}

// The closed forms on cases with a known answer.
TEST(ExactProjection, ClosedFormCases) {
  using Vec = hf::InputT<2>;
  const Vec lo(-10.0, -10.0), hi(10.0, 10.0);
  // half-plane u0 >= 1 (k = 0): the projection of (-3, 2) is (1, 2)
  hf::BarrierCondition half;
  half.F = -1.0;
  half.G = Vec(1.0, 0.0);
  auto r = hf::exact_projection(&half, 1, 0.0, Vec(-3.0, 2.0), lo, hi);
  ASSERT_TRUE(r.feasible);
  EXPECT_NEAR((r.u - Vec(1.0, 2.0)).norm(), 0.0, 1e-15);
  // a disc |u| <= 2 (G = 0, F - eps l_sum = 2, eps l_g = 1): the radial projection
  hf::BarrierCondition disc;
  disc.F = 2.0;
  disc.G = Vec::Zero();
  disc.l_g = 1.0;
  r = hf::exact_projection(&disc, 1, 1.0, Vec(3.0, 4.0), lo, hi);
  ASSERT_TRUE(r.feasible);
  EXPECT_NEAR((r.u - Vec(1.2, 1.6)).norm(), 0.0, 1e-14);
  // the disc inside a box that cuts it: u0 <= 1 forces the edge root (1, sqrt 3)
  r = hf::exact_projection(&disc, 1, 1.0, Vec(3.0, 4.0), lo, Vec(1.0, 10.0));
  ASSERT_TRUE(r.feasible);
  EXPECT_NEAR((r.u - Vec(1.0, std::sqrt(3.0))).norm(), 0.0, 1e-14);
  // two discs of radius 2 centred... as half-planes u1 >= 1 and u0 + u1 <= 0:
  // the corner of the wedge (-1, 1) is the projection of (1, 0)
  hf::BarrierCondition w[2];
  w[0].F = -1.0;
  w[0].G = Vec(0.0, 1.0);
  w[1].F = 0.0;
  w[1].G = Vec(-1.0, -1.0);
  r = hf::exact_projection(w, 2, 0.0, Vec(1.0, 0.0), lo, hi);
  ASSERT_TRUE(r.feasible);
  EXPECT_NEAR((r.u - Vec(-1.0, 1.0)).norm(), 0.0, 1e-14);
  // the disc outside the box: no input
  r = hf::exact_projection(&disc, 1, 1.0, Vec(3.0, 4.0), Vec(5.0, 5.0), Vec(6.0, 6.0));
  EXPECT_FALSE(r.feasible);
}
