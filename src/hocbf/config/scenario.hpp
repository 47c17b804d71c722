#pragma once
// Plain config structs with defaults. The only way to fill them from a file is
// config::load_scenario (scenario_reader.hpp), which validates every field.
// Units are SI, angles in radians. docs/config.md lists every key.
#include <cstdint>
#include <string>
#include <vector>

#include "hocbf/types.hpp"

namespace hocbf::config {

struct InputBounds {
  Input lo{-5.0, -1.0};  ///< [a_min (m/s^2), omega_min (rad/s)]
  Input hi{5.0, 1.0};    ///< [a_max, omega_max]
};

struct SimulationConfig {
  double duration = 20.0;          ///< s
  double control_period = 0.05;    ///< s, zero-order hold of the filtered input
  double rel_tol = 1e-8;           ///< CVODE relative tolerance
  double abs_tol = 1e-10;          ///< CVODE absolute tolerance
  int max_internal_steps = 10000;  ///< CVODE mxstep per control period
};

struct Obstacle {
  Vec2 center{10.0, 12.0};  ///< m
  double radius = 2.0;      ///< m, D in eq. 18
};

enum class SensingErrorType { kNone, kConstantBias, kRandomBias, kUniformBall, kWorstCase };

struct SensingConfig {
  SensingErrorType type = SensingErrorType::kNone;
  Vec2 bias{0.0, 0.0};     ///< m, constant_bias only: estimate = true + bias
  double magnitude = 0.0;  ///< m, random_bias / uniform_ball / worst_case
  std::uint64_t seed = 1;
};

enum class ControllerType { kMpc, kGoToGoal };

// MPC cost weights (docs/mpc.md). Stage terms are integrals over the horizon
// (dt * w * term); the goal and terminal terms are pseudo-Huber in the
// distance d to the goal: d^2 within about approach_distance, linear beyond.
struct MpcWeights {
  double goal = 0.2;          ///< stage weight on the goal penalty (1/(m^2 s))
  double speed = 10.0;        ///< stage weight on (v - v_ref(d))^2, v_ref tapering to 0 at the goal
  double effort_a = 0.05;     ///< stage weight on a^2
  double effort_omega = 0.1;  ///< stage weight on omega^2
  double rate_a = 0.1;        ///< stage weight on (da/dt)^2, i.e. (w/dt) (a_k - a_{k-1})^2
  double rate_omega = 0.5;    ///< stage weight on (domega/dt)^2
  double terminal = 1.0;      ///< weight on the goal penalty at the end of the horizon
};

struct ControllerConfig {
  ControllerType type = ControllerType::kMpc;
  Vec2 goal{20.0, 20.0};        ///< m
  double goal_tolerance = 0.5;  ///< m, reached_goal when the true position is this close
  double speed_ref = 2.0;       ///< m/s, cruise speed the MPC tracks far from the goal
  /// m, distance over which the reference speed tapers to 0 and the goal cost
  /// turns from quadratic to linear (go_to_goal slows down over it too)
  double approach_distance = 2.0;
  // go_to_goal feedback gains
  double k_speed = 1.0;    ///< 1/s
  double k_heading = 2.0;  ///< 1/s
  // MPC
  int horizon = 20;   ///< steps
  double step = 0.1;  ///< s per horizon step
  MpcWeights weights;
  std::string algorithm = "LD_SLSQP";  ///< any gradient-based NLopt algorithm name
  int max_iterations = 200;            ///< cap on NLopt cost/gradient evaluations per solve
  /// s per solve. A safety net only: a solve stopped by the clock depends on
  /// the machine's load, so runs are reproducible only while the evaluation
  /// cap binds first (it does, by far, at the defaults).
  double max_time = 1.0;
  double tolerance = 1e-6;  ///< relative tolerance on the cost
};

enum class FilterType { kNone, kCbf, kHocbf, kMrCbf, kHoMrCbf };

enum class ClassKType { kLinear, kPower };

struct ClassKConfig {
  ClassKType type = ClassKType::kLinear;
  /// One penalty for every order (size 1) or one per order (size = relative degree).
  std::vector<double> penalty{1.5};
  double exponent = 1.0;  ///< power type only: alpha(s) = p s |s|^(exponent-1)
};

enum class LipschitzMode { kAnalytic, kManual, kSampled };

struct LipschitzConfig {
  LipschitzMode mode = LipschitzMode::kAnalytic;
  double l_sum = 0.0;          ///< manual: L_sum
  double l_g = 0.0;            ///< manual: L[Lg Lf^{m-1} h]
  int samples = 64;            ///< sampled: samples of the eps-ball per evaluation
  double safety_factor = 1.2;  ///< sampled: multiplies the largest sampled gradient norm
};

enum class OnInfeasible { kLeastViolation, kPerformance, kBrake };

struct FilterConfig {
  FilterType type = FilterType::kNone;
  ClassKConfig class_k;
  double epsilon = 0.0;  ///< m, the error bound the filter assumes
  /// State components the measurement error touches (indices into [x,y,v,theta]).
  std::vector<int> error_components{0, 1};
  bool allow_unsafe_start = false;
  LipschitzConfig lipschitz;
  OnInfeasible on_infeasible = OnInfeasible::kLeastViolation;
  double tolerance = 1e-10;  ///< SLSQP tolerance on x
  int max_iterations = 200;
};

struct GridAxis {
  double min = 0.0;
  double max = 20.0;
  int count = 101;
};

struct BoundMapConfig {
  GridAxis x{0.0, 20.0, 101};
  GridAxis y{2.0, 22.0, 101};
  double v = 10.0;              ///< m/s
  double theta = 0.0;           ///< rad
  double eps_max = 10.0;        ///< m, upper end of the bisection for eps_feasible
  double eps_tolerance = 1e-6;  ///< m, bisection stops when the bracket is this narrow
};

struct Scenario {
  std::string source = "<memory>";  ///< file the scenario came from (for messages)
  std::string model = "unicycle";
  State initial_state{0.0, 0.0, 2.0, 0.7853981633974483};
  InputBounds input_bounds;
  SimulationConfig simulation;
  std::vector<Obstacle> obstacles{Obstacle{}};
  SensingConfig sensing;
  ControllerConfig controller;
  FilterConfig filter;
  BoundMapConfig bound_map;
};

}  // namespace hocbf::config
