// The unicycle of eq. 17: known values, the input-affine structure, and the
// state Jacobian three ways (hand-derived, central differences, Eigen's
// forward-mode automatic differentiation through the templated model).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>

#include "hocbf/model/unicycle.hpp"
#include "hocbf/types.hpp"

namespace hocbf::model {
namespace {

using Jacobian = Eigen::Matrix<double, kStateDim, kStateDim>;

constexpr double kPi = 3.14159265358979323846;

// df/dx by hand: only x' = v cos th and y' = v sin th depend on the state.
Jacobian analytic_jacobian(const State& x) {
  Jacobian j = Jacobian::Zero();
  j(0, 2) = std::cos(x(3));
  j(0, 3) = -x(2) * std::sin(x(3));
  j(1, 2) = std::sin(x(3));
  j(1, 3) = x(2) * std::cos(x(3));
  return j;
}

Jacobian central_difference_jacobian(const State& x, const Input& u) {
  Jacobian j;
  const double h = 1e-6;
  for (int k = 0; k < kStateDim; ++k) {
    State xp = x, xm = x;
    xp(k) += h;
    xm(k) -= h;
    j.col(k) = (Unicycle::dynamics<double>(xp, u) - Unicycle::dynamics<double>(xm, u)) / (2 * h);
  }
  return j;
}

Jacobian autodiff_jacobian(const State& x, const Input& u) {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, kStateDim, 1>>;
  Unicycle::StateT<AD> xa;
  for (int k = 0; k < kStateDim; ++k) {
    xa(k) = AD(x(k), kStateDim, k);  // seed the k-th direction
  }
  const Unicycle::InputT<AD> ua = u.cast<AD>();
  const Unicycle::StateT<AD> f = Unicycle::dynamics<AD>(xa, ua);
  Jacobian j;
  for (int r = 0; r < kStateDim; ++r) j.row(r) = f(r).derivatives().transpose();
  return j;
}

const State kStates[] = {
    State(0.0, 0.0, 2.0, kPi / 4),
    State(1.5, -3.0, -0.7, 2.9),
    State(10.0, 12.0, 0.0, -1.2),
    State(-4.0, 7.0, 10.0, 0.0),
};

TEST(Unicycle, DriftKnownValues) {
  const State f = Unicycle::drift<double>(State(1.0, 2.0, 2.0, kPi / 2));
  EXPECT_NEAR(f(0), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(f(1), 2.0);
  EXPECT_EQ(f(2), 0.0);
  EXPECT_EQ(f(3), 0.0);
  const State g = Unicycle::drift<double>(State(0.0, 0.0, 3.0, kPi));
  EXPECT_DOUBLE_EQ(g(0), -3.0);
  EXPECT_NEAR(g(1), 0.0, 1e-15);
}

TEST(Unicycle, InputMatrixMapsAToSpeedAndOmegaToHeading) {
  // docs/math.md: the g matrix is authoritative (the paper's prose swaps them).
  Eigen::Matrix<double, kStateDim, kInputDim> expected;
  expected << 0, 0, 0, 0, 1, 0, 0, 1;
  for (const State& x : kStates) EXPECT_EQ(Unicycle::input_matrix<double>(x), expected);
}

TEST(Unicycle, DynamicsIsDriftPlusInputMatrixTimesInput) {
  const Input u(-2.0, 0.6);
  for (const State& x : kStates) {
    const State expected = Unicycle::drift<double>(x) + Unicycle::input_matrix<double>(x) * u;
    EXPECT_EQ(Unicycle::dynamics<double>(x, u), expected);
    EXPECT_DOUBLE_EQ(Unicycle::dynamics<double>(x, u)(2), -2.0);
    EXPECT_DOUBLE_EQ(Unicycle::dynamics<double>(x, u)(3), 0.6);
  }
}

TEST(Unicycle, InputDerivativeByFiniteDifferencesIsTheInputMatrix) {
  // The model is affine in u, so a finite difference in u recovers g exactly
  // up to rounding, for any step.
  for (const State& x : kStates) {
    const Input u(0.3, -0.4);
    for (int k = 0; k < kInputDim; ++k) {
      Input up = u;
      up(k) += 0.5;
      const State column =
          (Unicycle::dynamics<double>(x, up) - Unicycle::dynamics<double>(x, u)) / 0.5;
      EXPECT_LT((column - Unicycle::input_matrix<double>(x).col(k)).norm(), 1e-12);
    }
  }
}

TEST(Unicycle, StateJacobianByFiniteDifferencesMatchesTheHandDerivation) {
  const Input u(1.0, -0.5);
  for (const State& x : kStates) {
    EXPECT_LT((central_difference_jacobian(x, u) - analytic_jacobian(x)).norm(), 1e-8)
        << "at x = " << x.transpose();
  }
}

TEST(Unicycle, AutomaticDifferentiationThroughTheTemplateMatchesBoth) {
  const Input u(1.0, -0.5);
  for (const State& x : kStates) {
    const Jacobian ad = autodiff_jacobian(x, u);
    EXPECT_LT((ad - analytic_jacobian(x)).norm(), 1e-14) << "at x = " << x.transpose();
    EXPECT_LT((ad - central_difference_jacobian(x, u)).norm(), 1e-8);
  }
}

TEST(Unicycle, OtherScalarTypesAgreeWithDouble) {
  const Input u(0.2, 0.1);
  for (const State& x : kStates) {
    const auto xf = x.cast<long double>().eval();
    const auto fl = Unicycle::dynamics<long double>(xf, u.cast<long double>());
    EXPECT_LT((fl.cast<double>() - Unicycle::dynamics<double>(x, u)).norm(), 1e-14);
  }
}

}  // namespace
}  // namespace hocbf::model
