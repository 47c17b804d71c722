#include "hocbf/filter/barrier_safety_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hocbf::filter {

BarrierSafetyFilter::BarrierSafetyFilter(const config::Scenario& scenario)
    : problem_(scenario),
      cascade_(problem_.barrier_count(), scenario.input_bounds.lo, scenario.input_bounds.hi,
               scenario.filter.tolerance, scenario.filter.max_iterations),
      conditions_(static_cast<size_t>(problem_.barrier_count())),
      eps_(problem_.filter_epsilon()),
      on_infeasible_(scenario.filter.on_infeasible),
      control_period_(scenario.simulation.control_period) {
  result_.margins.assign(conditions_.size(), 0.0);
}

Input BarrierSafetyFilter::fallback(const State& x_hat, const Input& u_box,
                                    const Input& least_violation) const {
  switch (on_infeasible_) {
    case config::OnInfeasible::kPerformance:
      return u_box;
    case config::OnInfeasible::kBrake: {
      // Decelerate towards v = 0 within one control period, hold the heading.
      const double v = std::isfinite(x_hat(2)) ? x_hat(2) : 0.0;
      const double period = control_period_ > 0.0 ? control_period_ : 1.0;
      return cascade_.solver().clip(Input(-v / period, 0.0));
    }
    case config::OnInfeasible::kLeastViolation:
      break;
  }
  return least_violation;
}

const FilterResult& BarrierSafetyFilter::filter(const Eigen::Ref<const State>& x_hat_in,
                                                const Eigen::Ref<const Input>& u_perf_in) {
  const State x_hat = x_hat_in;
  const Input u_perf = u_perf_in;
  FilterResult& r = result_;
  r.iterations = 0;
  const Input u_box = cascade_.solver().clip(u_perf);

  CascadeResult<kInputDim> out;  // kFailed, kNotFinite unless solved below
  if (x_hat.allFinite() && u_box.allFinite()) {
    problem_.conditions(x_hat, eps_, conditions_.data());
    out = cascade_.solve(conditions_.data(), eps_, u_perf, has_previous_ ? &previous_ : nullptr);
  }
  if (out.stage == FilterStage::kNotFinite) {
    // Nothing sensible can be solved; stay in the box with the mildest input.
    r.status = FilterStatus::kFailed;
    r.stage = FilterStage::kNotFinite;
    const Input zero = cascade_.solver().clip(Input::Zero());
    r.u = u_box.allFinite() ? fallback(x_hat, u_box, zero) : zero;
    std::fill(r.margins.begin(), r.margins.end(), std::numeric_limits<double>::quiet_NaN());
    return r;
  }
  r.status = out.status;
  r.stage = out.stage;
  r.iterations = out.iterations;
  r.u = out.status == FilterStatus::kSolved ? out.u : fallback(x_hat, u_box, out.u);
  for (size_t i = 0; i < conditions_.size(); ++i) {
    r.margins[i] = condition_margin(conditions_[i], eps_, r.u);
  }
  previous_ = r.u;
  has_previous_ = true;
  return r;
}

}  // namespace hocbf::filter
