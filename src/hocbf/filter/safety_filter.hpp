#pragma once
// The safety filter: u_safe = argmin 1/2 ||u - u_perf||^2 subject to every
// barrier's (robust) HOCBF condition and the input box (DESIGN.md section 1).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "hocbf/config/diagnostics.hpp"
#include "hocbf/config/scenario.hpp"
#include "hocbf/filter/filter_outcome.hpp"
#include "hocbf/types.hpp"

namespace hocbf::filter {

struct FilterResult {
  Input u = Input::Zero();  ///< always inside the input box, never NaN
  FilterStatus status = FilterStatus::kSolved;
  /// Which step of the solve produced u (or found that no input satisfies
  /// every condition); filter_outcome.hpp and docs/filters.md list them.
  FilterStage stage = FilterStage::kFastPath;
  /// SLSQP objective evaluations of this solve (0: no iterative solve ran).
  int iterations = 0;
  /// Each barrier's margin c_i(x_hat, u) - eps (L_sum + L_g ||u||) at u, in obstacle order.
  std::vector<double> margins;
};

class SafetyFilter {
 public:
  virtual ~SafetyFilter() = default;
  /// Filters u_perf at estimate x_hat. The reference stays valid until the next call.
  virtual const FilterResult& filter(const Eigen::Ref<const State>& x_hat,
                                     const Eigen::Ref<const Input>& u_perf) = 0;
  /// Forget the warm start (a new run starts).
  virtual void reset() = 0;
};

/// The filter selected by scenario.filter.type (kNone passes u_perf through).
/// The scenario must have passed validate_filter.
std::unique_ptr<SafetyFilter> make_safety_filter(const config::Scenario& scenario);

/// Checks that need the math: the filter type applies to the barriers' relative
/// degree, penalty list lengths match it, the start lies in every S_i (an error
/// unless filter.allow_unsafe_start, then a warning). Errors name the key path.
void validate_filter(const config::Scenario& scenario, config::Diagnostics& diagnostics);

}  // namespace hocbf::filter
