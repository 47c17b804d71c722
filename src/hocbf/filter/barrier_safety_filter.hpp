#pragma once
// The CBF-QP family (cbf, hocbf, mr-cbf, ho-mr-cbf): one implementation, since
// they differ only in eps (0 for the plain filters) and in the relative degree
// the chain finds. u_safe = argmin 1/2 ||u - u_perf||^2 s.t. every margin >= 0
// and the box (DESIGN.md section 1).
//
// Per solve: the conditions are computed into preallocated storage and handed
// to the ProjectionCascade (projection_cascade.hpp) with the previous solution
// as warm start; when it reports no feasible input, filter.on_infeasible
// picks the input from its least-violation answer.
#include <vector>

#include "hocbf/filter/filter_problem.hpp"
#include "hocbf/filter/projection_cascade.hpp"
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
  ProjectionCascade<kInputDim> cascade_;
  std::vector<BarrierCondition> conditions_;
  FilterResult result_;
  Input previous_ = Input::Zero();
  bool has_previous_ = false;
  double eps_;
  config::OnInfeasible on_infeasible_;
  double control_period_;
};

}  // namespace hocbf::filter
