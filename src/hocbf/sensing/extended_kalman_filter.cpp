#include "hocbf/sensing/extended_kalman_filter.hpp"

namespace hocbf::sensing {

void ExtendedKalmanFilter::predict(const InputVector& u, double dt, double t_end) {
  x_ = rk4_predict(system_, x_, u, dt, f_);
  if (!f_.allFinite()) fail("non-finite Jacobian of the prediction", t_end);
  StateMatrix fp = f_ * p_;
  p_ = fp * f_.transpose();
  p_.diagonal() += q_diag_;
  settle("prediction", t_end);
  keep_positive_definite("prediction", t_end);
}

void ExtendedKalmanFilter::predict_measurement(int step, double t) {
  step_ = step;
  measurements_.evaluate(step, x_, z_pred_, h_);
  skipped_ = measurements_.skip_mask(step, x_, skip_);
  if (skipped_ > 0) {
    // A bearing at the landmark: no information, no row.
    for (Eigen::Index r = 0; r < h_.rows(); ++r)
      if (skip_(r) != 0.0) h_.row(r).setZero();
  }
  if (!h_.allFinite() || !z_pred_.allFinite()) fail("non-finite measurement Jacobian", t);
  measurements_.noise_std(step, r_diag_);
  measurements_.angle_mask(step, angles_);
  const MeasurementJacobian hp = h_ * p_;
  s_ = hp * h_.transpose();
  s_.diagonal() += r_diag_.cwiseProduct(r_diag_);
  factor_innovation(t);
  // K^T = S^-1 H P (P symmetric)
  k_ = s_factor_.solve(hp).transpose();
}

void ExtendedKalmanFilter::correct(const MeasurementVector& residual, double t) {
  const StateMatrix prior = p_;
  x_ += k_ * residual;
  StateMatrix a = -k_ * h_;
  a.diagonal().array() += 1.0;
  const StateMatrix ap = a * p_;
  const GainMatrix kr = k_ * r_diag_.cwiseProduct(r_diag_).asDiagonal();
  p_ = ap * a.transpose();
  p_ += kr * k_.transpose();
  if (!covariance_usable()) {
    const MeasurementVector r = r_diag_.cwiseProduct(r_diag_);
    information_update(prior, h_, MeasurementMatrix(r.asDiagonal()), t);
  }
  settle("update", t);
}

}  // namespace hocbf::sensing
