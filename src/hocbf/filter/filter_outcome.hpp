#pragma once
// What a filter solve reports besides the input: whether the conditions hold
// (FilterStatus) and which step of the solve produced the answer
// (FilterStage; docs/filters.md, "Solver and fallback cascade").

namespace hocbf::filter {

enum class FilterStatus {
  kSolved,      ///< every barrier's condition holds at the returned input
  kInfeasible,  ///< no input in the box satisfies every condition: the fallback was used
  kFailed,      ///< the solver failed: the fallback was used
};

/// The step of ProjectionCascade that produced the answer (for kSolved) or
/// decided that there is none (kInfeasible / kFailed).
enum class FilterStage {
  kPassThrough,      ///< filter.type none: u_perf clipped to the box, no condition evaluated
  kNotFinite,        ///< the estimate, u_perf or a condition was not finite (kFailed)
  kFastPath,         ///< clip(u_perf) satisfies every condition: it is the optimum, no solve
  kExactProjection,  ///< the exact projection: NU = 1 onto an interval in closed form; NU = 2
                     ///< with filter.solver: exact, the active-set solve (exact_projection.hpp)
  kWarmProjection,   ///< SLSQP from the warm start (the previous solution, else clip(u_perf))
  kColdProjection,   ///< SLSQP from clip(u_perf) after the warm run stopped uncertified
  kLeastViolation,   ///< the least-violation input itself (polished): the feasible set is
                     ///< (numerically) that point, or every projection run failed
  kRetryFromLeastViolation,  ///< SLSQP restarted from the (feasible) least-violation input
  kRepairedNearEnd,          ///< a projection end a hair outside the set, moved inside, polished
  kProvenInfeasible,         ///< some barrier is violated on the whole box (exact bound), no SLSQP
  kInfeasible,               ///< no feasible end found and the least violation is negative
};

/// A short lower-case name ("fast_path", ...) for logs and tests.
const char* to_string(FilterStage stage);

}  // namespace hocbf::filter
