#pragma once
// CVODE integration of the true robot over one control period with the input
// held constant. The SUNContext, N_Vector, matrix, linear solver and CVODE
// memory are owned by RAII; the solver is created once and re-initialised
// (CVodeReInit) each period. Root finding on every barrier h_i and on its time
// derivative catches an obstacle entered between two samples, with its time,
// and the continuous-time closest approach.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "hocbf/config/scenario.hpp"
#include "hocbf/types.hpp"

namespace hocbf::sim {

struct SegmentResult {
  State x_end = State::Zero();
  /// Smallest distance to the nearest obstacle boundary over [t0, t1]
  /// (continuous time; negative inside an obstacle).
  double min_distance = 0.0;
  /// Smallest barrier value h over all obstacles over [t0, t1] (continuous time).
  double min_h = 0.0;
  /// Time of the first entry into an obstacle within the segment, or NaN if none.
  double entry_time = 0.0;
  bool entered = false;
  long internal_steps = 0;
};

class CvodeIntegrator {
 public:
  CvodeIntegrator(const config::SimulationConfig& sim, std::vector<config::Obstacle> obstacles);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  /// Integrates from (t0, x0) to t1 under constant u. Throws hocbf::RuntimeFailure
  /// with CVODE's message on any failed return code.
  const SegmentResult& advance(double t0, double t1, const Eigen::Ref<const State>& x0,
                               const Eigen::Ref<const Input>& u);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hocbf::sim
