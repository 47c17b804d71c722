#pragma once
// The fallback cascade of the CBF-QP family: from the conditions at one
// estimate to one answer of
//   u* = argmin 1/2 |u - u_perf|^2  s.t.  every margin >= 0,  lo <= u <= hi
// with the stage that produced it (docs/filters.md, "Solver and fallback
// cascade"). In order:
//   not finite      a condition or clip(u_perf) is not finite: failed
//   fast path       clip(u_perf) satisfies every condition: it is u*
//                   (the objective is separable, so clipping minimises it over the box)
//   NU = 1          exact: the clamp of u_perf to the feasible interval
//                   (exact projection); if that is empty the exact least-violation
//                   input, solved when its smallest margin is >= -1e-8 (least
//                   violation), else proven infeasible. No SLSQP.
//   exact (NU = 2)  filter.solver: exact: the exact active-set solve
//                   (exact_projection.hpp), KKT-certified (exact projection); when
//                   it finds no feasible input, the least-violation input: solved
//                   when its smallest margin is >= -1e-8 (least violation), else
//                   proven infeasible. An uncertified answer (never seen) goes on
//                   to SLSQP below.
//   NU >= 2         proven infeasible when some barrier alone cannot hold in the box;
//                   else SLSQP from the warm start (warm projection); from clip(u_perf)
//                   when the warm run ended feasible but uncertified (cold projection);
//                   then, if still uncertified, the least-violation input: negative
//                   smallest margin and no feasible end means infeasible, otherwise it
//                   is offered itself (least violation), ends that stopped a hair
//                   outside are moved inside towards it (repaired near end), and SLSQP
//                   restarts from it (retry from least violation).
// Every end is polished (Newton on its active set) before it is offered; a
// KKT-certified end beats an uncertified one, then the lower objective wins.
#include "hocbf/filter/condition_solver.hpp"
#include "hocbf/filter/filter_outcome.hpp"
#include "hocbf/filter/filter_settings.hpp"

namespace hocbf::filter {

template <int NU>
struct CascadeResult {
  /// kSolved: the answer (in the box, every margin >= -1e-8). Otherwise the
  /// least-violation input found (clip(0) for kNotFinite), to which the
  /// caller applies its own fallback.
  InputT<NU> u = InputT<NU>::Zero();
  FilterStatus status = FilterStatus::kFailed;
  FilterStage stage = FilterStage::kNotFinite;
  int iterations = 0;  ///< SLSQP objective evaluations over every run (0 for NU = 1)
};

template <int NU>
class ProjectionCascade {
 public:
  using Vec = InputT<NU>;
  using Condition = BarrierConditionT<NU>;

  /// As ConditionSolverT: barrier_count conditions, the box, SLSQP tolerance
  /// and evaluation limit; the projection solver (kExact needs NU <=
  /// kExactMaxInputDim, std::invalid_argument otherwise).
  ProjectionCascade(int barrier_count, const Vec& lo, const Vec& hi, double xtol,
                    int max_evaluations, FilterSolver solver = FilterSolver::kSlsqp);

  /// One solve. `conditions` holds barrier_count() entries; `warm_start` is
  /// the previous solution, or null for none (then SLSQP starts from
  /// clip(u_perf) and the cold restart is skipped). Allocates nothing.
  CascadeResult<NU> solve(const Condition* conditions, double eps, const Vec& u_perf,
                          const Vec* warm_start);

  int barrier_count() const { return solver_.barrier_count(); }
  FilterSolver projection_solver() const { return projection_solver_; }
  ConditionSolverT<NU>& solver() { return solver_; }
  const ConditionSolverT<NU>& solver() const { return solver_; }

 private:
  ConditionSolverT<NU> solver_;
  FilterSolver projection_solver_;
};

}  // namespace hocbf::filter
