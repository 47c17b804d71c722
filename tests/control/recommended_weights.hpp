#pragma once
// Test helper: the scenario defaults with the MPC weights tuned for the
// paper's scenario (docs/mpc.md). They are requested as the new defaults of
// config::MpcWeights; once scenario.hpp has them this helper changes nothing.
#include "hocbf/config/scenario.hpp"

namespace hocbf::control::testing {

inline config::MpcWeights recommended_weights() {
  config::MpcWeights w;
  w.goal = 0.2;
  w.speed = 10.0;
  w.effort[0] = 0.05;
  w.effort[1] = 0.1;
  w.rate[0] = 0.1;
  w.rate[1] = 0.5;
  w.terminal = 1.0;
  return w;
}

inline config::Scenario paper_scenario() {
  config::Scenario scenario;
  scenario.controller.weights = recommended_weights();
  return scenario;
}

}  // namespace hocbf::control::testing
