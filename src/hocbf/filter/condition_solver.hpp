#pragma once
// The two small nonlinear programs behind the filter, solved with NLopt
// LD_SLSQP (exact gradients, the input box as bounds, one inequality per
// barrier). Both NLopt problems are created once, in the constructor, for a
// fixed number of barriers; a solve only sets the data the callbacks read, so
// our side of a solve allocates nothing.
#include <memory>

#include "hocbf/filter/barrier_condition.hpp"
#include "hocbf/types.hpp"

namespace hocbf::filter {

struct SolverRun {
  Input u = Input::Zero();  ///< in the box, finite
  double min_margin = 0.0;  ///< smallest margin at u
  int evaluations = 0;      ///< objective evaluations (SLSQP iterations and line-search steps)
  int nlopt_code = 0;       ///< nlopt_result of the last nlopt_optimize (0 if none ran)
  bool solver_error =
      false;  ///< NLopt failed outright (invalid args, out of memory, a callback threw)
};

class ConditionSolver {
 public:
  /// Margins at or above -kFeasibilityTolerance count as satisfied.
  static constexpr double kFeasibilityTolerance = 1e-8;

  /// barrier_count >= 0 conditions, box lo <= u <= hi, SLSQP x tolerance
  /// (relative and absolute) and evaluation limit.
  ConditionSolver(int barrier_count, const Input& lo, const Input& hi, double xtol,
                  int max_evaluations);
  ~ConditionSolver();
  ConditionSolver(const ConditionSolver&) = delete;
  ConditionSolver& operator=(const ConditionSolver&) = delete;

  int barrier_count() const;
  Input clip(const Input& u) const;
  /// The smallest margin at u (+inf with no barriers).
  double min_margin(const BarrierCondition* conditions, double eps, const Input& u) const;

  /// First-order optimality of u for the projection problem: u - u_perf is a
  /// nonnegative combination of the active constraints' normals (margins within
  /// 1e-7 of 0, bounds within 1e-12) up to 1e-8 (1 + ||u - u_perf||). The
  /// problem is convex, so this certifies the minimiser. SLSQP can stop early
  /// (ROUNDOFF_LIMITED from a warm start), which this catches.
  bool satisfies_kkt(const BarrierCondition* conditions, double eps, const Input& u_perf,
                     const Input& u) const;

  /// argmin 1/2 ||u - u_perf||^2 s.t. every margin >= 0 and the box, from `start`.
  SolverRun project(const BarrierCondition* conditions, double eps, const Input& u_perf,
                    const Input& start);

  /// argmax over the box of the smallest margin (the least-violation input): the
  /// epigraph problem max s s.t. margin_i(u) >= s. Exact (closed form) for
  /// one barrier; for several, SLSQP from the best three of `start`, 0, the
  /// box corners and each barrier's own maximiser.
  /// Newton refinement of an SLSQP end on the active set it suggests (margins
  /// within 1e-6 of 0, bounds within 1e-9): the stationary point of the
  /// Lagrangian with one active margin, or the intersection of an active
  /// margin with a bound or with a second margin. Returns u itself when no
  /// refinement is feasible and certified (satisfies_kkt).
  Input polish(const BarrierCondition* conditions, double eps, const Input& u_perf,
               const Input& u) const;

  /// True when some barrier's margin is below -kFeasibilityTolerance on the
  /// whole box (each barrier's maximum is exact, in closed form): then no input
  /// satisfies every condition. With one barrier, false means feasible.
  bool certainly_infeasible(const BarrierCondition* conditions, double eps) const;

  /// Moves a nearly feasible u (smallest margin slightly below 0) towards a
  /// strictly feasible `inside` just far enough that every margin is >= 0:
  /// the margins are concave, so along the segment they lie above the chord.
  Input repair(const BarrierCondition* conditions, double eps, const Input& u,
               const Input& inside) const;

  SolverRun maximize_min_margin(const BarrierCondition* conditions, double eps, const Input& start);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hocbf::filter
