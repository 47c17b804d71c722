#pragma once
// The domain of each scenario value, written once. The reader checks a value
// against its rule as it reads it (and reports FILE:LINE:COL); each
// component's settings check (filter/filter_settings_check.hpp,
// control::validate_controller), which also sees settings built in code, tests
// the same rule, so the two cannot disagree.
// The README's key table states these rules; keep it in step.
#include <cmath>
#include <string>

namespace hocbf {

/// A rule on a finite number: the predicate and the words for what it expects.
struct NumberRule {
  bool (*holds)(double);  ///< true when the value is in the domain (finiteness is separate)
  const char* expected;   ///< e.g. "a finite number > 0"
  bool accepts(double v) const { return std::isfinite(v) && holds(v); }
};

/// An integer in [lo, hi].
struct IntegerRule {
  long lo;
  long hi;
  bool accepts(long v) const { return v >= lo && v <= hi; }
  std::string expected() const {
    return "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  }
};

namespace rules {

inline constexpr NumberRule kFinite{[](double) { return true; }, "a finite number"};
inline constexpr NumberRule kPositive{[](double v) { return v > 0.0; }, "a finite number > 0"};
inline constexpr NumberRule kNonNegative{[](double v) { return v >= 0.0; }, "a finite number >= 0"};
inline constexpr NumberRule kAtLeastOne{[](double v) { return v >= 1.0; }, "a finite number >= 1"};

/// filter.class_k.penalty, each entry.
inline constexpr NumberRule kPenalty{[](double v) { return v > 0.0; },
                                     "a finite number > 0, or a list of them, one per order"};
/// filter.class_k.exponent: below 1, d/ds |s|^k is unbounded at s = 0, and the
/// chain differentiates alpha at psi = 0 (the boundary of each S_i).
inline constexpr NumberRule kClassKExponent{
    [](double v) { return v >= 1.0; },
    "a finite number >= 1: below 1 the chain's derivatives of alpha are unbounded at psi = 0"};

/// controller.horizon (steps of the MPC).
inline constexpr IntegerRule kHorizon{1, 1000};
/// controller.max_iterations and filter.max_iterations (NLopt evaluations per solve).
inline constexpr IntegerRule kSolverIterations{1, 1000000};
/// filter.lipschitz.samples (points of the eps-ball).
inline constexpr IntegerRule kBallSamples{1, 1000000};
/// simulation.max_internal_steps (CVODE steps per control period).
inline constexpr IntegerRule kMaxInternalSteps{1, 100000000};
/// The count of a bound_map axis.
inline constexpr IntegerRule kGridCount{1, 100000};
/// filter.class_k.penalty entries, MPC weights... see each key's table row.
/// clf_qp rate and weights.
inline constexpr NumberRule kClfRate{[](double v) { return v > 0.0; }, "a finite number > 0 (1/s)"};

/// estimator.false_alarm_rate and sensing.attack.false_alarm_rate. The
/// detector's (and the attacker's) threshold is chi_squared_quantile(1 - rate),
/// defined for 0 < 1 - rate < 1 as computed in doubles: that is this domain
/// exactly. 1 - rate rounds to 1 for every rate <= 2^-54 (5.55e-17), so the
/// smallest rate accepted is the double just above 2^-54; the largest is the
/// double just below 1.
inline constexpr NumberRule kProbability{
    [](double v) { return v < 1.0 && 1.0 - v < 1.0; },
    "a number in (0, 1) above 2^-54 = 5.55e-17, so that 1 - rate < 1 in doubles"};
/// estimator.initial_std and sensing.measurements[i].noise_std (in the
/// state's or the measurement's unit). The estimators keep a covariance in
/// double precision: a standard deviation far below the states' own
/// rounding (1e-9 of a position of 10 m is 1e6 of its ulps; 1e-12 is not
/// resolved by the UKF's sigma points any more) or whose square overflows the
/// products of the update cannot be represented (docs/estimation.md, Numerics).
inline constexpr NumberRule kStandardDeviation{
    [](double v) { return v >= 1e-9 && v <= 1e6; },
    "a number in [1e-9, 1e6]: beyond it the estimator's covariance is lost to round-off"};
/// estimator.process_noise_std.
inline constexpr NumberRule kProcessNoiseStd{
    [](double v) { return v >= 0.0 && v <= 1e6; },
    "a number in [0, 1e6]: beyond it the estimator's covariance is lost to round-off"};
/// estimator.ukf.beta: the centre point's extra covariance weight (2 for a
/// Gaussian); beyond 1e6 it swamps the other sigma points' spread and the
/// covariance loses its factor (docs/estimation.md, Numerics).
inline constexpr NumberRule kUkfBeta{[](double v) { return v >= 0.0 && v <= 1e6; },
                                     "a number in [0, 1e6]"};
/// sensing.measurements[i].every (control steps between measurements).
inline constexpr IntegerRule kMeasurementEvery{1, 1000000};

}  // namespace rules
}  // namespace hocbf
