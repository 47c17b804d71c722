#pragma once
// Test helper: a closed loop without obstacle or filter. The plant is the
// exact flow under the zero-order-held input, the controller is called every
// control period on the true state (no sensing error).
#include <vector>

#include "exact_unicycle.hpp"
#include "hocbf/control/performance_controller.hpp"

namespace hocbf::control::testing {

struct LoopSample {
  double t = 0.0;
  State x = State::Zero();
  Input u = Input::Zero();
  ControllerStatus status = ControllerStatus::kSolved;
};

inline std::vector<LoopSample> run_closed_loop(PerformanceController& controller, State x,
                                               double duration, double period = 0.05) {
  std::vector<LoopSample> samples;
  const int steps = static_cast<int>(duration / period + 0.5);
  for (int k = 0; k < steps; ++k) {
    const double t = k * period;
    const ControllerOutput out = controller.compute(t, x);
    samples.push_back({t, x, out.u, out.status});
    x = exact_flow(x, out.u, period);
  }
  samples.push_back({steps * period, x, Input::Zero(), ControllerStatus::kSolved});
  return samples;
}

}  // namespace hocbf::control::testing
