#pragma once
// The CBF-QP family (cbf, hocbf, mr-cbf, ho-mr-cbf): one implementation, since
// they differ only in eps (0 for the plain filters) and in the relative degree
// the chain finds. u_safe = argmin 1/2 ||u - u_perf||^2 s.t. every margin >= 0
// and the box (DESIGN.md section 1).
//
// Per solve: the conditions are computed into preallocated storage; if the
// clipped u_perf already satisfies them it is the optimum (the objective is
// separable, so clipping is the minimiser over the box) and SLSQP is skipped;
// otherwise SLSQP runs from the previous solution. When SLSQP ends infeasible
// the least-violation problem decides: a positive smallest margin means the
// problem was feasible after all (SLSQP is retried from that feasible point),
// a negative one means infeasible and filter.on_infeasible picks the input.
#include <vector>

#include "hocbf/filter/condition_solver.hpp"
#include "hocbf/filter/filter_problem.hpp"
#include "hocbf/filter/safety_filter.hpp"

namespace hocbf::filter {

class BarrierSafetyFilter final : public SafetyFilter {
 public:
  /// The scenario must have passed validate_filter.
  explicit BarrierSafetyFilter(const config::Scenario& scenario);
  BarrierSafetyFilter(const BarrierSafetyFilter&) = delete;
  BarrierSafetyFilter& operator=(const BarrierSafetyFilter&) = delete;

  const FilterResult& filter(const Eigen::Ref<const State>& x_hat,
                             const Eigen::Ref<const Input>& u_perf) override;
  void reset() override { has_previous_ = false; }

  const FilterProblem& problem() const { return problem_; }
  double epsilon() const { return eps_; }

 private:
  Input fallback(const State& x_hat, const Input& u_box, const Input& least_violation) const;

  FilterProblem problem_;
  ConditionSolver solver_;
  std::vector<BarrierCondition> conditions_;
  FilterResult result_;
  Input previous_ = Input::Zero();
  bool has_previous_ = false;
  double eps_;
  config::OnInfeasible on_infeasible_;
  double control_period_;
};

}  // namespace hocbf::filter
