#pragma once
// Sensing error models (DESIGN.md section 3): the measurement z = x + e with the
// error e on the position components. Seeded and reproducible: the same config
// and seed give the same sequence of errors.
#include <Eigen/Core>
#include <memory>
#include <random>
#include <vector>

#include "hocbf/config/scenario.hpp"
#include "hocbf/types.hpp"

namespace hocbf::sensing {

class SensingModel {
 public:
  virtual ~SensingModel() = default;
  /// Measurement of the true state at one control step.
  virtual State measure(const Eigen::Ref<const State>& x_true) = 0;
  /// Restart the error sequence from the seed.
  virtual void reset() = 0;
};

/// The model selected by scenario.sensing (worst_case uses scenario.obstacles).
std::unique_ptr<SensingModel> make_sensing_model(const config::Scenario& scenario);

}  // namespace hocbf::sensing
