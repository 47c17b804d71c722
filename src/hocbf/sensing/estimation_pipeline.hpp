#pragma once
// From the true state to the estimate the controller sees, at each control
// step. Without an estimator (estimator.type none) the estimate is the true
// state with the sensing.error model's error, as it always was. With one:
//
//   x --(sensing.error: x + e)--> s(x + e) + v, v ~ N(0, R)  (the measurements due)
//     --(+ the stealthy attacker's bias)--> z
//     --> the estimator: prediction with the applied input, correction by z
//     --> x_hat, P; the chi-squared detector on the normalised innovation
//         squared; eps = sigma sqrt(lambda_max(P over the error components))
//
// Built once per run with every buffer; no allocation per step.
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "hocbf/barrier/barrier_kinds.hpp"
#include "hocbf/model/system.hpp"
#include "hocbf/sensing/estimator.hpp"
#include "hocbf/sensing/estimator_settings.hpp"
#include "hocbf/sensing/measurement_model.hpp"
#include "hocbf/sensing/sensing_model.hpp"
#include "hocbf/sensing/sensing_settings.hpp"
#include "hocbf/sensing/sensor_readings.hpp"
#include "hocbf/sensing/stealthy_attack.hpp"

namespace hocbf::sensing {

/// What one step of the pipeline produced.
struct EstimationStep {
  StateVector x_hat;
  bool measured = false;  ///< a measurement was due and the estimate corrected by it
  double nis = std::numeric_limits<double>::quiet_NaN();   ///< r^T S^-1 r (when measured)
  int dof = 0;                                             ///< its degrees of freedom
  bool alarm = false;                                      ///< nis > the detector's threshold
  double nees = std::numeric_limits<double>::quiet_NaN();  ///< (x - x_hat)^T P^-1 (x - x_hat)
  double cov_trace = 0.0;                                  ///< trace of P over the error components
  double eps = 0.0;  ///< sigma sqrt(lambda_max of that block) (0 without a sigma)
  double attack_bias =
      0.0;  ///< the attacker's bias along its direction (m, the measurement's units)
};

struct EstimationSetup {
  SensingSettings sensing;
  EstimatorSettings estimator;
  std::vector<barrier::AnyBarrier> barriers;
  StateVector initial_state;
  std::vector<int> error_components;  ///< the covariance block eps and cov_trace read
  double eps_sigma = 0.0;             ///< > 0: eps = sigma sqrt(lambda_max); else eps 0
};

class EstimationPipeline {
 public:
  /// SYSTEM must outlive the pipeline; SETUP must be valid (the reader checks).
  EstimationPipeline(const model::System& system, EstimationSetup setup);
  ~EstimationPipeline();
  EstimationPipeline(const EstimationPipeline&) = delete;
  EstimationPipeline& operator=(const EstimationPipeline&) = delete;

  bool active() const { return estimator_ != nullptr; }
  bool attacked() const { return attack_ != nullptr; }
  /// The detector's threshold for DOF degrees of freedom.
  double threshold(int dof) const { return thresholds_[static_cast<std::size_t>(dof)]; }
  /// The estimator (null with estimator.type none).
  const Estimator* estimator() const { return estimator_.get(); }

  /// Restart from the prior and the seeds.
  void reset();
  /// Step K at time T: the true state X, the input U_PREV applied over the
  /// previous period of length DT (ignored at K = 0). RuntimeFailure when the
  /// estimator fails.
  const EstimationStep& step(int k, double t, const StateVector& x, const InputVector& u_prev,
                             double dt);

 private:
  void finish_step(const StateVector& x, double t);

  const model::System& system_;
  EstimationSetup setup_;
  std::unique_ptr<SensingModel> error_;
  std::unique_ptr<MeasurementModel> measurements_;
  std::unique_ptr<Estimator> estimator_;
  std::unique_ptr<StealthyAttack> attack_;
  std::array<double, kMaxMeasurementDim + 1> thresholds_{};
  std::unique_ptr<SensorReadings> readings_;
  EstimationStep out_;
  MeasurementVector z_, r_, bias_;
};

}  // namespace hocbf::sensing
