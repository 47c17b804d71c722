#pragma once
// The performance controller: proposes an input from the state estimate alone.
// It knows nothing of obstacles; the safety filter corrects its output.
#include <Eigen/Core>
#include <memory>

#include "hocbf/config/diagnostics.hpp"
#include "hocbf/config/scenario.hpp"
#include "hocbf/types.hpp"

namespace hocbf::control {

enum class ControllerStatus {
  kSolved,    ///< a fresh solution
  kFallback,  ///< the solve failed or hit a limit: the previous plan, shifted, was used
};

struct ControllerOutput {
  Input u = Input::Zero();  ///< always inside the input box, never NaN
  ControllerStatus status = ControllerStatus::kSolved;
  int iterations = 0;
};

class PerformanceController {
 public:
  virtual ~PerformanceController() = default;
  /// Input to apply over [t, t + control_period) given the estimate x_hat.
  virtual ControllerOutput compute(double t, const Eigen::Ref<const State>& x_hat) = 0;
  /// Forget warm-start data (a new run starts).
  virtual void reset() = 0;
};

/// Checks of the controller settings that need the controller itself (e.g. that
/// controller.algorithm names a gradient-based NLopt algorithm).
void validate_controller(const config::Scenario& scenario, config::Diagnostics& diagnostics);

/// The controller selected by scenario.controller.type. The scenario must be valid.
std::unique_ptr<PerformanceController> make_performance_controller(
    const config::Scenario& scenario);

}  // namespace hocbf::control
