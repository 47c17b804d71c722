#pragma once
// The CBF-QP family (cbf, hocbf, mr-cbf, ho-mr-cbf): one implementation, since
// they differ only in eps (0 for the plain filters) and in the relative degree
// the chain finds. u_safe = argmin 1/2 ||u - u_perf||^2 s.t. every margin >= 0
// and the box (docs/math.md), for system Sys.
//
// Per solve: the conditions are computed into preallocated storage and the
// fallback cascade (projection_cascade.hpp) answers, with the stage that
// produced the answer; when no input in the box satisfies every condition,
// filter.on_infeasible picks the input.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "hocbf/filter/condition_solver.hpp"
#include "hocbf/filter/filter_settings.hpp"
#include "hocbf/filter/projection_cascade.hpp"
#include "hocbf/filter/safety_filter.hpp"
#include "hocbf/filter/system_filter_problem.hpp"
#include "hocbf/model/system_traits.hpp"

namespace hocbf::filter {

template <class Sys>
class BarrierSafetyFilterT final : public SafetyFilter {
 public:
  using Problem = SystemFilterProblem<Sys>;
  using StateFixed = typename Problem::StateFixed;
  using InputFixed = typename Problem::InputFixed;
  using Condition = typename Problem::Condition;
  using Solver = typename Problem::Solver;

  /// The settings must have passed validate_filter. control_period: the brake
  /// fallback decelerates over it.
  BarrierSafetyFilterT(const Sys& sys, const std::vector<barrier::AnyBarrier>& barriers,
                       const FilterSettings& settings, const model::InputBounds& bounds,
                       const StateVector& probe_center, double control_period)
      : sys_(sys),
        problem_(sys, barriers, settings, bounds, probe_center),
        cascade_(problem_.barrier_count(), problem_.lower(), problem_.upper(), settings.tolerance,
                 settings.max_iterations, settings.solver),
        conditions_(static_cast<size_t>(problem_.barrier_count())),
        eps_(problem_.filter_epsilon()),
        on_infeasible_(settings.on_infeasible),
        control_period_(control_period) {
    result_.margins.assign(conditions_.size(), 0.0);
  }
  BarrierSafetyFilterT(const BarrierSafetyFilterT&) = delete;
  BarrierSafetyFilterT& operator=(const BarrierSafetyFilterT&) = delete;

  const FilterResult& filter(const StateVector& x_hat, const InputVector& u_perf) override;
  void reset() override { has_previous_ = false; }
  /// The robust types take EPS (the others keep 0, as filter_epsilon()).
  void set_epsilon(double eps) override {
    if (problem_.robust()) eps_ = eps;
  }
  void set_time(double t) override { problem_.set_time(t); }

  const Problem& problem() const { return problem_; }
  double epsilon() const { return eps_; }

 private:
  InputFixed fallback(const StateFixed& x_hat, const InputFixed& u_box,
                      const InputFixed& least_violation) const;

  Sys sys_;
  Problem problem_;
  ProjectionCascade<Problem::kU> cascade_;
  std::vector<Condition> conditions_;
  FilterResult result_;
  InputFixed previous_ = InputFixed::Zero();
  bool has_previous_ = false;
  double eps_;
  OnInfeasible on_infeasible_;
  double control_period_;
};

template <class Sys>
typename BarrierSafetyFilterT<Sys>::InputFixed BarrierSafetyFilterT<Sys>::fallback(
    const StateFixed& x_hat, const InputFixed& u_box, const InputFixed& least_violation) const {
  switch (on_infeasible_) {
    case OnInfeasible::kPerformance:
      return u_box;
    case OnInfeasible::kBrake:
      if constexpr (model::kHasSpeed<Sys>) {
        // (an expression system has speed<S>() but may declare no speed)
        if (!model::has_speed(sys_)) return cascade_.solver().clip(InputFixed::Zero());
        // Bring the speed s to 0 within one control period with the least
        // input: s' = Lf s + Lg s u = -s / period (the unicycle: a = -v /
        // period, omega = 0), clipped to the box.
        if (!x_hat.allFinite()) return cascade_.solver().clip(InputFixed::Zero());
        using D = barrier::Dual<double>;
        const auto directional = [&](const StateFixed& dir) {
          typename Sys::template StateT<D> xd;
          for (int i = 0; i < Sys::kStateDim; ++i) xd(i) = D(x_hat(i), dir(i));
          return sys_.template speed<D>(xd).d;
        };
        const double s = sys_.template speed<double>(x_hat);
        const double lf = directional(sys_.template drift<double>(x_hat));
        const auto g = sys_.template input_matrix<double>(x_hat);
        InputFixed lg;
        for (int j = 0; j < Sys::kInputDim; ++j) lg(j) = directional(StateFixed(g.col(j)));
        const double period = control_period_ > 0.0 ? control_period_ : 1.0;
        const double n2 = lg.squaredNorm();
        if (!(n2 > 0.0)) return cascade_.solver().clip(InputFixed::Zero());
        return cascade_.solver().clip(InputFixed(-lg * ((s / period + lf) / n2)));
      } else {
        // No speed to bring down: the input nearest zero in the box.
        (void)x_hat;
        return cascade_.solver().clip(InputFixed::Zero());
      }
    case OnInfeasible::kLeastViolation:
      break;
  }
  return least_violation;
}

template <class Sys>
const FilterResult& BarrierSafetyFilterT<Sys>::filter(const StateVector& x_hat_in,
                                                      const InputVector& u_perf_in) {
  const StateFixed x_hat = x_hat_in;
  const InputFixed u_perf = u_perf_in;
  FilterResult& r = result_;
  r.iterations = 0;
  const InputFixed u_box = cascade_.solver().clip(u_perf);

  CascadeResult<Problem::kU> out;  // kFailed, kNotFinite unless solved below
  if (x_hat.allFinite() && u_box.allFinite()) {
    problem_.conditions(x_hat, eps_, conditions_.data());
    out = cascade_.solve(conditions_.data(), eps_, u_perf, has_previous_ ? &previous_ : nullptr);
  }
  if (out.stage == FilterStage::kNotFinite) {
    // Nothing sensible can be solved; stay in the box with the mildest input.
    r.status = FilterStatus::kFailed;
    r.stage = FilterStage::kNotFinite;
    const InputFixed zero = cascade_.solver().clip(InputFixed::Zero());
    r.u = u_box.allFinite() ? fallback(x_hat, u_box, zero) : zero;
    std::fill(r.margins.begin(), r.margins.end(), std::numeric_limits<double>::quiet_NaN());
    return r;
  }
  r.status = out.status;
  r.stage = out.stage;
  r.iterations = out.iterations;
  const InputFixed u = out.status == FilterStatus::kSolved ? out.u : fallback(x_hat, u_box, out.u);
  for (size_t i = 0; i < conditions_.size(); ++i) {
    r.margins[i] = condition_margin(conditions_[i], eps_, u);
  }
  r.u = u;
  previous_ = u;
  has_previous_ = true;
  return r;
}

/// The paper's robot.
using BarrierSafetyFilter = BarrierSafetyFilterT<model::Unicycle>;

}  // namespace hocbf::filter
