#pragma once
// Which NLopt algorithms the MPC accepts (controller.algorithm), and the
// controller's config checks that need this knowledge. Config validation calls these.
#include <string>

#include "hocbf/control/controller_settings.hpp"
#include "hocbf/diagnostics.hpp"
#include "hocbf/model/system.hpp"

namespace hocbf::control {

/// The box-constrained DDP solver of box_ddp.hpp (the default).
inline constexpr const char* kBoxDdp = "box_ddp";
bool is_box_ddp(const std::string& name);

/// True for box_ddp and for the NLopt names of local, gradient-based algorithms that accept
/// bound constraints and need no subsidiary optimizer: LD_SLSQP, LD_MMA,
/// LD_CCSAQ, LD_LBFGS, LD_TNEWTON, LD_TNEWTON_RESTART, LD_TNEWTON_PRECOND,
/// LD_TNEWTON_PRECOND_RESTART, LD_VAR1, LD_VAR2. Derivative-free (LN_*, GN_*),
/// global (GD_*) and wrapper algorithms (LD_AUGLAG*, G_MLSL*, AUGLAG*) are not.
bool is_supported_mpc_algorithm(const std::string& name);

/// The dense MPC algorithms: LD_SLSQP keeps a dense quasi-Newton matrix and
/// solves a dense least-squares subproblem over all horizon x inputs
/// variables, so one iteration costs their cube, and NLopt reads the clock
/// (controller.max_time) only between iterations: at 2,000 variables one
/// solve took 19 s with max_time 1 s (issue 22, A5). The others are
/// limited-memory or DDP: linear in the horizon.
bool is_dense_mpc_algorithm(const std::string& name);
/// The most variables (controller.horizon x the system's inputs) a dense
/// algorithm is given: at 400, one LD_SLSQP solve stopped by max_time takes
/// 0.1 s on the reference machine (docs/mpc.md), a tenth of the default
/// max_time; the cost grows as the cube beyond (0.85 s at 800).
inline constexpr int kDenseMpcMaxVariables = 400;
/// "" when HORIZON steps of INPUTS inputs suit ALGORITHM, else what is wrong.
std::string dense_horizon_problem(const std::string& algorithm, long horizon, int inputs);

/// The controller.* checks the performance controllers rely on: algorithm
/// name, horizon >= 1 (and, for a dense algorithm, horizon x inputs <=
/// kDenseMpcMaxVariables), step > 0, finite non-negative weights (one effort and
/// one rate weight per input of SYSTEM), max_iterations >= 1, max_time > 0,
/// tolerance >= 0, speed_ref >= 0, gains >= 0, clf_qp rate > 0 and weights.
void validate_controller(const ControllerSettings& settings, const model::System& system,
                         Diagnostics& diagnostics);

}  // namespace hocbf::control
