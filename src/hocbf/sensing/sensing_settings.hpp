#pragma once
// sensing.*: which error corrupts the measurement, on which state components;
// what the sensors measure (with an estimator) and the attacker on them.
#include <cstdint>
#include <utility>
#include <vector>

#include "hocbf/sensing/measurement_settings.hpp"

namespace hocbf::sensing {

enum class SensingErrorType { kNone, kConstantBias, kRandomBias, kUniformBall, kWorstCase };

struct SensingSettings {
  SensingErrorType type = SensingErrorType::kNone;
  /// constant_bias: (state index, bias) pairs; estimate = true + bias on those
  /// components. The unicycle's default is {x: 0, y: 0}.
  std::vector<std::pair<int, double>> bias{{0, 0.0}, {1, 0.0}};
  /// random_bias / uniform_ball / worst_case: the error's norm (in the units
  /// of the components).
  double magnitude = 0.0;
  /// The state components the random and worst-case errors act on (the
  /// system's default: the position of a planar system, the gap of acc).
  std::vector<int> components{0, 1};
  std::uint64_t seed = 1;
  /// sensing.measurements (read by the estimators only; empty with
  /// estimator.type none).
  std::vector<MeasurementSpec> measurements;
  /// sensing.attack.
  AttackSettings attack;
};

}  // namespace hocbf::sensing
