#include "hocbf/filter/condition_solver.hpp"

#include <nlopt.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "hocbf/nlopt_handle.hpp"

namespace hocbf::filter {
namespace {

bool is_error(nlopt_result r) {
  return r == NLOPT_FAILURE || r == NLOPT_INVALID_ARGS || r == NLOPT_OUT_OF_MEMORY ||
         r == NLOPT_FORCED_STOP;
}

}  // namespace

struct ConditionSolver::Impl {
  int n_barriers;
  Input lo, hi;
  NloptHandle projection = make_nlopt(NLOPT_LD_SLSQP, 2, "safety filter");
  NloptHandle epigraph = make_nlopt(NLOPT_LD_SLSQP, 3, "safety filter");

  // What the callbacks read during one solve (set just before nlopt_optimize).
  const BarrierCondition* conditions = nullptr;
  double eps = 0.0;
  Input u_perf = Input::Zero();
  int evaluations = 0;
  bool callback_failed = false;

  Impl(int n, const Input& l, const Input& h) : n_barriers(n), lo(l), hi(h) {}

  // The callbacks are arithmetic on preallocated data and should not throw;
  // the guards make sure no exception can ever cross the C library: the
  // failure is recorded, NLopt is told to stop, and the caller reports it.
  template <class Body>
  void guarded(nlopt_opt opt, Body&& body) {
    try {
      body();
    } catch (...) {
      callback_failed = true;
      nlopt_force_stop(opt);
    }
  }

  static double projection_objective(unsigned /*n*/, const double* u, double* grad, void* data) {
    auto* self = static_cast<Impl*>(data);
    double value = 0.0;
    self->guarded(self->projection.get(), [&] {
      ++self->evaluations;
      const double d0 = u[0] - self->u_perf(0), d1 = u[1] - self->u_perf(1);
      if (grad != nullptr) {
        grad[0] = d0;
        grad[1] = d1;
      }
      value = 0.5 * (d0 * d0 + d1 * d1);
    });
    return value;
  }

  // NLopt wants fc(u) <= 0: fc_i = -margin_i(u).
  static void projection_constraints(unsigned m, double* result, unsigned /*n*/, const double* u,
                                     double* grad, void* data) {
    auto* self = static_cast<Impl*>(data);
    self->guarded(self->projection.get(), [&] {
      const Input uu(u[0], u[1]);
      for (unsigned i = 0; i < m; ++i) {
        const BarrierCondition& c = self->conditions[i];
        result[i] = -condition_margin(c, self->eps, uu);
        if (grad != nullptr) {
          const Input g = condition_margin_gradient(c, self->eps, uu);
          grad[2 * i] = -g(0);
          grad[2 * i + 1] = -g(1);
        }
      }
    });
  }

  // Epigraph variables z = [u0, u1, s]: minimise -s s.t. s - margin_i(u) <= 0.
  static double epigraph_objective(unsigned /*n*/, const double* z, double* grad, void* data) {
    auto* self = static_cast<Impl*>(data);
    ++self->evaluations;
    if (grad != nullptr) {
      grad[0] = 0.0;
      grad[1] = 0.0;
      grad[2] = -1.0;
    }
    return -z[2];
  }

  static void epigraph_constraints(unsigned m, double* result, unsigned /*n*/, const double* z,
                                   double* grad, void* data) {
    auto* self = static_cast<Impl*>(data);
    self->guarded(self->epigraph.get(), [&] {
      const Input uu(z[0], z[1]);
      for (unsigned i = 0; i < m; ++i) {
        const BarrierCondition& c = self->conditions[i];
        result[i] = z[2] - condition_margin(c, self->eps, uu);
        if (grad != nullptr) {
          const Input g = condition_margin_gradient(c, self->eps, uu);
          grad[3 * i] = -g(0);
          grad[3 * i + 1] = -g(1);
          grad[3 * i + 2] = 1.0;
        }
      }
    });
  }

  Input clip(const Input& u) const { return u.cwiseMax(lo).cwiseMin(hi); }

  double min_margin(const BarrierCondition* c, double e, const Input& u) const {
    double m = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n_barriers; ++i) m = std::min(m, condition_margin(c[i], e, u));
    return m;
  }
};

ConditionSolver::ConditionSolver(int barrier_count, const Input& lo, const Input& hi, double xtol,
                                 int max_evaluations)
    : impl_(std::make_unique<Impl>(barrier_count, lo, hi)) {
  if (barrier_count < 0) throw std::invalid_argument("ConditionSolver: negative barrier count");
  const auto m = static_cast<unsigned>(barrier_count);
  Impl& s = *impl_;
  // NLopt reports the best point whose constraints hold within this tolerance.
  // With 0, SLSQP's last iterates on the boundary (off by rounding, ~1e-15)
  // would not count and a warm start inside the set would be returned as is.
  const std::vector<double> constraint_tol(m, 0.1 * kFeasibilityTolerance);
  {
    nlopt_opt o = s.projection.get();
    nlopt_set_lower_bounds(o, lo.data());
    nlopt_set_upper_bounds(o, hi.data());
    nlopt_set_min_objective(o, &Impl::projection_objective, &s);
    if (m > 0) {
      nlopt_add_inequality_mconstraint(o, m, &Impl::projection_constraints, &s,
                                       constraint_tol.data());
    }
    nlopt_set_xtol_rel(o, xtol);
    const double xabs[2] = {xtol, xtol};
    nlopt_set_xtol_abs(o, xabs);
    nlopt_set_maxeval(o, max_evaluations);
  }
  {
    nlopt_opt o = s.epigraph.get();
    const double inf = std::numeric_limits<double>::infinity();
    const double zlo[3] = {lo(0), lo(1), -inf}, zhi[3] = {hi(0), hi(1), inf};
    nlopt_set_lower_bounds(o, zlo);
    nlopt_set_upper_bounds(o, zhi);
    nlopt_set_min_objective(o, &Impl::epigraph_objective, &s);
    if (m > 0) {
      nlopt_add_inequality_mconstraint(o, m, &Impl::epigraph_constraints, &s,
                                       constraint_tol.data());
    }
    nlopt_set_xtol_rel(o, xtol);
    const double xabs[3] = {xtol, xtol, xtol};
    nlopt_set_xtol_abs(o, xabs);
    nlopt_set_maxeval(o, max_evaluations);
  }
}

ConditionSolver::~ConditionSolver() = default;

int ConditionSolver::barrier_count() const { return impl_->n_barriers; }

Input ConditionSolver::clip(const Input& u) const { return impl_->clip(u); }

double ConditionSolver::min_margin(const BarrierCondition* conditions, double eps,
                                   const Input& u) const {
  return impl_->min_margin(conditions, eps, u);
}

bool ConditionSolver::satisfies_kkt(const BarrierCondition* conditions, double eps,
                                    const Input& u_perf, const Input& u) const {
  const Impl& s = *impl_;
  const Input b = u - u_perf;
  const double tol = 1e-8 * (1.0 + b.norm());
  if (b.norm() <= tol) return true;
  // Active normals; a cone in the plane is spanned by at most two of them
  // (Caratheodory), so singletons and pairs are enough.
  auto normal = [&](int k) -> Input {
    if (k < s.n_barriers) return condition_margin_gradient(conditions[k], eps, u);
    const int a = (k - s.n_barriers) / 2;
    const bool lower = ((k - s.n_barriers) % 2) == 0;
    return lower ? Input(Input::Unit(a)) : Input(-Input::Unit(a));
  };
  auto active = [&](int k) {
    if (k < s.n_barriers) return condition_margin(conditions[k], eps, u) <= 1e-7;
    const int a = (k - s.n_barriers) / 2;
    const bool lower = ((k - s.n_barriers) % 2) == 0;
    return lower ? u(a) <= s.lo(a) + 1e-12 : u(a) >= s.hi(a) - 1e-12;
  };
  const int n = s.n_barriers + 4;
  for (int i = 0; i < n; ++i) {
    if (!active(i)) continue;
    const Input ni = normal(i);
    const double nn = ni.squaredNorm();
    if (nn > 0.0) {
      const double lambda = ni.dot(b) / nn;
      if (lambda >= 0.0 && (lambda * ni - b).norm() <= tol) return true;
    }
    for (int j = i + 1; j < n; ++j) {
      if (!active(j)) continue;
      Eigen::Matrix2d A;
      A.col(0) = ni;
      A.col(1) = normal(j);
      if (std::abs(A.determinant()) < 1e-14 * (1.0 + A.squaredNorm())) continue;
      const Eigen::Vector2d lambda = A.inverse() * b;
      if ((lambda.array() >= 0.0).all() && (A * lambda - b).norm() <= tol) return true;
    }
  }
  return false;
}

namespace {

Eigen::Matrix2d margin_hessian(const BarrierCondition& c, double eps, const Input& u) {
  const double r = u.norm();
  const double k = eps * c.l_g;
  if (r == 0.0 || k == 0.0) return Eigen::Matrix2d::Zero();
  const Input uh = u / r;
  return -(k / r) * (Eigen::Matrix2d::Identity() - uh * uh.transpose());
}

}  // namespace

Input ConditionSolver::polish(const BarrierCondition* conditions, double eps, const Input& u_perf,
                              const Input& u) const {
  const Impl& s = *impl_;
  constexpr int kNewton = 20;
  auto accept = [&](const Input& v) {
    return v.allFinite() && (v.array() >= s.lo.array()).all() &&
           (v.array() <= s.hi.array()).all() && min_margin(conditions, eps, v) >= -1e-12 &&
           satisfies_kkt(conditions, eps, u_perf, v);
  };
  for (int j = 0; j < s.n_barriers; ++j) {
    const BarrierCondition& cj = conditions[j];
    if (std::abs(condition_margin(cj, eps, u)) > 1e-6) continue;
    // (a) margin j alone: u - u_perf = lambda grad c_j, c_j = 0
    {
      Input v = u;
      Input g = condition_margin_gradient(cj, eps, v);
      double lambda = g.squaredNorm() > 0.0 ? (v - u_perf).dot(g) / g.squaredNorm() : 0.0;
      for (int it = 0; it < kNewton; ++it) {
        g = condition_margin_gradient(cj, eps, v);
        Eigen::Vector3d res;
        res.head<2>() = v - u_perf - lambda * g;
        res(2) = condition_margin(cj, eps, v);
        if (res.norm() < 1e-15) break;
        Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
        J.topLeftCorner<2, 2>() = Eigen::Matrix2d::Identity() - lambda * margin_hessian(cj, eps, v);
        J.topRightCorner<2, 1>() = -g;
        J.bottomLeftCorner<1, 2>() = g.transpose();
        const Eigen::Vector3d step = J.partialPivLu().solve(-res);
        v += step.head<2>();
        lambda += step(2);
      }
      if (accept(v)) return v;
    }
    // (b) margin j with a bound on one coordinate: 1-D Newton in the other
    for (int a = 0; a < 2; ++a) {
      for (const double bound : {s.lo(a), s.hi(a)}) {
        if (std::abs(u(a) - bound) > 1e-9) continue;
        const int b = 1 - a;
        Input v = u;
        v(a) = bound;
        for (int it = 0; it < kNewton; ++it) {
          const double m = condition_margin(cj, eps, v);
          const double d = condition_margin_gradient(cj, eps, v)(b);
          if (std::abs(m) < 1e-15 || d == 0.0) break;
          v(b) -= m / d;
        }
        if (accept(v)) return v;
      }
    }
    // (c) margins j and k together: 2-D Newton on c_j = c_k = 0
    for (int k = j + 1; k < s.n_barriers; ++k) {
      const BarrierCondition& ck = conditions[k];
      if (std::abs(condition_margin(ck, eps, u)) > 1e-6) continue;
      Input v = u;
      for (int it = 0; it < kNewton; ++it) {
        const Eigen::Vector2d res(condition_margin(cj, eps, v), condition_margin(ck, eps, v));
        if (res.norm() < 1e-15) break;
        Eigen::Matrix2d J;
        J.row(0) = condition_margin_gradient(cj, eps, v).transpose();
        J.row(1) = condition_margin_gradient(ck, eps, v).transpose();
        if (std::abs(J.determinant()) < 1e-300) break;
        v -= J.inverse() * res;
      }
      if (accept(v)) return v;
    }
  }
  return u;
}

Input ConditionSolver::repair(const BarrierCondition* conditions, double eps, const Input& u,
                              const Input& inside) const {
  const double m_u = min_margin(conditions, eps, u);
  const double m_in = min_margin(conditions, eps, inside);
  if (m_u >= 0.0 || m_in <= 0.0) return u;
  // chord: (1 - t) m_u + t m_in >= 0 at t = -m_u / (m_in - m_u); a hair more for rounding
  const double t = std::min(1.0, (-m_u / (m_in - m_u)) * (1.0 + 1e-6) + 1e-15);
  return clip(u + t * (inside - u));
}

SolverRun ConditionSolver::project(const BarrierCondition* conditions, double eps,
                                   const Input& u_perf, const Input& start) {
  Impl& s = *impl_;
  s.conditions = conditions;
  s.eps = eps;
  s.u_perf = u_perf;
  s.evaluations = 0;
  s.callback_failed = false;
  Input start_in_box = s.clip(start);
  if (!start_in_box.allFinite()) start_in_box = s.clip(Input::Zero());
  std::array<double, 2> u{start_in_box(0), start_in_box(1)};
  double f = 0.0;
  const nlopt_result r = nlopt_optimize(s.projection.get(), u.data(), &f);
  SolverRun run;
  run.nlopt_code = static_cast<int>(r);
  run.evaluations = s.evaluations;
  run.u = s.clip(Input(u[0], u[1]));
  run.solver_error = s.callback_failed || (is_error(r) && r != NLOPT_FAILURE) || !run.u.allFinite();
  if (!run.u.allFinite()) run.u = start_in_box;
  run.min_margin = s.min_margin(conditions, eps, run.u);
  return run;
}

namespace {

/// argmax over the box of one margin, exactly: G u - k ||u|| is concave and
/// positively homogeneous, so the maximum is at 0 (if 0 is in the box and
/// ||G|| <= k), or on the box boundary, where each edge is a 1-D concave
/// problem with a closed-form stationary point.
Input maximize_single_margin(const BarrierCondition& c, double eps, const Input& lo,
                             const Input& hi) {
  const double k = eps * c.l_g;
  Input best = Input(lo(0), lo(1));
  double best_m = condition_margin(c, eps, best);
  auto offer = [&](const Input& u) {
    const double m = condition_margin(c, eps, u);
    if (m > best_m) {
      best_m = m;
      best = u;
    }
  };
  offer(Input(hi(0), hi(1)));
  offer(Input(lo(0), hi(1)));
  offer(Input(hi(0), lo(1)));
  offer(Input::Zero().cwiseMax(lo).cwiseMin(hi));
  for (int a = 0; a < 2; ++a) {  // edges where coordinate b is fixed, a varies
    const int b = 1 - a;
    for (const double fixed : {lo(b), hi(b)}) {
      double t;
      if (k == 0.0) {
        t = c.G(a) > 0.0 ? hi(a) : lo(a);
      } else {
        // d/dt [G_a t - k sqrt(t^2 + f^2)] = 0  =>  t / sqrt(t^2 + f^2) = G_a / k
        const double r = c.G(a) / k;
        if (r >= 1.0) {
          t = hi(a);
        } else if (r <= -1.0) {
          t = lo(a);
        } else {
          t = std::abs(fixed) * r / std::sqrt(1.0 - r * r);
        }
      }
      Input u;
      u(a) = std::min(hi(a), std::max(lo(a), t));
      u(b) = fixed;
      offer(u);
    }
  }
  return best;
}

}  // namespace

bool ConditionSolver::certainly_infeasible(const BarrierCondition* conditions, double eps) const {
  const Impl& s = *impl_;
  for (int i = 0; i < s.n_barriers; ++i) {
    const Input u = maximize_single_margin(conditions[i], eps, s.lo, s.hi);
    if (condition_margin(conditions[i], eps, u) < -kFeasibilityTolerance) return true;
  }
  return false;
}

SolverRun ConditionSolver::maximize_min_margin(const BarrierCondition* conditions, double eps,
                                               const Input& start) {
  Impl& s = *impl_;
  // Candidates: the start, 0 (where the norm has its kink), the corners, and
  // each barrier's own exact maximiser. With several barriers SLSQP on the
  // epigraph refines them; it can stop early, so it runs from the best few
  // candidates and the best end wins.
  constexpr int kMaxCandidates = 6 + 8;
  std::array<Input, kMaxCandidates> cand;
  int n_cand = 0;
  cand[n_cand++] = s.clip(start);
  cand[n_cand++] = s.clip(Input::Zero());
  cand[n_cand++] = s.lo;
  cand[n_cand++] = s.hi;
  cand[n_cand++] = Input(s.lo(0), s.hi(1));
  cand[n_cand++] = Input(s.hi(0), s.lo(1));
  for (int i = 0; i < s.n_barriers && n_cand < kMaxCandidates; ++i) {
    cand[n_cand++] = maximize_single_margin(conditions[i], eps, s.lo, s.hi);
  }
  std::array<double, kMaxCandidates> margin;
  for (int k = 0; k < n_cand; ++k) {
    margin[k] = cand[k].allFinite() ? s.min_margin(conditions, eps, cand[k])
                                    : -std::numeric_limits<double>::infinity();
  }
  SolverRun run;
  {
    const int best = static_cast<int>(std::max_element(margin.begin(), margin.begin() + n_cand) -
                                      margin.begin());
    run.u = cand[best];
    run.min_margin = margin[best];
  }
  // One barrier: the closed form above is the exact answer.
  if (s.n_barriers <= 1) return run;

  s.conditions = conditions;
  s.eps = eps;
  s.evaluations = 0;
  s.callback_failed = false;
  constexpr int kStarts = 3;
  for (int k = 0; k < kStarts && k < n_cand; ++k) {
    // the k-th best remaining candidate
    const int pick = static_cast<int>(std::max_element(margin.begin(), margin.begin() + n_cand) -
                                      margin.begin());
    if (!std::isfinite(margin[pick])) break;
    std::array<double, 3> z{cand[pick](0), cand[pick](1), margin[pick]};
    margin[pick] = -std::numeric_limits<double>::infinity();
    double f = 0.0;
    const nlopt_result r = nlopt_optimize(s.epigraph.get(), z.data(), &f);
    run.nlopt_code = static_cast<int>(r);
    const Input u = s.clip(Input(z[0], z[1]));
    if (!u.allFinite()) continue;
    const double mm = s.min_margin(conditions, eps, u);
    if (mm > run.min_margin) {
      run.u = u;
      run.min_margin = mm;
    }
  }
  run.evaluations = s.evaluations;
  run.solver_error = s.callback_failed;
  return run;
}

}  // namespace hocbf::filter
