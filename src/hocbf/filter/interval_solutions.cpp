#include "hocbf/filter/interval_solutions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hocbf::filter {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double min_margin(const BarrierConditionT<1>* c, int n, double eps, double u) {
  double m = kInf;
  for (int i = 0; i < n; ++i) m = std::min(m, condition_margin(c[i], eps, InputT<1>(u)));
  return m;
}

}  // namespace

ScalarInterval superlevel_interval(const BarrierConditionT<1>& c, double eps) {
  const double a = c.F - eps * c.l_sum;  // the margin at u = 0
  const double k = eps * c.l_g;
  const double s_pos = c.G(0) - k;  // slope for u > 0
  const double s_neg = c.G(0) + k;  // slope for u < 0 (>= s_pos)
  ScalarInterval out;
  if (a >= 0.0) {
    // 0 is inside; each side ends where its line crosses 0, if it descends.
    out.lo = s_neg > 0.0 ? -a / s_neg : -kInf;
    out.hi = s_pos < 0.0 ? -a / s_pos : kInf;
  } else if (s_pos > 0.0) {
    out.lo = -a / s_pos;  // > 0: only the rising right side reaches 0
    out.hi = kInf;
  } else if (s_neg < 0.0) {
    out.lo = -kInf;
    out.hi = -a / s_neg;  // < 0: only the left side (rising towards -inf) reaches 0
  } else {
    out.lo = kInf;  // the maximum, a at 0, is negative: empty
    out.hi = -kInf;
  }
  return out;
}

ScalarInterval feasible_interval(const BarrierConditionT<1>* conditions, int count, double eps,
                                 double lo, double hi) {
  ScalarInterval out{lo, hi};
  for (int i = 0; i < count; ++i) {
    const ScalarInterval s = superlevel_interval(conditions[i], eps);
    out.lo = std::max(out.lo, s.lo);
    out.hi = std::min(out.hi, s.hi);
  }
  return out;
}

double maximize_min_margin_exact(const BarrierConditionT<1>* c, int n, double eps, double lo,
                                 double hi) {
  double best = lo;
  double best_m = min_margin(c, n, eps, lo);
  auto offer = [&](double u) {
    if (!(u >= lo && u <= hi)) return;
    const double m = min_margin(c, n, eps, u);
    if (m > best_m) {
      best_m = m;
      best = u;
    }
  };
  offer(hi);
  offer(std::min(hi, std::max(lo, 0.0)));
  // Crossings of two pieces on one side: a_i + s_i u = a_j + s_j u.
  for (int side = 0; side < 2; ++side) {
    for (int i = 0; i < n; ++i) {
      const double ai = c[i].F - eps * c[i].l_sum;
      const double si = side == 0 ? c[i].G(0) - eps * c[i].l_g : c[i].G(0) + eps * c[i].l_g;
      for (int j = i + 1; j < n; ++j) {
        const double aj = c[j].F - eps * c[j].l_sum;
        const double sj = side == 0 ? c[j].G(0) - eps * c[j].l_g : c[j].G(0) + eps * c[j].l_g;
        if (si == sj) continue;  // parallel: no crossing
        const double u = (aj - ai) / (si - sj);
        if (side == 0 ? u >= 0.0 : u <= 0.0) offer(u);
      }
    }
  }
  return best;
}

}  // namespace hocbf::filter
