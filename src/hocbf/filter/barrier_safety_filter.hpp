#pragma once
// The CBF-QP family (cbf, hocbf, mr-cbf, ho-mr-cbf): one implementation, since
// they differ only in eps (0 for the plain filters) and in the relative degree
// the chain finds. u_safe = argmin 1/2 ||u - u_perf||^2 s.t. every margin >= 0
// and the box (docs/math.md), for system Sys.
//
// Per solve: the conditions are computed into preallocated storage; if the
// clipped u_perf already satisfies them it is the optimum (the objective is
// separable, so clipping is the minimiser over the box) and SLSQP is skipped;
// otherwise SLSQP runs from the previous solution. When SLSQP ends infeasible
// the least-violation problem decides: a positive smallest margin means the
// problem was feasible after all (SLSQP is retried from that feasible point),
// a negative one means infeasible and filter.on_infeasible picks the input.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "hocbf/filter/condition_solver.hpp"
#include "hocbf/filter/filter_settings.hpp"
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
        solver_(problem_.barrier_count(), problem_.lower(), problem_.upper(), settings.tolerance,
                settings.max_iterations),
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

  const Problem& problem() const { return problem_; }
  double epsilon() const { return eps_; }

 private:
  InputFixed fallback(const StateFixed& x_hat, const InputFixed& u_box,
                      const InputFixed& least_violation) const;

  Sys sys_;
  Problem problem_;
  Solver solver_;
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
        // Bring the speed s to 0 within one control period with the least
        // input: s' = Lf s + Lg s u = -s / period (the unicycle: a = -v /
        // period, omega = 0), clipped to the box.
        if (!x_hat.allFinite()) return solver_.clip(InputFixed::Zero());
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
        if (!(n2 > 0.0)) return solver_.clip(InputFixed::Zero());
        return solver_.clip(InputFixed(-lg * ((s / period + lf) / n2)));
      } else {
        // No speed to bring down: the input nearest zero in the box.
        (void)x_hat;
        return solver_.clip(InputFixed::Zero());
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
  constexpr double kTol = Solver::kFeasibilityTolerance;
  FilterResult& r = result_;
  r.iterations = 0;
  const InputFixed u_box = solver_.clip(u_perf);
  InputFixed u_out = u_box;

  bool finite = x_hat.allFinite() && u_box.allFinite();
  if (finite) {
    problem_.conditions(x_hat, eps_, conditions_.data());
    for (const Condition& c : conditions_) {
      finite = finite && std::isfinite(c.F) && c.G.allFinite() && std::isfinite(c.l_sum) &&
               std::isfinite(c.l_g);
    }
  }
  const Condition* c = conditions_.data();
  if (!finite) {
    // Nothing sensible can be solved; stay in the box with the mildest input.
    r.status = FilterStatus::kFailed;
    u_out = u_box.allFinite() ? fallback(x_hat, u_box, solver_.clip(InputFixed::Zero()))
                              : solver_.clip(InputFixed::Zero());
    r.u = u_out;
    std::fill(r.margins.begin(), r.margins.end(), std::numeric_limits<double>::quiet_NaN());
    return r;
  }

  if (solver_.min_margin(c, eps_, u_box) >= 0.0) {
    r.status = FilterStatus::kSolved;  // the clipped u_perf is the optimum
    u_out = u_box;
  } else if (solver_.certainly_infeasible(c, eps_)) {
    // Some barrier cannot be satisfied anywhere in the box (exact per barrier):
    // no SLSQP run can succeed, go straight to the fallback.
    const auto least = solver_.maximize_min_margin(c, eps_, u_box);
    r.iterations = least.evaluations;
    r.status = least.solver_error ? FilterStatus::kFailed : FilterStatus::kInfeasible;
    u_out = fallback(x_hat, u_box, least.u);
  } else {
    // SLSQP from the previous solution; if that does not end at a certified
    // minimiser (SLSQP can stop early from a warm start), from the clipped
    // u_perf, then from the least-violation point. Among feasible ends the
    // lowest objective wins, so the answer is feasible whenever one was found.
    bool found = false, certified = false, error = false;
    double best_objective = std::numeric_limits<double>::infinity();
    // A certified end (KKT holds) beats an uncertified one; then the lower
    // objective wins. Each end is first polished by Newton on its active set.
    auto offer = [&](const InputFixed& raw) {
      const InputFixed u = solver_.polish(c, eps_, u_perf, raw);
      if (solver_.min_margin(c, eps_, u) < -kTol) return;
      const double objective = 0.5 * (u - u_perf).squaredNorm();
      const bool cert = solver_.satisfies_kkt(c, eps_, u_perf, u);
      if ((cert && !certified) || (cert == certified && objective < best_objective)) {
        best_objective = objective;
        u_out = u;
        found = true;
        certified = cert;
      }
    };
    // SLSQP may end a hair outside (ROUNDOFF_LIMITED); such ends are kept and
    // repaired once a strictly feasible point is known.
    constexpr double kNearlyFeasible = 1e-4;
    std::array<InputFixed, 2> near_ends;
    int n_near = 0;
    auto consider = [&](const auto& run) {
      r.iterations += run.evaluations;
      error = error || run.solver_error;
      if (run.solver_error) return;
      if (run.min_margin < -kTol && run.min_margin >= -kNearlyFeasible && n_near < 2) {
        near_ends[n_near++] = run.u;
      }
      offer(run.u);
    };
    const auto warm = solver_.project(c, eps_, u_perf, has_previous_ ? previous_ : u_box);
    consider(warm);
    // A cold restart helps when the warm run stopped early at a feasible point;
    // when it ended infeasible the least-violation problem decides first.
    if (!certified && has_previous_ && found) consider(solver_.project(c, eps_, u_perf, u_box));
    if (!certified) {
      const auto least = solver_.maximize_min_margin(c, eps_, found ? u_out : u_box);
      r.iterations += least.evaluations;
      error = error || least.solver_error;
      if (least.min_margin >= -kTol) {
        offer(least.u);
        for (int k = 0; k < n_near && !certified; ++k) {
          offer(solver_.repair(c, eps_, near_ends[k], least.u));
        }
        if (!certified) {
          const auto retry = solver_.project(c, eps_, u_perf, least.u);
          consider(retry);
          if (!certified && retry.min_margin < -kTol)
            offer(solver_.repair(c, eps_, retry.u, least.u));
        }
      } else if (!found) {
        r.status = error ? FilterStatus::kFailed : FilterStatus::kInfeasible;
        u_out = fallback(x_hat, u_box, least.u);
      }
    }
    if (found) r.status = FilterStatus::kSolved;
  }
  for (size_t i = 0; i < conditions_.size(); ++i) {
    r.margins[i] = condition_margin(conditions_[i], eps_, u_out);
  }
  r.u = u_out;
  previous_ = u_out;
  has_previous_ = true;
  return r;
}

/// The paper's robot.
using BarrierSafetyFilter = BarrierSafetyFilterT<model::Unicycle>;

}  // namespace hocbf::filter
