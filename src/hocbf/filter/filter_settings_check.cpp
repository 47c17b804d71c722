#include "hocbf/filter/filter_settings_check.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "hocbf/filter/exact_projection.hpp"
#include "hocbf/value_rules.hpp"

namespace hocbf::filter {
namespace {

std::string num(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

bool check_class_k(const barrier::ClassKSettings& k, Diagnostics& d) {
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
  if (k.type == barrier::ClassKType::kPower && !rules::kClassKExponent.accepts(k.exponent)) {
    d.error("filter.class_k.exponent", "exponent " + num(k.exponent) + " is out of range",
            rules::kClassKExponent.expected);
    ok = false;
  }
  return ok;
}

bool check_robust_settings(const FilterSettings& f, int state_dim, Diagnostics& d) {
  bool ok = true;
  const auto& c = f.error_components;
  std::set<int> seen;
  bool components_ok = !c.empty() && c.size() <= 4;
  for (int i : c) components_ok = components_ok && i >= 0 && i < state_dim && seen.insert(i).second;
  if (!components_ok) {
    d.error("filter.error_components", "not a list of distinct state components",
            "1 to 4 distinct state names (or indices below " + std::to_string(state_dim) + ")");
    ok = false;
  }
  const auto& l = f.lipschitz;
  if (l.mode == robust::LipschitzMode::kManual) {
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

// The baselines' own keys (filter.issf.*, ...), for the type in use only.
bool check_baseline_settings(const FilterSettings& f, Diagnostics& d) {
  bool ok = true;
  const auto check = [&](const char* path, double v, const NumberRule& rule) {
    if (!rule.accepts(v)) {
      d.error(path, "out of range, found " + num(v), rule.expected);
      ok = false;
    }
  };
  switch (f.type) {
    case FilterType::kIssf:
      check("filter.issf.epsilon", f.issf.epsilon, rules::kPositive);
      break;
    case FilterType::kTissf:
      check("filter.tissf.eps0", f.tissf.eps0, rules::kPositive);
      check("filter.tissf.beta", f.tissf.beta, rules::kNonNegative);
      break;
    case FilterType::kRcbf:
      check("filter.rcbf.k1", f.rcbf.k1, rules::kNonNegative);
      check("filter.rcbf.k2", f.rcbf.k2, rules::kNonNegative);
      break;
    case FilterType::kTrcbf:
      check("filter.trcbf.k1", f.trcbf.k1, rules::kNonNegative);
      check("filter.trcbf.k2", f.trcbf.k2, rules::kNonNegative);
      check("filter.trcbf.eps0", f.trcbf.eps0, rules::kPositive);
      check("filter.trcbf.beta", f.trcbf.beta, rules::kNonNegative);
      break;
    default:
      break;
  }
  return ok;
}

}  // namespace

bool check_filter_settings(const FilterSettings& f, int state_dim, int input_dim, Diagnostics& d) {
  const FilterTypeInfo& info = filter_type_info(f.type);
  const bool uses_epsilon = info.uses_epsilon();
  const std::string type = info.name;
  bool ok = check_class_k(f.class_k, d);
  if (!rules::kNonNegative.accepts(f.epsilon)) {
    d.error("filter.epsilon", "error bound " + num(f.epsilon) + " is not a distance",
            rules::kNonNegative.expected);
    ok = false;
  } else if (!uses_epsilon && f.epsilon > 0.0) {
    d.warning("filter.epsilon",
              "ignored by `" + type + "`: only " + filter_types_using_epsilon() + " use it");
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
  if (f.solver == FilterSolver::kExact && input_dim > kExactMaxInputDim) {
    d.error("filter.solver",
            "`exact` solves systems of 1 to " + std::to_string(kExactMaxInputDim) +
                " inputs, this one has " + std::to_string(input_dim),
            "slsqp");
    ok = false;
  }
  if (uses_epsilon) ok = check_robust_settings(f, state_dim, d) && ok;
  ok = check_baseline_settings(f, d) && ok;
  return ok;
}

}  // namespace hocbf::filter
