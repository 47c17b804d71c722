#include "hocbf/filter/nlopt_programs.hpp"

#include <Eigen/Core>
#include <limits>
#include <vector>

namespace hocbf::filter {
namespace {

// The callbacks are arithmetic on preallocated data and should not throw; the
// guard makes sure no exception can ever cross the C library.
template <class Body>
void guarded(nlopt_opt opt, bool& failed, Body&& body) {
  try {
    body();
  } catch (...) {
    failed = true;
    nlopt_force_stop(opt);
  }
}

}  // namespace

bool nlopt_failed(nlopt_result r) {
  return r == NLOPT_FAILURE || r == NLOPT_INVALID_ARGS || r == NLOPT_OUT_OF_MEMORY ||
         r == NLOPT_FORCED_STOP;
}

// --- projection ------------------------------------------------------------

template <int NU>
ProjectionProgram<NU>::ProjectionProgram(int barrier_count, const Vec& lo, const Vec& hi,
                                         double xtol, int max_evaluations,
                                         double constraint_tolerance)
    : opt_(make_nlopt(NLOPT_LD_SLSQP, NU, "safety filter")) {
  const auto m = static_cast<unsigned>(barrier_count);
  const std::vector<double> constraint_tol(m, constraint_tolerance);
  nlopt_opt o = opt_.get();
  nlopt_set_lower_bounds(o, lo.data());
  nlopt_set_upper_bounds(o, hi.data());
  nlopt_set_min_objective(o, &ProjectionProgram::objective, this);
  if (m > 0) {
    nlopt_add_inequality_mconstraint(o, m, &ProjectionProgram::constraints, this,
                                     constraint_tol.data());
  }
  nlopt_set_xtol_rel(o, xtol);
  std::array<double, NU> xabs;
  xabs.fill(xtol);
  nlopt_set_xtol_abs(o, xabs.data());
  nlopt_set_maxeval(o, max_evaluations);
}

template <int NU>
nlopt_result ProjectionProgram<NU>::run(const Condition* conditions, double eps, const Vec& u_perf,
                                        std::array<double, NU>& u) {
  conditions_ = conditions;
  eps_ = eps;
  u_perf_ = u_perf;
  evaluations_ = 0;
  callback_failed_ = false;
  double f = 0.0;
  return nlopt_optimize(opt_.get(), u.data(), &f);
}

template <int NU>
double ProjectionProgram<NU>::objective(unsigned /*n*/, const double* u, double* grad, void* data) {
  auto* self = static_cast<ProjectionProgram*>(data);
  double value = 0.0;
  guarded(self->opt_.get(), self->callback_failed_, [&] {
    ++self->evaluations_;
    double sum = 0.0;
    for (int a = 0; a < NU; ++a) {
      const double d = u[a] - self->u_perf_(a);
      if (grad != nullptr) grad[a] = d;
      sum += d * d;
    }
    value = 0.5 * sum;
  });
  return value;
}

// NLopt wants fc(u) <= 0: fc_i = -margin_i(u).
template <int NU>
void ProjectionProgram<NU>::constraints(unsigned m, double* result, unsigned /*n*/, const double* u,
                                        double* grad, void* data) {
  auto* self = static_cast<ProjectionProgram*>(data);
  guarded(self->opt_.get(), self->callback_failed_, [&] {
    const Vec uu = Eigen::Map<const Vec>(u);
    for (unsigned i = 0; i < m; ++i) {
      const Condition& c = self->conditions_[i];
      result[i] = -condition_margin(c, self->eps_, uu);
      if (grad != nullptr) {
        const Vec g = condition_margin_gradient(c, self->eps_, uu);
        for (int a = 0; a < NU; ++a) grad[NU * i + a] = -g(a);
      }
    }
  });
}

// --- epigraph --------------------------------------------------------------

template <int NU>
EpigraphProgram<NU>::EpigraphProgram(int barrier_count, const Vec& lo, const Vec& hi, double xtol,
                                     int max_evaluations, double constraint_tolerance)
    : opt_(make_nlopt(NLOPT_LD_SLSQP, NU + 1, "safety filter")) {
  const auto m = static_cast<unsigned>(barrier_count);
  const std::vector<double> constraint_tol(m, constraint_tolerance);
  nlopt_opt o = opt_.get();
  const double inf = std::numeric_limits<double>::infinity();
  std::array<double, NU + 1> zlo, zhi, xabs;
  for (int a = 0; a < NU; ++a) {
    zlo[static_cast<size_t>(a)] = lo(a);
    zhi[static_cast<size_t>(a)] = hi(a);
  }
  zlo[NU] = -inf;
  zhi[NU] = inf;
  nlopt_set_lower_bounds(o, zlo.data());
  nlopt_set_upper_bounds(o, zhi.data());
  nlopt_set_min_objective(o, &EpigraphProgram::objective, this);
  if (m > 0) {
    nlopt_add_inequality_mconstraint(o, m, &EpigraphProgram::constraints, this,
                                     constraint_tol.data());
  }
  nlopt_set_xtol_rel(o, xtol);
  xabs.fill(xtol);
  nlopt_set_xtol_abs(o, xabs.data());
  nlopt_set_maxeval(o, max_evaluations);
}

template <int NU>
void EpigraphProgram<NU>::begin(const Condition* conditions, double eps) {
  conditions_ = conditions;
  eps_ = eps;
  evaluations_ = 0;
  callback_failed_ = false;
}

template <int NU>
nlopt_result EpigraphProgram<NU>::run(std::array<double, NU + 1>& z) {
  double f = 0.0;
  return nlopt_optimize(opt_.get(), z.data(), &f);
}

// minimise -s s.t. s - margin_i(u) <= 0
template <int NU>
double EpigraphProgram<NU>::objective(unsigned /*n*/, const double* z, double* grad, void* data) {
  auto* self = static_cast<EpigraphProgram*>(data);
  ++self->evaluations_;  // (nothing here can throw)
  if (grad != nullptr) {
    for (int a = 0; a < NU; ++a) grad[a] = 0.0;
    grad[NU] = -1.0;
  }
  return -z[NU];
}

template <int NU>
void EpigraphProgram<NU>::constraints(unsigned m, double* result, unsigned /*n*/, const double* z,
                                      double* grad, void* data) {
  auto* self = static_cast<EpigraphProgram*>(data);
  guarded(self->opt_.get(), self->callback_failed_, [&] {
    const Vec uu = Eigen::Map<const Vec>(z);
    for (unsigned i = 0; i < m; ++i) {
      const Condition& c = self->conditions_[i];
      result[i] = z[NU] - condition_margin(c, self->eps_, uu);
      if (grad != nullptr) {
        const Vec g = condition_margin_gradient(c, self->eps_, uu);
        for (int a = 0; a < NU; ++a) grad[(NU + 1) * i + a] = -g(a);
        grad[(NU + 1) * i + NU] = 1.0;
      }
    }
  });
}

// NU = 1 never runs SLSQP (its problems have closed forms).
template class ProjectionProgram<2>;
template class ProjectionProgram<3>;
template class ProjectionProgram<4>;
template class EpigraphProgram<2>;
template class EpigraphProgram<3>;
template class EpigraphProgram<4>;

}  // namespace hocbf::filter
