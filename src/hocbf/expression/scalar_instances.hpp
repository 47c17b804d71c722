#pragma once
// The scalars the components evaluate programs with, compiled once here
// (extern templates; scalar_instances_*.cpp instantiate them) rather than in
// every file that evaluates a program: the expression systems' registry
// files would otherwise each compile the same evaluator for the same nested
// duals again, and that was most of their build time. The list is an
// optimisation only: a scalar not listed is compiled where it is used, as any
// template. Included at the end of evaluator.hpp.
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "hocbf/math/dual.hpp"
#include "hocbf/math/multi_dual.hpp"
#include "hocbf/math/uncertain.hpp"

namespace hocbf::expression::instances {

template <class T>
using D1 = math::Dual<T>;
template <class T>
using D2 = D1<D1<T>>;
template <class T>
using D3 = D1<D2<T>>;
template <class T>
using D4 = D1<D3<T>>;
template <class T>
using D5 = D1<D4<T>>;
/// Eigen's AutoDiffScalar over K derivatives, and nested (the MPC's Hessians).
template <int K>
using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, K, 1>>;
template <int K>
using Ad2 = Eigen::AutoDiffScalar<Eigen::Matrix<Ad<K>, K, 1>>;

}  // namespace hocbf::expression::instances

// X(S) for every listed scalar S, in four groups (one file each).
// The barrier chain and the error bounds: nested duals over double and over
// Uncertain, up to the chain's degree 4 (and 5 for its gradient).
#define HOCBF_EXPRESSION_SCALARS_DUAL(X)                          \
  X(double)                                                       \
  X(::hocbf::expression::instances::D1<double>)                   \
  X(::hocbf::expression::instances::D2<double>)                   \
  X(::hocbf::expression::instances::D3<double>)                   \
  X(::hocbf::expression::instances::D4<double>)                   \
  X(::hocbf::expression::instances::D5<double>)                   \
  X(::hocbf::math::Uncertain)                                     \
  X(::hocbf::expression::instances::D1<::hocbf::math::Uncertain>) \
  X(::hocbf::expression::instances::D2<::hocbf::math::Uncertain>) \
  X(::hocbf::expression::instances::D3<::hocbf::math::Uncertain>) \
  X(::hocbf::expression::instances::D4<::hocbf::math::Uncertain>)
// The chain's Lg terms: a MultiDual over 1 + inputs, nested in up to 3 duals.
#define HOCBF_EXPRESSION_SCALARS_MULTI_K(X, K)                       \
  X(::hocbf::math::MultiDual<K>)                                     \
  X(::hocbf::expression::instances::D1<::hocbf::math::MultiDual<K>>) \
  X(::hocbf::expression::instances::D2<::hocbf::math::MultiDual<K>>) \
  X(::hocbf::expression::instances::D3<::hocbf::math::MultiDual<K>>)
#define HOCBF_EXPRESSION_SCALARS_MULTI(X) \
  HOCBF_EXPRESSION_SCALARS_MULTI_K(X, 2)  \
  HOCBF_EXPRESSION_SCALARS_MULTI_K(X, 3)  \
  HOCBF_EXPRESSION_SCALARS_MULTI_K(X, 4)  \
  HOCBF_EXPRESSION_SCALARS_MULTI_K(X, 5)
// The MPC: first derivatives over the states (1..12) and over states and
// inputs (up to 16), second over the states.
#define HOCBF_EXPRESSION_SCALARS_AD(X)      \
  X(::hocbf::expression::instances::Ad<1>)  \
  X(::hocbf::expression::instances::Ad<2>)  \
  X(::hocbf::expression::instances::Ad<3>)  \
  X(::hocbf::expression::instances::Ad<4>)  \
  X(::hocbf::expression::instances::Ad<5>)  \
  X(::hocbf::expression::instances::Ad<6>)  \
  X(::hocbf::expression::instances::Ad<7>)  \
  X(::hocbf::expression::instances::Ad<8>)  \
  X(::hocbf::expression::instances::Ad<9>)  \
  X(::hocbf::expression::instances::Ad<10>) \
  X(::hocbf::expression::instances::Ad<11>) \
  X(::hocbf::expression::instances::Ad<12>) \
  X(::hocbf::expression::instances::Ad<13>) \
  X(::hocbf::expression::instances::Ad<14>) \
  X(::hocbf::expression::instances::Ad<15>) \
  X(::hocbf::expression::instances::Ad<16>)
#define HOCBF_EXPRESSION_SCALARS_AD2(X)      \
  X(::hocbf::expression::instances::Ad2<1>)  \
  X(::hocbf::expression::instances::Ad2<2>)  \
  X(::hocbf::expression::instances::Ad2<3>)  \
  X(::hocbf::expression::instances::Ad2<4>)  \
  X(::hocbf::expression::instances::Ad2<5>)  \
  X(::hocbf::expression::instances::Ad2<6>)  \
  X(::hocbf::expression::instances::Ad2<7>)  \
  X(::hocbf::expression::instances::Ad2<8>)  \
  X(::hocbf::expression::instances::Ad2<9>)  \
  X(::hocbf::expression::instances::Ad2<10>) \
  X(::hocbf::expression::instances::Ad2<11>) \
  X(::hocbf::expression::instances::Ad2<12>)

#define HOCBF_EXPRESSION_RUN_SIGNATURE(S)                                        \
  S hocbf::expression::detail::run<S, hocbf::expression::detail::NoCheck>(       \
      const hocbf::expression::Program&, const hocbf::expression::Variables<S>&, \
      hocbf::expression::detail::NoCheck&&);
#define HOCBF_EXPRESSION_EXTERN_RUN(S) extern template HOCBF_EXPRESSION_RUN_SIGNATURE(S)
#define HOCBF_EXPRESSION_INSTANTIATE_RUN(S) template HOCBF_EXPRESSION_RUN_SIGNATURE(S)

#ifndef HOCBF_EXPRESSION_INSTANTIATING
HOCBF_EXPRESSION_SCALARS_DUAL(HOCBF_EXPRESSION_EXTERN_RUN)
HOCBF_EXPRESSION_SCALARS_MULTI(HOCBF_EXPRESSION_EXTERN_RUN)
HOCBF_EXPRESSION_SCALARS_AD(HOCBF_EXPRESSION_EXTERN_RUN)
HOCBF_EXPRESSION_SCALARS_AD2(HOCBF_EXPRESSION_EXTERN_RUN)
#endif
