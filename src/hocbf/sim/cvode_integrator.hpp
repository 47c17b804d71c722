#pragma once
// CVODE integration of the true system over one control period with the input
// held constant. The SUNContext, N_Vector, nonlinear solver and CVODE memory
// are owned by RAII; the solver is created once and re-initialised
// (CVodeReInit) each period. Root finding on every barrier h_i and on its time
// derivative catches an obstacle entered between two samples, with its time,
// and the continuous-time closest approach.
#include <Eigen/Core>
#include <limits>
#include <memory>
#include <vector>

#include "hocbf/barrier/barrier_kinds.hpp"
#include "hocbf/model/system.hpp"
#include "hocbf/sim/simulation_settings.hpp"
#include "hocbf/types.hpp"

namespace hocbf::sim {

struct SegmentResult {
  StateVector x_end;
  /// Smallest distance to the nearest barrier's boundary (each kind's
  /// distance(); |p - c_i| - D_i for a circle) over [t0, t1] (continuous time;
  /// negative inside an obstacle, with the sign of min_h). +inf without barriers.
  double min_distance = std::numeric_limits<double>::infinity();
  /// Smallest barrier value h_i over all barriers over [t0, t1] (continuous
  /// time). +inf without barriers.
  double min_h = std::numeric_limits<double>::infinity();
  /// Time of the first entry into any unsafe set (the open set h_i < 0) within
  /// [t0, t1]; NaN when `entered` is false. An entry is a state inside (h < 0)
  /// or on the boundary moving in (h = 0 and the first nonzero of dh/dt,
  /// d2h/dt2 negative); a segment that starts so counts as entered at t0. A
  /// touch (h reaches 0 and turns back) is not an entry. min_distance < 0
  /// implies entered, and entered implies min_distance <= 0.
  double entry_time = std::numeric_limits<double>::quiet_NaN();
  bool entered = false;
  /// CVODE internal steps taken in this segment.
  long internal_steps = 0;
};

class CvodeIntegrator {
 public:
  /// Creates the CVODE solver once. Throws hocbf::RuntimeFailure when CVODE
  /// rejects the settings (e.g. non-positive tolerances).
  /// SYSTEM must outlive the integrator.
  CvodeIntegrator(const SimulationSettings& sim, const model::System& system,
                  std::vector<barrier::AnyBarrier> barriers);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  /// Integrates from (t0, x0) to t1 >= t0 under constant u. Throws
  /// hocbf::RuntimeFailure with the CVODE function, flag name and message on any
  /// failed return code (the integrator stays usable afterwards). A root at
  /// which some root function stays exactly 0 (CVODE's "root found at and very
  /// near t", e.g. a touch far from the origin) is stepped past by restarting
  /// CVODE there, not reported as a failure; a root found where the state is
  /// still bit for bit the state CVODE started from (a time its doubles do
  /// not resolve) is not looked for again until the state moves. Allocates no
  /// heap memory on success. The reference stays valid until the next call.
  const SegmentResult& advance(double t0, double t1, const StateVector& x0, const InputVector& u);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hocbf::sim
