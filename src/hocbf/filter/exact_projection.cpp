#include "hocbf/filter/exact_projection.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace hocbf::filter {
namespace {

using Vec = InputT<2>;
using Condition = BarrierConditionT<2>;

// Margins at or above -this count as satisfied by a candidate: the rounding
// of the margin's own terms at u, so that a point computed on a boundary is
// on it, and nothing measurably outside is.
double margin_slack(const Condition& c, double eps, const Vec& u) {
  return 1e-12 * (1.0 + std::abs(c.F) + eps * c.l_sum + (c.G.norm() + eps * c.l_g) * u.norm());
}

// The least-objective feasible candidate so far.
class Selection {
 public:
  Selection(const Condition* c, int n, double eps, const Vec& p, const Vec& lo, const Vec& hi)
      : c_(c), n_(n), eps_(eps), p_(p), lo_(lo), hi_(hi) {
    for (int a = 0; a < 2; ++a) box_slack_(a) = 1e-12 * (1.0 + std::abs(lo(a)) + std::abs(hi(a)));
  }

  /// Keeps u when it is in the box and satisfies every margin (within the
  /// slacks) with a lower objective than the best so far; true when kept
  /// (before the first feasible candidate: true when feasible).
  bool offer(const Vec& raw) {
    ++count_;
    if (!raw.allFinite()) return false;
    for (int a = 0; a < 2; ++a) {
      if (raw(a) < lo_(a) - box_slack_(a) || raw(a) > hi_(a) + box_slack_(a)) return false;
    }
    const Vec u = raw.cwiseMax(lo_).cwiseMin(hi_);
    const double objective = (u - p_).squaredNorm();
    // Not better than the best so far: it cannot be chosen, its margins do
    // not matter. (Only after a feasible candidate, so a first one is judged.)
    if (found_ && !(objective < best_objective_)) return false;
    // condition_margin's expression with |u| once per candidate, and none
    // when eps = 0 (the norm term is then 0 * (l_sum + l_g |u|) = 0 anyway)
    const double u_norm = eps_ != 0.0 ? u.norm() : 0.0;
    for (int i = 0; i < n_; ++i) {
      const Condition& c = c_[i];
      const double m = c.F + c.G.dot(u) - eps_ * (c.l_sum + c.l_g * u_norm);
      if (m < 0.0 && m < -margin_slack(c, eps_, u)) return false;  // the slack only if needed
    }
    if (!found_ || objective < best_objective_) {
      found_ = true;
      best_objective_ = objective;
      best_ = u;
    }
    return true;
  }

  bool found() const { return found_; }
  const Vec& best() const { return best_; }
  int count() const { return count_; }

 private:
  const Condition* c_;
  int n_;
  double eps_;
  Vec p_, lo_, hi_;
  Vec box_slack_;
  bool found_ = false;
  double best_objective_ = std::numeric_limits<double>::infinity();
  Vec best_ = Vec::Zero();
  int count_ = 0;
};

// The projection of p onto {u : G u + c - k |u| >= 0} (no box), false when
// that set is empty or the root is not bracketed. k = 0: a half-plane.
// k > 0: the dual. For a multiplier l >= 0 the Lagrangian
// 1/2 |u - p|^2 - l margin(u) is minimised by the soft threshold
// u(l) = max(0, 1 - l k / |q|) q, q = p + l G, and phi(l) = margin(u(l)) is
// the negated derivative of the concave dual function: nondecreasing, so its
// root (the multiplier of the projection) is bracketed by doubling and found
// by Newton's method kept inside the bracket (bisection when it would leave).
bool project_onto_margin(const Vec& G, double c, double k, const Vec& p, Vec* out) {
  const double m0 = G.dot(p) + c - k * p.norm();
  if (m0 >= 0.0) {
    *out = p;
    return true;
  }
  const double a = G.squaredNorm();
  if (k == 0.0) {
    if (!(a > 0.0)) return false;
    *out = p - (m0 / a) * G;
    return true;
  }
  // G u <= |G| |u| <= k |u| when |G| <= k: every margin is at most c (at
  // u = 0), so with c < 0 the set is empty. Said at once: the doubling below
  // would not bracket a root and would end only after its 200 steps.
  if (c < 0.0 && a <= k * k) return false;
  const auto phi = [&](double l, double* slope) {
    const Vec q = p + l * G;
    const double n = q.norm();
    if (n <= l * k) {  // u(l) = 0
      *slope = 0.0;
      return c;
    }
    const double s = G.dot(q);
    const double inv_n = 1.0 / n;  // one division (the loop's latency is its divisions)
    const double t = l * k * inv_n;
    *slope = a - 2.0 * k * s * inv_n - t * (a - s * s * inv_n * inv_n) + k * k;
    return s * (1.0 - t) + c - k * (n - l * k);
  };
  double lo = 0.0, hi = -m0 / (a + k * k), slope = 0.0;
  double f_hi = phi(hi, &slope);
  for (int doubling = 0; doubling < 200 && f_hi < 0.0; ++doubling) {
    lo = hi;
    hi *= 2.0;
    f_hi = phi(hi, &slope);
  }
  if (!(f_hi >= 0.0)) return false;
  double l = hi, f = f_hi;
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  for (int it = 0; it < 100 && f != 0.0; ++it) {
    const double step = f / slope;
    // Converged: the Newton step is within two roundings of l. (Newton
    // approaches the root from one side, so without this stop the bracket
    // would then be closed by bisection from its far end: 20 more steps.)
    if (slope > 0.0 && std::abs(step) <= 2.0 * kEps * l) break;
    double next = l - step;
    if (!(slope > 0.0) || !(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == l || !(hi - lo > 0.0)) break;
    l = next;
    f = phi(l, &slope);
    (f < 0.0 ? lo : hi) = l;
    if (hi - lo <= 4.0 * kEps * hi) break;
  }
  const Vec q = p + l * G;
  const double n = q.norm();
  *out = n <= l * k ? Vec(Vec::Zero()) : Vec((1.0 - l * k / n) * q);
  return true;
}

// Newton steps on margin(t) = g t + cc - k sqrt(t^2 + f^2) = 0 from a root of
// its squared form (the quadratic loses digits near a double root).
double polish_edge_root(double g, double cc, double k, double f, double t) {
  for (int it = 0; it < 3; ++it) {
    const double r = std::sqrt(t * t + f * f);
    const double m = g * t + cc - k * r;
    const double d = r > 0.0 ? g - k * t / r : g;
    if (m == 0.0 || d == 0.0) break;
    const double next = t - m / d;
    if (!std::isfinite(next) || next == t) break;  // converged: another step repeats it
    t = next;
  }
  return t;
}

// Newton steps on margin_i = margin_j = 0 from a crossing in closed form.
Vec polish_crossing(const Condition& ci, const Condition& cj, double eps, Vec u) {
  for (int it = 0; it < 3; ++it) {
    const Eigen::Vector2d res(condition_margin(ci, eps, u), condition_margin(cj, eps, u));
    if (res.isZero(0.0)) break;
    Eigen::Matrix2d J;
    J.row(0) = condition_margin_gradient(ci, eps, u).transpose();
    J.row(1) = condition_margin_gradient(cj, eps, u).transpose();
    const double det = J.determinant();
    if (!(std::abs(det) > 1e-300)) break;
    const Vec next = u - J.inverse() * res;
    if (!next.allFinite()) break;
    u = next;
  }
  return u;
}

}  // namespace

ExactProjectionResult exact_projection(const Condition* cond, int n, double eps, const Vec& p,
                                       const Vec& lo, const Vec& hi) {
  ExactProjectionResult out;
  Selection sel(cond, n, eps, p, lo, hi);
  const auto c_of = [&](int i) { return cond[i].F - eps * cond[i].l_sum; };
  const auto k_of = [&](int i) { return eps * cond[i].l_g; };

  // No margin active: the box's own projection (the cascade's fast path).
  if (sel.offer(p.cwiseMax(lo).cwiseMin(hi))) {
    out.feasible = true;
    out.u = sel.best();
    out.candidates = sel.count();
    return out;
  }

  // One margin active: its projection. A feasible one solves a relaxation
  // (fewer constraints, no box), so it is the answer.
  for (int i = 0; i < n; ++i) {
    if (condition_margin(cond[i], eps, p) >= 0.0) continue;  // its projection is p itself
    Vec u;
    if (project_onto_margin(cond[i].G, c_of(i), k_of(i), p, &u) && sel.offer(u)) {
      out.feasible = true;
      out.u = sel.best();
      out.candidates = sel.count();
      return out;
    }
  }

  // One margin and one bound: coordinate a at f, coordinate b = t free, where
  // g t + cc = k sqrt(t^2 + f^2) with g t + cc >= 0, i.e. the roots of
  // (g^2 - k^2) t^2 + 2 g cc t + cc^2 - k^2 f^2 (spurious ones fail the offer).
  for (int a = 0; a < 2; ++a) {
    const int b = 1 - a;
    for (const double f : {lo(a), hi(a)}) {
      for (int i = 0; i < n; ++i) {
        const double g = cond[i].G(b), k = k_of(i), cc = c_of(i) + cond[i].G(a) * f;
        // A root well outside the edge stays outside after the polish (a few
        // roundings of the quadratic): not polished, not offered.
        const double edge_slack = 1e-6 * (1.0 + std::abs(lo(b)) + std::abs(hi(b)));
        const auto offer_t = [&](double t) {
          if (!(t >= lo(b) - edge_slack - 1e-6 * std::abs(t) &&
                t <= hi(b) + edge_slack + 1e-6 * std::abs(t))) {
            return;
          }
          // A root of the squared form with g t + cc = -k sqrt(t^2 + f^2) < 0
          // is the other branch (margin -2 k sqrt(.)), clearly: not a candidate.
          if (k > 0.0 && g * t + cc < -1e-6 * (std::abs(g * t) + std::abs(cc))) return;
          Vec u;
          u(a) = f;
          u(b) = k > 0.0 ? polish_edge_root(g, cc, k, f, t) : t;
          sel.offer(u);
        };
        if (k == 0.0) {
          if (g != 0.0) offer_t(-cc / g);
          continue;
        }
        const double A = g * g - k * k, B = 2.0 * g * cc, C = cc * cc - k * k * f * f;
        if (std::abs(A) <= 1e-14 * (g * g + k * k)) {
          if (B != 0.0) offer_t(-C / B);
          continue;
        }
        double disc = B * B - 4.0 * A * C;
        if (disc < 0.0) {
          if (disc < -1e-12 * B * B) continue;
          disc = 0.0;  // a double root, lost to rounding
        }
        const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
        if (q == 0.0) {
          offer_t(-B / (2.0 * A));
        } else {
          offer_t(q / A);
          offer_t(C / q);
        }
      }
    }
  }

  // Two margins active: u = r e(theta) with r = c_i / (k_i - G_i e) = c_j /
  // (k_j - G_j e), i.e. w . e = d, w = c_j G_i - c_i G_j, d = c_j k_i - c_i k_j.
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const double ci = c_of(i), cj = c_of(j), ki = k_of(i), kj = k_of(j);
      const Vec w = cj * cond[i].G - ci * cond[j].G;
      const double d = cj * ki - ci * kj;
      const double W = w.norm();
      if (!(W > 0.0)) continue;  // equal or proportional conditions: no isolated crossing
      double ratio = d / W;
      if (std::abs(ratio) > 1.0 + 1e-12) continue;
      ratio = std::min(1.0, std::max(-1.0, ratio));
      const double base = std::atan2(w(1), w(0)), delta = std::acos(ratio);
      for (const double theta : {base + delta, base - delta}) {
        const Vec e(std::cos(theta), std::sin(theta));
        const double di = ki - cond[i].G.dot(e), dj = kj - cond[j].G.dot(e);
        const double r = std::abs(di) >= std::abs(dj) ? ci / di : cj / dj;
        if (!(r >= 0.0) || !std::isfinite(r)) continue;
        sel.offer(polish_crossing(cond[i], cond[j], eps, Vec(r * e)));
        if (delta == 0.0) break;
      }
    }
  }

  // Two bounds: the corners; and the kink of every norm term.
  sel.offer(lo);
  sel.offer(hi);
  sel.offer(Vec(lo(0), hi(1)));
  sel.offer(Vec(hi(0), lo(1)));
  sel.offer(Vec::Zero());

  out.feasible = sel.found();
  out.u = sel.best();
  out.candidates = sel.count();
  return out;
}

}  // namespace hocbf::filter
