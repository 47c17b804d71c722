#pragma once
// The filter's two small problems over the input box, for NU inputs
// (1 <= NU <= kMaxInputDim):
//   projection:       argmin 1/2 |u - u_perf|^2  s.t. every margin >= 0
//   least violation:  argmax over the box of the smallest margin
// plus the geometry that certifies and refines their answers
// (margin_geometry.hpp). NU = 1 has exact closed forms and never runs an
// optimiser (interval_solutions.hpp). NU >= 2 uses NLopt LD_SLSQP
// (nlopt_programs.hpp), whose problems are created once, in the constructor,
// for a fixed number of barriers: a solve only sets the data the callbacks
// read, so our side of a solve allocates nothing. One solver per thread.
//
// Instantiated for NU = 1..4 in condition_solver.cpp; ConditionSolver is the
// unicycle's (NU = 2), whose results are those of the 2-input solver this
// generalises, bit for bit.
#include <memory>

#include "hocbf/filter/barrier_condition.hpp"
#include "hocbf/filter/margin_geometry.hpp"
#include "hocbf/types.hpp"

namespace hocbf::filter {

template <int NU>
class ProjectionProgram;
template <int NU>
class EpigraphProgram;

template <int NU>
struct SolverRunT {
  InputT<NU> u = InputT<NU>::Zero();  ///< in the box, finite
  double min_margin = 0.0;            ///< smallest margin at u
  int evaluations =
      0;  ///< objective evaluations (SLSQP iterations and line-search steps; 0 for NU = 1)
  int nlopt_code = 0;  ///< nlopt_result of the last nlopt_optimize (0 if none ran)
  bool solver_error =
      false;  ///< NLopt failed outright (invalid args, out of memory, a callback threw)
};

using SolverRun = SolverRunT<2>;

template <int NU>
class ConditionSolverT {
 public:
  using Vec = InputT<NU>;
  using Condition = BarrierConditionT<NU>;
  using Run = SolverRunT<NU>;

  /// Margins at or above -kFeasibilityTolerance count as satisfied.
  static constexpr double kFeasibilityTolerance = ::hocbf::filter::kFeasibilityTolerance;

  /// barrier_count >= 0 conditions (std::invalid_argument otherwise), box
  /// lo <= u <= hi, SLSQP x tolerance (relative and absolute) and evaluation
  /// limit (both unused for NU = 1).
  ConditionSolverT(int barrier_count, const Vec& lo, const Vec& hi, double xtol,
                   int max_evaluations);
  ~ConditionSolverT();
  ConditionSolverT(const ConditionSolverT&) = delete;
  ConditionSolverT& operator=(const ConditionSolverT&) = delete;

  int barrier_count() const { return geometry_.barrier_count(); }
  const Vec& lo() const { return geometry_.lo(); }
  const Vec& hi() const { return geometry_.hi(); }
  const MarginGeometry<NU>& geometry() const { return geometry_; }
  Vec clip(const Vec& u) const { return geometry_.clip(u); }
  /// The smallest margin at u (+inf with no barriers).
  double min_margin(const Condition* conditions, double eps, const Vec& u) const {
    return geometry_.min_margin(conditions, eps, u);
  }

  /// First-order optimality of u for the projection problem (see
  /// MarginGeometry::satisfies_kkt): certifies the minimiser, which SLSQP
  /// does not (it can stop early, ROUNDOFF_LIMITED from a warm start).
  bool satisfies_kkt(const Condition* conditions, double eps, const Vec& u_perf,
                     const Vec& u) const {
    return geometry_.satisfies_kkt(conditions, eps, u_perf, u);
  }

  /// argmin 1/2 ||u - u_perf||^2 s.t. every margin >= 0 and the box.
  /// NU >= 2: SLSQP from `start` (clipped; 0 if not finite), its end clipped
  /// to the box; min_margin < 0 says it ended outside the set. NU = 1: exact,
  /// the clamp of u_perf to the feasible interval, `start` unused; when no
  /// input satisfies every margin, the least-violation input (min_margin < 0).
  Run project(const Condition* conditions, double eps, const Vec& u_perf, const Vec& start);

  /// Newton refinement of an end on the active set it suggests (see
  /// MarginGeometry::polish); u itself when no refinement is certified.
  Vec polish(const Condition* conditions, double eps, const Vec& u_perf, const Vec& u) const {
    return geometry_.polish(conditions, eps, u_perf, u);
  }

  /// True only when provably no input in the box satisfies every condition
  /// (see MarginGeometry::certainly_infeasible: exact for NU = 1; for NU >= 2
  /// some barrier alone is violated on the whole box).
  bool certainly_infeasible(const Condition* conditions, double eps) const {
    return geometry_.certainly_infeasible(conditions, eps);
  }

  /// Moves a nearly feasible u towards a strictly feasible `inside` just far
  /// enough that every margin is >= 0 (see MarginGeometry::repair).
  Vec repair(const Condition* conditions, double eps, const Vec& u, const Vec& inside) const {
    return geometry_.repair(conditions, eps, u, inside);
  }

  /// argmax over the box of the smallest margin (the least-violation input).
  /// NU = 1: exact, by enumeration of the breakpoints, `start` unused (but
  /// returned, clipped, with no barriers). NU >= 2: exact with one barrier
  /// (maximize_single_margin); with several, the epigraph problem
  /// max s s.t. margin_i(u) >= s by SLSQP from the best three of `start`, 0,
  /// the box corners and the first 8 barriers' own maximisers: a lower bound
  /// of the maximum, which SLSQP can miss when it stops early.
  Run maximize_min_margin(const Condition* conditions, double eps, const Vec& start);

 private:
  MarginGeometry<NU> geometry_;
  std::unique_ptr<ProjectionProgram<NU>> projection_;  // null for NU = 1
  std::unique_ptr<EpigraphProgram<NU>> epigraph_;      // null for NU = 1
};

using ConditionSolver = ConditionSolverT<2>;

}  // namespace hocbf::filter
