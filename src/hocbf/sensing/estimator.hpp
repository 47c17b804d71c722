#pragma once
// State estimator behind an interface: x_hat from the measurement. For now the
// estimate is the measurement itself (the paper's setting); a Kalman filter
// could take its place.
#include <Eigen/Core>

#include "hocbf/types.hpp"

namespace hocbf::sensing {

class Estimator {
 public:
  virtual ~Estimator() = default;
  virtual State estimate(double t, const Eigen::Ref<const State>& z) = 0;
  virtual void reset() = 0;
};

class PassThroughEstimator final : public Estimator {
 public:
  State estimate(double /*t*/, const Eigen::Ref<const State>& z) override { return z; }
  void reset() override {}
};

}  // namespace hocbf::sensing
