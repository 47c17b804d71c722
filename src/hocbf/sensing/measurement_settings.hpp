#pragma once
// sensing.measurements and sensing.attack: what the sensors measure, how
// noisy and how often, and the stealthy attacker's bias on them
// (docs/estimation.md). Only read when an estimator runs (estimator.type
// ekf or ukf); without measurements the estimate is the state with the
// sensing.error model's error, as before.
#include <vector>

#include "hocbf/types.hpp"

namespace hocbf::sensing {

/// The measurement models (sensing.measurements[i].type). Every kind but
/// range_bearing reads states directly (z = x_i + v for the states named by
/// MeasurementSpec::states).
enum class MeasurementKind { kFullState, kPosition, kSpeed, kHeading, kGap, kRangeBearing };

/// The largest stacked measurement (every measurement due at one step) and
/// the most landmarks of one range_bearing measurement.
inline constexpr int kMaxMeasurementDim = 16;
inline constexpr int kMaxLandmarks = 8;

struct MeasurementSpec {
  MeasurementKind kind = MeasurementKind::kPosition;
  /// Measured at the control steps k with k % every == 0.
  int every = 1;
  /// The states read: the picked states in order (full_state, position, speed,
  /// heading, gap), or for range_bearing {x, y, theta} (theta -1 when the
  /// system has no heading: the bearing is then measured from +x).
  std::vector<int> states;
  /// range_bearing: the landmarks' positions (m).
  std::vector<Vec2> landmarks;
  /// The noise's standard deviation of each component of the block (range_bearing:
  /// range, bearing of each landmark in turn); R = diag(noise_std^2).
  std::vector<double> noise_std;
};

/// sensing.attack: a bias on one measurement that grows as fast as the
/// detector allows (docs/estimation.md).
struct AttackSettings {
  bool enabled = false;
  int measurement = 0;            ///< index into sensing.measurements
  std::vector<double> direction;  ///< in that measurement's components, normalised
  double magnitude = 0.0;         ///< largest norm of the bias
  /// The attacker keeps the detector's statistic under the chi-squared
  /// threshold of this false-alarm rate (< 0: the detector's own rate).
  double false_alarm_rate = -1.0;
  double start = 0.0;  ///< s, the attack begins at the first step at or after it
};

}  // namespace hocbf::sensing
