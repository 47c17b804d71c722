#pragma once
// The components of an expression system as the simulator sees them: in the
// system's own n states. They are compiled for a struct of NX >= n states
// (model/expression_system.hpp, where the states n..NX-1 are padding with
// f = 0 and g = 0); these adaptors append the padding (zeros) to every state
// they pass in. No state-sized value comes out of a component (inputs,
// margins and numbers only), so nothing needs cutting on the way back. The
// padding is exact: a padded state stays 0, and no barrier, cost or error
// reads it.
#include <memory>

#include "hocbf/control/performance_controller.hpp"
#include "hocbf/filter/filter_problem.hpp"
#include "hocbf/filter/safety_filter.hpp"
#include "hocbf/types.hpp"

namespace hocbf::systems {

/// x (n values) followed by zeros up to `capacity` values.
StateVector padded_state(const StateVector& x, int capacity);

class PaddedFilterProblem final : public filter::FilterProblem {
 public:
  PaddedFilterProblem(std::unique_ptr<filter::FilterProblem> inner, int state_dim);

  int barrier_count() const override { return inner_->barrier_count(); }
  int state_dim() const override { return n_; }
  int input_dim() const override { return inner_->input_dim(); }
  int relative_degree(int i) const override { return inner_->relative_degree(i); }
  bool robust() const override { return inner_->robust(); }
  double filter_epsilon() const override { return inner_->filter_epsilon(); }
  const model::InputBounds& input_bounds() const override { return inner_->input_bounds(); }
  double barrier_value(int i, const StateVector& x) const override;
  filter::ConditionValue condition(int i, const StateVector& x) const override;
  robust::LipschitzBounds lipschitz(int i, const StateVector& x_hat, double eps) const override;
  std::optional<robust::LipschitzInEps> lipschitz_in_eps(int i,
                                                         const StateVector& x_hat) const override;
  std::array<double, barrier::kMaxRelativeDegree> psi_lipschitz(int i, const StateVector& x_hat,
                                                                double eps) const override;
  filter::BarrierTerms terms(int i, const StateVector& x_hat, double eps) const override;
  filter::Feasibility feasibility(const StateVector& x_hat, double eps) override;

 private:
  /// The inner problem at this problem's time (set_time is not virtual).
  filter::FilterProblem& inner() const;
  StateVector pad(const StateVector& x) const { return padded_state(x, capacity_); }

  std::unique_ptr<filter::FilterProblem> inner_;
  int n_, capacity_;
};

class PaddedSafetyFilter final : public filter::SafetyFilter {
 public:
  PaddedSafetyFilter(std::unique_ptr<filter::SafetyFilter> inner, int capacity)
      : inner_(std::move(inner)), capacity_(capacity) {}
  const filter::FilterResult& filter(const StateVector& x_hat, const InputVector& u_perf) override {
    return inner_->filter(padded_state(x_hat, capacity_), u_perf);
  }
  void reset() override { inner_->reset(); }
  void set_epsilon(double eps) override { inner_->set_epsilon(eps); }
  void set_time(double t) override { inner_->set_time(t); }

 private:
  std::unique_ptr<filter::SafetyFilter> inner_;
  int capacity_;
};

class PaddedController final : public control::PerformanceController {
 public:
  PaddedController(std::unique_ptr<control::PerformanceController> inner, int capacity)
      : inner_(std::move(inner)), capacity_(capacity) {}
  control::ControllerOutput compute(double t, const StateVector& x_hat) override {
    return inner_->compute(t, padded_state(x_hat, capacity_));
  }
  void reset() override { inner_->reset(); }

 private:
  std::unique_ptr<control::PerformanceController> inner_;
  int capacity_;
};

}  // namespace hocbf::systems
