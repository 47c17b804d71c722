#include "hocbf/control/mpc_algorithm.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "hocbf/value_rules.hpp"

namespace hocbf::control {

bool is_box_ddp(const std::string& name) { return name == kBoxDdp; }

bool is_supported_mpc_algorithm(const std::string& name) {
  if (is_box_ddp(name)) return true;
  // nlopt_algorithm_from_string returns -1 for an unknown name.
  const int code = static_cast<int>(nlopt_algorithm_from_string(name.c_str()));
  if (code < 0) return false;
  switch (static_cast<nlopt_algorithm>(code)) {
    case NLOPT_LD_SLSQP:
    case NLOPT_LD_MMA:
    case NLOPT_LD_CCSAQ:
    case NLOPT_LD_LBFGS:
    case NLOPT_LD_TNEWTON:
    case NLOPT_LD_TNEWTON_RESTART:
    case NLOPT_LD_TNEWTON_PRECOND:
    case NLOPT_LD_TNEWTON_PRECOND_RESTART:
    case NLOPT_LD_VAR1:
    case NLOPT_LD_VAR2:
      return true;
    default:
      return false;
  }
}

bool is_dense_mpc_algorithm(const std::string& name) { return name == "LD_SLSQP"; }

std::string dense_horizon_problem(const std::string& algorithm, long horizon, int inputs) {
  if (!is_dense_mpc_algorithm(algorithm)) return "";
  const long variables = horizon * inputs;
  if (variables <= kDenseMpcMaxVariables) return "";
  return "horizon " + std::to_string(horizon) + " x " + std::to_string(inputs) +
         " inputs = " + std::to_string(variables) + " variables for " + algorithm +
         ", a dense solver whose iteration is cubic in them and which looks at max_time only "
         "between iterations";
}

namespace {
std::string str(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// The reader checks the same rules (value_rules.hpp); these repeat them for
// settings built in code.
void require(const NumberRule& rule, Diagnostics& diagnostics, const std::string& path,
             double value) {
  if (!rule.accepts(value)) {
    diagnostics.error(path, "value " + str(value) + " is out of range", rule.expected);
  }
}
void require(const IntegerRule& rule, Diagnostics& diagnostics, const std::string& path,
             long value) {
  if (!rule.accepts(value)) {
    diagnostics.error(path, "value " + std::to_string(value) + " is out of range", rule.expected());
  }
}
}  // namespace

void validate_controller(const ControllerSettings& c, const model::System& system,
                         Diagnostics& diagnostics) {
  require(rules::kNonNegative, diagnostics, "controller.speed_ref", c.speed_ref);
  require(rules::kPositive, diagnostics, "controller.k_speed", c.k_speed);
  require(rules::kPositive, diagnostics, "controller.k_heading", c.k_heading);
  if (c.type == ControllerType::kClfQp) {
    require(rules::kClfRate, diagnostics, "controller.clf_qp.rate", c.clf_qp.rate);
    require(rules::kPositive, diagnostics, "controller.clf_qp.slack_weight", c.clf_qp.slack_weight);
    // < 0 means the system's default (ClfQpSettings)
    if (c.clf_qp.input_weight >= 0.0 || !std::isfinite(c.clf_qp.input_weight)) {
      require(rules::kPositive, diagnostics, "controller.clf_qp.input_weight",
              c.clf_qp.input_weight);
    }
  }
  if (c.type != ControllerType::kMpc) return;
  if (!is_supported_mpc_algorithm(c.algorithm)) {
    diagnostics.error("controller.algorithm",
                      "'" + c.algorithm + "' is not a supported MPC algorithm",
                      "box_ddp or a local gradient-based NLopt algorithm with bound constraints: "
                      "LD_SLSQP, "
                      "LD_MMA, LD_CCSAQ, LD_LBFGS, LD_TNEWTON, LD_TNEWTON_RESTART, "
                      "LD_TNEWTON_PRECOND, LD_TNEWTON_PRECOND_RESTART, LD_VAR1 or LD_VAR2");
  }
  require(rules::kHorizon, diagnostics, "controller.horizon", c.horizon);
  const int input_count = static_cast<int>(system.inputs().size());
  const std::string dense = dense_horizon_problem(c.algorithm, c.horizon, input_count);
  if (rules::kHorizon.accepts(c.horizon) && !dense.empty()) {
    diagnostics.error("controller.horizon", dense,
                      "horizon x inputs <= " + std::to_string(kDenseMpcMaxVariables) + " with " +
                          c.algorithm + " (here horizon <= " +
                          std::to_string(kDenseMpcMaxVariables / std::max(input_count, 1)) +
                          "), or box_ddp or a limited-memory algorithm (LD_LBFGS, LD_MMA, ...)");
  }
  require(rules::kPositive, diagnostics, "controller.step", c.step);
  require(rules::kSolverIterations, diagnostics, "controller.max_iterations", c.max_iterations);
  require(rules::kPositive, diagnostics, "controller.max_time", c.max_time);
  require(rules::kPositive, diagnostics, "controller.tolerance", c.tolerance);
  const MpcWeights& w = c.weights;
  std::vector<std::pair<std::string, double>> weights = {
      {"goal", w.goal}, {"speed", w.speed}, {"terminal", w.terminal}};
  const auto& inputs = system.inputs();
  if (w.effort.size() != inputs.size() || w.rate.size() != inputs.size()) {
    diagnostics.error("controller.weights",
                      "the effort and rate weights do not match the " +
                          std::to_string(inputs.size()) + " inputs of model " + system.type(),
                      "one effort_<input> and one rate_<input> per input");
    return;
  }
  for (std::size_t j = 0; j < inputs.size(); ++j) {
    weights.emplace_back("effort_" + inputs[j].name, w.effort[j]);
    weights.emplace_back("rate_" + inputs[j].name, w.rate[j]);
  }
  for (const auto& [name, value] : weights) {
    require(rules::kNonNegative, diagnostics, "controller.weights." + name, value);
  }
}

}  // namespace hocbf::control
