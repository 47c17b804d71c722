#pragma once
// controller.*: the performance controller and its settings (docs/mpc.md).
#include <string>
#include <vector>

#include "hocbf/control/controller_types.hpp"
#include "hocbf/types.hpp"

namespace hocbf::control {

// MPC cost weights (docs/mpc.md). Stage terms are integrals over the horizon
// (dt * w * term); the goal and terminal terms are pseudo-Huber in the
// distance d to the goal: d^2 within about approach_distance, linear beyond.
struct MpcWeights {
  double goal = 0.2;    ///< stage weight on the goal penalty (1/(m^2 s)); planar systems
  double speed = 10.0;  ///< stage weight on (speed - v_ref(d))^2, v_ref tapering to 0 at the goal
  /// Stage weights on u_j^2, one per input (weights.effort_<input>). The
  /// unicycle's: effort_a 0.05, effort_omega 0.1.
  std::vector<double> effort{0.05, 0.1};
  /// Stage weights on (du_j/dt)^2, i.e. (w/dt) (u_j,k - u_j,k-1)^2 (weights.rate_<input>).
  std::vector<double> rate{0.1, 0.5};
  double terminal = 1.0;  ///< weight on the goal penalty at the end of the horizon
};

/// The CLF-QP performance controller (Ames et al. 2014, the CBF-CLF-Helper
/// ACC demo): min 1/2 w |u - u_ref|^2 + 1/2 p d^2 s.t.
/// LgV u - d <= -LfV - rate V, V = (speed - speed_ref)^2.
struct ClfQpSettings {
  double rate = 5.0;           ///< lambda, 1/s
  double input_weight = -1.0;  ///< w; < 0 means the system's default (acc: 2/m^2, else 1)
  double slack_weight = 2e-2;  ///< p
};

struct ControllerSettings {
  ControllerType type = ControllerType::kMpc;
  Vec2 goal{20.0, 20.0};        ///< m (planar systems)
  double goal_tolerance = 0.5;  ///< m, reached_goal when the true position is this close
  double speed_ref = 2.0;       ///< m/s, cruise speed the controllers track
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
  std::string algorithm = "box_ddp";  ///< box_ddp or a gradient-based NLopt algorithm name
  int max_iterations = 200;           ///< cap on NLopt cost/gradient evaluations per solve
  /// s per solve. A safety net only: a solve stopped by the clock depends on
  /// the machine's load, so runs are reproducible only while the evaluation
  /// cap binds first (it does, by far, at the defaults).
  double max_time = 1.0;
  double tolerance = 1e-6;  ///< relative tolerance on the cost
  ClfQpSettings clf_qp;
};

}  // namespace hocbf::control
