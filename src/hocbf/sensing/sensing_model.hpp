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

/// The registry of error models (sensing.error.type): one line a model in
/// sensing_model.cpp says its name, which keys it takes and how it is made;
/// the reader and the factory read it from there (docs/extending.md).
struct ErrorModelInfo {
  SensingErrorType type;
  const char* name;     ///< sensing.error.type
  bool bias;            ///< takes sensing.error.bias.<state> (required)
  bool magnitude;       ///< takes sensing.error.magnitude (required) and .components
  bool needs_barriers;  ///< needs at least one barrier
  const char* summary;  ///< one line for the README
  std::unique_ptr<SensingModel> (*make)(const SensingSettings&,
                                        const std::vector<barrier::AnyBarrier>&);
};

/// Every error model, in the order the reader lists them.
const std::vector<ErrorModelInfo>& error_models();
const ErrorModelInfo& error_model_info(SensingErrorType type);

/// The model selected by SETTINGS; worst_case hides the nearest of BARRIERS
/// (it needs at least one: InputError otherwise).
std::unique_ptr<SensingModel> make_sensing_model(const SensingSettings& settings,
                                                 const std::vector<barrier::AnyBarrier>& barriers);

}  // namespace hocbf::sensing
