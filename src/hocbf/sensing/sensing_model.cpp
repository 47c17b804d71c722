#include "hocbf/sensing/sensing_model.hpp"

#include <string>

#include "hocbf/errors.hpp"
#include "hocbf/sensing/random.hpp"
#include "hocbf/sensing/worst_case.hpp"

namespace hocbf::sensing {
namespace {

// The error touches the position only (DESIGN.md section 1).
State with_position_error(const Eigen::Ref<const State>& x, const Vec2& e) {
  State z = x;
  z.head<2>() += e;
  return z;
}

class NoError final : public SensingModel {
 public:
  State measure(const Eigen::Ref<const State>& x) override { return x; }
  void reset() override {}
};

class ConstantBias final : public SensingModel {
 public:
  explicit ConstantBias(const Vec2& bias) : bias_(bias) {}
  State measure(const Eigen::Ref<const State>& x) override { return with_position_error(x, bias_); }
  void reset() override {}

 private:
  Vec2 bias_;
};

// A bias of fixed norm whose direction is drawn once per run from the seed.
class RandomBias final : public SensingModel {
 public:
  RandomBias(double magnitude, std::uint64_t seed) : magnitude_(magnitude), seed_(seed) { reset(); }
  State measure(const Eigen::Ref<const State>& x) override { return with_position_error(x, bias_); }
  void reset() override {
    std::mt19937_64 engine(seed_);
    bias_ = magnitude_ * uniform_unit_direction(engine);
  }

 private:
  double magnitude_;
  std::uint64_t seed_;
  Vec2 bias_ = Vec2::Zero();
};

// A fresh error every step, uniform by area in the disk of radius magnitude.
class UniformBall final : public SensingModel {
 public:
  UniformBall(double magnitude, std::uint64_t seed)
      : magnitude_(magnitude), seed_(seed), engine_(seed) {}
  State measure(const Eigen::Ref<const State>& x) override {
    return with_position_error(x, magnitude_ * uniform_in_unit_disk(engine_));
  }
  void reset() override { engine_.seed(seed_); }

 private:
  double magnitude_;
  std::uint64_t seed_;
  std::mt19937_64 engine_;
};

// Each step the error of norm magnitude that hides the nearest obstacle most.
class WorstCase final : public SensingModel {
 public:
  WorstCase(double magnitude, std::vector<config::Obstacle> obstacles)
      : magnitude_(magnitude), obstacles_(std::move(obstacles)) {}
  State measure(const Eigen::Ref<const State>& x) override {
    return with_position_error(x, worst_case_error(x.head<2>(), obstacles_, magnitude_));
  }
  void reset() override {}

 private:
  double magnitude_;
  std::vector<config::Obstacle> obstacles_;
};

}  // namespace

std::unique_ptr<SensingModel> make_sensing_model(const config::Scenario& scenario) {
  const config::SensingConfig& s = scenario.sensing;
  switch (s.type) {
    case config::SensingErrorType::kNone:
      return std::make_unique<NoError>();
    case config::SensingErrorType::kConstantBias:
      return std::make_unique<ConstantBias>(s.bias);
    case config::SensingErrorType::kRandomBias:
      return std::make_unique<RandomBias>(s.magnitude, s.seed);
    case config::SensingErrorType::kUniformBall:
      return std::make_unique<UniformBall>(s.magnitude, s.seed);
    case config::SensingErrorType::kWorstCase:
      if (scenario.obstacles.empty()) {
        throw InputError(scenario.source +
                         ": sensing.error.type: worst_case needs at least one obstacle "
                         "(the error points away from the nearest one)");
      }
      return std::make_unique<WorstCase>(s.magnitude, scenario.obstacles);
  }
  throw InputError(scenario.source + ": sensing.error.type: unknown value " +
                   std::to_string(static_cast<int>(s.type)));
}

}  // namespace hocbf::sensing
