#pragma once
// estimator.*: the state estimator between the sensors and the controller
// (docs/estimation.md). kNone keeps the historical estimate: the true state
// plus the sensing.error model's error.
#include <vector>

namespace hocbf::sensing {

enum class EstimatorType { kNone, kEkf, kUkf };

struct EstimatorSettings {
  EstimatorType type = EstimatorType::kNone;
  /// The prior's mean, one value a state (empty: the scenario's initial_state).
  std::vector<double> initial_mean;
  /// The prior's standard deviation of each state: P0 = diag(initial_std^2)
  /// (empty: 0.1 for every state).
  std::vector<double> initial_std;
  /// Add a draw of N(0, P0) (from sensing.seed) to the prior's mean, so that
  /// the initial estimate error is distributed as the filter assumes.
  bool draw_initial_error = false;
  /// The process noise's standard deviation of each state over one control
  /// period: Q = diag(process_noise_std^2) is added at every prediction
  /// (empty: 0 for every state; the truth has no process noise).
  std::vector<double> process_noise_std;
  /// The detector's false-alarm rate: an alarm when the normalised innovation
  /// squared exceeds the chi-squared quantile of 1 - this rate.
  double false_alarm_rate = 0.01;
  /// The unscented transform's alpha, beta, kappa (ukf only).
  double ukf_alpha = 1.0;
  double ukf_beta = 2.0;
  double ukf_kappa = 0.0;
};

}  // namespace hocbf::sensing
