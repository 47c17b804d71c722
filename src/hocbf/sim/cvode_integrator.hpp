#pragma once
// CVODE integration of the true robot over one control period with the input
// held constant. The SUNContext, N_Vector, nonlinear solver and CVODE memory
// are owned by RAII; the solver is created once and re-initialised
// (CVodeReInit) each period. Root finding on every barrier h_i and on its time
// derivative catches an obstacle entered between two samples, with its time,
// and the continuous-time closest approach.
#include <Eigen/Core>
#include <limits>
#include <memory>
#include <vector>

#include "hocbf/config/scenario.hpp"
#include "hocbf/types.hpp"

namespace hocbf::sim {

struct SegmentResult {
  State x_end = State::Zero();
  /// Smallest distance to the nearest obstacle boundary, |p - c_i| - D_i, over
  /// [t0, t1] (continuous time; negative inside an obstacle). +inf without obstacles.
  double min_distance = std::numeric_limits<double>::infinity();
  /// Smallest barrier value h_i = |p - c_i|^2 - D_i^2 over all obstacles over
  /// [t0, t1] (continuous time). +inf without obstacles.
  double min_h = std::numeric_limits<double>::infinity();
  /// Time of the first entry into any obstacle within [t0, t1]; NaN when
  /// `entered` is false. A segment that starts inside an obstacle (h < 0), or on
  /// its boundary moving inwards (h = 0, dh/dt < 0), counts as entered at t0.
  double entry_time = std::numeric_limits<double>::quiet_NaN();
  bool entered = false;
  /// CVODE internal steps taken in this segment.
  long internal_steps = 0;
};

class CvodeIntegrator {
 public:
  /// Creates the CVODE solver once. Throws hocbf::RuntimeFailure when CVODE
  /// rejects the settings (e.g. non-positive tolerances).
  CvodeIntegrator(const config::SimulationConfig& sim, std::vector<config::Obstacle> obstacles);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  /// Integrates from (t0, x0) to t1 >= t0 under constant u. Throws
  /// hocbf::RuntimeFailure with the CVODE function, flag name and message on any
  /// failed return code (the integrator stays usable afterwards). Allocates no
  /// heap memory on success. The reference stays valid until the next call.
  const SegmentResult& advance(double t0, double t1, const Eigen::Ref<const State>& x0,
                               const Eigen::Ref<const Input>& u);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hocbf::sim
