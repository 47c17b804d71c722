#pragma once
// The state estimators behind one interface (estimator.type ekf, ukf;
// docs/estimation.md): a Gaussian belief (mean, covariance) predicted through
// the system's dynamics with the input that was applied, and corrected by
// the measurements due at each control step. The step is split so that the
// detector and the stealthy attacker can read the predicted measurement and
// the innovation covariance before the correction.
//
// Numerics: the covariance is kept symmetric (symmetrised after every
// prediction and update; the EKF corrects in Joseph form, the UKF draws its
// sigma points from a Cholesky factor). An update whose covariance is then
// not positive definite (round-off, with a measurement far more precise than
// the prior) is redone in information form (information_update); normal
// updates are not touched by that, bit for bit. A covariance or innovation
// covariance that is not positive definite, or a non-finite value, throws
// RuntimeFailure naming the estimator, the stage and the time: never a
// silent NaN.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include "hocbf/model/system.hpp"
#include "hocbf/sensing/discrete_prediction.hpp"
#include "hocbf/sensing/estimator_settings.hpp"
#include "hocbf/sensing/measurement_model.hpp"
#include "hocbf/types.hpp"

namespace hocbf::sensing {

/// K = P H^T S^-1 (state_dim x measurement dim).
using GainMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                 kMaxStateDim, kMaxMeasurementDim>;

class Estimator {
 public:
  /// SYSTEM and MEASUREMENTS must outlive the estimator.
  Estimator(const model::System& system, const MeasurementModel& measurements,
            const EstimatorSettings& settings, const char* name);
  virtual ~Estimator() = default;
  Estimator(const Estimator&) = delete;
  Estimator& operator=(const Estimator&) = delete;

  const char* name() const { return name_; }
  /// A new run starts from this prior (P must be symmetric positive definite).
  void reset(const StateVector& mean, const StateMatrix& covariance);

  /// The belief at t + dt from the belief at t, with U held over [t, t + dt).
  virtual void predict(const InputVector& u, double dt, double t_end) = 0;
  /// The predicted measurement and innovation covariance S = cov(z) + R of the
  /// measurements due at STEP, at the current belief, and the factor of S.
  virtual void predict_measurement(int step, double t) = 0;
  /// The correction by RESIDUAL = z - predicted measurement (angles wrapped)
  /// of the measurements predict_measurement was called for. Computed, then
  /// checked, then committed: a residual that is not finite, whose
  /// normalised innovation squared overflows (a measurement of 1e308), or a
  /// correction that fails (RuntimeFailure) leaves the belief as it was.
  void update(const MeasurementVector& residual, double t);

  /// RESIDUAL = Z - the predicted measurement, its angle components wrapped
  /// to (-pi, pi] (after predict_measurement; Z of the due components).
  void residual(const MeasurementVector& z, MeasurementVector& residual) const;
  /// The normalised innovation squared RESIDUAL^T S^-1 RESIDUAL (after
  /// predict_measurement), the detector's statistic; skipped components
  /// count as 0.
  double normalised_innovation_squared(const MeasurementVector& residual) const;
  /// The components the last predict_measurement skipped (the bearings of
  /// landmarks within kBearingMinRange of the estimate: their row of H is 0,
  /// their residual counts as 0, so they change nothing), and the degrees of
  /// freedom left for the detector: the due components minus those.
  int skipped_count() const { return skipped_; }
  int degrees_of_freedom() const { return static_cast<int>(z_pred_.size()) - skipped_; }

  const StateVector& mean() const { return x_; }
  const StateMatrix& covariance() const { return p_; }
  const MeasurementVector& predicted_measurement() const { return z_pred_; }
  const MeasurementMatrix& innovation_covariance() const { return s_; }
  /// The Cholesky factor of S (valid after predict_measurement).
  const Eigen::LLT<MeasurementMatrix>& innovation_factor() const { return s_factor_; }

 protected:
  /// The kind's correction of x_ and p_ (update() checks and restores).
  virtual void correct(const MeasurementVector& residual, double t) = 0;
  /// Factors s_ (RuntimeFailure when it is not positive definite).
  void factor_innovation(double t);
  /// Symmetrises p_ and checks that it and x_ are finite (RuntimeFailure).
  void settle(const char* stage, double t);
  /// Symmetrises p_; true when it is then finite and positive definite (its
  /// Cholesky factor exists): whether the standard update can stand.
  bool covariance_usable();
  /// The fallback of an update whose standard form lost positive
  /// definiteness to round-off (a measurement so precise that the posterior
  /// variance is below the rounding of the prior's, 1e-16 of it): the
  /// information form P = (PRIOR^-1 + H^T R^-1 H)^-1, a sum of positive
  /// definite terms inverted through Cholesky factors, whose errors are
  /// relative to each entry instead of to the largest. Into p_
  /// (RuntimeFailure when even that is not positive definite).
  void information_update(const StateMatrix& prior, const MeasurementJacobian& h,
                          const MeasurementMatrix& r, double t);
  /// After a prediction: when p_ (symmetric, finite, positive variances) has
  /// no Cholesky factor, a state the belief pins down to below the rounding
  /// of the others' variances (after a very precise measurement, x and v
  /// become correlated to 1 - 1e-30), inflates each variance by the smallest
  /// of 1e-15, 1e-14, ..., 1e-10 of itself that restores one: a conservative
  /// change below what double precision resolves. RuntimeFailure when none
  /// does. A covariance that has a factor is left as it is, bit for bit.
  void keep_positive_definite(const char* stage, double t);
  /// RESIDUAL with the skipped components (skip_) set to 0: what the
  /// detector and the correction use of a residual that may have been
  /// changed after residual() (an attack's bias).
  MeasurementVector without_skipped(const MeasurementVector& residual) const;
  [[noreturn]] void fail(const std::string& what, double t) const;

  const model::System& system_;

  const MeasurementModel& measurements_;
  const char* name_;
  int n_;
  StateVector q_diag_;  ///< process noise variances per step
  StateVector x_;
  StateMatrix p_;
  MeasurementVector z_pred_;
  MeasurementMatrix s_;
  Eigen::LLT<MeasurementMatrix> s_factor_;
  MeasurementVector r_diag_;  ///< measurement noise variances of the due components
  MeasurementVector angles_;  ///< 1 where a due component is an angle
  MeasurementVector skip_;    ///< 1 where a due component is skipped at this step
  int skipped_ = 0;
  int step_ = -1;  ///< the step predict_measurement was called for
};

/// The estimator of SETTINGS.type (ekf or ukf).
std::unique_ptr<Estimator> make_estimator(const model::System& system,
                                          const MeasurementModel& measurements,
                                          const EstimatorSettings& settings);

/// A run's prior belief: mean estimator.initial_mean (default INITIAL_STATE),
/// covariance diag(estimator.initial_std^2) (default 0.1 each), plus a draw of
/// N(0, P0) from SEED (sensing.seed, on a stream of its own) with
/// estimator.draw_initial_error.
struct Prior {
  StateVector mean;
  StateMatrix covariance;
};
Prior run_prior(const EstimatorSettings& settings, const StateVector& initial_state,
                std::uint64_t seed);

}  // namespace hocbf::sensing
