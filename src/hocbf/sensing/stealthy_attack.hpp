#pragma once
// sensing.attack: the stealthy attacker the paper is written against
// (docs/estimation.md). It sits on one measurement's channel, knows the
// estimator (its predicted measurement and innovation covariance S) and sees
// the clean measurement. Each step it adds a bias b to that measurement's
// components that keeps the detector's statistic (r0 + b)^T S^-1 (r0 + b)
// at or under the chi-squared threshold of its own false-alarm rate, and
// pushes the bias's progress d . b along its unit direction d as far as that
// allows, up to the magnitude: b = centre + s A^-1 d on the line of fastest
// progress through the ellipsoid of hidden biases (centre: the bias of the
// smallest statistic, which also cancels the noise it can see). When the
// estimate has run past the magnitude (the filter's velocity and heading
// carry it on), every hidden bias lies beyond it and the attacker takes the
// nearest: it stays hidden and its progress exceeds the magnitude (reported).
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
  /// residual R0 = z - z_pred and the factor of S; returns d . b, the bias's
  /// component along the attack's direction.
  double bias(int step, double t, const MeasurementVector& r0,
              const Eigen::LLT<MeasurementMatrix>& s_factor, MeasurementVector& bias) const;

  double threshold(int dof) const { return thresholds_[static_cast<std::size_t>(dof)]; }

 private:
  AttackSettings settings_;
  const MeasurementModel& measurements_;
  std::array<double, kMaxMeasurementDim + 1> thresholds_{};
};

}  // namespace hocbf::sensing
