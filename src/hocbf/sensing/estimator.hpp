#pragma once
// State estimator behind an interface: x_hat from the measurement. For now the
// estimate is the measurement itself (the paper's setting); a Kalman filter
// takes its place in the estimation issue.
#include "hocbf/types.hpp"

namespace hocbf::sensing {

class Estimator {
 public:
  virtual ~Estimator() = default;
  virtual StateVector estimate(double t, const StateVector& z) = 0;
  virtual void reset() = 0;
};

class PassThroughEstimator final : public Estimator {
 public:
  StateVector estimate(double /*t*/, const StateVector& z) override { return z; }
  void reset() override {}
};

}  // namespace hocbf::sensing
