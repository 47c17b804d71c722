#pragma once
// The simulated sensors of a run: at each control step, the readings
// z = s(x + e) + v of the measurements due (sensing.measurements), e the
// sensing.error model's error on the true state x and v ~ N(0, R) drawn from
// sensing.seed on a stream of its own (the same bytes on every machine;
// docs/estimation.md). The stealthy attacker's bias is not part of them (it
// needs the estimator: EstimationPipeline adds it). Used by the pipeline and
// by hocbf.Sensors; no allocation per step.
#include <cstdint>
#include <random>

#include "hocbf/sensing/measurement_model.hpp"
#include "hocbf/sensing/sensing_model.hpp"

namespace hocbf::sensing {

class SensorReadings {
 public:
  /// ERROR and MEASUREMENTS must outlive the readings; SEED is sensing.seed.
  SensorReadings(SensingModel& error, const MeasurementModel& measurements, std::uint64_t seed);

  /// Restart the noise from the seed (the error model is reset by its owner).
  void reset();
  /// The readings of the measurements due at STEP from the true state X
  /// into Z (MeasurementModel::due_dim(STEP) components). At a step with
  /// nothing due, Z is empty and neither the error model nor the noise
  /// advances.
  void read(int step, const StateVector& x, MeasurementVector& z);

 private:
  SensingModel& error_;
  const MeasurementModel& measurements_;
  std::uint64_t seed_;
  std::mt19937_64 noise_engine_;
  MeasurementVector sd_;
};

}  // namespace hocbf::sensing
