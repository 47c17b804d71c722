#pragma once
// FilterProblem for one system struct Sys (see filter_problem.hpp): the
// derivative chains of the scenario's barriers along Sys, their Lipschitz
// constants, and the typed conditions the safety filter solves. Instantiated
// once per registered system (systems/).
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hocbf/barrier/barrier_kinds.hpp"
#include "hocbf/barrier/derivative_chain.hpp"
#include "hocbf/filter/barrier_condition.hpp"
#include "hocbf/filter/condition_solver.hpp"
#include "hocbf/filter/filter_problem.hpp"
#include "hocbf/filter/filter_settings.hpp"
#include "hocbf/filter/filter_types.hpp"
#include "hocbf/filter/inflated_barrier.hpp"
#include "hocbf/filter/robustifying_term.hpp"
#include "hocbf/robust/analytic_lipschitz.hpp"
#include "hocbf/robust/ball_samples.hpp"
#include "hocbf/robust/lipschitz.hpp"

namespace hocbf::filter {

template <class Sys>
class SystemFilterProblem final : public FilterProblem {
 public:
  static constexpr int kN = Sys::kStateDim;
  static constexpr int kU = Sys::kInputDim;
  using Chain = barrier::DerivativeChain<Sys, barrier::AnyBarrier>;
  using StateFixed = typename Chain::StateVec;
  using InputFixed = typename Chain::InputVec;
  using Condition = BarrierConditionT<kU>;
  using Solver = ConditionSolverT<kU>;

  /// The relative degree of BARRIER along SYS with CLASS_K, judged at probes
  /// around x0 (degree 0 when not found up to Chain::kMaxDegree, or when the
  /// chain overflowed there: not_finite).
  static barrier::RelativeDegree relative_degree_of(const Sys& sys,
                                                    const barrier::AnyBarrier& barrier,
                                                    const barrier::ClassK& class_k,
                                                    const StateFixed& x0) {
    return Chain::relative_degree(sys, barrier, class_k, Chain::default_probes(x0));
  }
  static int find_relative_degree(const Sys& sys, const barrier::AnyBarrier& barrier,
                                  const barrier::ClassK& class_k, const StateFixed& x0) {
    return relative_degree_of(sys, barrier, class_k, x0).degree;
  }

  /// The settings must be valid (validate_filter) and every barrier must have
  /// a relative degree along sys (std::invalid_argument otherwise).
  SystemFilterProblem(const Sys& sys, const std::vector<barrier::AnyBarrier>& barriers,
                      const FilterSettings& settings, const model::InputBounds& bounds,
                      const StateVector& probe_center)
      : bounds_(bounds),
        lo_(bounds.lo),
        hi_(bounds.hi),
        lipschitz_(settings.lipschitz),
        error_components_(settings.error_components),
        robust_(filter_type_info(settings.type).robust),
        filter_eps_(robust_ ? settings.epsilon : 0.0),
        robustifying_(settings) {
    const barrier::ClassK k(settings.class_k);
    const StateFixed x0 = probe_center;
    const bool inflates = filter_type_info(settings.type).inflates;
    for (const auto& given : barriers) {
      // inflated: the chain of h - c (inflated_barrier.hpp) instead of h
      const Inflation inflation =
          inflates ? barrier_inflation(given, settings.epsilon, error_components_) : Inflation{};
      if (!inflation.unavailable.empty()) throw std::invalid_argument(inflation.unavailable);
      const barrier::AnyBarrier b = inflates ? given.shifted(inflation.shift) : given;
      const int m = find_relative_degree(sys, b, k, x0);
      if (m == 0) throw std::invalid_argument("FilterProblem: barrier without a relative degree");
      chains_.emplace_back(sys, b, k, m);
      analytic_ok_.push_back(
          robust::analytic_unavailable<Sys>(b, settings.class_k.type, error_components_, m)
              .empty());
    }
    const int dim = static_cast<int>(error_components_.size());
    if (dim >= 1 && dim <= 4) {
      samples_ = std::make_unique<robust::BallSamples>(dim, std::max(1, lipschitz_.samples));
    }
    solver_ = std::make_unique<Solver>(barrier_count(), lo_, hi_, settings.tolerance,
                                       settings.max_iterations);
    scratch_.resize(chains_.size());
    scratch_in_eps_.resize(chains_.size());
  }

  const Chain& chain(int i) const { return chains_[static_cast<size_t>(i)]; }

  int barrier_count() const override { return static_cast<int>(chains_.size()); }
  int state_dim() const override { return kN; }
  int input_dim() const override { return kU; }
  int relative_degree(int i) const override { return chain(i).relative_degree(); }
  bool robust() const override { return robust_; }
  double filter_epsilon() const override { return filter_eps_; }
  const model::InputBounds& input_bounds() const override { return bounds_; }
  const InputFixed& lower() const { return lo_; }
  const InputFixed& upper() const { return hi_; }

  double barrier_value(int i, const StateVector& x) const override {
    const StateFixed xs = x;
    return chain(i).barrier().template value<double>(xs, time_);
  }

  ConditionValue condition(int i, const StateVector& x) const override {
    const auto c = chain(i).condition(StateFixed(x), time_);
    return {c.F, InputVector(c.G)};
  }

  robust::LipschitzBounds lipschitz(int i, const StateVector& x_hat, double eps) const override {
    return lipschitz_fixed(i, StateFixed(x_hat), eps);
  }

  robust::LipschitzBounds lipschitz_fixed(int i, const StateFixed& x_hat, double eps) const {
    const Chain& c = chain(i);
    switch (lipschitz_.mode) {
      case robust::LipschitzMode::kManual:
        return {lipschitz_.l_sum, lipschitz_.l_g};
      case robust::LipschitzMode::kAnalytic:
        if (analytic_ok_[static_cast<size_t>(i)]) {
          return robust::analytic_bounds<Sys>(c.barrier(), c.class_k(), x_hat, eps, time_);
        }
        [[fallthrough]];  // validate_filter refuses this; sampled is the safe default
      case robust::LipschitzMode::kSampled:
        break;
    }
    if (!samples_) return {};
    return robust::sampled_lipschitz(c, x_hat, eps, error_components_, *samples_,
                                     lipschitz_.safety_factor, time_);
  }

  std::optional<robust::LipschitzInEps> lipschitz_in_eps(int i,
                                                         const StateVector& x_hat) const override {
    return lipschitz_in_eps_fixed(i, StateFixed(x_hat));
  }

  std::optional<robust::LipschitzInEps> lipschitz_in_eps_fixed(int i,
                                                               const StateFixed& x_hat) const {
    const Chain& c = chain(i);
    switch (lipschitz_.mode) {
      case robust::LipschitzMode::kManual:
        return robust::LipschitzInEps{lipschitz_.l_sum, 0.0, 0.0, lipschitz_.l_g};
      case robust::LipschitzMode::kAnalytic:
        if (analytic_ok_[static_cast<size_t>(i)]) {
          return robust::analytic_bounds_in_eps<Sys>(c.barrier(), c.class_k(), x_hat, time_);
        }
        [[fallthrough]];  // as in lipschitz_fixed: sampled
      case robust::LipschitzMode::kSampled:
        break;
    }
    return std::nullopt;
  }

  std::array<double, barrier::kMaxRelativeDegree> psi_lipschitz(int i, const StateVector& x_hat,
                                                                double eps) const override {
    const Chain& c = chain(i);
    const StateFixed xs = x_hat;
    if (analytic_ok_[static_cast<size_t>(i)] &&
        lipschitz_.mode == robust::LipschitzMode::kAnalytic) {
      return robust::analytic_psi_bounds<Sys>(c.barrier(), c.class_k(), xs, eps, time_);
    }
    if (!samples_) return {};
    return robust::sampled_psi_lipschitz(c, xs, eps, error_components_, *samples_,
                                         lipschitz_.safety_factor, time_);
  }

  BarrierTerms terms(int i, const StateVector& x_hat, double eps) const override {
    const StateFixed xs = x_hat;
    const auto t = chain(i).terms(xs, time_);
    BarrierTerms out;
    out.relative_degree = t.relative_degree;
    out.psi = t.psi;
    out.lf_m_h = t.lf_m_h;
    out.lg_lf_m1_h = t.lg_lf_m1_h;
    out.o_h = t.o_h;
    out.alpha_m_psi = t.alpha_m_psi;
    out.F = t.F;
    const auto l = lipschitz_fixed(i, xs, eps);
    out.l_sum = l.l_sum;
    out.l_g = l.l_g;
    return out;
  }

  /// The conditions of every barrier (out: barrier_count() entries). With
  /// eps = 0 the constants are not computed (they would be multiplied by 0).
  void conditions(const StateFixed& x_hat, double eps, Condition* out) const {
    for (int i = 0; i < barrier_count(); ++i) {
      const auto c = chain(i).condition(x_hat, time_);
      Condition& b = out[i];
      b.F = c.F - robustifying_(c.G.squaredNorm(), c.psi);  // 0 but for the baselines
      b.G = c.G;
      if (eps != 0.0) {
        const auto l = lipschitz_fixed(i, x_hat, eps);
        b.l_sum = l.l_sum;
        b.l_g = l.l_g;
      } else {
        b.l_sum = 0.0;
        b.l_g = 0.0;
      }
    }
  }

  /// The error-bound searches ask this for one x_hat at many eps: the
  /// eps-independent terms (F and G, the derivative chain, and the constants
  /// as functions of eps where the mode gives them: lipschitz_in_eps) are
  /// kept from the previous call with the same x_hat, bit for bit, and only
  /// what depends on eps is evaluated (sampled constants in full).
  Feasibility feasibility(const StateVector& x_hat, double eps) override {
    const StateFixed xs = x_hat;
    if (!(feasibility_cached_ && feasibility_t_ == time_ &&
          (xs.array() == feasibility_x_.array()).all())) {
      for (int i = 0; i < barrier_count(); ++i) {
        const auto c = chain(i).condition(xs, time_);
        scratch_[static_cast<size_t>(i)].F = c.F - robustifying_(c.G.squaredNorm(), c.psi);
        scratch_[static_cast<size_t>(i)].G = c.G;
        scratch_in_eps_[static_cast<size_t>(i)] = lipschitz_in_eps_fixed(i, xs);
      }
      feasibility_x_ = xs;
      feasibility_t_ = time_;
      feasibility_cached_ = xs.allFinite();
    }
    for (int i = 0; i < barrier_count(); ++i) {
      Condition& b = scratch_[static_cast<size_t>(i)];
      if (eps != 0.0) {
        const auto& in_eps = scratch_in_eps_[static_cast<size_t>(i)];
        const auto l = in_eps ? in_eps->at(eps) : lipschitz_fixed(i, xs, eps);
        b.l_sum = l.l_sum;
        b.l_g = l.l_g;
      } else {
        b.l_sum = 0.0;
        b.l_g = 0.0;
      }
    }
    const auto run = solver_->maximize_min_margin(scratch_.data(), eps, InputFixed::Zero());
    Feasibility out;
    out.u = run.u;
    out.max_min_margin = run.min_margin;
    out.feasible = run.min_margin >= -Solver::kFeasibilityTolerance;
    return out;
  }

 private:
  std::vector<Chain> chains_;
  std::vector<bool> analytic_ok_;  ///< per barrier: the analytic formulas apply
  model::InputBounds bounds_;
  InputFixed lo_, hi_;
  robust::LipschitzSettings lipschitz_;
  std::vector<int> error_components_;
  std::unique_ptr<robust::BallSamples> samples_;
  bool robust_ = false;
  double filter_eps_ = 0.0;
  RobustifyingTerm robustifying_;  ///< issf, tissf, rcbf, trcbf: subtracted from F
  std::unique_ptr<Solver> solver_;
  std::vector<Condition> scratch_;
  /// per barrier: the constants of feasibility_x_ as functions of eps, where the mode gives them
  std::vector<std::optional<robust::LipschitzInEps>> scratch_in_eps_;
  StateFixed feasibility_x_ = StateFixed::Zero();  ///< the x_hat whose F, G scratch_ holds
  double feasibility_t_ = 0.0;                     ///< and the time they were evaluated at
  bool feasibility_cached_ = false;
};

}  // namespace hocbf::filter
