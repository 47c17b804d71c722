#pragma once
// estimator.type: ekf. Prediction x- = RK4(x, u), P- = F P F^T + Q with F the
// step's Jacobian; correction with H = ds/dx at x-, S = H P- H^T + R,
// K = P- H^T S^-1, x = x- + K r and the covariance in Joseph form
// P = (I - K H) P- (I - K H)^T + K R K^T, which stays symmetric positive
// semi-definite for any K (docs/estimation.md).
#include "hocbf/sensing/estimator.hpp"

namespace hocbf::sensing {

class ExtendedKalmanFilter final : public Estimator {
 public:
  ExtendedKalmanFilter(const model::System& system, const MeasurementModel& measurements,
                       const EstimatorSettings& settings)
      : Estimator(system, measurements, settings, "ekf") {}

  void predict(const InputVector& u, double dt, double t_end) override;
  void predict_measurement(int step, double t) override;

 private:
  void correct(const MeasurementVector& residual, double t) override;
  StateMatrix f_;
  MeasurementJacobian h_;
  GainMatrix k_;
};

}  // namespace hocbf::sensing
