#pragma once
// The HOCBF derivative chain of a barrier h along a control-affine model
// x' = f(x) + g(x) u (the paper's eq. 9 and 11; docs/math.md section 1):
//   psi_0 = h,   psi_i = Lf psi_{i-1} + alpha_i(psi_{i-1})   (i < m, Lg psi_{i-1} = 0)
//   c(x, u) = Lf psi_{m-1} + Lg psi_{m-1} u + alpha_m(psi_{m-1}) = F(x) + G(x) u
// with F = Lf^m h + O(h) + alpha_m(psi_{m-1}) and G = Lg Lf^{m-1} h, because the
// lower terms of psi_{m-1} have relative degree > 1 and add nothing to Lg.
//
// Every derivative comes from nested forward-mode dual numbers through the
// templated model and barrier: a Lie derivative along f (or a column of g) is
// the directional derivative seeded with that vector, so psi_i costs one more
// nesting level than psi_{i-1}. The relative degree m is a runtime value
// (found from the model and barrier) dispatched to compile-time depths 1..M,
// M = MaxRelativeDegreeOf<Model> (at most 4): the cost of compiling depth k
// grows steeply with k, and a model that declares a smaller bound is compiled
// for the depths it can have only.
//
// Time: h may depend on t (a moving obstacle, barrier/time_dependence.hpp).
// The chain treats t as one more state with t' = 1 and no input: every
// function of it takes (x, t), the derivative along f is seeded with (f(x), 1)
// and along a column of g with (g_k(x), 0), so "Lf" below is the derivative
// along (f, 1), which includes the partial derivative in t. A barrier that
// does not depend on t never reads it, and its results are the same doubles
// as without time.
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "hocbf/barrier/class_k.hpp"
#include "hocbf/barrier/time_dependence.hpp"
#include "hocbf/math/dual.hpp"
#include "hocbf/math/multi_dual.hpp"
#include "hocbf/math/uncertain.hpp"

namespace hocbf::barrier {

/// What the relative-degree search found.
struct RelativeDegree {
  int degree = 0;  ///< 1..kMaxRelativeDegree; 0 when none was found (or not_finite)
  /// The chain overflowed (inf or NaN) at a probe state before a degree was
  /// found: the numbers are too large for doubles, and nothing was judged.
  bool not_finite = false;
};

/// The largest relative degree any barrier can have along Model: the model's
/// own `static constexpr int kMaxRelativeDegree` where it declares one (a
/// property of f and g alone, argued in the model's header and checked by
/// RelativeDegreeCap.* in tests/barrier), else kMaxRelativeDegree. The search
/// stops there, and the chain is compiled for depths 1..that.
template <class Model, class = void>
struct MaxRelativeDegreeOf : std::integral_constant<int, kMaxRelativeDegree> {};
template <class Model>
struct MaxRelativeDegreeOf<Model, std::void_t<decltype(Model::kMaxRelativeDegree)>>
    : std::integral_constant<int, Model::kMaxRelativeDegree> {
  static_assert(Model::kMaxRelativeDegree >= 1 && Model::kMaxRelativeDegree <= kMaxRelativeDegree,
                "a model's kMaxRelativeDegree is in 1..barrier::kMaxRelativeDegree");
};

namespace detail {

/// fn evaluated at (x + dir e, t + dt e) (e^2 = 0): the value and the
/// directional derivative.
template <class S, int N, class Fn>
auto seeded(const Fn& fn, const Eigen::Matrix<S, N, 1>& x, const Eigen::Matrix<S, N, 1>& dir,
            const S& t, const S& dt) {
  Eigen::Matrix<Dual<S>, N, 1> xd;
  for (int j = 0; j < N; ++j) xd(j) = Dual<S>(x(j), dir(j));
  return fn(xd, Dual<S>(t, dt));
}

template <class Barrier>
struct BarrierValue {
  const Barrier* barrier;
  template <class X>
  typename X::Scalar operator()(const X& x, const typename X::Scalar& t) const {
    return barrier_value<typename X::Scalar>(*barrier, x, t);
  }
};

/// psi_I of the chain, for any scalar.
template <class Model, class Barrier, int I>
struct Psi {
  const Model* model;
  const Barrier* barrier;
  const ClassK* class_k;
  template <class X>
  typename X::Scalar operator()(const X& x, const typename X::Scalar& t) const {
    using S = typename X::Scalar;
    if constexpr (I == 0) {
      return barrier_value<S>(*barrier, x, t);
    } else {
      const auto r = seeded(Psi<Model, Barrier, I - 1>{model, barrier, class_k}, x,
                            model->template drift<S>(x), t, S(1.0));
      return r.d + class_k->apply(I, r.v);  // Lf psi_{I-1} + alpha_I(psi_{I-1})
    }
  }
};

/// The N-fold Lie derivative Lf^N fn, for any scalar.
template <class Model, int N, class Fn>
struct LieF {
  const Model* model;
  Fn fn;
  template <class X>
  typename X::Scalar operator()(const X& x, const typename X::Scalar& t) const {
    using S = typename X::Scalar;
    if constexpr (N == 0) {
      return fn(x, t);
    } else {
      return seeded(LieF<Model, N - 1, Fn>{model, fn}, x, model->template drift<S>(x), t, S(1.0)).d;
    }
  }
};

/// alpha_order o fn.
template <class Fn>
struct AlphaOf {
  Fn fn;
  const ClassK* class_k;
  int order;
  template <class X>
  typename X::Scalar operator()(const X& x, const typename X::Scalar& t) const {
    return class_k->apply(order, fn(x, t));
  }
};

}  // namespace detail

template <class Model, class Barrier>
class DerivativeChain {
 public:
  static constexpr int kN = Model::kStateDim;
  static constexpr int kU = Model::kInputDim;
  /// The depths this chain is compiled for: 1..kMaxDegree.
  static constexpr int kMaxDegree = MaxRelativeDegreeOf<Model>::value;
  template <class S>
  using StateT = Eigen::Matrix<S, kN, 1>;
  template <class S>
  using InputT = Eigen::Matrix<S, kU, 1>;
  using StateVec = StateT<double>;
  using InputVec = InputT<double>;

  /// Every piece of the chain at one state, on scalar S.
  template <class S>
  struct TermsT {
    int relative_degree = 0;
    std::array<S, kMaxRelativeDegree> psi{};  ///< psi_0..psi_{m-1} (the rest 0)
    S lf_m_h{};                               ///< Lf^m h
    InputT<S> lg_lf_m1_h;                     ///< Lg Lf^{m-1} h, the G of the condition
    S o_h{};                                  ///< O(h) = Lf psi_{m-1} - Lf^m h
    S alpha_m_psi{};                          ///< alpha_m(psi_{m-1})
    S F{};                                    ///< Lf^m h + O(h) + alpha_m(psi_{m-1})
    /// The functions whose Lipschitz constants add up to L_sum, in the order
    /// [Lf^m h, Lf^1(alpha_{m-1} o psi_{m-2}), ..., Lf^{m-1}(alpha_1 o psi_0),
    /// alpha_m o psi_{m-1}]: m + 1 entries. Their sum is F.
    std::array<S, kMaxRelativeDegree + 1> sum_terms{};
  };
  using Terms = TermsT<double>;

  /// The condition c(x, u) = F + G u.
  struct Condition {
    double F = 0.0;
    InputVec G = InputVec::Zero();
    double psi = 0.0;  ///< psi_{m-1}(x), the barrier of the last condition (a by-product)
  };

  /// How fast each term changes with the components the error touches, at x:
  /// Euclidean norms of the gradients restricted to those components, and the
  /// spectral norm of the Jacobian of G (what multiplies ||u|| in the bound).
  struct Sensitivity {
    std::array<double, kMaxRelativeDegree> psi_gradient{};
    std::array<double, kMaxRelativeDegree + 1> sum_term_gradient{};
    double g_jacobian = 0.0;
  };

  DerivativeChain(const Model& model, const Barrier& barrier, const ClassK& class_k,
                  int relative_degree)
      : model_(model), barrier_(barrier), class_k_(class_k), m_(relative_degree) {
    if (m_ < 1 || m_ > kMaxDegree) {
      throw std::logic_error("DerivativeChain: relative degree out of range");
    }
  }

  /// For models without parameters (default-constructible).
  DerivativeChain(const Barrier& barrier, const ClassK& class_k, int relative_degree)
      : DerivativeChain(Model{}, barrier, class_k, relative_degree) {}

  int relative_degree() const { return m_; }
  const Model& model() const { return model_; }
  const Barrier& barrier() const { return barrier_; }
  const ClassK& class_k() const { return class_k_; }

  /// The relative degree: the smallest m with Lg psi_{m-1} (= Lg Lf^{m-1} h)
  /// not identically 0, judged at the probe states (at t = 0: a moving
  /// obstacle's shift of the centre does not change where Lg vanishes): Lg psi_i is evaluated with
  /// a bound on its rounding error (Uncertain), and counts as nonzero at a
  /// probe where it exceeds that bound. So the test scales with the numbers
  /// that make up Lg psi_i (a penalty of 1e12 does not hide it), while a
  /// cancellation to round-off level still counts as 0, and a structural 0
  /// is exactly 0 with bound 0. degree 0 when Lg psi_i vanishes at every probe
  /// for every i < kMaxDegree; not_finite when a probe overflowed first.
  static RelativeDegree relative_degree(const Model& model, const Barrier& barrier,
                                        const ClassK& class_k,
                                        const std::vector<StateVec>& probes) {
    return find_from<0>(model, barrier, class_k, probes);
  }
  /// For models without parameters (default-constructible).
  static RelativeDegree relative_degree(const Barrier& barrier, const ClassK& class_k,
                                        const std::vector<StateVec>& probes) {
    return relative_degree(Model{}, barrier, class_k, probes);
  }
  /// The degree alone (0 when not found or not finite).
  static int find_relative_degree(const Model& model, const Barrier& barrier, const ClassK& class_k,
                                  const std::vector<StateVec>& probes) {
    return relative_degree(model, barrier, class_k, probes).degree;
  }
  static int find_relative_degree(const Barrier& barrier, const ClassK& class_k,
                                  const std::vector<StateVec>& probes) {
    return relative_degree(Model{}, barrier, class_k, probes).degree;
  }

  /// x0 and deterministic states around it (a Halton set in x0 +- 5 per
  /// component): generic points at which "identically zero" is judged.
  static std::vector<StateVec> default_probes(const StateVec& x0) {
    std::vector<StateVec> probes{x0};
    constexpr int kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29};
    for (int k = 1; k <= 16; ++k) {
      StateVec x = x0;
      for (int j = 0; j < kN; ++j) x(j) += 10.0 * (halton(k, kPrimes[j % 10]) - 0.5);
      probes.push_back(x);
    }
    return probes;
  }

  /// F and G at (x, t): what the filter needs each step (1 + kU evaluations
  /// of psi_{m-1}). t matters only for a barrier that depends on time.
  Condition condition(const StateVec& x, double t = 0.0) const {
    return dispatch([&](auto mc) { return condition_at<decltype(mc)::value>(x, t); });
  }

  /// Every term at (x, t).
  Terms terms(const StateVec& x, double t = 0.0) const {
    return dispatch([&](auto mc) { return terms_at<decltype(mc)::value, double>(x, t); });
  }

  /// psi_i(x, t), i < m.
  double psi(int i, const StateVec& x, double t = 0.0) const {
    return terms(x, t).psi[static_cast<size_t>(i)];
  }

  /// Gradient norms over the state components listed (indices into x) at
  /// time t; t itself has no error, so it is never differentiated here.
  Sensitivity sensitivity(const StateVec& x, const std::vector<int>& components,
                          double t = 0.0) const {
    return dispatch([&](auto mc) { return sensitivity_at<decltype(mc)::value>(x, components, t); });
  }

 private:
  // m_ is in 1..kMaxDegree (the constructor checks it); depths above
  // kMaxDegree are not compiled.
  template <class Fn>
  auto dispatch(Fn&& fn) const {
    if constexpr (kMaxDegree >= 4) {
      if (m_ == 4) return fn(std::integral_constant<int, 4>{});
    }
    if constexpr (kMaxDegree >= 3) {
      if (m_ == 3) return fn(std::integral_constant<int, 3>{});
    }
    if constexpr (kMaxDegree >= 2) {
      if (m_ == 2) return fn(std::integral_constant<int, 2>{});
    }
    return fn(std::integral_constant<int, 1>{});
  }

  static double halton(int index, int base) {
    double f = 1.0, r = 0.0;
    for (int i = index; i > 0; i /= base) {
      f /= base;
      r += f * (i % base);
    }
    return r;
  }

  template <int I>
  static RelativeDegree find_from(const Model& model, const Barrier& barrier, const ClassK& class_k,
                                  const std::vector<StateVec>& probes) {
    if constexpr (I >= kMaxDegree) {
      return {};
    } else {
      const detail::Psi<Model, Barrier, I> psi{&model, &barrier, &class_k};
      bool nonzero = false;
      for (const StateVec& probe : probes) {
        const StateT<Uncertain> x = probe.template cast<Uncertain>();
        const auto g = model.template input_matrix<Uncertain>(x);
        for (int k = 0; k < kU; ++k) {
          const StateT<Uncertain> dir = g.col(k);
          // r.v = psi_I, r.d = (Lg psi_I)_k; g moves x only (t' has no input)
          const auto r = detail::seeded(psi, x, dir, Uncertain(0.0), Uncertain(0.0));
          if (!r.v.finite() || !r.d.finite()) return {0, true};
          nonzero = nonzero || r.d.surely_nonzero();
        }
      }
      if (nonzero) return {I + 1, false};
      return find_from<I + 1>(model, barrier, class_k, probes);
    }
  }

  // psi_{m-1} along f and along every column of g in one pass: tangent 0 is
  // the drift, tangent 1 + k column k of g (multi_dual.hpp). Each is the same
  // double as a Dual seeded with that one direction (terms_at computes them
  // so), and the value and the lower levels are computed once, not 1 + kU
  // times.
  template <int M>
  Condition condition_at(const StateVec& x, double t) const {
    using Jet = math::MultiDual<1 + kU>;
    const detail::Psi<Model, Barrier, M - 1> top{&model_, &barrier_, &class_k_};
    const StateVec f = model_.template drift<double>(x);
    const auto g = model_.template input_matrix<double>(x);
    StateT<Jet> xj;
    for (int j = 0; j < kN; ++j) {
      xj(j) = Jet(x(j));
      xj(j).d[0] = f(j);
      for (int k = 0; k < kU; ++k) xj(j).d[static_cast<size_t>(1 + k)] = g(j, k);
    }
    Jet tj(t);  // t' = 1 along f, 0 along the columns of g
    tj.d[0] = 1.0;
    const Jet r = top(xj, tj);
    Condition c;
    c.F = r.d[0] + class_k_.apply(M, r.v);
    c.psi = r.v;  // psi_{m-1}, for the tunable baselines (tissf, trcbf)
    for (int k = 0; k < kU; ++k) c.G(k) = r.d[static_cast<size_t>(1 + k)];
    return c;
  }

  template <int I, int M, class S>
  void fill_levels(TermsT<S>& t, const StateT<S>& x, const S& time) const {
    if constexpr (I < M) {
      const detail::Psi<Model, Barrier, I> psi{&model_, &barrier_, &class_k_};
      t.psi[I] = psi(x, time);
      if constexpr (I >= 1) {
        // sum term i = M - I: Lf^{M-I}(alpha_I o psi_{I-1})
        using Lower = detail::Psi<Model, Barrier, I - 1>;
        const detail::AlphaOf<Lower> alpha_of{Lower{&model_, &barrier_, &class_k_}, &class_k_, I};
        t.sum_terms[M - I] =
            detail::LieF<Model, M - I, detail::AlphaOf<Lower>>{&model_, alpha_of}(x, time);
      }
      fill_levels<I + 1, M>(t, x, time);
    }
  }

  template <int M, class S>
  TermsT<S> terms_at(const StateT<S>& x, const S& time) const {
    TermsT<S> t;
    t.relative_degree = M;
    fill_levels<0, M>(t, x, time);
    const detail::Psi<Model, Barrier, M - 1> top{&model_, &barrier_, &class_k_};
    const auto along_f = detail::seeded(top, x, model_.template drift<S>(x), time, S(1.0));
    const auto g = model_.template input_matrix<S>(x);
    for (int k = 0; k < kU; ++k) {
      const StateT<S> dir = g.col(k);
      t.lg_lf_m1_h(k) = detail::seeded(top, x, dir, time, S(0.0)).d;
    }
    using H = detail::BarrierValue<Barrier>;
    t.lf_m_h = detail::LieF<Model, M, H>{&model_, H{&barrier_}}(x, time);
    t.o_h = along_f.d - t.lf_m_h;
    t.alpha_m_psi = class_k_.apply(M, along_f.v);
    t.F = along_f.d + t.alpha_m_psi;
    t.sum_terms[0] = t.lf_m_h;
    t.sum_terms[M] = t.alpha_m_psi;
    return t;
  }

  template <int M>
  Sensitivity sensitivity_at(const StateVec& x, const std::vector<int>& components,
                             double time) const {
    using D = Dual<double>;
    const int nc = static_cast<int>(components.size());
    std::array<std::array<double, kN>, kMaxRelativeDegree + 1> sum_grad{};
    std::array<std::array<double, kN>, kMaxRelativeDegree> psi_grad{};
    Eigen::Matrix<double, kU, kN> jg = Eigen::Matrix<double, kU, kN>::Zero();
    for (int c = 0; c < nc; ++c) {
      StateT<D> xd;
      for (int j = 0; j < kN; ++j) xd(j) = D(x(j), j == components[c] ? 1.0 : 0.0);
      const TermsT<D> t = terms_at<M, D>(xd, D(time, 0.0));
      for (int i = 0; i < M; ++i) psi_grad[i][c] = t.psi[i].d;
      for (int i = 0; i <= M; ++i) sum_grad[i][c] = t.sum_terms[i].d;
      for (int k = 0; k < kU; ++k) jg(k, c) = t.lg_lf_m1_h(k).d;
    }
    auto norm = [nc](const std::array<double, kN>& g) {
      double s = 0.0;
      for (int c = 0; c < nc; ++c) s += g[c] * g[c];
      return std::sqrt(s);
    };
    Sensitivity out;
    for (int i = 0; i < M; ++i) out.psi_gradient[i] = norm(psi_grad[i]);
    for (int i = 0; i <= M; ++i) out.sum_term_gradient[i] = norm(sum_grad[i]);
    // spectral norm: sqrt of the largest eigenvalue of J J^T (kU x kU)
    const Eigen::Matrix<double, kU, kU> jjt = jg * jg.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kU, kU>> es(jjt, Eigen::EigenvaluesOnly);
    out.g_jacobian = std::sqrt(std::max(0.0, es.eigenvalues().maxCoeff()));
    return out;
  }

  Model model_;
  Barrier barrier_;
  ClassK class_k_;
  int m_;
};

}  // namespace hocbf::barrier
