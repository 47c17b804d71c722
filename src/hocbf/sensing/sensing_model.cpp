#include "hocbf/sensing/sensing_model.hpp"

#include <stdexcept>
#include <string>

#include "hocbf/errors.hpp"
#include "hocbf/sensing/random.hpp"
#include "hocbf/sensing/worst_case.hpp"

namespace hocbf::sensing {
namespace {

StateVector with_error(const StateVector& x, const std::vector<int>& components,
                       const ErrorVector& e) {
  StateVector z = x;
  for (std::size_t k = 0; k < components.size(); ++k) {
    z(components[k]) += e(static_cast<int>(k));
  }
  return z;
}

class NoError final : public SensingModel {
 public:
  StateVector measure(const StateVector& x) override { return x; }
  void reset() override {}
};

class ConstantBias final : public SensingModel {
 public:
  explicit ConstantBias(const std::vector<std::pair<int, double>>& bias) {
    for (const auto& [i, b] : bias) {
      components_.push_back(i);
      values_.push_back(b);
    }
  }
  StateVector measure(const StateVector& x) override {
    StateVector z = x;
    for (std::size_t k = 0; k < components_.size(); ++k) z(components_[k]) += values_[k];
    return z;
  }
  void reset() override {}

 private:
  std::vector<int> components_;
  std::vector<double> values_;
};

// A bias of fixed norm whose direction is drawn once per run from the seed.
class RandomBias final : public SensingModel {
 public:
  RandomBias(double magnitude, std::uint64_t seed, std::vector<int> components)
      : magnitude_(magnitude), seed_(seed), components_(std::move(components)) {
    reset();
  }
  StateVector measure(const StateVector& x) override { return with_error(x, components_, bias_); }
  void reset() override {
    std::mt19937_64 engine(seed_);
    bias_ = magnitude_ * uniform_unit_direction(engine, static_cast<int>(components_.size()));
  }

 private:
  double magnitude_;
  std::uint64_t seed_;
  std::vector<int> components_;
  ErrorVector bias_;
};

// A fresh error every step, uniform by volume in the ball of radius magnitude.
class UniformBall final : public SensingModel {
 public:
  UniformBall(double magnitude, std::uint64_t seed, std::vector<int> components)
      : magnitude_(magnitude), seed_(seed), components_(std::move(components)), engine_(seed) {}
  StateVector measure(const StateVector& x) override {
    return with_error(
        x, components_,
        magnitude_ * uniform_in_unit_ball(engine_, static_cast<int>(components_.size())));
  }
  void reset() override { engine_.seed(seed_); }

 private:
  double magnitude_;
  std::uint64_t seed_;
  std::vector<int> components_;
  std::mt19937_64 engine_;
};

// Each step the error of norm magnitude that hides the nearest barrier most.
class WorstCase final : public SensingModel {
 public:
  WorstCase(double magnitude, std::vector<barrier::AnyBarrier> barriers,
            std::vector<int> components)
      : magnitude_(magnitude), barriers_(std::move(barriers)), components_(std::move(components)) {}
  StateVector measure(const StateVector& x) override {
    return with_error(x, components_, worst_case_error(x, barriers_, components_, magnitude_));
  }
  void reset() override {}

 private:
  double magnitude_;
  std::vector<barrier::AnyBarrier> barriers_;
  std::vector<int> components_;
};

}  // namespace

const std::vector<ErrorModelInfo>& error_models() {
  using Barriers = std::vector<barrier::AnyBarrier>;
  // The registration lines: one an error model.
  static const std::vector<ErrorModelInfo> models = {
      {SensingErrorType::kNone, "none", false, false, false, "no error: the estimate is the state",
       [](const SensingSettings&, const Barriers&) -> std::unique_ptr<SensingModel> {
         return std::make_unique<NoError>();
       }},
      {SensingErrorType::kConstantBias, "constant_bias", true, false, false,
       "estimate = true + bias on the states named in bias",
       [](const SensingSettings& s, const Barriers&) -> std::unique_ptr<SensingModel> {
         return std::make_unique<ConstantBias>(s.bias);
       }},
      {SensingErrorType::kRandomBias, "random_bias", false, true, false,
       "a constant bias of norm magnitude, direction drawn once per run from the seed",
       [](const SensingSettings& s, const Barriers&) -> std::unique_ptr<SensingModel> {
         return std::make_unique<RandomBias>(s.magnitude, s.seed, s.components);
       }},
      {SensingErrorType::kUniformBall, "uniform_ball", false, true, false,
       "a fresh error each step, uniform in the ball of radius magnitude",
       [](const SensingSettings& s, const Barriers&) -> std::unique_ptr<SensingModel> {
         return std::make_unique<UniformBall>(s.magnitude, s.seed, s.components);
       }},
      {SensingErrorType::kWorstCase, "worst_case", false, true, true,
       "each step the error of norm magnitude that hides the nearest barrier most",
       [](const SensingSettings& s, const Barriers& b) -> std::unique_ptr<SensingModel> {
         return std::make_unique<WorstCase>(s.magnitude, b, s.components);
       }},
  };
  return models;
}

const ErrorModelInfo& error_model_info(SensingErrorType type) {
  for (const auto& m : error_models()) {
    if (m.type == type) return m;
  }
  throw std::logic_error("sensing error type without a registry entry");
}

std::unique_ptr<SensingModel> make_sensing_model(const SensingSettings& s,
                                                 const std::vector<barrier::AnyBarrier>& barriers) {
  const ErrorModelInfo& info = error_model_info(s.type);
  if (info.needs_barriers && barriers.empty()) {
    throw InputError(std::string("sensing.error.type: ") + info.name +
                     " needs at least one barrier (the error points away from the nearest one)");
  }
  return info.make(s, barriers);
}

}  // namespace hocbf::sensing
