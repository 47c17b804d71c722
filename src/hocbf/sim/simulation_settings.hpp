#pragma once
// simulation.*: the run's length, control period and CVODE's settings.
#include <cmath>

#include "hocbf/diagnostics.hpp"

namespace hocbf::sim {

struct SimulationSettings {
  double duration = 20.0;          ///< s
  double control_period = 0.05;    ///< s, zero-order hold of the filtered input
  double rel_tol = 1e-8;           ///< CVODE relative tolerance
  double abs_tol = 1e-10;          ///< CVODE absolute tolerance
  int max_internal_steps = 10000;  ///< CVODE mxstep per control period
};

}  // namespace hocbf::sim
