#pragma once
// estimator.type: ukf. The unscented transform with 2n + 1 sigma points
// x +- sqrt(n + lambda) L_i, L the lower Cholesky factor of P (a factor that
// fails is a RuntimeFailure: the covariance lost positive definiteness),
// lambda = alpha^2 (n + kappa) - n, weights W_m0 = lambda / (n + lambda),
// W_c0 = W_m0 + 1 - alpha^2 + beta, W_i = 1 / (2 (n + lambda)). Prediction
// through RK4 with the applied input; the correction from sigma points drawn
// again at the predicted belief, angles averaged through wrapped differences
// (docs/estimation.md).
#include "hocbf/sensing/estimator.hpp"

namespace hocbf::sensing {

class UnscentedKalmanFilter final : public Estimator {
 public:
  UnscentedKalmanFilter(const model::System& system, const MeasurementModel& measurements,
                        const EstimatorSettings& settings);

  void predict(const InputVector& u, double dt, double t_end) override;
  void predict_measurement(int step, double t) override;

 private:
  void correct(const MeasurementVector& residual, double t) override;
  static constexpr int kMaxSigma = 2 * kMaxStateDim + 1;
  using SigmaStates = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                    kMaxStateDim, kMaxSigma>;
  using SigmaMeasurements = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                          kMaxMeasurementDim, kMaxSigma>;
  /// The sigma points of the current belief into sigma_.
  void draw_sigma_points(const char* stage, double t);
  double mean_weight(int i) const { return i == 0 ? wm0_ : wi_; }
  double cov_weight(int i) const { return i == 0 ? wc0_ : wi_; }

  double scale_;  ///< sqrt(n + lambda)
  double wm0_, wc0_, wi_;
  SigmaStates sigma_, propagated_;
  SigmaMeasurements z_sigma_;
  GainMatrix pxz_;
  GainMatrix k_;
  Eigen::LLT<StateMatrix> p_factor_;
  StateVector prior_mean_;  ///< the mean the update's sigma points were drawn at
};

}  // namespace hocbf::sensing
