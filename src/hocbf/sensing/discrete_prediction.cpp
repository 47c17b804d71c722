#include "hocbf/sensing/discrete_prediction.hpp"

namespace hocbf::sensing {
namespace {

struct Stages {
  StateVector x2, x3, x4;  // the points the stages 2 to 4 are evaluated at
  StateVector k1, k2, k3, k4;
};

StateVector step(const model::System& sys, const StateVector& x, const InputVector& u, double dt,
                 Stages& s) {
  s.k1 = sys.dynamics(x, u);
  s.x2 = x + s.k1 * (0.5 * dt);
  s.k2 = sys.dynamics(s.x2, u);
  s.x3 = x + s.k2 * (0.5 * dt);
  s.k3 = sys.dynamics(s.x3, u);
  s.x4 = x + s.k3 * dt;
  s.k4 = sys.dynamics(s.x4, u);
  return x + (s.k1 + s.k2 * 2.0 + s.k3 * 2.0 + s.k4) * (dt / 6.0);
}

}  // namespace

StateVector rk4_predict(const model::System& system, const StateVector& x, const InputVector& u,
                        double dt) {
  Stages s;
  return step(system, x, u, dt, s);
}

StateVector rk4_predict(const model::System& system, const StateVector& x, const InputVector& u,
                        double dt, StateMatrix& f) {
  Stages s;
  const StateVector next = step(system, x, u, dt, s);
  const int n = static_cast<int>(x.size());
  f.resize(n, n);
  StateVector v(n), d1(n), d2(n), d3(n), d4(n), dx(n);
  // Column c: the tangent of the step along e_c, each stage k_i = F(x_i)
  // differentiated along the tangent of its point x_i.
  for (int c = 0; c < n; ++c) {
    v.setZero();
    v(c) = 1.0;
    system.dynamics_jvp(x.data(), u.data(), v.data(), d1.data());
    dx = v + d1 * (0.5 * dt);
    system.dynamics_jvp(s.x2.data(), u.data(), dx.data(), d2.data());
    dx = v + d2 * (0.5 * dt);
    system.dynamics_jvp(s.x3.data(), u.data(), dx.data(), d3.data());
    dx = v + d3 * dt;
    system.dynamics_jvp(s.x4.data(), u.data(), dx.data(), d4.data());
    f.col(c) = v + (d1 + d2 * 2.0 + d3 * 2.0 + d4) * (dt / 6.0);
  }
  return next;
}

}  // namespace hocbf::sensing
