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

  const char* type() const override { return kExpressionType; }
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
    double f[kMaxStateDim], g[kMaxStateDim * kMaxInputDim];
    def_->evaluate_f(x, f);
    def_->evaluate_g(x, g);
    for (int i = 0; i < n; ++i) {
      double gu = 0.0;
      for (int j = 0; j < m; ++j) gu += g[i * m + j] * u[j];
      x_dot[i] = f[i] + gu;
    }
  }
  void drift(const double* x, double* f) const override { def_->evaluate_f(x, f); }
  void input_matrix(const double* x, double* g) const override {
    const int n = state_dim(), m = input_dim();
    double row_major[kMaxStateDim * kMaxInputDim];
    def_->evaluate_g(x, row_major);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < m; ++j) g[j * n + i] = row_major[i * m + j];  // column-major
    }
  }
  void dynamics_jvp(const double* x, const double* u, const double* v, double* out) const override {
    using D = math::Dual<double>;
    const int n = state_dim(), m = input_dim();
    D xd[kMaxStateDim], f[kMaxStateDim], g[kMaxStateDim * kMaxInputDim];
    for (int i = 0; i < n; ++i) xd[i] = D(x[i], v[i]);
    def_->evaluate_f(xd, f);
    def_->evaluate_g(xd, g);
    for (int i = 0; i < n; ++i) {
      D gu(0.0, 0.0);
      for (int j = 0; j < m; ++j) gu = gu + g[i * m + j] * D(u[j], 0.0);
      const D r = f[i] + gu;
      out[i] = r.d;
    }
  }

  std::string explain_non_finite(const double* x, const double* u) const override {
    const auto bad = def_->first_non_finite(x, u, false);
    if (!bad) return {};
    const char* what = std::isnan(bad->value) ? "NaN" : "not finite";
    if (bad->input < 0) return "model." + bad->key + " '" + bad->entry->text + "' is " + what;
    return "model." + bad->key + " '" + bad->entry->text + "' times " +
           def_->inputs[static_cast<std::size_t>(bad->input)].name + " is " + what;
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
