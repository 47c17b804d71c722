// validate_filter: the checks that need the math (safety_filter.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <sstream>
#include <string>

#include "hocbf/config/value_rules.hpp"
#include "hocbf/filter/filter_problem.hpp"
#include "hocbf/filter/safety_filter.hpp"

namespace hocbf::filter {
namespace {

const char* type_name(config::FilterType t) {
  switch (t) {
    case config::FilterType::kNone:
      return "none";
    case config::FilterType::kCbf:
      return "cbf";
    case config::FilterType::kHocbf:
      return "hocbf";
    case config::FilterType::kMrCbf:
      return "mr-cbf";
    case config::FilterType::kHoMrCbf:
      return "ho-mr-cbf";
  }
  return "?";
}

std::string num(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

namespace rules = config::rules;

bool check_class_k(const config::ClassKConfig& k, config::Diagnostics& d) {
  bool ok = true;
  if (k.penalty.empty()) {
    d.error("filter.class_k.penalty", "no penalty given",
            "a positive number, or a list with one per order");
    ok = false;
  }
  for (size_t j = 0; j < k.penalty.size(); ++j) {
    if (!rules::kPenalty.accepts(k.penalty[j])) {
      const std::string path = k.penalty.size() == 1
                                   ? std::string("filter.class_k.penalty")
                                   : "filter.class_k.penalty." + std::to_string(j);
      d.error(path, "penalty " + num(k.penalty[j]) + " does not make a class-K function",
              rules::kPenalty.expected);
      ok = false;
    }
  }
  if (k.type == config::ClassKType::kPower && !rules::kClassKExponent.accepts(k.exponent)) {
    d.error("filter.class_k.exponent", "exponent " + num(k.exponent) + " is out of range",
            rules::kClassKExponent.expected);
    ok = false;
  }
  return ok;
}

bool check_robust_settings(const config::FilterConfig& f, config::Diagnostics& d) {
  bool ok = true;
  const auto& c = f.error_components;
  std::set<int> seen;
  bool components_ok = !c.empty() && c.size() <= 4;
  for (int i : c)
    components_ok = components_ok && rules::kStateIndex.accepts(i) && seen.insert(i).second;
  if (!components_ok) {
    d.error("filter.error_components", "not a list of distinct state indices",
            "1 to 4 distinct indices in 0..3 of [x, y, v, theta]");
    ok = false;
  }
  const bool position_only = c.size() == 2 && seen.count(0) == 1 && seen.count(1) == 1;
  const auto& l = f.lipschitz;
  switch (l.mode) {
    case config::LipschitzMode::kAnalytic:
      if (f.class_k.type != config::ClassKType::kLinear) {
        d.error("filter.lipschitz.mode",
                "analytic Lipschitz constants are derived for linear class-K functions only, "
                "and filter.class_k.type is power",
                "lipschitz.mode sampled or manual, or class_k.type linear");
        ok = false;
      }
      if (components_ok && !position_only) {
        d.error("filter.lipschitz.mode",
                "analytic Lipschitz constants are derived for a position-only error, "
                "and filter.error_components is not [0, 1]",
                "lipschitz.mode sampled or manual, or error_components [0, 1]");
        ok = false;
      }
      break;
    case config::LipschitzMode::kManual:
      if (!rules::kNonNegative.accepts(l.l_sum)) {
        d.error("filter.lipschitz.l_sum", "L_sum " + num(l.l_sum) + " is not a Lipschitz constant",
                rules::kNonNegative.expected);
        ok = false;
      }
      if (!rules::kNonNegative.accepts(l.l_g)) {
        d.error("filter.lipschitz.l_g", "L_g " + num(l.l_g) + " is not a Lipschitz constant",
                rules::kNonNegative.expected);
        ok = false;
      }
      break;
    case config::LipschitzMode::kSampled:
      break;
  }
  // The samples also serve the start check in manual mode.
  if (!rules::kBallSamples.accepts(l.samples)) {
    d.error("filter.lipschitz.samples",
            std::to_string(l.samples) + " samples of the eps-ball is out of range",
            rules::kBallSamples.expected());
    ok = false;
  }
  if (!rules::kAtLeastOne.accepts(l.safety_factor)) {
    d.error("filter.lipschitz.safety_factor",
            "safety factor " + num(l.safety_factor) + " would shrink the sampled estimate",
            rules::kAtLeastOne.expected);
    ok = false;
  }
  return ok;
}

// Why the chain of obstacle i overflowed near the start: the numbers it is
// made of, the largest first (h grows like the squared distance, psi_k like
// the penalties times that).
std::string overflow_reason(const config::Scenario& scenario, int i) {
  const config::Obstacle& o = scenario.obstacles[static_cast<std::size_t>(i)];
  const Vec2 d = scenario.initial_state.head<2>() - o.center;
  const double distance = std::hypot(d.x(), d.y());  // no overflow of the squares
  double penalty = 0.0;
  for (double p : scenario.filter.class_k.penalty) penalty = std::max(penalty, p);
  return "the barrier's derivatives overflow (not finite) near the initial state: the start is " +
         num(distance) + " m from the centre [" + num(o.center.x()) + ", " + num(o.center.y()) +
         "], radius " + num(o.radius) + ", speed " + num(scenario.initial_state(2)) +
         ", largest penalty " + num(penalty) + "; the relative degree cannot be judged";
}

}  // namespace

void validate_filter(const config::Scenario& scenario, config::Diagnostics& d) {
  const config::FilterConfig& f = scenario.filter;
  if (f.type == config::FilterType::kNone) return;
  const std::string type = type_name(f.type);
  const bool robust =
      f.type == config::FilterType::kMrCbf || f.type == config::FilterType::kHoMrCbf;
  const bool first_order =
      f.type == config::FilterType::kCbf || f.type == config::FilterType::kMrCbf;

  if (scenario.model != "unicycle") {
    d.error("model.type", "filter `" + type + "` has barriers for the unicycle only", "unicycle");
    return;
  }
  bool ok = check_class_k(f.class_k, d);
  if (!rules::kNonNegative.accepts(f.epsilon)) {
    d.error("filter.epsilon", "error bound " + num(f.epsilon) + " is not a distance",
            rules::kNonNegative.expected);
    ok = false;
  } else if (!robust && f.epsilon > 0.0) {
    d.warning("filter.epsilon", "ignored by `" + type + "`: only mr-cbf and ho-mr-cbf use it");
  }
  if (!rules::kPositive.accepts(f.tolerance)) {
    d.error("filter.tolerance", "SLSQP tolerance " + num(f.tolerance) + " cannot be met",
            rules::kPositive.expected);
    ok = false;
  }
  if (!rules::kSolverIterations.accepts(f.max_iterations)) {
    d.error("filter.max_iterations",
            std::to_string(f.max_iterations) + " SLSQP evaluations is out of range",
            rules::kSolverIterations.expected());
    ok = false;
  }
  if (robust) ok = check_robust_settings(f, d) && ok;
  if (!ok) return;  // the chain needs valid class-K functions

  for (int i = 0; i < static_cast<int>(scenario.obstacles.size()); ++i) {
    const barrier::RelativeDegree found = barrier_relative_degree(scenario, i);
    const int m = found.degree;
    const std::string obstacle = "obstacles." + std::to_string(i);
    if (found.not_finite) {
      d.error(obstacle, overflow_reason(scenario, i),
              "positions, radius and penalties small enough for h and its derivatives to be "
              "finite doubles");
      return;
    }
    if (m == 0) {
      d.error(obstacle, "the input never reaches this barrier (Lg Lf^k h = 0 for every k < 4)",
              "a barrier of relative degree 1 to 4");
      return;
    }
    if (first_order && m != 1) {
      d.error("filter.type",
              "`" + type + "` needs relative degree 1, but the circle barrier of " + obstacle +
                  " has relative degree " + std::to_string(m) +
                  " with the unicycle: Lg h is identically 0 (a and omega do not move the "
                  "position directly)",
              robust ? "ho-mr-cbf" : "hocbf");
      return;
    }
    const size_t n_pen = f.class_k.penalty.size();
    if (n_pen != 1 && n_pen != static_cast<size_t>(m)) {
      d.error("filter.class_k.penalty",
              std::to_string(n_pen) + " penalties for relative degree " + std::to_string(m),
              "1 (every order) or " + std::to_string(m) + " (one per order)");
      return;
    }
  }

  // The guarantee needs the start inside every S_k = {psi_k >= 0}, k < m; for
  // the robust filters, for every state the true one can be: psi_k(x0) -
  // eps L[psi_k] >= 0 with L[psi_k] the local Lipschitz constant over the
  // eps-ball (analytic mode: exact bounds; otherwise the sampled estimate).
  const FilterProblem problem(scenario);
  const State& x0 = scenario.initial_state;
  const double eps = problem.filter_epsilon();
  for (int i = 0; i < problem.barrier_count(); ++i) {
    const auto t = problem.terms(i, x0, 0.0);
    // (error_components were validated only for the robust types)
    const auto lpsi = robust && eps > 0.0 ? problem.psi_lipschitz(i, x0, eps)
                                          : std::array<double, barrier::kMaxRelativeDegree>{};
    for (int k = 0; k < t.relative_degree; ++k) {
      const double worst = t.psi[k] - eps * lpsi[k];
      if (!std::isfinite(worst)) {
        // Never print a NaN as if it were a value: say what overflowed.
        const std::string psi_k = "psi_" + std::to_string(k);
        const std::string what = std::isfinite(t.psi[k])
                                     ? "the Lipschitz bound of " + psi_k + " over the eps-ball"
                                     : psi_k + "(x0)";
        d.error("initial_state",
                what + " of obstacle " + std::to_string(i) +
                    " overflows (not finite): the numbers are too large for doubles",
                "a scenario whose barrier values are finite doubles");
        return;
      }
      if (worst >= 0.0) continue;
      std::string what = "the start is outside S_" + std::to_string(k) + " of obstacle " +
                         std::to_string(i) + ": psi_" + std::to_string(k) +
                         "(x0) = " + num(t.psi[k]);
      if (robust && eps > 0.0) {
        what += ", and psi_" + std::to_string(k) + "(x0) - eps L[psi_" + std::to_string(k) +
                "] = " + num(worst) + " (a state within eps = " + num(eps) + " of x0 may be)";
      }
      if (f.allow_unsafe_start) {
        d.warning("initial_state", what + "; the safety guarantee does not hold");
      } else {
        d.error("initial_state", what,
                "psi_k(x0) >= 0 for every k < m (or filter.allow_unsafe_start: true)");
      }
    }
  }
}

}  // namespace hocbf::filter
