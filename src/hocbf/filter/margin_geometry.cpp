#include "hocbf/filter/margin_geometry.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "hocbf/filter/interval_solutions.hpp"

namespace hocbf::filter {
namespace {

// Small dense blocks of fixed maximum size: Eigen keeps them on the stack.
template <int Rows, int MaxCols>
using SmallMatrix = Eigen::Matrix<double, Rows, Eigen::Dynamic, 0, Rows, MaxCols>;
template <int Max>
using SquareUpTo = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, Max, Max>;
template <int Max>
using VectorUpTo = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, Max, 1>;

// ---------------------------------------------------------------------------
// Nonnegative least squares (Lawson and Hanson, "Solving Least Squares
// Problems", 1974, ch. 23): min |A x - b| s.t. x >= 0 over the columns that
// `columns.active(j)` selects among `columns.count()`. The passive set keeps
// linearly independent columns, so at most NU of them: everything is
// fixed-size, and the columns are computed when needed, not stored.
template <int NU, class Columns>
double nnls_residual(const Columns& columns, const InputT<NU>& b) {
  const int n = columns.count();
  std::array<int, NU> passive{};
  std::array<double, NU> x{};
  int np = 0;
  InputT<NU> r = b;
  const double tol_w = 1e-15 * (1.0 + b.norm());
  auto in_passive = [&](int j) {
    for (int q = 0; q < np; ++q)
      if (passive[static_cast<size_t>(q)] == j) return true;
    return false;
  };
  for (int outer = 0; outer < 3 * (n + 1) && np < NU; ++outer) {
    // the column most correlated with the residual enters
    int pick = -1;
    double best_w = tol_w;
    for (int j = 0; j < n; ++j) {
      if (!columns.active(j) || in_passive(j)) continue;
      const double w = columns.column(j).dot(r);
      if (w > best_w) {
        best_w = w;
        pick = j;
      }
    }
    if (pick < 0) break;
    passive[static_cast<size_t>(np)] = pick;
    x[static_cast<size_t>(np)] = 0.0;
    ++np;
    bool stop = false;
    for (int inner = 0; inner < 3 * NU + 3 && np > 0; ++inner) {
      SmallMatrix<NU, NU> A(NU, np);
      for (int q = 0; q < np; ++q) A.col(q) = columns.column(passive[static_cast<size_t>(q)]);
      const VectorUpTo<NU> z = A.colPivHouseholderQr().solve(b);
      bool positive = true;
      for (int q = 0; q < np; ++q) positive = positive && z(q) > 0.0;
      if (positive) {
        for (int q = 0; q < np; ++q) x[static_cast<size_t>(q)] = z(q);
        break;
      }
      if (inner == 0 && z(np - 1) <= 0.0) {
        // The entering column does not help (its correlation was rounding):
        // impossible in exact arithmetic; leave it out and stop.
        --np;
        stop = true;
        break;
      }
      // step from x towards z until the first coefficient reaches 0; drop it
      // (and any other that rounding took to 0 or below)
      double alpha = 1.0;
      int first = -1;
      for (int q = 0; q < np; ++q) {
        const double xq = x[static_cast<size_t>(q)];
        if (z(q) <= 0.0 && xq / (xq - z(q)) < alpha) {
          alpha = xq / (xq - z(q));
          first = q;
        }
      }
      int kept = 0;
      for (int q = 0; q < np; ++q) {
        const double xq = x[static_cast<size_t>(q)] + alpha * (z(q) - x[static_cast<size_t>(q)]);
        if (q != first && xq > 0.0) {
          passive[static_cast<size_t>(kept)] = passive[static_cast<size_t>(q)];
          x[static_cast<size_t>(kept)] = xq;
          ++kept;
        }
      }
      np = kept;
    }
    r = b;
    for (int q = 0; q < np; ++q) {
      r -= x[static_cast<size_t>(q)] * columns.column(passive[static_cast<size_t>(q)]);
    }
    if (stop) break;
  }
  return r.norm();
}

// The constraints' normals at u for the KKT test: margin i (its gradient),
// then for each coordinate a its lower bound (+e_a) and upper bound (-e_a);
// active: margins within 1e-7 of 0 or below, bounds within 1e-12.
template <int NU>
class KktColumns {
 public:
  KktColumns(const BarrierConditionT<NU>* c, int n, double eps, const InputT<NU>& u,
             const InputT<NU>& lo, const InputT<NU>& hi)
      : c_(c), n_(n), eps_(eps), u_(u), lo_(lo), hi_(hi) {}
  int count() const { return n_ + 2 * NU; }
  bool active(int j) const {
    if (j < n_) return condition_margin(c_[j], eps_, u_) <= 1e-7;
    const int a = (j - n_) / 2;
    return (j - n_) % 2 == 0 ? u_(a) <= lo_(a) + 1e-12 : u_(a) >= hi_(a) - 1e-12;
  }
  InputT<NU> column(int j) const {
    if (j < n_) return condition_margin_gradient(c_[j], eps_, u_);
    const int a = (j - n_) / 2;
    return (j - n_) % 2 == 0 ? InputT<NU>(InputT<NU>::Unit(a)) : InputT<NU>(-InputT<NU>::Unit(a));
  }

 private:
  const BarrierConditionT<NU>* c_;
  int n_;
  double eps_;
  const InputT<NU>& u_;
  const InputT<NU>& lo_;
  const InputT<NU>& hi_;
};

// Newton's method on the KKT system of
//   min 1/2 |v - u_perf|^2  s.t.  margin_j(v) = 0 (j in J), v_a = bound_a (a fixed)
// in the free coordinates and one multiplier per margin (|J| <= free count).
template <int NU>
bool active_set_newton(const BarrierConditionT<NU>* c, double eps, const InputT<NU>& u_perf,
                       const InputT<NU>& u, const int* J, int nJ,
                       const std::array<double, NU>& fixed_value, const std::array<bool, NU>& fixed,
                       InputT<NU>* out) {
  constexpr int kNewton = 20;
  std::array<int, NU> free_idx{};
  int nf = 0;
  InputT<NU> v = u;
  for (int a = 0; a < NU; ++a) {
    if (fixed[static_cast<size_t>(a)]) {
      v(a) = fixed_value[static_cast<size_t>(a)];
    } else {
      free_idx[static_cast<size_t>(nf++)] = a;
    }
  }
  if (nJ < 1 || nJ > nf) return false;
  const int dim = nf + nJ;
  auto free_part = [&](const InputT<NU>& w) {
    VectorUpTo<NU> p(nf);
    for (int q = 0; q < nf; ++q) p(q) = w(free_idx[static_cast<size_t>(q)]);
    return p;
  };
  // multipliers: least squares (v - u_perf)_F = sum_j lambda_j grad_j,F
  VectorUpTo<NU> lambda(nJ);
  {
    SquareUpTo<NU> A(nf, nJ);
    for (int j = 0; j < nJ; ++j) A.col(j) = free_part(condition_margin_gradient(c[J[j]], eps, v));
    lambda = A.colPivHouseholderQr().solve(free_part(v - u_perf));
  }
  for (int it = 0; it < kNewton; ++it) {
    VectorUpTo<2 * NU> res(dim);
    res.head(nf) = free_part(v - u_perf);
    SquareUpTo<2 * NU> Jac = SquareUpTo<2 * NU>::Zero(dim, dim);
    Jac.topLeftCorner(nf, nf).setIdentity();
    for (int j = 0; j < nJ; ++j) {
      const BarrierConditionT<NU>& cj = c[J[j]];
      const VectorUpTo<NU> g = free_part(condition_margin_gradient(cj, eps, v));
      res.head(nf) -= lambda(j) * g;
      res(nf + j) = condition_margin(cj, eps, v);
      const Eigen::Matrix<double, NU, NU> H = margin_hessian(cj, eps, v);
      for (int p = 0; p < nf; ++p) {
        for (int q = 0; q < nf; ++q) {
          Jac(p, q) -=
              lambda(j) * H(free_idx[static_cast<size_t>(p)], free_idx[static_cast<size_t>(q)]);
        }
      }
      Jac.block(0, nf + j, nf, 1) = -g;
      Jac.block(nf + j, 0, 1, nf) = g.transpose();
    }
    if (res.norm() < 1e-15) break;
    const VectorUpTo<2 * NU> step = Jac.partialPivLu().solve(-res);
    for (int q = 0; q < nf; ++q) v(free_idx[static_cast<size_t>(q)]) += step(q);
    lambda += step.tail(nJ);
  }
  *out = v;
  return v.allFinite();
}

}  // namespace

// ---------------------------------------------------------------------------
template <int NU>
Eigen::Matrix<double, NU, NU> margin_hessian(const BarrierConditionT<NU>& c, double eps,
                                             const InputT<NU>& u) {
  using Mat = Eigen::Matrix<double, NU, NU>;
  const double r = u.norm();
  const double k = eps * c.l_g;
  if (r == 0.0 || k == 0.0) return Mat::Zero();
  if constexpr (NU == 1) {
    return Mat::Zero();  // |u| is linear on either side of 0
  } else {
    const InputT<NU> uh = u / r;
    return -(k / r) * (Mat::Identity() - uh * uh.transpose());
  }
}

template <int NU>
InputT<NU> maximize_single_margin(const BarrierConditionT<NU>& c, double eps, const InputT<NU>& lo,
                                  const InputT<NU>& hi) {
  using Vec = InputT<NU>;
  const double k = eps * c.l_g;
  if constexpr (NU == 1) {
    // concave piecewise linear with its kink at 0: lo, hi or 0
    Vec best = lo;
    double best_m = condition_margin(c, eps, best);
    for (const Vec& u : {Vec(hi), Vec(Vec::Zero().cwiseMax(lo).cwiseMin(hi))}) {
      const double m = condition_margin(c, eps, u);
      if (m > best_m) {
        best_m = m;
        best = u;
      }
    }
    return best;
  } else if constexpr (NU == 2) {
    // (The closed form of the unicycle filter since the first release; kept
    // operation for operation so that its runs do not change by one bit.)
    Vec best = Vec(lo(0), lo(1));
    double best_m = condition_margin(c, eps, best);
    auto offer = [&](const Vec& u) {
      const double m = condition_margin(c, eps, u);
      if (m > best_m) {
        best_m = m;
        best = u;
      }
    };
    offer(Vec(hi(0), hi(1)));
    offer(Vec(lo(0), hi(1)));
    offer(Vec(hi(0), lo(1)));
    offer(Vec::Zero().cwiseMax(lo).cwiseMin(hi));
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
        Vec u;
        u(a) = std::min(hi(a), std::max(lo(a), t));
        u(b) = fixed;
        offer(u);
      }
    }
    return best;
  } else {
    if (k == 0.0) {  // linear: each coordinate at the bound its sign of G prefers
      Vec u;
      for (int a = 0; a < NU; ++a) u(a) = c.G(a) > 0.0 ? hi(a) : lo(a);
      return u;
    }
    Vec best = Vec::Zero().cwiseMax(lo).cwiseMin(hi);
    double best_m = condition_margin(c, eps, best);
    int faces = 1;
    for (int a = 0; a < NU; ++a) faces *= 3;
    for (int face = 0; face < faces; ++face) {
      // digit a of `face` in base 3: 0 at lo, 1 at hi, 2 free
      Vec u = Vec::Zero();
      double fixed_sq = 0.0, g_free_sq = 0.0;
      int code = face;
      std::array<bool, NU> is_free{};
      for (int a = 0; a < NU; ++a, code /= 3) {
        const int d = code % 3;
        is_free[static_cast<size_t>(a)] = d == 2;
        if (d == 2) {
          g_free_sq += c.G(a) * c.G(a);
        } else {
          u(a) = d == 0 ? lo(a) : hi(a);
          fixed_sq += u(a) * u(a);
        }
      }
      const double g_free = std::sqrt(g_free_sq);
      const double r = g_free / k;
      if (r >= 1.0) continue;  // increasing along G_F: no stationary point inside the face
      // s / sqrt(s^2 + |f|^2) = r  =>  s = |f| r / sqrt(1 - r^2)
      const double s = std::sqrt(fixed_sq) * r / std::sqrt(1.0 - r * r);
      for (int a = 0; a < NU; ++a) {
        if (is_free[static_cast<size_t>(a)]) {
          u(a) = g_free > 0.0 ? (s / g_free) * c.G(a) : 0.0;
        }
      }
      u = u.cwiseMax(lo).cwiseMin(hi);
      const double m = condition_margin(c, eps, u);
      if (m > best_m) {
        best_m = m;
        best = u;
      }
    }
    return best;
  }
}

// ---------------------------------------------------------------------------
template <int NU>
MarginGeometry<NU>::MarginGeometry(int barrier_count, const Vec& lo, const Vec& hi)
    : n_(barrier_count), lo_(lo), hi_(hi) {}

template <int NU>
double MarginGeometry<NU>::min_margin(const Condition* c, double e, const Vec& u) const {
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n_; ++i) m = std::min(m, condition_margin(c[i], e, u));
  return m;
}

template <int NU>
bool MarginGeometry<NU>::satisfies_kkt(const Condition* conditions, double eps, const Vec& u_perf,
                                       const Vec& u) const {
  const Vec b = u - u_perf;
  const double tol = 1e-8 * (1.0 + b.norm());
  if (b.norm() <= tol) return true;
  if constexpr (NU == 1) {
    // b = lambda n with lambda >= 0 for an active normal n of b's sign.
    const double bb = b(0);
    auto agrees = [&](double n) { return (n > 0.0 && bb > 0.0) || (n < 0.0 && bb < 0.0); };
    for (int i = 0; i < n_; ++i) {
      const Condition& c = conditions[i];
      if (condition_margin(c, eps, u) > 1e-7) continue;
      const double k = eps * c.l_g;
      if (u(0) == 0.0 && k > 0.0) {
        // at the kink every slope between G - k and G + k is a supergradient
        if (agrees(c.G(0) - k) || agrees(c.G(0) + k)) return true;
      } else if (agrees(condition_margin_gradient(c, eps, u)(0))) {
        return true;
      }
    }
    if (u(0) <= lo_(0) + 1e-12 && agrees(1.0)) return true;
    if (u(0) >= hi_(0) - 1e-12 && agrees(-1.0)) return true;
    return false;
  } else if constexpr (NU == 2) {
    // Active normals; a cone in the plane is spanned by at most two of them
    // (Caratheodory), so singletons and pairs are enough.
    auto normal = [&](int k) -> Vec {
      if (k < n_) return condition_margin_gradient(conditions[k], eps, u);
      const int a = (k - n_) / 2;
      const bool lower = ((k - n_) % 2) == 0;
      return lower ? Vec(Vec::Unit(a)) : Vec(-Vec::Unit(a));
    };
    auto active = [&](int k) {
      if (k < n_) return condition_margin(conditions[k], eps, u) <= 1e-7;
      const int a = (k - n_) / 2;
      const bool lower = ((k - n_) % 2) == 0;
      return lower ? u(a) <= lo_(a) + 1e-12 : u(a) >= hi_(a) - 1e-12;
    };
    const int n = n_ + 4;
    for (int i = 0; i < n; ++i) {
      if (!active(i)) continue;
      const Vec ni = normal(i);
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
  } else {
    // NNLS over every active normal: the smallest residual of a nonnegative
    // combination, exactly (Lawson-Hanson terminates), whatever their number.
    const KktColumns<NU> cols(conditions, n_, eps, u, lo_, hi_);
    return nnls_residual<NU>(cols, b) <= tol;
  }
}

template <int NU>
bool MarginGeometry<NU>::accept(const Condition* conditions, double eps, const Vec& u_perf,
                                const Vec& v) const {
  return v.allFinite() && (v.array() >= lo_.array()).all() && (v.array() <= hi_.array()).all() &&
         min_margin(conditions, eps, v) >= -1e-12 && satisfies_kkt(conditions, eps, u_perf, v);
}

template <int NU>
InputT<NU> MarginGeometry<NU>::polish(const Condition* conditions, double eps, const Vec& u_perf,
                                      const Vec& u) const {
  if constexpr (NU == 1) {
    // The active margin's exact roots (nearest first), then the bounds.
    for (int j = 0; j < n_; ++j) {
      if (std::abs(condition_margin(conditions[j], eps, u)) > 1e-6) continue;
      const ScalarInterval s = superlevel_interval(conditions[j], eps);
      const bool lo_first = std::abs(u(0) - s.lo) <= std::abs(u(0) - s.hi);
      for (const double root : {lo_first ? s.lo : s.hi, lo_first ? s.hi : s.lo}) {
        if (std::isfinite(root) && accept(conditions, eps, u_perf, Vec(root))) return Vec(root);
      }
    }
    for (const double bound : {lo_(0), hi_(0)}) {
      if (std::abs(u(0) - bound) <= 1e-9 && accept(conditions, eps, u_perf, Vec(bound))) {
        return Vec(bound);
      }
    }
    return u;
  } else if constexpr (NU == 2) {
    // (The unicycle filter's polish, kept operation for operation.)
    constexpr int kNewton = 20;
    auto accept2 = [&](const Vec& v) { return accept(conditions, eps, u_perf, v); };
    for (int j = 0; j < n_; ++j) {
      const Condition& cj = conditions[j];
      if (std::abs(condition_margin(cj, eps, u)) > 1e-6) continue;
      // (a) margin j alone: u - u_perf = lambda grad c_j, c_j = 0
      {
        Vec v = u;
        Vec g = condition_margin_gradient(cj, eps, v);
        double lambda = g.squaredNorm() > 0.0 ? (v - u_perf).dot(g) / g.squaredNorm() : 0.0;
        for (int it = 0; it < kNewton; ++it) {
          g = condition_margin_gradient(cj, eps, v);
          Eigen::Vector3d res;
          res.head<2>() = v - u_perf - lambda * g;
          res(2) = condition_margin(cj, eps, v);
          if (res.norm() < 1e-15) break;
          Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
          J.topLeftCorner<2, 2>() =
              Eigen::Matrix2d::Identity() - lambda * margin_hessian(cj, eps, v);
          J.topRightCorner<2, 1>() = -g;
          J.bottomLeftCorner<1, 2>() = g.transpose();
          const Eigen::Vector3d step = J.partialPivLu().solve(-res);
          v += step.head<2>();
          lambda += step(2);
        }
        if (accept2(v)) return v;
      }
      // (b) margin j with a bound on one coordinate: 1-D Newton in the other
      for (int a = 0; a < 2; ++a) {
        for (const double bound : {lo_(a), hi_(a)}) {
          if (std::abs(u(a) - bound) > 1e-9) continue;
          const int b = 1 - a;
          Vec v = u;
          v(a) = bound;
          for (int it = 0; it < kNewton; ++it) {
            const double m = condition_margin(cj, eps, v);
            const double d = condition_margin_gradient(cj, eps, v)(b);
            if (std::abs(m) < 1e-15 || d == 0.0) break;
            v(b) -= m / d;
          }
          if (accept2(v)) return v;
        }
      }
      // (c) margins j and k together: 2-D Newton on c_j = c_k = 0
      for (int k = j + 1; k < n_; ++k) {
        const Condition& ck = conditions[k];
        if (std::abs(condition_margin(ck, eps, u)) > 1e-6) continue;
        Vec v = u;
        for (int it = 0; it < kNewton; ++it) {
          const Eigen::Vector2d res(condition_margin(cj, eps, v), condition_margin(ck, eps, v));
          if (res.norm() < 1e-15) break;
          Eigen::Matrix2d J;
          J.row(0) = condition_margin_gradient(cj, eps, v).transpose();
          J.row(1) = condition_margin_gradient(ck, eps, v).transpose();
          if (std::abs(J.determinant()) < 1e-300) break;
          v -= J.inverse() * res;
        }
        if (accept2(v)) return v;
      }
    }
    return u;
  } else {
    // The suggested active set: margins near 0, coordinates near a bound.
    std::array<bool, NU> at_bound{}, none{};
    std::array<double, NU> bound_value{};
    bool any_bound = false;
    for (int a = 0; a < NU; ++a) {
      for (const double bound : {lo_(a), hi_(a)}) {
        if (!at_bound[static_cast<size_t>(a)] && std::abs(u(a) - bound) <= 1e-9) {
          at_bound[static_cast<size_t>(a)] = true;
          bound_value[static_cast<size_t>(a)] = bound;
          any_bound = true;
        }
      }
    }
    std::array<int, NU> near{};
    int n_near = 0;
    Vec v;
    for (int j = 0; j < n_; ++j) {
      if (std::abs(condition_margin(conditions[j], eps, u)) > 1e-6) continue;
      if (n_near < NU) near[static_cast<size_t>(n_near++)] = j;
      // (a) margin j alone
      if (active_set_newton<NU>(conditions, eps, u_perf, u, &j, 1, bound_value, none, &v) &&
          accept(conditions, eps, u_perf, v)) {
        return v;
      }
      // (b) margin j with the suggested bounds
      if (any_bound &&
          active_set_newton<NU>(conditions, eps, u_perf, u, &j, 1, bound_value, at_bound, &v) &&
          accept(conditions, eps, u_perf, v)) {
        return v;
      }
    }
    // (c) every suggested margin together (with and without the bounds)
    if (n_near >= 2) {
      if (any_bound &&
          active_set_newton<NU>(conditions, eps, u_perf, u, near.data(), n_near, bound_value,
                                at_bound, &v) &&
          accept(conditions, eps, u_perf, v)) {
        return v;
      }
      if (active_set_newton<NU>(conditions, eps, u_perf, u, near.data(), n_near, bound_value, none,
                                &v) &&
          accept(conditions, eps, u_perf, v)) {
        return v;
      }
    }
    return u;
  }
}

template <int NU>
bool MarginGeometry<NU>::certainly_infeasible(const Condition* conditions, double eps) const {
  if constexpr (NU == 1) {
    if (n_ == 0) return false;
    const double u = maximize_min_margin_exact(conditions, n_, eps, lo_(0), hi_(0));
    return min_margin(conditions, eps, Vec(u)) < -kFeasibilityTolerance;
  } else {
    for (int i = 0; i < n_; ++i) {
      const Vec u = maximize_single_margin(conditions[i], eps, lo_, hi_);
      if (condition_margin(conditions[i], eps, u) < -kFeasibilityTolerance) return true;
    }
    return false;
  }
}

template <int NU>
InputT<NU> MarginGeometry<NU>::repair(const Condition* conditions, double eps, const Vec& u,
                                      const Vec& inside) const {
  const double m_u = min_margin(conditions, eps, u);
  const double m_in = min_margin(conditions, eps, inside);
  if (m_u >= 0.0 || m_in <= 0.0) return u;
  // chord: (1 - t) m_u + t m_in >= 0 at t = -m_u / (m_in - m_u); a hair more for rounding
  const double t = std::min(1.0, (-m_u / (m_in - m_u)) * (1.0 + 1e-6) + 1e-15);
  return clip(u + t * (inside - u));
}

#define HOCBF_INSTANTIATE_MARGIN_GEOMETRY(NU)                                                     \
  template Eigen::Matrix<double, NU, NU> margin_hessian<NU>(const BarrierConditionT<NU>&, double, \
                                                            const InputT<NU>&);                   \
  template InputT<NU> maximize_single_margin<NU>(const BarrierConditionT<NU>&, double,            \
                                                 const InputT<NU>&, const InputT<NU>&);           \
  template class MarginGeometry<NU>;
HOCBF_INSTANTIATE_MARGIN_GEOMETRY(1)
HOCBF_INSTANTIATE_MARGIN_GEOMETRY(2)
HOCBF_INSTANTIATE_MARGIN_GEOMETRY(3)
HOCBF_INSTANTIATE_MARGIN_GEOMETRY(4)
#undef HOCBF_INSTANTIATE_MARGIN_GEOMETRY

}  // namespace hocbf::filter
