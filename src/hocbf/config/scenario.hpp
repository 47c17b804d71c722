#pragma once
// A scenario: one plain struct of every component's settings, with defaults
// (the paper's unicycle set-up). The settings structs belong to the
// components they configure; config/ only reads YAML into them
// (scenario_reader.hpp, which validates every field). Units are SI, angles in
// radians. The README lists every key.
#include <memory>
#include <string>
#include <vector>

#include "hocbf/analysis/bound_map_settings.hpp"
#include "hocbf/barrier/barrier_fields.hpp"
#include "hocbf/barrier/class_k.hpp"
#include "hocbf/config/diagnostics.hpp"
#include "hocbf/control/controller_settings.hpp"
#include "hocbf/filter/filter_settings.hpp"
#include "hocbf/model/input_bounds.hpp"
#include "hocbf/model/system.hpp"
#include "hocbf/robust/lipschitz_settings.hpp"
#include "hocbf/sensing/estimator_settings.hpp"
#include "hocbf/sensing/sensing_settings.hpp"
#include "hocbf/sim/simulation_settings.hpp"
#include "hocbf/types.hpp"

namespace hocbf::config {

// The component settings under their historical config names.
using InputBounds = model::InputBounds;
using SimulationConfig = sim::SimulationSettings;
using SensingErrorType = sensing::SensingErrorType;
using SensingConfig = sensing::SensingSettings;
using ControllerType = control::ControllerType;
using MpcWeights = control::MpcWeights;
using ControllerConfig = control::ControllerSettings;
using FilterType = filter::FilterType;
using OnInfeasible = filter::OnInfeasible;
using FilterConfig = filter::FilterSettings;
using ClassKType = barrier::ClassKType;
using ClassKConfig = barrier::ClassKSettings;
using LipschitzMode = robust::LipschitzMode;
using LipschitzConfig = robust::LipschitzSettings;
using GridAxis = analysis::GridAxis;
using BoundMapConfig = analysis::BoundMapSettings;

/// obstacles: the circle shorthand of planar systems, {center, radius, velocity}.
struct Obstacle {
  Vec2 center{10.0, 12.0};  ///< m
  double radius = 2.0;      ///< m, D in eq. 18
  /// m/s: the centre moves, c(t) = center + velocity t (a moving obstacle).
  Vec2 velocity{0.0, 0.0};
  bool moving() const { return velocity.x() != 0.0 || velocity.y() != 0.0; }
};

struct Scenario {
  std::string source = "<memory>";  ///< file the scenario came from (for messages)
  std::string model = "unicycle";   ///< model.type
  /// model.<parameter>, in the order of the system's parameter_info().
  std::vector<double> model_parameters;
  /// The system built from model and model_parameters (the reader sets it;
  /// the default is the unicycle). Immutable and shared by every component.
  std::shared_ptr<const model::System> system;
  StateVector initial_state = (StateVector(4) << 0.0, 0.0, 2.0, 0.7853981633974483).finished();
  InputBounds input_bounds;
  SimulationConfig simulation;
  /// The circle shorthand; each is one barrier (listed before `barriers`).
  std::vector<Obstacle> obstacles{Obstacle{}};
  /// barriers: every other barrier, any kind (barrier/barrier_kinds.hpp).
  std::vector<barrier::BarrierSpec> barriers;
  /// The key of the first barrier whose h depends on time (a moving
  /// obstacle: "obstacles.1.velocity"), and its FILE:LINE:COL; empty when
  /// every barrier is static. What evaluates barriers without a time (the
  /// bound map, the filter command) refuses it by this key (the reader sets it).
  std::string moving_barrier_key;
  std::string moving_barrier_location;
  SensingConfig sensing;
  /// estimator.*: none (the estimate is the measurement), ekf or ukf.
  sensing::EstimatorSettings estimator;
  ControllerConfig controller;
  FilterConfig filter;
  BoundMapConfig bound_map;

  Scenario();
  /// The system (never null).
  const model::System& system_model() const { return *system; }
};

}  // namespace hocbf::config
