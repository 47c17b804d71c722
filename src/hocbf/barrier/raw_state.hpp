#pragma once
// A state held as a plain array, readable as x(i) like an Eigen vector, so a
// kind's templated value() also serves the runtime code that has only a
// pointer (the integrator's root functions, the outputs).
namespace hocbf::barrier {

struct RawState {
  const double* p;
  double operator()(int i) const { return p[i]; }
};

}  // namespace hocbf::barrier
