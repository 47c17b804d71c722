#include "hocbf/filter/projection_cascade.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "hocbf/filter/exact_projection.hpp"
#include "hocbf/filter/interval_solutions.hpp"

namespace hocbf::filter {

template <int NU>
ProjectionCascade<NU>::ProjectionCascade(int barrier_count, const Vec& lo, const Vec& hi,
                                         double xtol, int max_evaluations, FilterSolver solver)
    : solver_(barrier_count, lo, hi, xtol, max_evaluations), projection_solver_(solver) {
  if (solver == FilterSolver::kExact && NU > kExactMaxInputDim) {
    throw std::invalid_argument("ProjectionCascade: the exact solver covers at most " +
                                std::to_string(kExactMaxInputDim) + " inputs");
  }
}

template <int NU>
CascadeResult<NU> ProjectionCascade<NU>::solve(const Condition* c, double eps, const Vec& u_perf,
                                               const Vec* warm_start) {
  using Run = SolverRunT<NU>;
  constexpr double kTol = kFeasibilityTolerance;
  ConditionSolverT<NU>& s = solver_;
  CascadeResult<NU> res;
  res.iterations = 0;
  const Vec u_box = s.clip(u_perf);

  bool finite = u_box.allFinite();
  for (int i = 0; i < s.barrier_count(); ++i) {
    finite = finite && std::isfinite(c[i].F) && c[i].G.allFinite() && std::isfinite(c[i].l_sum) &&
             std::isfinite(c[i].l_g);
  }
  if (!finite) {
    res.status = FilterStatus::kFailed;
    res.stage = FilterStage::kNotFinite;
    res.u = s.clip(Vec::Zero());
    return res;
  }

  if (s.min_margin(c, eps, u_box) >= 0.0) {
    res.status = FilterStatus::kSolved;  // the clipped u_perf is the optimum
    res.stage = FilterStage::kFastPath;
    res.u = u_box;
    return res;
  }

  if constexpr (NU == 1) {
    // Everything is exact for one input (interval_solutions.hpp); SLSQP never
    // runs and iterations stays 0.
    const ScalarInterval feasible =
        feasible_interval(c, s.barrier_count(), eps, s.lo()(0), s.hi()(0));
    if (!feasible.empty()) {
      res.u = s.project(c, eps, u_perf, u_box).u;
      res.status = FilterStatus::kSolved;
      res.stage = FilterStage::kExactProjection;
      return res;
    }
    // No input has every margin >= 0; within the tolerance the feasible set
    // is the least-violation input, or it is empty (exactly: proven).
    const Run least = s.maximize_min_margin(c, eps, u_box);
    res.u = least.u;
    if (least.min_margin >= -kTol) {
      res.status = FilterStatus::kSolved;
      res.stage = FilterStage::kLeastViolation;
    } else {
      res.status = FilterStatus::kInfeasible;
      res.stage = FilterStage::kProvenInfeasible;
    }
    return res;
  } else {
    if constexpr (NU == 2) {
      if (projection_solver_ == FilterSolver::kExact) {
        const ExactProjectionResult exact =
            exact_projection(c, s.barrier_count(), eps, u_perf, s.lo(), s.hi());
        if (exact.feasible) {
          if (s.min_margin(c, eps, exact.u) >= -kTol && s.satisfies_kkt(c, eps, u_perf, exact.u)) {
            res.u = exact.u;
            res.status = FilterStatus::kSolved;
            res.stage = FilterStage::kExactProjection;
            return res;
          }
          // Not certified (rounding at a degenerate point): SLSQP decides below.
        } else {
          // The enumeration is complete: no input in the box satisfies every
          // margin. Within the tolerance the feasible set may still be the
          // least-violation input (as in the SLSQP cascade).
          const Run least = s.maximize_min_margin(c, eps, u_box);
          res.iterations = least.evaluations;
          res.u = least.u;
          if (least.solver_error) {
            res.status = FilterStatus::kFailed;
            res.stage = FilterStage::kProvenInfeasible;
          } else if (least.min_margin >= -kTol) {
            res.u = s.polish(c, eps, u_perf, least.u);
            if (s.min_margin(c, eps, res.u) < -kTol) res.u = least.u;
            res.status = FilterStatus::kSolved;
            res.stage = FilterStage::kLeastViolation;
          } else {
            res.status = FilterStatus::kInfeasible;
            res.stage = FilterStage::kProvenInfeasible;
          }
          return res;
        }
      }
    }
    if (s.certainly_infeasible(c, eps)) {
      // Some barrier cannot be satisfied anywhere in the box (exact per
      // barrier): no SLSQP run can succeed, go straight to the fallback.
      const Run least = s.maximize_min_margin(c, eps, u_box);
      res.iterations = least.evaluations;
      res.status = least.solver_error ? FilterStatus::kFailed : FilterStatus::kInfeasible;
      res.stage = FilterStage::kProvenInfeasible;
      res.u = least.u;
      return res;
    }
    // SLSQP from the warm start; if that does not end at a certified
    // minimiser (SLSQP can stop early from a warm start), from the clipped
    // u_perf, then from the least-violation point. Among feasible ends the
    // lowest objective wins, so the answer is feasible whenever one was found.
    bool found = false, certified = false, error = false;
    double best_objective = std::numeric_limits<double>::infinity();
    // A certified end (KKT holds) beats an uncertified one; then the lower
    // objective wins. Each end is first polished by Newton on its active set.
    auto offer = [&](const Vec& raw, FilterStage stage) {
      const Vec u = s.polish(c, eps, u_perf, raw);
      if (s.min_margin(c, eps, u) < -kTol) return;
      const double objective = 0.5 * (u - u_perf).squaredNorm();
      const bool cert = s.satisfies_kkt(c, eps, u_perf, u);
      if ((cert && !certified) || (cert == certified && objective < best_objective)) {
        best_objective = objective;
        res.u = u;
        res.stage = stage;
        found = true;
        certified = cert;
      }
    };
    // SLSQP may end a hair outside (ROUNDOFF_LIMITED); such ends are kept and
    // repaired once a strictly feasible point is known.
    constexpr double kNearlyFeasible = 1e-4;
    std::array<Vec, 2> near_ends;
    int n_near = 0;
    auto consider = [&](const Run& run, FilterStage stage) {
      res.iterations += run.evaluations;
      error = error || run.solver_error;
      if (run.solver_error) return;
      if (run.min_margin < -kTol && run.min_margin >= -kNearlyFeasible && n_near < 2) {
        near_ends[static_cast<size_t>(n_near++)] = run.u;
      }
      offer(run.u, stage);
    };
    const Run warm = s.project(c, eps, u_perf, warm_start != nullptr ? *warm_start : u_box);
    consider(warm, FilterStage::kWarmProjection);
    // A cold restart helps when the warm run stopped early at a feasible point;
    // when it ended infeasible the least-violation problem decides first.
    if (!certified && warm_start != nullptr && found) {
      consider(s.project(c, eps, u_perf, u_box), FilterStage::kColdProjection);
    }
    if (!certified) {
      const Run least = s.maximize_min_margin(c, eps, found ? res.u : u_box);
      res.iterations += least.evaluations;
      error = error || least.solver_error;
      if (least.min_margin >= -kTol) {
        offer(least.u, FilterStage::kLeastViolation);
        for (int k = 0; k < n_near && !certified; ++k) {
          offer(s.repair(c, eps, near_ends[static_cast<size_t>(k)], least.u),
                FilterStage::kRepairedNearEnd);
        }
        // The retry starts at least.u. No repair of its end follows (there
        // was one, which never acted): NLopt's SLSQP evaluates its start first
        // and then returns the best point whose constraints hold within their
        // tolerance (0.1 kTol) once it has seen one. A repair needs
        // min margin(least.u) > 0, and then the retry ends with every margin
        // >= -0.1 kTol, never below -kTol where a repair would begin.
        if (!certified) {
          consider(s.project(c, eps, u_perf, least.u), FilterStage::kRetryFromLeastViolation);
        }
      } else if (!found) {
        res.status = error ? FilterStatus::kFailed : FilterStatus::kInfeasible;
        res.stage = FilterStage::kInfeasible;
        res.u = least.u;
      }
    }
    if (found) res.status = FilterStatus::kSolved;
    return res;
  }
}

const char* to_string(FilterStage stage) {
  switch (stage) {
    case FilterStage::kPassThrough:
      return "pass_through";
    case FilterStage::kNotFinite:
      return "not_finite";
    case FilterStage::kFastPath:
      return "fast_path";
    case FilterStage::kExactProjection:
      return "exact_projection";
    case FilterStage::kWarmProjection:
      return "warm_projection";
    case FilterStage::kColdProjection:
      return "cold_projection";
    case FilterStage::kLeastViolation:
      return "least_violation";
    case FilterStage::kRetryFromLeastViolation:
      return "retry_from_least_violation";
    case FilterStage::kRepairedNearEnd:
      return "repaired_near_end";
    case FilterStage::kProvenInfeasible:
      return "proven_infeasible";
    case FilterStage::kInfeasible:
      return "infeasible";
  }
  return "unknown";
}

template class ProjectionCascade<1>;
template class ProjectionCascade<2>;
template class ProjectionCascade<3>;
template class ProjectionCascade<4>;

}  // namespace hocbf::filter
