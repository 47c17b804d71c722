#include "hocbf/filter/filter_problem.hpp"

#include <stdexcept>

namespace hocbf::filter {
namespace {

bool is_position_only(const std::vector<int>& c) {
  return c.size() == 2 && ((c[0] == 0 && c[1] == 1) || (c[0] == 1 && c[1] == 0));
}

}  // namespace

barrier::RelativeDegree barrier_relative_degree(const config::Scenario& scenario, int obstacle) {
  const barrier::CircleBarrier circle(scenario.obstacles[static_cast<size_t>(obstacle)]);
  const barrier::ClassK k(scenario.filter.class_k);
  return UnicycleCircleChain::relative_degree(
      circle, k, UnicycleCircleChain::default_probes(scenario.initial_state));
}

FilterProblem::FilterProblem(const config::Scenario& scenario)
    : bounds_(scenario.input_bounds),
      lipschitz_(scenario.filter.lipschitz),
      error_components_(scenario.filter.error_components) {
  const config::FilterConfig& f = scenario.filter;
  robust_ = f.type == config::FilterType::kMrCbf || f.type == config::FilterType::kHoMrCbf;
  filter_eps_ = robust_ ? f.epsilon : 0.0;
  const barrier::ClassK k(f.class_k);
  for (int i = 0; i < static_cast<int>(scenario.obstacles.size()); ++i) {
    const int m = barrier_relative_degree(scenario, i).degree;
    if (m == 0) throw std::invalid_argument("FilterProblem: barrier without a relative degree");
    chains_.emplace_back(barrier::CircleBarrier(scenario.obstacles[static_cast<size_t>(i)]), k, m);
    centers_.push_back(scenario.obstacles[static_cast<size_t>(i)].center);
  }
  analytic_ok_ = scenario.model == "unicycle" && f.class_k.type == config::ClassKType::kLinear &&
                 is_position_only(error_components_);
  for (const auto& c : chains_) analytic_ok_ = analytic_ok_ && c.relative_degree() == 2;
  const int dim = static_cast<int>(error_components_.size());
  if (dim >= 1 && dim <= 4) {
    samples_ = std::make_unique<robust::BallSamples>(dim, std::max(1, lipschitz_.samples));
  }
  solver_ = std::make_unique<ConditionSolver>(barrier_count(), bounds_.lo, bounds_.hi, f.tolerance,
                                              f.max_iterations);
  scratch_.resize(chains_.size());
}

robust::LipschitzBounds FilterProblem::lipschitz(int i, const State& x_hat, double eps) const {
  const auto& chain = chains_[static_cast<size_t>(i)];
  switch (lipschitz_.mode) {
    case config::LipschitzMode::kManual:
      return {lipschitz_.l_sum, lipschitz_.l_g};
    case config::LipschitzMode::kAnalytic:
      if (analytic_ok_) {
        return robust::analytic_unicycle_circle(x_hat, centers_[static_cast<size_t>(i)],
                                                chain.class_k().penalty(1),
                                                chain.class_k().penalty(2), eps);
      }
      [[fallthrough]];  // validate_filter refuses this; sampled is the safe default
    case config::LipschitzMode::kSampled:
      break;
  }
  if (!samples_) return {};
  return robust::sampled_lipschitz(chain, x_hat, eps, error_components_, *samples_,
                                   lipschitz_.safety_factor);
}

std::array<double, barrier::kMaxRelativeDegree> FilterProblem::psi_lipschitz(int i,
                                                                             const State& x_hat,
                                                                             double eps) const {
  const auto& chain = chains_[static_cast<size_t>(i)];
  std::array<double, barrier::kMaxRelativeDegree> out{};
  if (analytic_ok_ && lipschitz_.mode == config::LipschitzMode::kAnalytic) {
    const auto a = robust::analytic_unicycle_circle_psi(x_hat, centers_[static_cast<size_t>(i)],
                                                        chain.class_k().penalty(1), eps);
    out[0] = a[0];
    out[1] = a[1];
    return out;
  }
  if (!samples_) return out;
  return robust::sampled_psi_lipschitz(chain, x_hat, eps, error_components_, *samples_,
                                       lipschitz_.safety_factor);
}

BarrierTerms FilterProblem::terms(int i, const State& x_hat, double eps) const {
  const auto t = chains_[static_cast<size_t>(i)].terms(x_hat);
  BarrierTerms out;
  out.relative_degree = t.relative_degree;
  out.psi = t.psi;
  out.lf_m_h = t.lf_m_h;
  out.lg_lf_m1_h = t.lg_lf_m1_h;
  out.o_h = t.o_h;
  out.alpha_m_psi = t.alpha_m_psi;
  out.F = t.F;
  const auto l = lipschitz(i, x_hat, eps);
  out.l_sum = l.l_sum;
  out.l_g = l.l_g;
  return out;
}

void FilterProblem::conditions(const State& x_hat, double eps, BarrierCondition* out) const {
  for (int i = 0; i < barrier_count(); ++i) {
    const auto c = chains_[static_cast<size_t>(i)].condition(x_hat);
    BarrierCondition& b = out[i];
    b.F = c.F;
    b.G = c.G;
    if (eps != 0.0) {
      const auto l = lipschitz(i, x_hat, eps);
      b.l_sum = l.l_sum;
      b.l_g = l.l_g;
    } else {
      b.l_sum = 0.0;
      b.l_g = 0.0;
    }
  }
}

Feasibility FilterProblem::feasibility(const State& x_hat, double eps) {
  conditions(x_hat, eps, scratch_.data());
  const SolverRun run = solver_->maximize_min_margin(scratch_.data(), eps, Input::Zero());
  Feasibility out;
  out.u = run.u;
  out.max_min_margin = run.min_margin;
  out.feasible = run.min_margin >= -ConditionSolver::kFeasibilityTolerance;
  return out;
}

}  // namespace hocbf::filter
