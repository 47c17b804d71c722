#include "hocbf/systems/padded_components.hpp"

#include <utility>

namespace hocbf::systems {

StateVector padded_state(const StateVector& x, int capacity) {
  StateVector out = StateVector::Zero(capacity);
  const int n = static_cast<int>(x.size()) < capacity ? static_cast<int>(x.size()) : capacity;
  out.head(n) = x.head(n);
  return out;
}

PaddedFilterProblem::PaddedFilterProblem(std::unique_ptr<filter::FilterProblem> inner,
                                         int state_dim)
    : inner_(std::move(inner)), n_(state_dim), capacity_(inner_->state_dim()) {}

filter::FilterProblem& PaddedFilterProblem::inner() const {
  inner_->set_time(time());
  return *inner_;
}

double PaddedFilterProblem::barrier_value(int i, const StateVector& x) const {
  return inner().barrier_value(i, pad(x));
}
filter::ConditionValue PaddedFilterProblem::condition(int i, const StateVector& x) const {
  return inner().condition(i, pad(x));
}
robust::LipschitzBounds PaddedFilterProblem::lipschitz(int i, const StateVector& x_hat,
                                                       double eps) const {
  return inner().lipschitz(i, pad(x_hat), eps);
}
std::optional<robust::LipschitzInEps> PaddedFilterProblem::lipschitz_in_eps(
    int i, const StateVector& x_hat) const {
  return inner().lipschitz_in_eps(i, pad(x_hat));
}
std::array<double, barrier::kMaxRelativeDegree> PaddedFilterProblem::psi_lipschitz(
    int i, const StateVector& x_hat, double eps) const {
  return inner().psi_lipschitz(i, pad(x_hat), eps);
}
filter::BarrierTerms PaddedFilterProblem::terms(int i, const StateVector& x_hat, double eps) const {
  return inner().terms(i, pad(x_hat), eps);
}
filter::Feasibility PaddedFilterProblem::feasibility(const StateVector& x_hat, double eps) {
  return inner().feasibility(pad(x_hat), eps);
}

}  // namespace hocbf::systems
