#pragma once
// A simple feedback performance controller (controller.type: go_to_goal): the
// system's law of go_to_goal_law.hpp. A cheap baseline beside the MPC, and a
// controller with no solver to fail.
#include <Eigen/Core>
#include <limits>

#include "hocbf/control/controller_settings.hpp"
#include "hocbf/control/go_to_goal_law.hpp"
#include "hocbf/control/performance_controller.hpp"
#include "hocbf/model/input_bounds.hpp"

namespace hocbf::control {

template <class Sys>
class GoToGoalControllerT final : public PerformanceController {
 public:
  using InputFixed = typename Sys::template InputT<double>;
  using StateFixed = typename Sys::template StateT<double>;

  GoToGoalControllerT(const Sys& sys, const ControllerSettings& config,
                      const model::InputBounds& bounds, double approach_distance)
      : sys_(sys),
        config_(config),
        lo_(bounds.lo),
        hi_(bounds.hi),
        approach_distance_(approach_distance) {}
  GoToGoalControllerT(const ControllerSettings& config, const model::InputBounds& bounds,
                      double approach_distance)
      : GoToGoalControllerT(Sys{}, config, bounds, approach_distance) {}

  ControllerOutput compute(double /*t*/, const StateVector& x_hat) override {
    ControllerOutput out;
    const StateFixed x = x_hat;
    // A non-finite estimate must not reach the law: clipping would hide a NaN
    // as a bound.
    InputFixed u = x.allFinite() ? go_to_goal_law(sys_, config_, lo_, hi_, approach_distance_, x)
                                 : InputFixed::Constant(std::numeric_limits<double>::quiet_NaN());
    if (!u.allFinite()) {
      u = InputFixed::Zero().cwiseMax(lo_).cwiseMin(hi_);
      out.status = ControllerStatus::kFallback;
    }
    out.u = u;
    return out;
  }
  void reset() override {}

 private:
  Sys sys_;
  ControllerSettings config_;
  InputFixed lo_, hi_;
  double approach_distance_;
};

using GoToGoalController = GoToGoalControllerT<model::Unicycle>;

}  // namespace hocbf::control
