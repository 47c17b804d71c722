#pragma once
// The two small nonlinear programs behind the filter for NU >= 2, solved with
// NLopt LD_SLSQP (exact gradients, the input box as bounds, one inequality
// per barrier):
//   projection:  min 1/2 |u - u_perf|^2      s.t. margin_i(u) >= 0
//   epigraph:    max s over z = [u, s]       s.t. margin_i(u) >= s
// Each owns its nlopt_opt (RAII, hocbf/nlopt_handle.hpp), created once for a
// fixed number of barriers; a run only sets the data the callbacks read, so
// our side of a run allocates nothing. No exception crosses the C callbacks:
// a failure inside one is recorded, NLopt is told to stop, the run reports it.
// Internal to the filter's solver layer (ConditionSolverT uses them).
#include <nlopt.h>

#include <array>

#include "hocbf/filter/barrier_condition.hpp"
#include "hocbf/nlopt_handle.hpp"

namespace hocbf::filter {

/// NLopt gave up for a reason other than the problem (bad arguments, memory,
/// a forced stop from a failed callback, generic failure).
bool nlopt_failed(nlopt_result r);

template <int NU>
class ProjectionProgram {
 public:
  using Vec = InputT<NU>;
  using Condition = BarrierConditionT<NU>;

  /// The box, SLSQP x tolerance (relative and absolute), evaluation limit;
  /// NLopt counts margins >= -constraint_tolerance as satisfied.
  ProjectionProgram(int barrier_count, const Vec& lo, const Vec& hi, double xtol,
                    int max_evaluations, double constraint_tolerance);
  // NLopt holds `this` as the callbacks' data: neither copied nor moved.
  ProjectionProgram(const ProjectionProgram&) = delete;
  ProjectionProgram& operator=(const ProjectionProgram&) = delete;

  /// SLSQP from u (in the box, finite); u is overwritten with the end.
  nlopt_result run(const Condition* conditions, double eps, const Vec& u_perf,
                   std::array<double, NU>& u);
  int evaluations() const { return evaluations_; }  ///< objective evaluations of the last run
  bool callback_failed() const { return callback_failed_; }

 private:
  static double objective(unsigned n, const double* u, double* grad, void* data);
  static void constraints(unsigned m, double* result, unsigned n, const double* u, double* grad,
                          void* data);

  NloptHandle opt_;
  const Condition* conditions_ = nullptr;
  double eps_ = 0.0;
  Vec u_perf_ = Vec::Zero();
  int evaluations_ = 0;
  bool callback_failed_ = false;
};

template <int NU>
class EpigraphProgram {
 public:
  using Vec = InputT<NU>;
  using Condition = BarrierConditionT<NU>;

  EpigraphProgram(int barrier_count, const Vec& lo, const Vec& hi, double xtol, int max_evaluations,
                  double constraint_tolerance);
  EpigraphProgram(const EpigraphProgram&) = delete;
  EpigraphProgram& operator=(const EpigraphProgram&) = delete;

  /// Sets the conditions for the following runs and resets the counters
  /// (evaluations and failures add up over the runs after one begin).
  void begin(const Condition* conditions, double eps);
  /// SLSQP from z = [u, s]; z is overwritten with the end.
  nlopt_result run(std::array<double, NU + 1>& z);
  int evaluations() const { return evaluations_; }
  bool callback_failed() const { return callback_failed_; }

 private:
  static double objective(unsigned n, const double* z, double* grad, void* data);
  static void constraints(unsigned m, double* result, unsigned n, const double* z, double* grad,
                          void* data);

  NloptHandle opt_;
  const Condition* conditions_ = nullptr;
  double eps_ = 0.0;
  int evaluations_ = 0;
  bool callback_failed_ = false;
};

}  // namespace hocbf::filter
