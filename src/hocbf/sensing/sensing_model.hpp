#pragma once
// Sensing error models (sensing.error): the measurement z = x + e with the
// error e on chosen state components (sensing.error.components; the bias's
// keys for constant_bias). Seeded and reproducible: the same settings and
// seed give the same sequence of errors on every machine.
#include <memory>
#include <vector>

#include "hocbf/barrier/barrier_kinds.hpp"
#include "hocbf/sensing/sensing_settings.hpp"
#include "hocbf/types.hpp"

namespace hocbf::sensing {

class SensingModel {
 public:
  virtual ~SensingModel() = default;
  /// Measurement of the true state at one control step.
  virtual StateVector measure(const StateVector& x_true) = 0;
  /// Restart the error sequence from the seed.
  virtual void reset() = 0;
};

/// The model selected by SETTINGS; worst_case hides the nearest of BARRIERS
/// (it needs at least one: InputError otherwise).
std::unique_ptr<SensingModel> make_sensing_model(const SensingSettings& settings,
                                                 const std::vector<barrier::AnyBarrier>& barriers);

}  // namespace hocbf::sensing
