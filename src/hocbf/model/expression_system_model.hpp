#pragma once
// The runtime face (system.hpp) of an expression system, in its own n states
// and m inputs: what the integrator, the sensing, the estimators and the
// outputs see. The components are compiled for a padded struct
// (expression_system.hpp) and reach these same expressions through it.
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hocbf/math/dual.hpp"
#include "hocbf/model/expression_system.hpp"
#include "hocbf/model/system.hpp"

namespace hocbf::model {

class ExpressionSystemModel final : public System {
 public:
  explicit ExpressionSystemModel(std::shared_ptr<const ExpressionSystemDefinition> definition)
      : def_(std::move(definition)) {}

  const ExpressionSystemDefinition& definition() const { return *def_; }
  const std::shared_ptr<const ExpressionSystemDefinition>& shared_definition() const {
    return def_;
  }

  const char* type() const override { return "expression"; }
  int state_dim() const override { return def_->state_dim(); }
  int input_dim() const override { return def_->input_dim(); }
  const std::vector<VariableInfo>& states() const override { return def_->states; }
  const std::vector<VariableInfo>& inputs() const override { return def_->inputs; }
  const std::vector<ParameterInfo>& parameter_info() const override { return def_->parameter_info; }
  const std::vector<double>& parameters() const override { return def_->parameters; }
  int position_x() const override { return def_->position_x; }
  int position_y() const override { return def_->position_y; }
  bool has_speed() const override { return def_->has_speed; }

  /// f + (g u), summed in the order of a compiled system's f + g * u (Eigen's
  /// product first, then the sum), so the same expressions give the same doubles.
  void dynamics(const double* x, const double* u, double* x_dot) const override {
    const int n = state_dim(), m = input_dim();
    const double* p = def_->parameters.data();
    for (int i = 0; i < n; ++i) {
      double gu = 0.0;
      for (int j = 0; j < m; ++j) {
        gu += detail::evaluate_entry<double>(def_->g[static_cast<std::size_t>(i * m + j)], x, p) *
              u[j];
      }
      x_dot[i] = detail::evaluate_entry<double>(def_->f[static_cast<std::size_t>(i)], x, p) + gu;
    }
  }
  void drift(const double* x, double* f) const override {
    const double* p = def_->parameters.data();
    for (int i = 0; i < state_dim(); ++i) {
      f[i] = detail::evaluate_entry<double>(def_->f[static_cast<std::size_t>(i)], x, p);
    }
  }
  void input_matrix(const double* x, double* g) const override {
    const int n = state_dim(), m = input_dim();
    const double* p = def_->parameters.data();
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < m; ++j) {
        g[j * n + i] =  // column-major
            detail::evaluate_entry<double>(def_->g[static_cast<std::size_t>(i * m + j)], x, p);
      }
    }
  }
  void dynamics_jvp(const double* x, const double* u, const double* v, double* out) const override {
    using D = math::Dual<double>;
    const int n = state_dim(), m = input_dim();
    const double* p = def_->parameters.data();
    D xd[kMaxStateDim];
    for (int i = 0; i < n; ++i) xd[i] = D(x[i], v[i]);
    for (int i = 0; i < n; ++i) {
      D gu(0.0, 0.0);
      for (int j = 0; j < m; ++j) {
        gu = gu + detail::evaluate_entry<D>(def_->g[static_cast<std::size_t>(i * m + j)], xd, p) *
                      D(u[j], 0.0);
      }
      const D r = detail::evaluate_entry<D>(def_->f[static_cast<std::size_t>(i)], xd, p) + gu;
      out[i] = r.d;
    }
  }

  std::string explain_non_finite(const double* x, const double* u) const override {
    const int n = state_dim(), m = input_dim();
    const double* p = def_->parameters.data();
    const auto bad = [](double v) { return std::isnan(v) ? "NaN" : "not finite"; };
    for (int i = 0; i < n; ++i) {
      const ExpressionEntry& e = def_->f[static_cast<std::size_t>(i)];
      const double v = detail::evaluate_entry<double>(e, x, p);
      if (!std::isfinite(v)) {
        return "model.f." + std::to_string(i) + " '" + e.text + "' is " + bad(v);
      }
    }
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < m; ++j) {
        const ExpressionEntry& e = def_->g[static_cast<std::size_t>(i * m + j)];
        const double v = detail::evaluate_entry<double>(e, x, p);
        if (!std::isfinite(v) || !std::isfinite(v * u[j])) {
          return "model.g." + std::to_string(i) + "." + std::to_string(j) + " '" + e.text +
                 "' times " + def_->inputs[static_cast<std::size_t>(j)].name + " is " +
                 bad(v * u[j]);
        }
      }
    }
    return {};
  }

  StateVector default_initial_state() const override {
    return to_vector<StateVector>(def_->initial_state);
  }
  InputVector default_input_lower() const override {
    return to_vector<InputVector>(def_->input_lower);
  }
  InputVector default_input_upper() const override {
    return to_vector<InputVector>(def_->input_upper);
  }
  std::vector<int> default_error_components() const override { return def_->error_components; }
  std::vector<double> default_effort_weights() const override {
    return std::vector<double>(static_cast<std::size_t>(input_dim()), 0.05);
  }
  std::vector<double> default_rate_weights() const override {
    return std::vector<double>(static_cast<std::size_t>(input_dim()), 0.1);
  }

 private:
  template <class V>
  static V to_vector(const std::vector<double>& values) {
    V out(static_cast<Eigen::Index>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i) out(static_cast<Eigen::Index>(i)) = values[i];
    return out;
  }

  std::shared_ptr<const ExpressionSystemDefinition> def_;
};

}  // namespace hocbf::model
