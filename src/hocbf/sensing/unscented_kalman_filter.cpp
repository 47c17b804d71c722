#include "hocbf/sensing/unscented_kalman_filter.hpp"

#include <cmath>

namespace hocbf::sensing {

UnscentedKalmanFilter::UnscentedKalmanFilter(const model::System& system,
                                             const MeasurementModel& measurements,
                                             const EstimatorSettings& settings)
    : Estimator(system, measurements, settings, "ukf") {
  const double n = n_;
  const double a2 = settings.ukf_alpha * settings.ukf_alpha;
  const double lambda = a2 * (n + settings.ukf_kappa) - n;
  scale_ = std::sqrt(n + lambda);  // the reader keeps n + lambda > 0
  wm0_ = lambda / (n + lambda);
  wc0_ = wm0_ + 1.0 - a2 + settings.ukf_beta;
  wi_ = 0.5 / (n + lambda);
}

void UnscentedKalmanFilter::draw_sigma_points(const char* stage, double t) {
  p_factor_.compute(p_);
  if (p_factor_.info() != Eigen::Success) {
    fail(std::string("the covariance is not positive definite (Cholesky failed drawing the "
                     "sigma points of the ") +
             stage + ")",
         t);
  }
  const StateMatrix l = p_factor_.matrixL();
  sigma_.resize(n_, 2 * n_ + 1);
  sigma_.col(0) = x_;
  for (int i = 0; i < n_; ++i) {
    sigma_.col(1 + i) = x_ + scale_ * l.col(i);
    sigma_.col(1 + n_ + i) = x_ - scale_ * l.col(i);
  }
}

void UnscentedKalmanFilter::predict(const InputVector& u, double dt, double t_end) {
  draw_sigma_points("prediction", t_end);
  const int count = 2 * n_ + 1;
  propagated_.resize(n_, count);
  for (int i = 0; i < count; ++i) {
    propagated_.col(i) = rk4_predict(system_, StateVector(sigma_.col(i)), u, dt);
  }
  x_.setZero();
  for (int i = 0; i < count; ++i) x_ += mean_weight(i) * propagated_.col(i);
  p_.setZero();
  for (int i = 0; i < count; ++i) {
    const StateVector d = propagated_.col(i) - x_;
    p_ += cov_weight(i) * d * d.transpose();
  }
  p_.diagonal() += q_diag_;
  settle("prediction", t_end);
  keep_positive_definite("prediction", t_end);
}

void UnscentedKalmanFilter::predict_measurement(int step, double t) {
  step_ = step;
  draw_sigma_points("update", t);
  const int count = 2 * n_ + 1;
  const int m = measurements_.due_dim(step);
  measurements_.noise_std(step, r_diag_);
  measurements_.angle_mask(step, angles_);
  z_sigma_.resize(m, count);
  MeasurementVector z;
  for (int i = 0; i < count; ++i) {
    measurements_.evaluate(step, StateVector(sigma_.col(i)), z);
    z_sigma_.col(i) = z;
  }
  if (!z_sigma_.allFinite()) fail("non-finite predicted measurement", t);
  skipped_ = measurements_.skip_mask(step, x_, skip_);
  if (skipped_ > 0) {
    // A bearing at the landmark: the sigma points' bearings scatter over
    // (-pi, pi] and say nothing; held at the centre's, it has no spread, no
    // cross-covariance, and so no effect.
    for (int r = 0; r < m; ++r)
      if (skip_(r) != 0.0) z_sigma_.row(r).setConstant(z_sigma_(r, 0));
  }
  // The mean of angles through their wrapped differences from the centre point.
  const MeasurementVector centre = z_sigma_.col(0);
  MeasurementVector mean_offset = MeasurementVector::Zero(m);
  for (int i = 0; i < count; ++i) {
    for (int r = 0; r < m; ++r) {
      const double d = z_sigma_(r, i) - centre(r);
      mean_offset(r) += mean_weight(i) * (angles_(r) != 0.0 ? wrap_angle(d) : d);
    }
  }
  z_pred_ = centre + mean_offset;
  prior_mean_ = x_;
  s_.setZero(m, m);
  pxz_.setZero(n_, m);
  for (int i = 0; i < count; ++i) {
    MeasurementVector dz(m);
    for (int r = 0; r < m; ++r) {
      const double d = z_sigma_(r, i) - z_pred_(r);
      dz(r) = angles_(r) != 0.0 ? wrap_angle(d) : d;
    }
    const StateVector dx = sigma_.col(i) - x_;
    s_ += cov_weight(i) * dz * dz.transpose();
    pxz_ += cov_weight(i) * dx * dz.transpose();
  }
  s_.diagonal() += r_diag_.cwiseProduct(r_diag_);
  factor_innovation(t);
  k_ = s_factor_.solve(pxz_.transpose()).transpose();
}

void UnscentedKalmanFilter::correct(const MeasurementVector& residual, double t) {
  const StateMatrix prior = p_;
  x_ += k_ * residual;
  const GainMatrix ks = k_ * s_;
  p_ -= ks * k_.transpose();
  if (!covariance_usable()) {
    // The EKF's information form at the mean the sigma points were drawn at,
    // with the measurement's exact Jacobian: the statistical linearisation
    // Pxz^T P^-1 carries the round-off of Pxz, 1e-16 of it, which R^-1
    // magnifies beyond the prior's information when R is that small.
    MeasurementVector z;
    MeasurementJacobian h;
    measurements_.evaluate(step_, prior_mean_, z, h);
    for (Eigen::Index r = 0; r < h.rows(); ++r)
      if (skipped_ > 0 && skip_(r) != 0.0) h.row(r).setZero();  // as the standard form has it
    if (!h.allFinite()) fail("non-finite measurement Jacobian (the update's fallback)", t);
    const MeasurementVector r = r_diag_.cwiseProduct(r_diag_);
    information_update(prior, h, MeasurementMatrix(r.asDiagonal()), t);
  }
  settle("update", t);
}

}  // namespace hocbf::sensing
