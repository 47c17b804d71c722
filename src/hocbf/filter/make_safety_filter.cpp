#include <memory>

#include "hocbf/filter/barrier_safety_filter.hpp"
#include "hocbf/filter/safety_filter.hpp"

namespace hocbf::filter {
namespace {

/// filter.type: none. The input is only clipped to the box, which keeps the
/// FilterResult promise (always in the box); no barrier is evaluated.
class PassThroughFilter final : public SafetyFilter {
 public:
  explicit PassThroughFilter(const config::InputBounds& b) : bounds_(b) {}
  const FilterResult& filter(const Eigen::Ref<const State>& /*x_hat*/,
                             const Eigen::Ref<const Input>& u_perf) override {
    const Input u = u_perf;
    result_.u = u.allFinite() ? Input(u.cwiseMax(bounds_.lo).cwiseMin(bounds_.hi))
                              : Input(Input::Zero().cwiseMax(bounds_.lo).cwiseMin(bounds_.hi));
    result_.status = u.allFinite() ? FilterStatus::kSolved : FilterStatus::kFailed;
    result_.stage = u.allFinite() ? FilterStage::kPassThrough : FilterStage::kNotFinite;
    return result_;
  }
  void reset() override {}

 private:
  config::InputBounds bounds_;
  FilterResult result_;
};

}  // namespace

std::unique_ptr<SafetyFilter> make_safety_filter(const config::Scenario& scenario) {
  if (scenario.filter.type == config::FilterType::kNone) {
    return std::make_unique<PassThroughFilter>(scenario.input_bounds);
  }
  return std::make_unique<BarrierSafetyFilter>(scenario);
}

}  // namespace hocbf::filter
