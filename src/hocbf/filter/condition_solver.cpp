#include "hocbf/filter/condition_solver.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "hocbf/filter/interval_solutions.hpp"
#include "hocbf/filter/nlopt_programs.hpp"

namespace hocbf::filter {
namespace {

int checked_count(int barrier_count) {
  if (barrier_count < 0) throw std::invalid_argument("ConditionSolver: negative barrier count");
  return barrier_count;
}

}  // namespace

template <int NU>
ConditionSolverT<NU>::ConditionSolverT(int barrier_count, const Vec& lo, const Vec& hi, double xtol,
                                       int max_evaluations)
    : geometry_(checked_count(barrier_count), lo, hi) {
  if constexpr (NU >= 2) {
    // NLopt reports the best point whose constraints hold within this
    // tolerance. With 0, SLSQP's last iterates on the boundary (off by
    // rounding, ~1e-15) would not count and a warm start inside the set
    // would be returned as is.
    const double constraint_tol = 0.1 * kFeasibilityTolerance;
    projection_ = std::make_unique<ProjectionProgram<NU>>(barrier_count, lo, hi, xtol,
                                                          max_evaluations, constraint_tol);
    epigraph_ = std::make_unique<EpigraphProgram<NU>>(barrier_count, lo, hi, xtol, max_evaluations,
                                                      constraint_tol);
  } else {
    (void)xtol;
    (void)max_evaluations;
  }
}

template <int NU>
ConditionSolverT<NU>::~ConditionSolverT() = default;

template <int NU>
SolverRunT<NU> ConditionSolverT<NU>::project(const Condition* conditions, double eps,
                                             const Vec& u_perf, const Vec& start) {
  Run run;
  if constexpr (NU == 1) {
    // Exact: every margin's superlevel set is an interval, so the feasible
    // set is one too, and the projection is a clamp. No SLSQP.
    (void)start;
    const ScalarInterval feasible =
        feasible_interval(conditions, barrier_count(), eps, geometry_.lo()(0), geometry_.hi()(0));
    if (!feasible.empty()) {
      run.u(0) = std::min(feasible.hi, std::max(feasible.lo, u_perf(0)));
    } else {
      run.u(0) = maximize_min_margin_exact(conditions, barrier_count(), eps, geometry_.lo()(0),
                                           geometry_.hi()(0));
    }
    run.min_margin = min_margin(conditions, eps, run.u);
    return run;
  } else {
    Vec start_in_box = clip(start);
    if (!start_in_box.allFinite()) start_in_box = clip(Vec::Zero());
    std::array<double, NU> u;
    for (int a = 0; a < NU; ++a) u[static_cast<size_t>(a)] = start_in_box(a);
    const nlopt_result r = projection_->run(conditions, eps, u_perf, u);
    run.nlopt_code = static_cast<int>(r);
    run.evaluations = projection_->evaluations();
    run.u = clip(Eigen::Map<const Vec>(u.data()));
    run.solver_error = projection_->callback_failed() || (nlopt_failed(r) && r != NLOPT_FAILURE) ||
                       !run.u.allFinite();
    if (!run.u.allFinite()) run.u = start_in_box;
    run.min_margin = min_margin(conditions, eps, run.u);
    return run;
  }
}

template <int NU>
SolverRunT<NU> ConditionSolverT<NU>::maximize_min_margin(const Condition* conditions, double eps,
                                                         const Vec& start) {
  Run run;
  if constexpr (NU == 1) {
    // Exact: the smallest margin is concave piecewise linear; its maximum is
    // at a breakpoint, and all of them are enumerated. No SLSQP.
    if (barrier_count() == 0) {
      run.u = start.allFinite() ? clip(start) : clip(Vec::Zero());
    } else {
      run.u(0) = maximize_min_margin_exact(conditions, barrier_count(), eps, geometry_.lo()(0),
                                           geometry_.hi()(0));
    }
    run.min_margin = min_margin(conditions, eps, run.u);
    return run;
  } else {
    const Vec& lo = geometry_.lo();
    const Vec& hi = geometry_.hi();
    // Candidates: the start, 0 (where the norm has its kink), the corners,
    // and each barrier's own exact maximiser. With several barriers SLSQP on
    // the epigraph refines them; it can stop early, so it runs from the best
    // few candidates and the best end wins.
    constexpr int kCorners = 1 << NU;
    constexpr int kMaxCandidates = 2 + kCorners + 8;
    std::array<Vec, kMaxCandidates> cand;
    int n_cand = 0;
    cand[n_cand++] = clip(start);
    cand[n_cand++] = clip(Vec::Zero());
    if constexpr (NU == 2) {
      cand[n_cand++] = lo;
      cand[n_cand++] = hi;
      cand[n_cand++] = Vec(lo(0), hi(1));
      cand[n_cand++] = Vec(hi(0), lo(1));
    } else {
      for (int corner = 0; corner < kCorners; ++corner) {
        Vec u;
        for (int a = 0; a < NU; ++a) u(a) = (corner >> a) & 1 ? hi(a) : lo(a);
        cand[n_cand++] = u;
      }
    }
    for (int i = 0; i < barrier_count() && n_cand < kMaxCandidates; ++i) {
      cand[n_cand++] = maximize_single_margin(conditions[i], eps, lo, hi);
    }
    std::array<double, kMaxCandidates> margin;
    for (int k = 0; k < n_cand; ++k) {
      margin[k] = cand[k].allFinite() ? min_margin(conditions, eps, cand[k])
                                      : -std::numeric_limits<double>::infinity();
    }
    {
      const int best = static_cast<int>(std::max_element(margin.begin(), margin.begin() + n_cand) -
                                        margin.begin());
      run.u = cand[best];
      run.min_margin = margin[best];
    }
    // One barrier: its closed form above is the exact answer.
    if (barrier_count() <= 1) return run;

    epigraph_->begin(conditions, eps);
    constexpr int kStarts = 3;
    for (int k = 0; k < kStarts && k < n_cand; ++k) {
      // the k-th best remaining candidate
      const int pick = static_cast<int>(std::max_element(margin.begin(), margin.begin() + n_cand) -
                                        margin.begin());
      if (!std::isfinite(margin[pick])) break;
      std::array<double, NU + 1> z;
      for (int a = 0; a < NU; ++a) z[static_cast<size_t>(a)] = cand[pick](a);
      z[NU] = margin[pick];
      margin[pick] = -std::numeric_limits<double>::infinity();
      const nlopt_result r = epigraph_->run(z);
      run.nlopt_code = static_cast<int>(r);
      const Vec u = clip(Eigen::Map<const Vec>(z.data()));
      if (!u.allFinite()) continue;
      const double mm = min_margin(conditions, eps, u);
      if (mm > run.min_margin) {
        run.u = u;
        run.min_margin = mm;
      }
    }
    run.evaluations = epigraph_->evaluations();
    run.solver_error = epigraph_->callback_failed();
    return run;
  }
}

template class ConditionSolverT<1>;
template class ConditionSolverT<2>;
template class ConditionSolverT<3>;
template class ConditionSolverT<4>;

}  // namespace hocbf::filter
