#pragma once
// The performance controller: proposes an input from the state estimate alone.
// It knows nothing of obstacles; the safety filter corrects its output.
// Implementations are templated on the system (mpc_controller.hpp,
// go_to_goal_controller.hpp, clf_qp_controller.hpp) and built by the system
// registry (systems/).
#include <Eigen/Core>
#include <memory>

#include "hocbf/types.hpp"

namespace hocbf::control {

enum class ControllerStatus {
  kSolved,    ///< a fresh solution
  kFallback,  ///< the solve failed or hit a limit: the previous plan, shifted, was used
};

struct ControllerOutput {
  InputVector u;  ///< always inside the input box, never NaN
  ControllerStatus status = ControllerStatus::kSolved;
  int iterations = 0;
};

class PerformanceController {
 public:
  virtual ~PerformanceController() = default;
  /// Input to apply over [t, t + control_period) given the estimate x_hat.
  virtual ControllerOutput compute(double t, const StateVector& x_hat) = 0;
  /// Forget warm-start data (a new run starts).
  virtual void reset() = 0;
};

}  // namespace hocbf::control
