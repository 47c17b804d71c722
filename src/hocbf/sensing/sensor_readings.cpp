#include "hocbf/sensing/sensor_readings.hpp"

#include "hocbf/sensing/random.hpp"

namespace hocbf::sensing {
namespace {

// The noise draws from its own stream (the seed xor a constant), so that the
// error model's sequence (seeded with sensing.seed itself) is the same with
// or without it.
constexpr std::uint64_t kNoiseStream = 0x6e6f697365000001ULL;

}  // namespace

SensorReadings::SensorReadings(SensingModel& error, const MeasurementModel& measurements,
                               std::uint64_t seed)
    : error_(error), measurements_(measurements), seed_(seed) {
  reset();
}

void SensorReadings::reset() { noise_engine_.seed(seed_ ^ kNoiseStream); }

void SensorReadings::read(int step, const StateVector& x, MeasurementVector& z) {
  const int m = measurements_.due_dim(step);
  if (m == 0) {
    z.resize(0);
    return;
  }
  // The sensors read the state as the error model corrupts it, plus noise.
  const StateVector corrupted = error_.measure(x);
  measurements_.evaluate(step, corrupted, z);
  measurements_.noise_std(step, sd_);
  for (int r = 0; r < m; ++r) z(r) += sd_(r) * standard_normal(noise_engine_);
}

}  // namespace hocbf::sensing
