#pragma once
// The safety filter: u_safe = argmin 1/2 ||u - u_perf||^2 subject to every
// barrier's (robust) HOCBF condition and the input box (docs/math.md).
// Implementations are templated on the system (barrier_safety_filter.hpp) and
// built by the system registry (systems/).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "hocbf/filter/filter_outcome.hpp"
#include "hocbf/model/input_bounds.hpp"
#include "hocbf/types.hpp"

namespace hocbf::filter {

struct FilterResult {
  InputVector u;  ///< always inside the input box, never NaN
  FilterStatus status = FilterStatus::kSolved;
  /// Which step of the solve produced u (or found that no input satisfies
  /// every condition); filter_outcome.hpp and docs/filters.md list them.
  FilterStage stage = FilterStage::kFastPath;
  /// SLSQP objective evaluations of this solve (0: no iterative solve ran).
  int iterations = 0;
  /// Each barrier's margin c_i(x_hat, u) - eps (L_sum + L_g ||u||) at u, in barrier order.
  std::vector<double> margins;
};

class SafetyFilter {
 public:
  virtual ~SafetyFilter() = default;
  /// Filters u_perf at estimate x_hat. The reference stays valid until the next call.
  virtual const FilterResult& filter(const StateVector& x_hat, const InputVector& u_perf) = 0;
  /// Forget the warm start (a new run starts).
  virtual void reset() = 0;
  /// The eps of the next solves (filter.epsilon from the estimator's
  /// covariance); a filter that assumes no error bound ignores it.
  virtual void set_epsilon(double eps) { (void)eps; }
  /// The time of the next solves (s): a barrier that depends on time (a
  /// moving obstacle) is evaluated at it. 0 until set; a filter without such
  /// barriers ignores it.
  virtual void set_time(double t) { (void)t; }
};

/// filter.type: none. The input is only clipped to the box, which keeps the
/// FilterResult promise (always in the box); no barrier is evaluated.
class PassThroughFilter final : public SafetyFilter {
 public:
  explicit PassThroughFilter(const model::InputBounds& b) : bounds_(b) {}
  const FilterResult& filter(const StateVector& /*x_hat*/, const InputVector& u) override {
    result_.u = u.allFinite() ? bounds_.clip(u) : bounds_.clip(InputVector::Zero(u.size()));
    result_.status = u.allFinite() ? FilterStatus::kSolved : FilterStatus::kFailed;
    result_.stage = FilterStage::kPassThrough;
    return result_;
  }
  void reset() override {}

 private:
  model::InputBounds bounds_;
  FilterResult result_;
};

}  // namespace hocbf::filter
