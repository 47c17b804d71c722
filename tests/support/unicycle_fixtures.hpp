#pragma once
// The paper's unicycle as the runtime System and its circle obstacles as
// barriers, for tests that drive one component directly.
#include <vector>

#include "hocbf/barrier/barrier_kinds.hpp"
#include "hocbf/config/scenario.hpp"
#include "hocbf/model/system.hpp"
#include "hocbf/model/unicycle.hpp"

namespace hocbf::testing {

inline const model::System& unicycle() {
  static const model::SystemModel<model::Unicycle> system(std::vector<double>{});
  return system;
}

inline std::vector<barrier::AnyBarrier> circles(const std::vector<config::Obstacle>& obstacles) {
  std::vector<barrier::AnyBarrier> out;
  for (const auto& o : obstacles) out.emplace_back(barrier::CircleBarrier(o.center, o.radius));
  return out;
}

}  // namespace hocbf::testing
