// The filter's solver layer for every input dimension (1..4): the margin's
// derivatives, the exact one-input answers (the adaptive cruise control's
// force, the Dubins car's turn rate), the generic answers for two to four
// inputs against an independent reference, the KKT certificate, the exact
// single-margin maximum, and every stage of the fallback cascade pinned by a
// case where it is the one that produces the answer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "hocbf/filter/condition_solver.hpp"
#include "hocbf/filter/interval_solutions.hpp"
#include "hocbf/filter/margin_geometry.hpp"
#include "hocbf/filter/projection_cascade.hpp"
#include "reference_projection.hpp"

namespace hf = hocbf::filter;
using hf::FilterStage;
using hf::FilterStatus;

namespace {

template <int NU>
using Vec = hf::InputT<NU>;
template <int NU>
using Cond = hf::BarrierConditionT<NU>;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTol = hf::kFeasibilityTolerance;
// The scenario defaults (filter.tolerance, filter.max_iterations).
constexpr double kXtol = 1e-10;
constexpr int kMaxEvaluations = 200;

template <int NU>
struct Problem {
  std::vector<Cond<NU>> c;
  double eps = 0.0;
  Vec<NU> lo, hi, u_perf, warm;
};

/// Unit-scale random problems: 1..4 barriers, every fifth one affine in u
/// (l_g = 0), boxes around 0 of half-widths 0.5..3.5, u_perf up to 4.
template <int NU>
Problem<NU> random_problem(std::mt19937& rng, int index) {
  std::uniform_real_distribution<double> U(-1.0, 1.0), P(0.0, 1.0);
  Problem<NU> p;
  p.c.resize(static_cast<size_t>(1 + index % 4));
  for (int a = 0; a < NU; ++a) {
    p.lo(a) = -(0.5 + 3 * P(rng));
    p.hi(a) = 0.5 + 3 * P(rng);
    p.u_perf(a) = 4 * U(rng);
    p.warm(a) = 3 * U(rng);
  }
  for (auto& b : p.c) {
    b.F = 2 * U(rng);
    for (int a = 0; a < NU; ++a) b.G(a) = 3 * U(rng);
    b.l_sum = 0.5 * P(rng);
    b.l_g = index % 5 == 0 ? 0.0 : 2 * P(rng);
  }
  p.eps = P(rng);
  return p;
}

template <int NU>
double min_margin(const std::vector<Cond<NU>>& c, double eps, const Vec<NU>& u) {
  double m = kInf;
  for (const auto& b : c) m = std::min(m, hf::condition_margin(b, eps, u));
  return m;
}

template <int NU>
bool in_box(const Vec<NU>& u, const Vec<NU>& lo, const Vec<NU>& hi) {
  return u.allFinite() && (u.array() >= lo.array()).all() && (u.array() <= hi.array()).all();
}

// --- NU = 1 reference: concavity and bisection only --------------------------

/// max over [lo, hi] of a concave function by golden-section search.
template <class F>
double golden_max(const F& f, double lo, double hi, double* at) {
  const double r = (std::sqrt(5.0) - 1) / 2;
  double a = lo, b = hi;
  for (int it = 0; it < 300 && b - a > 1e-15 * (1 + std::abs(a) + std::abs(b)); ++it) {
    const double x1 = b - r * (b - a), x2 = a + r * (b - a);
    if (f(x1) < f(x2)) {
      a = x1;
    } else {
      b = x2;
    }
  }
  double best = 0.5 * (a + b);
  for (const double x : {lo, hi}) {
    if (f(x) > f(best)) best = x;
  }
  *at = best;
  return f(best);
}

struct Reference1 {
  enum class Verdict { kFeasible, kInfeasible, kAmbiguous } verdict = Verdict::kAmbiguous;
  double u = 0.0;
  double max_min_margin = 0.0;
};

/// The projection for one input from the definition: a dense scan and a
/// golden-section search find the largest smallest margin (concave), then
/// bisection finds where the feasible set ends on either side of it.
Reference1 reference_1d(const Problem<1>& p) {
  auto mm = [&](double u) { return min_margin<1>(p.c, p.eps, Vec<1>(u)); };
  const double lo = p.lo(0), hi = p.hi(0);
  const int n = 4000;
  int best_i = 0;
  for (int i = 1; i <= n; ++i) {
    if (mm(lo + (hi - lo) * i / n) > mm(lo + (hi - lo) * best_i / n)) best_i = i;
  }
  const double h = (hi - lo) / n;
  double at = 0.0;
  Reference1 out;
  out.max_min_margin =
      golden_max(mm, std::max(lo, lo + (best_i - 1) * h), std::min(hi, lo + (best_i + 1) * h), &at);
  const double scale = 1.0 + std::abs(out.max_min_margin);
  if (out.max_min_margin < -1e-7 * scale) {
    out.verdict = Reference1::Verdict::kInfeasible;
    return out;
  }
  if (out.max_min_margin < 1e-7 * scale) return out;  // a sliver: ambiguous
  out.verdict = Reference1::Verdict::kFeasible;
  // feasible set [L, R] around `at` (mm is monotone on either side of it)
  auto end = [&](double inside, double outside) {
    if (mm(outside) >= 0.0) return outside;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (inside + outside);
      (mm(mid) >= 0.0 ? inside : outside) = mid;
    }
    return inside;
  };
  const double L = end(at, lo), R = end(at, hi);
  out.u = std::min(R, std::max(L, p.u_perf(0)));
  return out;
}

// --- generic helpers ----------------------------------------------------------

/// Central differences of the margin and of its gradient.
template <int NU>
void expect_derivatives_match(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0), P(0.0, 1.0);
  for (int t = 0; t < 200; ++t) {
    Cond<NU> c;
    c.F = U(rng);
    for (int a = 0; a < NU; ++a) c.G(a) = 2 * U(rng);
    c.l_sum = P(rng);
    c.l_g = 2 * P(rng);
    const double eps = 0.2 + P(rng);
    Vec<NU> u;
    for (int a = 0; a < NU; ++a) u(a) = 2 * U(rng);
    if (u.norm() < 0.1) continue;  // away from the kink
    const double h = 1e-6;
    const Vec<NU> g = hf::condition_margin_gradient(c, eps, u);
    const Eigen::Matrix<double, NU, NU> H = hf::margin_hessian(c, eps, u);
    for (int a = 0; a < NU; ++a) {
      const Vec<NU> e = Vec<NU>::Unit(a) * h;
      const double fd =
          (hf::condition_margin(c, eps, u + e) - hf::condition_margin(c, eps, u - e)) / (2 * h);
      EXPECT_NEAR(g(a), fd, 1e-7) << "NU " << NU << " trial " << t;
      const Vec<NU> hd = (hf::condition_margin_gradient(c, eps, u + e) -
                          hf::condition_margin_gradient(c, eps, u - e)) /
                         (2 * h);
      for (int b = 0; b < NU; ++b) EXPECT_NEAR(H(b, a), hd(b), 1e-6) << "NU " << NU;
    }
  }
}

/// The projection onto one affine condition (l_g = 0) when the box does not
/// bind: u = u_perf + G max(0, -(F + G u_perf)) / |G|^2.
template <int NU>
void expect_affine_closed_form(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0), P(0.0, 1.0);
  const Vec<NU> lo = Vec<NU>::Constant(-1000.0), hi = Vec<NU>::Constant(1000.0);
  hf::ProjectionCascade<NU> cascade(1, lo, hi, kXtol, kMaxEvaluations);
  int active = 0;
  for (int t = 0; t < 300; ++t) {
    Cond<NU> c;
    do {
      for (int a = 0; a < NU; ++a) c.G(a) = 3 * U(rng);
    } while (c.G.norm() < 0.5);
    c.F = 5 * U(rng);
    c.l_sum = P(rng);  // eps l_sum is a constant offset
    const double eps = P(rng);
    Vec<NU> u_perf;
    for (int a = 0; a < NU; ++a) u_perf(a) = 5 * U(rng);
    const double violation = -(c.F - eps * c.l_sum + c.G.dot(u_perf));
    const Vec<NU> expected = u_perf + c.G * std::max(0.0, violation) / c.G.squaredNorm();
    ASSERT_TRUE(in_box<NU>(expected, lo * 0.99, hi * 0.99));  // the box does not bind
    const auto r = cascade.solve(&c, eps, u_perf, t % 2 ? &u_perf : nullptr);
    ASSERT_EQ(r.status, FilterStatus::kSolved) << "NU " << NU << " trial " << t;
    EXPECT_LE((r.u - expected).norm(), 1e-9 * (1 + expected.norm()))
        << "NU " << NU << " trial " << t << " stage " << hf::to_string(r.stage);
    active += violation > 0;
  }
  EXPECT_GT(active, 100);
}

/// Random problems against the log-barrier reference: the answer within 1e-6,
/// KKT at every solved answer, in the box, a solved answer when the reference
/// is feasible, infeasible when it is infeasible (and then no grid point does
/// better than the least-violation input).
/// (A grid too coarse to prove infeasibility, NU = 4 with 11 cells a side,
/// passes min_reference_infeasible = 0; the cascade's own infeasible answers
/// are still checked against every grid point.)
template <int NU>
void expect_random_problems_match_reference(int trials, int grid, unsigned seed,
                                            int min_reference_infeasible) {
  std::mt19937 rng(seed);
  int feasible = 0, infeasible = 0, active = 0, reported_infeasible = 0;
  for (int t = 0; t < trials; ++t) {
    const Problem<NU> p = random_problem<NU>(rng, t);
    const int n = static_cast<int>(p.c.size());
    hf::ProjectionCascade<NU> cascade(n, p.lo, p.hi, kXtol, kMaxEvaluations);
    const auto r = cascade.solve(p.c.data(), p.eps, p.u_perf, t % 2 ? &p.warm : nullptr);
    SCOPED_TRACE(::testing::Message()
                 << "NU " << NU << " trial " << t << " stage " << hf::to_string(r.stage));
    EXPECT_TRUE(in_box<NU>(r.u, p.lo, p.hi));
    const hocbf::testing::ReferenceProjectionT<NU> ref(p.c, p.eps, p.lo, p.hi);
    const auto rr = ref.solve(p.u_perf, grid);
    using V = typename hocbf::testing::ReferenceResultT<NU>::Verdict;
    if (r.status == FilterStatus::kSolved) {
      EXPECT_GE(min_margin<NU>(p.c, p.eps, r.u), -kTol);
      EXPECT_TRUE(cascade.solver().satisfies_kkt(p.c.data(), p.eps, p.u_perf, r.u));
      EXPECT_NE(rr.verdict, V::kInfeasible);
    } else {
      ++reported_infeasible;
      EXPECT_EQ(r.status, FilterStatus::kInfeasible);
      EXPECT_NE(rr.verdict, V::kFeasible);
      EXPECT_LT(rr.grid_max_min_margin, 0.0);  // no grid point is feasible either
      EXPECT_GE(min_margin<NU>(p.c, p.eps, r.u), rr.grid_max_min_margin - 1e-6);
    }
    if (rr.verdict == V::kFeasible) {
      ++feasible;
      EXPECT_EQ(r.status, FilterStatus::kSolved);
      EXPECT_LE((r.u - rr.u).norm(), 1e-6) << r.u.transpose() << " ref " << rr.u.transpose();
      active += (r.u - p.u_perf.cwiseMax(p.lo).cwiseMin(p.hi)).norm() > 1e-9;
    } else if (rr.verdict == V::kInfeasible) {
      ++infeasible;
      EXPECT_EQ(r.status, FilterStatus::kInfeasible);
    }
  }
  EXPECT_GT(active, trials / 4) << "too few active constraints to test anything";
  EXPECT_GE(infeasible, min_reference_infeasible);
  EXPECT_GT(reported_infeasible, trials / 50) << "the infeasible path was not exercised";
  EXPECT_GT(feasible, trials / 2);
}

/// maximize_single_margin against random sampling (a third of the samples
/// on a face of the box, where the maximum usually is) whose best ten are
/// refined by projected gradient ascent (the margin is concave): never
/// beaten by more than 1e-9.
template <int NU>
void expect_single_margin_maximum_exact(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> P(0.0, 1.0);
  for (int t = 0; t < 300; ++t) {
    const Problem<NU> p = random_problem<NU>(rng, t);
    Cond<NU> c = p.c[0];
    if (t % 3 == 0) c.l_g = 0.5 * c.G.norm() * (0.5 + P(rng));  // k near |G|
    const double eps = t % 4 == 0 ? 1.0 : p.eps;
    const Vec<NU> best = hf::maximize_single_margin(c, eps, p.lo, p.hi);
    ASSERT_TRUE(in_box<NU>(best, p.lo, p.hi));
    const double ours = hf::condition_margin(c, eps, best);
    std::vector<std::pair<double, Vec<NU>>> samples;
    for (int s = 0; s < 2000; ++s) {
      Vec<NU> u;
      for (int a = 0; a < NU; ++a) {
        const double x = P(rng);
        u(a) = s % 3 == 0 && a == s % NU ? (x < 0.5 ? p.lo(a) : p.hi(a))
                                         : p.lo(a) + x * (p.hi(a) - p.lo(a));
      }
      samples.emplace_back(hf::condition_margin(c, eps, u), u);
    }
    std::partial_sort(samples.begin(), samples.begin() + 10, samples.end(),
                      [](const auto& x, const auto& y) { return x.first > y.first; });
    double ref = -kInf;
    for (int s = 0; s < 10; ++s) {
      Vec<NU> u = samples[static_cast<size_t>(s)].second;
      double step = 0.05;
      double value = hf::condition_margin(c, eps, u);
      for (int it = 0; it < 3000 && step > 1e-14; ++it) {
        const Vec<NU> next =
            (u + step * hf::condition_margin_gradient(c, eps, u)).cwiseMax(p.lo).cwiseMin(p.hi);
        const double v = hf::condition_margin(c, eps, next);
        if (v > value) {
          u = next;
          value = v;
        } else {
          step *= 0.5;
        }
      }
      ref = std::max(ref, value);
    }
    EXPECT_GE(ours, ref - 1e-9) << "NU " << NU << " trial " << t;
  }
}

}  // namespace

// =============================================================================
// Margins

TEST(ConditionMargin, GradientAndHessianMatchFiniteDifferences) {
  expect_derivatives_match<1>(1);
  expect_derivatives_match<2>(2);
  expect_derivatives_match<3>(3);
  expect_derivatives_match<4>(4);
}

TEST(ConditionMargin, OneInputIsPiecewiseLinearWithExactSlopes) {
  const Cond<1> c{0.5, Vec<1>(2.0), 0.25, 3.0};
  const double eps = 0.5;  // k = 1.5, a = 0.375
  EXPECT_EQ(hf::condition_margin(c, eps, Vec<1>(2.0)), 0.375 + 2.0 * 2.0 - 1.5 * 2.0);
  EXPECT_EQ(hf::condition_margin(c, eps, Vec<1>(-2.0)), 0.375 - 2.0 * 2.0 - 1.5 * 2.0);
  EXPECT_EQ(hf::condition_margin_gradient(c, eps, Vec<1>(0.3))(0), 0.5);
  EXPECT_EQ(hf::condition_margin_gradient(c, eps, Vec<1>(-0.3))(0), 3.5);
  EXPECT_EQ(hf::condition_margin_gradient(c, eps, Vec<1>(0.0))(0), 2.0);  // G at the kink
}

// =============================================================================
// One input: exact closed forms

TEST(OneInput, SuperlevelIntervalMatchesTheSignOfTheMargin) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0), P(0.0, 1.0);
  for (int t = 0; t < 400; ++t) {
    const Cond<1> c{2 * U(rng), Vec<1>(3 * U(rng)), P(rng), t % 4 == 0 ? 0.0 : 3 * P(rng)};
    const double eps = P(rng);
    const hf::ScalarInterval s = hf::superlevel_interval(c, eps);
    for (int i = -2000; i <= 2000; ++i) {
      const double u = 0.01 * i;
      // the ends are roots up to rounding; away from them membership is exact
      if (std::abs(u - s.lo) < 1e-9 || std::abs(u - s.hi) < 1e-9) continue;
      const bool inside = !s.empty() && u >= s.lo && u <= s.hi;
      EXPECT_EQ(hf::condition_margin(c, eps, Vec<1>(u)) >= 0.0, inside)
          << "trial " << t << " u " << u << " [" << s.lo << ", " << s.hi << "]";
    }
    for (const double end : {s.lo, s.hi}) {
      if (!s.empty() && std::isfinite(end)) {
        EXPECT_NEAR(hf::condition_margin(c, eps, Vec<1>(end)), 0.0, 1e-12) << "trial " << t;
      }
    }
  }
}

TEST(OneInput, ProjectionAndLeastViolationMatchBisectionReference) {
  std::mt19937 rng(12);
  int feasible = 0, infeasible = 0, active = 0;
  for (int t = 0; t < 1500; ++t) {
    Problem<1> p = random_problem<1>(rng, t);
    if (t % 7 == 0) {  // more barriers sometimes
      p.c.resize(6, p.c[0]);
      p.c[5].F -= 0.3;
    }
    const int n = static_cast<int>(p.c.size());
    hf::ProjectionCascade<1> cascade(n, p.lo, p.hi, kXtol, kMaxEvaluations);
    hf::ConditionSolverT<1>& solver = cascade.solver();
    const auto r = cascade.solve(p.c.data(), p.eps, p.u_perf, &p.warm);
    SCOPED_TRACE(::testing::Message() << "trial " << t << " stage " << hf::to_string(r.stage));
    EXPECT_EQ(r.iterations, 0);  // no SLSQP for one input
    EXPECT_TRUE(in_box<1>(r.u, p.lo, p.hi));
    const Reference1 ref = reference_1d(p);
    // the least-violation maximum, exactly
    const auto least = solver.maximize_min_margin(p.c.data(), p.eps, p.warm);
    EXPECT_EQ(least.evaluations, 0);
    EXPECT_NEAR(least.min_margin, ref.max_min_margin, 1e-9 * (1 + std::abs(ref.max_min_margin)));
    if (ref.verdict == Reference1::Verdict::kFeasible) {
      ++feasible;
      ASSERT_EQ(r.status, FilterStatus::kSolved);
      EXPECT_NEAR(r.u(0), ref.u, 1e-9);
      EXPECT_GE(min_margin<1>(p.c, p.eps, r.u), -1e-12);
      EXPECT_TRUE(solver.satisfies_kkt(p.c.data(), p.eps, p.u_perf, r.u));
      EXPECT_FALSE(solver.certainly_infeasible(p.c.data(), p.eps));
      // the projection itself, from any start
      EXPECT_NEAR(solver.project(p.c.data(), p.eps, p.u_perf, p.warm).u(0), ref.u, 1e-9);
      active += r.stage == FilterStage::kExactProjection;
    } else if (ref.verdict == Reference1::Verdict::kInfeasible) {
      ++infeasible;
      EXPECT_EQ(r.status, FilterStatus::kInfeasible);
      EXPECT_EQ(r.stage, FilterStage::kProvenInfeasible);
      EXPECT_TRUE(solver.certainly_infeasible(p.c.data(), p.eps));
      EXPECT_NEAR(min_margin<1>(p.c, p.eps, r.u), ref.max_min_margin,
                  1e-9 * (1 + std::abs(ref.max_min_margin)));
    }
  }
  EXPECT_GT(feasible, 500);
  EXPECT_GT(infeasible, 100);
  EXPECT_GT(active, 200);
}

TEST(OneInput, AdaptiveCruiseControlScaleMatchesReference) {
  // ACC: F in [-0.3 m g, 0.3 m g] = +-4856 N (m = 1650 kg), Lg h = O(1e-3) per N.
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> U(-1.0, 1.0), P(0.0, 1.0);
  int feasible = 0, active = 0;
  for (int t = 0; t < 600; ++t) {
    Problem<1> p;
    p.lo(0) = -0.3 * 1650 * 9.81;
    p.hi(0) = 0.3 * 1650 * 9.81;
    p.u_perf(0) = 6000 * U(rng);
    p.c.resize(static_cast<size_t>(1 + t % 2));
    for (auto& b : p.c) {
      b.F = 10 * U(rng);
      b.G(0) = 2e-3 * U(rng);
      b.l_sum = 2 * P(rng);
      b.l_g = t % 3 == 0 ? 0.0 : 1e-3 * P(rng);
    }
    p.eps = P(rng);
    hf::ProjectionCascade<1> cascade(static_cast<int>(p.c.size()), p.lo, p.hi, kXtol,
                                     kMaxEvaluations);
    const auto r = cascade.solve(p.c.data(), p.eps, p.u_perf, nullptr);
    const Reference1 ref = reference_1d(p);
    SCOPED_TRACE(::testing::Message() << "trial " << t);
    if (ref.verdict == Reference1::Verdict::kFeasible) {
      ++feasible;
      ASSERT_EQ(r.status, FilterStatus::kSolved);
      EXPECT_NEAR(r.u(0), ref.u, 1e-9 * 4856);
      EXPECT_TRUE(cascade.solver().satisfies_kkt(p.c.data(), p.eps, p.u_perf, r.u));
      active += r.stage == FilterStage::kExactProjection;
    } else if (ref.verdict == Reference1::Verdict::kInfeasible) {
      EXPECT_EQ(r.status, FilterStatus::kInfeasible);
    }
  }
  EXPECT_GT(feasible, 200);
  EXPECT_GT(active, 50);
}

TEST(OneInput, KktIsExactAtTheKink) {
  // margin = G u - k |u| with |G| < k and no offset: only u = 0 satisfies it.
  const Cond<1> c{0.0, Vec<1>(0.5), 0.0, 1.0};
  const double eps = 1.0;
  hf::ConditionSolverT<1> solver(1, Vec<1>(-2.0), Vec<1>(2.0), kXtol, kMaxEvaluations);
  for (const double u_perf : {1.5, -1.5}) {
    const auto run = solver.project(&c, eps, Vec<1>(u_perf), Vec<1>(0.0));
    EXPECT_EQ(run.u(0), 0.0);
    // u - u_perf has either sign; the supergradients at 0 span [G - k, G + k] = [-0.5, 1.5]
    // (with the gradient G = 0.5 alone, u_perf = 1.5 would fail)
    EXPECT_TRUE(solver.satisfies_kkt(&c, eps, Vec<1>(u_perf), Vec<1>(0.0)));
  }
  // away from the kink only the one-sided slope counts
  const Cond<1> d{-1.0, Vec<1>(2.0), 0.0, 0.0};  // u >= 0.5
  EXPECT_TRUE(solver.satisfies_kkt(&d, eps, Vec<1>(0.0), Vec<1>(0.5)));
  EXPECT_FALSE(solver.satisfies_kkt(&d, eps, Vec<1>(1.0), Vec<1>(0.5)));
  // bounds: the upper bound's normal is -1
  EXPECT_TRUE(solver.satisfies_kkt(&d, eps, Vec<1>(3.0), Vec<1>(2.0)));
  EXPECT_FALSE(solver.satisfies_kkt(&d, eps, Vec<1>(1.0), Vec<1>(2.0)));
}

TEST(OneInput, PolishMovesToTheExactRoot) {
  const Cond<1> c{-1.0, Vec<1>(3.0), 0.1, 0.4};  // eps = 0.5: root of -1.05 + 2.8 u at u > 0
  const double eps = 0.5;
  hf::ConditionSolverT<1> solver(1, Vec<1>(-2.0), Vec<1>(2.0), kXtol, kMaxEvaluations);
  const Vec<1> rough(1.05 / 2.8 - 1e-8);  // slightly outside, as an iterative end would be
  const Vec<1> polished = solver.polish(&c, eps, Vec<1>(-1.0), rough);
  EXPECT_NEAR(polished(0), 1.05 / 2.8, 1e-15);
  EXPECT_GE(hf::condition_margin(c, eps, polished), -1e-15);
  EXPECT_TRUE(solver.satisfies_kkt(&c, eps, Vec<1>(-1.0), polished));
  // a point that is not near any active set is returned unchanged
  EXPECT_EQ(solver.polish(&c, eps, Vec<1>(-1.0), Vec<1>(1.0))(0), 1.0);
}

TEST(OneInput, CascadeStages) {
  hf::ProjectionCascade<1> cascade(2, Vec<1>(-3.0), Vec<1>(3.0), kXtol, kMaxEvaluations);
  // u >= 1 (2u - 2 >= 0) and u <= 2 (4 - 2u >= 0)
  std::vector<Cond<1>> c{{-2.0, Vec<1>(2.0), 0.0, 0.0}, {4.0, Vec<1>(-2.0), 0.0, 0.0}};
  auto fast = cascade.solve(c.data(), 0.0, Vec<1>(1.5), nullptr);
  EXPECT_EQ(fast.stage, FilterStage::kFastPath);
  EXPECT_EQ(fast.u(0), 1.5);
  auto exact = cascade.solve(c.data(), 0.0, Vec<1>(-2.5), nullptr);
  EXPECT_EQ(exact.stage, FilterStage::kExactProjection);
  EXPECT_EQ(exact.status, FilterStatus::kSolved);
  EXPECT_EQ(exact.u(0), 1.0);
  // u >= 1 and u <= 1 - 1e-10: no input has both margins >= 0, but u = 1 - 5e-11
  // has both >= -1e-8 (the feasibility tolerance): solved by the least violation
  c[1].F = 2.0 - 2e-10;
  auto sliver = cascade.solve(c.data(), 0.0, Vec<1>(-2.5), nullptr);
  EXPECT_EQ(sliver.stage, FilterStage::kLeastViolation);
  EXPECT_EQ(sliver.status, FilterStatus::kSolved);
  EXPECT_NEAR(sliver.u(0), 1.0 - 5e-11, 1e-15);
  // u >= 1 and u <= 0.5: proven infeasible; the least violation is u = 0.75
  c[1].F = 1.0;
  auto none = cascade.solve(c.data(), 0.0, Vec<1>(-2.5), nullptr);
  EXPECT_EQ(none.stage, FilterStage::kProvenInfeasible);
  EXPECT_EQ(none.status, FilterStatus::kInfeasible);
  EXPECT_NEAR(none.u(0), 0.75, 1e-15);
  c[0].F = std::nan("");
  auto nan = cascade.solve(c.data(), 0.0, Vec<1>(-2.5), nullptr);
  EXPECT_EQ(nan.stage, FilterStage::kNotFinite);
  EXPECT_EQ(nan.status, FilterStatus::kFailed);
  EXPECT_EQ(nan.u(0), 0.0);
}

// =============================================================================
// Closed form (every dimension): one affine condition

TEST(AffineCondition, ProjectionIsTheClosedForm) {
  expect_affine_closed_form<1>(21);
  expect_affine_closed_form<2>(22);
  expect_affine_closed_form<3>(23);
  expect_affine_closed_form<4>(24);
}

// =============================================================================
// Two to four inputs against the log-barrier reference

TEST(RandomProblems, TwoInputsMatchReference) {
  expect_random_problems_match_reference<2>(2000, 201, 31, 400);
}

TEST(RandomProblems, ThreeInputsMatchReference) {
  expect_random_problems_match_reference<3>(800, 31, 32, 40);
}

TEST(RandomProblems, FourInputsMatchReference) {
  expect_random_problems_match_reference<4>(250, 11, 33, 0);
}

TEST(SingleMarginMaximum, ExactForEveryDimension) {
  expect_single_margin_maximum_exact<1>(41);
  expect_single_margin_maximum_exact<2>(42);
  expect_single_margin_maximum_exact<3>(43);
  expect_single_margin_maximum_exact<4>(44);
}

TEST(SingleMarginMaximum, LinearMarginTakesTheCornerOfItsSigns) {
  const Cond<3> c{0.0, Vec<3>(1.0, -2.0, 0.5), 0.0, 0.0};
  const Vec<3> lo(-1, -2, -3), hi(1, 2, 3);
  EXPECT_EQ(hf::maximize_single_margin(c, 1.0, lo, hi), Vec<3>(1, -2, 3));
}

TEST(CertainlyInfeasible, ClaimsOnlyWhatASampledPointCannotRefute) {
  // Whenever it says infeasible, some barrier stays below -tolerance at every
  // sampled input, and a problem with a feasible sample is never claimed.
  std::mt19937 rng(51);
  std::uniform_real_distribution<double> P(0.0, 1.0);
  int claimed = 0;
  for (int t = 0; t < 1500; ++t) {
    const Problem<3> p = random_problem<3>(rng, t);
    const hf::MarginGeometry<3> g(static_cast<int>(p.c.size()), p.lo, p.hi);
    const bool claim = g.certainly_infeasible(p.c.data(), p.eps);
    double best_min = -kInf;
    std::vector<double> best_each(p.c.size(), -kInf);
    for (int s = 0; s < 4000; ++s) {
      Vec<3> u;
      for (int a = 0; a < 3; ++a) u(a) = p.lo(a) + P(rng) * (p.hi(a) - p.lo(a));
      if (s == 0) u.setZero();
      u = u.cwiseMax(p.lo).cwiseMin(p.hi);
      best_min = std::max(best_min, min_margin<3>(p.c, p.eps, u));
      for (size_t i = 0; i < p.c.size(); ++i) {
        best_each[i] = std::max(best_each[i], hf::condition_margin(p.c[i], p.eps, u));
      }
    }
    if (best_min >= 0.0) {
      EXPECT_FALSE(claim) << "trial " << t;
    }
    if (claim) {
      ++claimed;
      EXPECT_LT(*std::min_element(best_each.begin(), best_each.end()), -kTol) << "trial " << t;
    }
  }
  EXPECT_GT(claimed, 50);
}

TEST(Kkt, NonnegativeLeastSquaresAgreesWithSubsetEnumeration) {
  // Affine conditions active at u (F = -G u): satisfies_kkt must say whether
  // u - u_perf is a nonnegative combination of the active normals, which for
  // NU = 3 is decided independently by trying every subset of at most three
  // normals (Caratheodory).
  std::mt19937 rng(61);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int yes = 0, no = 0;
  for (int t = 0; t < 2000; ++t) {
    const int n = 1 + t % 6;
    // (one draw a statement: the order of function arguments is unspecified)
    auto draw = [&](double scale) {
      Vec<3> v;
      for (int a = 0; a < 3; ++a) v(a) = scale * U(rng);
      return v;
    };
    const Vec<3> u = draw(0.3);
    std::vector<Cond<3>> c(static_cast<size_t>(n));
    for (auto& b : c) {
      b.G = draw(1.0);
      b.F = -b.G.dot(u);
    }
    Vec<3> d = draw(1.0);
    if (t % 2 == 0) {  // half of them inside the cone by construction
      d.setZero();
      for (const auto& b : c) d += std::abs(U(rng)) * b.G;
    }
    const hf::MarginGeometry<3> g(n, Vec<3>::Constant(-1), Vec<3>::Constant(1));
    const bool ours = g.satisfies_kkt(c.data(), 0.0, u - d, u);
    double best = d.norm();
    for (int mask = 1; mask < (1 << n); ++mask) {
      std::vector<int> idx;
      for (int i = 0; i < n; ++i)
        if (mask & (1 << i)) idx.push_back(i);
      if (idx.size() > 3) continue;
      Eigen::MatrixXd A(3, idx.size());
      for (size_t k = 0; k < idx.size(); ++k) A.col(static_cast<Eigen::Index>(k)) = c[idx[k]].G;
      const Eigen::VectorXd lambda = A.colPivHouseholderQr().solve(d);
      if ((lambda.array() < 0.0).any()) continue;
      best = std::min(best, (A * lambda - d).norm());
    }
    const double tol = 1e-8 * (1 + d.norm());
    if (best <= 0.1 * tol) {
      ++yes;
      EXPECT_TRUE(ours) << "trial " << t;
    } else if (best > 10 * tol) {
      ++no;
      EXPECT_FALSE(ours) << "trial " << t;
    }
  }
  EXPECT_GT(yes, 900);
  EXPECT_GT(no, 300);
}

TEST(Polish, ThreeInputsRefinesAnEndNearItsActiveSet) {
  // Two curved active margins and a bound: the reference optimum, perturbed
  // by 1e-7, is polished back to a certified point within 1e-9 of it.
  std::mt19937 rng(71);
  int polished = 0;
  for (int t = 0; t < 400 && polished < 50; ++t) {
    const Problem<3> p = random_problem<3>(rng, t);
    hf::ProjectionCascade<3> cascade(static_cast<int>(p.c.size()), p.lo, p.hi, kXtol,
                                     kMaxEvaluations);
    const auto r = cascade.solve(p.c.data(), p.eps, p.u_perf, nullptr);
    if (r.status != FilterStatus::kSolved || r.stage == FilterStage::kFastPath) continue;
    // moved by 1e-7 off the answer, along the coordinates that are not at a bound
    Vec<3> rough = r.u;
    for (int a = 0; a < 3; ++a) {
      const bool at_bound =
          std::abs(r.u(a) - p.lo(a)) <= 1e-9 || std::abs(r.u(a) - p.hi(a)) <= 1e-9;
      if (!at_bound) rough(a) += a % 2 == 0 ? 1e-7 : -1e-7;
    }
    if (cascade.solver().satisfies_kkt(p.c.data(), p.eps, p.u_perf, rough)) continue;
    const Vec<3> v = cascade.solver().polish(p.c.data(), p.eps, p.u_perf, rough);
    EXPECT_TRUE(cascade.solver().satisfies_kkt(p.c.data(), p.eps, p.u_perf, v)) << "trial " << t;
    EXPECT_LE((v - r.u).norm(), 1e-9) << "trial " << t;
    ++polished;
  }
  EXPECT_GE(polished, 50);
}

// =============================================================================
// The cascade's stages (NU = 2), each in a case where it produces the answer.
// The rare ones were found by searching random estimates of the unicycle
// filter (and random conditions, for the least violation) for solves whose
// answer comes from that stage and whose answer, with the stage taken out,
// would not be certified; they depend on NLopt's SLSQP path (Debian's NLopt
// 2.7.1) and would need to be searched again if an NLopt upgrade moved it.

namespace {

using Input = hocbf::Input;
using C2 = hf::BarrierCondition;
const Input kUnicycleLo(-5.0, -1.0), kUnicycleHi(5.0, 1.0);

struct Pinned {
  std::vector<C2> c;
  double eps;
  Input lo, hi, u_perf;
  bool has_warm;
  Input warm;
};

/// Solves the case and checks that `stage` produced a certified answer that
/// agrees with the reference (when the reference is decisive).
void expect_stage_answers(const Pinned& k, FilterStage stage) {
  hf::ProjectionCascade<2> cascade(static_cast<int>(k.c.size()), k.lo, k.hi, kXtol,
                                   kMaxEvaluations);
  const auto r = cascade.solve(k.c.data(), k.eps, k.u_perf, k.has_warm ? &k.warm : nullptr);
  EXPECT_EQ(r.status, FilterStatus::kSolved);
  EXPECT_STREQ(hf::to_string(r.stage), hf::to_string(stage));
  EXPECT_TRUE(in_box<2>(r.u, k.lo, k.hi));
  EXPECT_GE(min_margin<2>(k.c, k.eps, r.u), -kTol);
  EXPECT_TRUE(cascade.solver().satisfies_kkt(k.c.data(), k.eps, k.u_perf, r.u));
  const hocbf::testing::ReferenceProjection ref(k.c, k.eps, k.lo, k.hi);
  const auto rr = ref.solve(k.u_perf);
  if (rr.verdict == hocbf::testing::ReferenceResult::Verdict::kFeasible) {
    EXPECT_LE((r.u - rr.u).norm(), 1e-6) << r.u.transpose() << " ref " << rr.u.transpose();
  } else {
    // a sliver of a feasible set: no feasible grid point near the answer is closer to u_perf
    const double objective = (r.u - k.u_perf).squaredNorm();
    for (int i = -100; i <= 100; ++i) {
      for (int j = -100; j <= 100; ++j) {
        const Input u = (r.u + Input(1e-3 * i, 1e-3 * j)).cwiseMax(k.lo).cwiseMin(k.hi);
        if (min_margin<2>(k.c, k.eps, u) >= 0.0) {
          EXPECT_GE((u - k.u_perf).squaredNorm(), objective - 1e-9);
        }
      }
    }
  }
}

}  // namespace

TEST(CascadeStage, FastPathWhenClippedPerformanceInputIsFeasible) {
  const std::vector<C2> c{{1.0, Input(1.0, 0.0), 0.0, 0.0}};  // u0 >= -1
  hf::ProjectionCascade<2> cascade(1, kUnicycleLo, kUnicycleHi, kXtol, kMaxEvaluations);
  const auto r = cascade.solve(c.data(), 0.0, Input(7.0, -0.5), nullptr);
  EXPECT_EQ(r.stage, FilterStage::kFastPath);
  EXPECT_EQ(r.iterations, 0);  // without the fast path SLSQP would run
  EXPECT_EQ(r.u, Input(5.0, -0.5));
}

TEST(CascadeStage, WarmProjectionSavesEvaluations) {
  // A sequence of slowly changing conditions, as in a closed loop: the warm
  // start from the previous answer certifies in fewer SLSQP evaluations than
  // the cold start from clip(u_perf) (what the cascade does without one).
  hf::ProjectionCascade<2> warm(1, kUnicycleLo, kUnicycleHi, kXtol, kMaxEvaluations);
  hf::ProjectionCascade<2> cold(1, kUnicycleLo, kUnicycleHi, kXtol, kMaxEvaluations);
  Input previous = Input::Zero();
  int warm_evaluations = 0, cold_evaluations = 0, steps = 0;
  for (int k = 0; k < 50; ++k) {
    const std::vector<C2> c{{-3.0 + 0.01 * k, Input(-1.0, -2.0 + 0.02 * k), 0.5, 1.5}};
    const Input u_perf(2.0, 0.5);
    const auto w = warm.solve(c.data(), 0.3, u_perf, k > 0 ? &previous : nullptr);
    const auto r = cold.solve(c.data(), 0.3, u_perf, nullptr);
    ASSERT_EQ(w.status, FilterStatus::kSolved);
    EXPECT_TRUE(warm.solver().satisfies_kkt(c.data(), 0.3, u_perf, w.u));
    EXPECT_LE((w.u - r.u).norm(), 1e-9);
    if (k > 0) {
      EXPECT_EQ(w.stage, FilterStage::kWarmProjection);
      warm_evaluations += w.iterations;
      cold_evaluations += r.iterations;
      ++steps;
    }
    previous = w.u;
  }
  EXPECT_LT(warm_evaluations, cold_evaluations) << steps << " steps";
}

TEST(CascadeStage, ColdProjectionAfterAWarmRunStoppedEarly) {
  // Unicycle HO-MR-CBF (eps = 0.2), warm start at a box corner: SLSQP from
  // there stops at a feasible point that is not the minimiser.
  expect_stage_answers(
      {{{-0x1.4857affde75f8p+5, Input(-0x1.3080420689019p+3, -0x1.907fab5c4678cp+3),
         0x1.87f63914e61dap+4, 0x1.1cc8148c6597bp+3}},
       0x1.999999999999ap-3,
       kUnicycleLo,
       kUnicycleHi,
       Input(0x1.7734676242a5ep+2, 0x1.a743eb13d464p-2),
       true,
       Input(-5.0, -1.0)},
      FilterStage::kColdProjection);
}

TEST(CascadeStage, RetryFromLeastViolationAfterInfeasibleEnds) {
  expect_stage_answers({{{-0x1.ebb72c97c12dp+4, Input(-0x1.5b18f2f5ffeacp+3, 0x1.363b6a4ac462ap+6),
                          0x1.79fed670f77bep+5, 0x1.1a2cd876ca341p+4}},
                        0x1.999999999999ap-3,
                        kUnicycleLo,
                        kUnicycleHi,
                        Input(0x1.6d40883622ea2p+2, -0x1.6ede538e9520dp+0),
                        true,
                        Input(0x1.facfb8fd03854p+1, 1.0)},
                       FilterStage::kRetryFromLeastViolation);
}

TEST(CascadeStage, RepairedNearEndWhenEveryRunStopsAHairOutside) {
  // Unicycle, two obstacles, eps = 0.2: the warm run ends just outside the
  // set (ROUNDOFF_LIMITED) and the retry from the least-violation input
  // cannot improve on its start; moving that end inside and polishing it is
  // what finds the minimiser.
  expect_stage_answers({{{0x1.1942ff403d059p+8, Input(-0x1.216831b34d5d6p-3, 0x1.02edac57b5b21p+7),
                          0x1.22139882375cdp+6, 0x1.40529083b9b72p+4},
                         {0x1.683fc62a729c9p+7, Input(-0x1.0ab501ee3e602p+3, 0x1.75b5799d42abep+7),
                          0x1.29abe1d4fe792p+6, 0x1.40529083b9b72p+4}},
                        0x1.999999999999ap-3,
                        kUnicycleLo,
                        kUnicycleHi,
                        Input(-0x1.6469d9b6bffp+2, -0x1.78db71a834f2ap+0),
                        true,
                        Input(0x1.0725d59cf4b66p-7, -1.0)},
                       FilterStage::kRepairedNearEnd);
}

TEST(CascadeStage, LeastViolationWhenTheFeasibleSetIsASliver) {
  // Four barriers whose feasible set is a sliver: no SLSQP run ends inside
  // it; without the least-violation input itself the problem would be
  // reported infeasible.
  expect_stage_answers({{{-0x1.cce8990afb0bdp-6, Input(-0x1.07eab1e0fef11p-5, 0x1.d612f5d725e8bp-7),
                          0.0, 0x1.f5c20e260281dp-7},
                         {0x1.96027ac6966b4p+4, Input(-0x1.182168a611effp+5, -0x1.c41f7997614d5p+4),
                          0.0, 0x1.9ec7c5f67f3ep+5},
                         {0x1.53555d9621339p-2, Input(0x1.5c394350f465ep-4, -0x1.1a2b1056d351ep-6),
                          0.0, 0x1.66f077240925ap-4},
                         {0x1.e25336838ad3p+5, Input(-0x1.547d7c8eb1661p+3, 0x1.2820f47f4fd3dp+5),
                          0.0, 0x1.1d3069756096ep+5}},
                        1.0,
                        Input(-0x1.85ff2df31534ap+1, -0x1.f27b29cfa49bep+0),
                        Input(0x1.6cf2882a90924p+2, 0x1.b1209aaad5c4dp+0),
                        Input(0x1.11cac0283d8bcp+1, -0x1.2eb09ca0ccf75p+1),
                        false,
                        Input::Zero()},
                       FilterStage::kLeastViolation);
}

TEST(CascadeStage, ProvenInfeasibleSkipsSlsqp) {
  // u0 >= 6 cannot hold in the box: decided before any SLSQP run (without the
  // proof SLSQP would run and end infeasible); the answer is the exact
  // least-violation input u0 = 5.
  const std::vector<C2> c{{-6.0, Input(1.0, 0.0), 0.0, 0.0}};
  hf::ProjectionCascade<2> cascade(1, kUnicycleLo, kUnicycleHi, kXtol, kMaxEvaluations);
  const auto r = cascade.solve(c.data(), 0.0, Input(1.0, 0.2), nullptr);
  EXPECT_EQ(r.status, FilterStatus::kInfeasible);
  EXPECT_EQ(r.stage, FilterStage::kProvenInfeasible);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.u(0), 5.0);
}

TEST(CascadeStage, InfeasibleWhenBarriersExcludeEachOther) {
  // u0 >= 1 and u0 <= -1 each hold somewhere in the box, never together: the
  // SLSQP runs end outside and the least violation (u0 = 0, margin -1)
  // decides. No grid point does better.
  const std::vector<C2> c{{-1.0, Input(1.0, 0.0), 0.0, 0.0}, {-1.0, Input(-1.0, 0.0), 0.0, 0.0}};
  hf::ProjectionCascade<2> cascade(2, kUnicycleLo, kUnicycleHi, kXtol, kMaxEvaluations);
  const auto r = cascade.solve(c.data(), 0.0, Input(3.0, 0.2), nullptr);
  EXPECT_EQ(r.status, FilterStatus::kInfeasible);
  EXPECT_EQ(r.stage, FilterStage::kInfeasible);
  EXPECT_GT(r.iterations, 0);
  EXPECT_NEAR(min_margin<2>(c, 0.0, r.u), -1.0, 1e-9);
}

TEST(CascadeStage, NotFiniteConditionFails) {
  std::vector<C2> c{{1.0, Input(1.0, 0.0), 0.0, 0.0}};
  c[0].G(1) = std::nan("");
  hf::ProjectionCascade<2> cascade(1, kUnicycleLo, kUnicycleHi, kXtol, kMaxEvaluations);
  const auto r = cascade.solve(c.data(), 0.0, Input(1.0, 0.2), nullptr);
  EXPECT_EQ(r.status, FilterStatus::kFailed);
  EXPECT_EQ(r.stage, FilterStage::kNotFinite);
  EXPECT_EQ(r.u, Input::Zero());
  c[0].G(1) = 0.0;
  const auto nan_input = cascade.solve(c.data(), 0.0, Input(std::nan(""), 0.2), nullptr);
  EXPECT_EQ(nan_input.status, FilterStatus::kFailed);
  EXPECT_EQ(nan_input.stage, FilterStage::kNotFinite);
}
