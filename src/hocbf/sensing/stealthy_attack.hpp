#pragma once
// sensing.attack: the stealthy attacker the paper is written against
// (docs/estimation.md). It sits on one measurement's channel, knows the
// estimator (its predicted measurement and innovation covariance S) and sees
// the clean measurement, and adds the bias b = beta d along a fixed unit
// direction d, with the largest beta in [0, magnitude] that keeps the
// detector's statistic (r + b)^T S^-1 (r + b) at or below the chi-squared
// threshold of its own false-alarm rate. When even beta = 0 is above it
// (the noise alone would be flagged), it takes the beta in [0, magnitude]
// that makes the statistic smallest.
#include <Eigen/Cholesky>
#include <array>

#include "hocbf/sensing/measurement_model.hpp"
#include "hocbf/sensing/measurement_settings.hpp"

namespace hocbf::sensing {

class StealthyAttack {
 public:
  /// DETECTOR_RATE is used when SETTINGS has no rate of its own.
  StealthyAttack(const AttackSettings& settings, const MeasurementModel& measurements,
                 double detector_rate);

  /// The bias on the stacked measurement of STEP at time T (zero before the
  /// start and when the attacked measurement is not due), given the clean
  /// residual R0 = z - z_pred and the factor of S; returns beta (the bias's norm).
  double bias(int step, double t, const MeasurementVector& r0,
              const Eigen::LLT<MeasurementMatrix>& s_factor, MeasurementVector& bias) const;

  double threshold(int dof) const { return thresholds_[static_cast<std::size_t>(dof)]; }

 private:
  AttackSettings settings_;
  const MeasurementModel& measurements_;
  std::array<double, kMaxMeasurementDim + 1> thresholds_{};
};

}  // namespace hocbf::sensing
