#include "hocbf/sim/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "hocbf/errors.hpp"
#include "hocbf/math/dual.hpp"

// Method choice. The systems shipped are not stiff with a held input. The
// unicycle's Jacobian
//   J = [[0,0,cos th,-v sin th],[0,0,sin th,v cos th],[0,0,0,0],[0,0,0,0]]
// is nilpotent (J^2 = 0), so every eigenvalue is zero; so are the double
// integrator's and the Dubins car's, and the adaptive cruise control's one
// nonzero eigenvalue, -Fr'(v)/m = -(f1 + 2 f2 v)/m ~ -0.01/s, is slow. Adams-
// Moulton is the right family for non-stiff problems (higher order for the
// same number of RHS evaluations than BDF), and the fixed-point corrector
// converges in a few iterations because h*gamma*J is nilpotent or small. That
// needs neither a Jacobian nor a dense matrix or linear solver, which keeps the
// per-step cost to a few RHS evaluations. A stiff system added later would
// want CV_BDF with a Newton corrector here.

namespace hocbf::sim {
namespace {

struct ContextDeleter {
  void operator()(std::remove_pointer_t<SUNContext>* ctx) const {
    SUNContext c = ctx;
    SUNContext_Free(&c);
  }
};
struct VectorDeleter {
  void operator()(std::remove_pointer_t<N_Vector>* v) const { N_VDestroy(v); }
};
struct NonlinearSolverDeleter {
  void operator()(std::remove_pointer_t<SUNNonlinearSolver>* s) const { SUNNonlinSolFree(s); }
};
struct CvodeDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};

// CVodeGetReturnFlagName returns a malloc'ed string; copy it and free it.
std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  if (name == nullptr) return "flag " + std::to_string(flag);
  std::string out(name);
  std::free(name);
  return out;
}

// Number of root functions per barrier: h_i and dh_i/dt.
constexpr int kRootsPerObstacle = 2;

// Restarts allowed in one control period after CVODE stopped at a root that
// stays exactly zero just after it (see advance()); each needs progress in t.
constexpr int kMaxCloseRootRestarts = 100;

}  // namespace

struct CvodeIntegrator::Impl {
  // Declaration order is the reverse of destruction order: CVODE memory goes
  // first, the context last.
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> ctx;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> y;  // state, in and out
  std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NonlinearSolverDeleter> nls;
  std::unique_ptr<void, CvodeDeleter> mem;

  SimulationSettings sim;
  const model::System* system = nullptr;
  int n = 0;  // state dimension
  std::vector<barrier::AnyBarrier> barriers;
  std::vector<int> roots_found;     // CVodeGetRootInfo output, sized once
  std::vector<int> root_direction;  // -1 for h (entry), +1 for dh/dt (distance minimum)

  InputVector u;  // the held input the RHS reads
  SegmentResult result;

  // Filled by the C callbacks instead of letting anything escape them.
  std::exception_ptr callback_error;
  std::array<char, 512> cvode_message{};  // last error reported by CVODE's handler
  // Set by the handler when CVODE refused to go on from a root because some
  // root function is exactly 0 at it and just after it (cvRcheck2's CLOSERT).
  bool close_roots = false;

  // Roots found where the state cannot resolve them (see advance()): while
  // the state is bit for bit `muted_at`, the root functions marked here read
  // a constant 1 instead of their value. Cleared at every advance().
  std::vector<char> muted;
  bool any_muted = false;
  StateVector muted_at;
  StateVector started_at;  // the state CVODE last (re)started from

  // "non-finite state derivative at t = T s, state (x = .., y = ..)", with the
  // term of f or g that is not finite where the system can name it.
  std::string non_finite_derivative(double t, const double* x) const {
    std::string what =
        "CVODE right-hand side: non-finite state derivative at t = " + format_time(t) + ", state (";
    const auto& states = system->states();
    for (int i = 0; i < n; ++i) {
      char value[32];
      std::snprintf(value, sizeof value, "%.9g", x[i]);
      what += (i ? ", " : "") + states[static_cast<std::size_t>(i)].name + " = " + value;
    }
    what += ")";
    const std::string term = system->explain_non_finite(x, u.data());
    if (!term.empty()) what += ": " + term;
    return what;
  }

  // --- C callbacks -------------------------------------------------------
  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* user_data) noexcept {
    auto* self = static_cast<Impl*>(user_data);
    try {
      const double* x = N_VGetArrayPointer(y);
      double* dx = N_VGetArrayPointer(ydot);
      self->system->dynamics(x, self->u.data(), dx);
      if (!Eigen::Map<const Eigen::VectorXd>(dx, self->n).allFinite()) {
        throw RuntimeFailure(self->non_finite_derivative(t, x));
      }
      return 0;
    } catch (...) {
      self->callback_error = std::current_exception();
      return -1;  // unrecoverable: CVode returns CV_RHSFUNC_FAIL
    }
  }

  static int roots(realtype t, N_Vector y, realtype* g, void* user_data) noexcept {
    auto* self = static_cast<Impl*>(user_data);
    try {
      const double* x = N_VGetArrayPointer(y);
      const bool at_muted = self->any_muted && self->is_muted_state(x);
      for (std::size_t i = 0; i < self->barriers.size(); ++i) {
        const auto [h, dh] = self->value_and_rate(i, x, t);
        g[kRootsPerObstacle * i] = h;
        g[kRootsPerObstacle * i + 1] = dh;
        if (at_muted) {
          for (std::size_t k = kRootsPerObstacle * i; k < kRootsPerObstacle * (i + 1); ++k) {
            if (self->muted[k]) g[k] = 1.0;
          }
        }
        // CVODE's sign tests silently misbehave on inf/NaN; say what happened.
        if (!std::isfinite(h) || !std::isfinite(dh)) {
          throw RuntimeFailure("CVODE root function: non-finite barrier value for barrier " +
                               std::to_string(i));
        }
      }
      return 0;
    } catch (...) {
      self->callback_error = std::current_exception();
      return -1;  // CVode returns CV_RTFUNC_FAIL
    }
  }

  bool is_muted_state(const double* x) const {
    for (int k = 0; k < n; ++k)
      if (x[k] != muted_at(k)) return false;
    return true;
  }

  // h_i(x, t) and dh_i/dt = grad h_i . (f(x) + g(x) u) + dh_i/dt_partial under
  // the held input. h is the kind's accurate value (a circle's without
  // cancellation: exactly 0 only on the boundary, which CVODE's root finding
  // needs when a path grazes it); its rate is one evaluation of h on dual
  // numbers seeded with the field and t' = 1 (a static barrier does not read t).
  std::pair<double, double> value_and_rate(std::size_t i, const double* x, double t) const {
    std::array<double, kMaxStateDim> x_dot{};
    system->dynamics(x, u.data(), x_dot.data());
    using D = math::Dual<double>;
    Eigen::Matrix<D, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStateDim, 1> xd(n);
    for (int k = 0; k < n; ++k) xd(k) = D(x[k], x_dot[static_cast<std::size_t>(k)]);
    const D h = barriers[i].value<D>(xd, D(t, 1.0));
    return {barriers[i].value_at(x, t), h.d};
  }

  // True when the state x goes strictly inside barrier i's unsafe set right
  // after this instant under the held input: h < 0, or h = 0 with the first
  // nonzero time derivative of h (up to the second) negative. A touch (h = 0,
  // dh/dt = 0, d2h/dt2 >= 0) is not an entry: the unsafe set is open, h < 0.
  bool enters(std::size_t i, const double* x, double t) const {
    const auto [h, dh] = value_and_rate(i, x, t);
    if (h != 0.0) return h < 0.0;
    if (dh != 0.0) return dh < 0.0;
    // d2h/dt2 = F' H F + grad h . (J_F F), F the held field: nested duals for
    // the first term, the system's exact directional derivative for the second.
    // With time, (F, 1) is the direction of the first term (which then adds
    // 2 h_xt F + h_tt), and t stays put in the second (J_F has no t row).
    std::array<double, kMaxStateDim> field{}, field_rate{};
    system->dynamics(x, u.data(), field.data());
    system->dynamics_jvp(x, u.data(), field.data(), field_rate.data());
    using D = math::Dual<double>;
    using DD = math::Dual<D>;
    Eigen::Matrix<DD, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStateDim, 1> xdd(n);
    Eigen::Matrix<D, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStateDim, 1> xd(n);
    for (int k = 0; k < n; ++k) {
      const double fk = field[static_cast<std::size_t>(k)];
      xdd(k) = DD(D(x[k], fk), D(fk, 0.0));
      xd(k) = D(x[k], field_rate[static_cast<std::size_t>(k)]);
    }
    const double curvature = barriers[i].value<DD>(xdd, DD(D(t, 1.0), D(1.0, 0.0))).d.d;
    const double along_rate = barriers[i].value<D>(xd, D(t, 0.0)).d;
    return curvature + along_rate < 0.0;
  }
  bool enters_any(const double* x, double t) const {
    for (std::size_t i = 0; i < barriers.size(); ++i)
      if (enters(i, x, t)) return true;
    return false;
  }

  static void error_handler(int error_code, const char* module, const char* function, char* msg,
                            void* user_data) noexcept {
    if (error_code == CV_WARNING) return;  // warnings are not failures; keep stderr quiet
    auto* self = static_cast<Impl*>(user_data);
    if (error_code == CV_ILL_INPUT && function != nullptr &&
        std::strcmp(function, "cvRcheck2") == 0) {
      self->close_roots = true;
    }
    std::snprintf(self->cvode_message.data(), self->cvode_message.size(), "%s in %s: %s",
                  module ? module : "CVODE", function ? function : "?", msg ? msg : "");
  }

  // --- error handling ----------------------------------------------------
  static std::string format_time(double t) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", t);
    return buf;
  }

  // Throws for a failed CVODE call: the exception a callback stored, if any,
  // else a RuntimeFailure naming the function, the flag and CVODE's message.
  [[noreturn]] void fail(const char* function, int flag, double t) {
    if (callback_error) {
      std::exception_ptr e = callback_error;
      callback_error = nullptr;
      std::rethrow_exception(e);
    }
    std::string what = std::string("CVODE ") + function + " failed with " + flag_name(flag);
    if (std::isfinite(t)) what += " at t = " + format_time(t);
    if (cvode_message[0] != '\0') what += std::string(": ") + cvode_message.data();
    if (flag == CV_TOO_MUCH_WORK) {
      what += " (simulation.max_internal_steps = " + std::to_string(sim.max_internal_steps) +
              " per control period)";
    }
    throw RuntimeFailure(what);
  }

  void check(int flag, const char* function, double t = std::nan("")) {
    if (flag < 0) fail(function, flag, t);
  }

  // --- segment bookkeeping -----------------------------------------------
  // Folds the state at time t into min_distance / min_h; returns min_i h_i.
  double record(const double* x, double t) {
    double h_min = std::numeric_limits<double>::infinity();
    for (const barrier::AnyBarrier& b : barriers) {
      h_min = std::min(h_min, b.value_at(x, t));
      result.min_distance = std::min(result.min_distance, b.distance(x, t));
    }
    result.min_h = std::min(result.min_h, h_min);
    return h_min;
  }

  void mark_entry(double t) {
    if (result.entered) return;
    result.entered = true;
    result.entry_time = t;
  }
};

CvodeIntegrator::CvodeIntegrator(const SimulationSettings& sim, const model::System& system,
                                 std::vector<barrier::AnyBarrier> barriers)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.sim = sim;
  m.system = &system;
  m.n = system.state_dim();
  m.u = InputVector::Zero(system.input_dim());
  // CVODE would silently replace a non-positive mxstep by its default of 500.
  if (sim.max_internal_steps <= 0) {
    throw RuntimeFailure("CvodeIntegrator: simulation.max_internal_steps must be positive, got " +
                         std::to_string(sim.max_internal_steps));
  }
  m.barriers = std::move(barriers);
  const int n_roots = static_cast<int>(kRootsPerObstacle * m.barriers.size());
  m.roots_found.assign(n_roots, 0);
  m.muted.assign(n_roots, 0);
  m.muted_at = StateVector::Zero(m.n);
  m.started_at = StateVector::Zero(m.n);
  m.root_direction.resize(n_roots);
  for (int i = 0; i < n_roots; i += kRootsPerObstacle) {
    m.root_direction[i] = -1;     // h decreasing through 0: entering the obstacle
    m.root_direction[i + 1] = 1;  // dh/dt increasing through 0: a distance minimum
  }

  SUNContext ctx = nullptr;
  if (SUNContext_Create(nullptr, &ctx) != 0 || ctx == nullptr) {
    throw RuntimeFailure("SUNDIALS SUNContext_Create failed");
  }
  m.ctx.reset(ctx);
  m.y.reset(N_VNew_Serial(m.n, ctx));
  if (!m.y) throw RuntimeFailure("SUNDIALS N_VNew_Serial failed");
  N_VConst(0.0, m.y.get());

  m.mem.reset(CVodeCreate(CV_ADAMS, ctx));
  if (!m.mem) throw RuntimeFailure("CVODE CVodeCreate failed");
  void* mem = m.mem.get();
  // The handler first, so that the set-up calls below report into it too.
  m.check(CVodeSetErrHandlerFn(mem, &Impl::error_handler, &m), "CVodeSetErrHandlerFn");
  m.check(CVodeInit(mem, &Impl::rhs, 0.0, m.y.get()), "CVodeInit");
  m.check(CVodeSetUserData(mem, &m), "CVodeSetUserData");
  m.check(CVodeSStolerances(mem, sim.rel_tol, sim.abs_tol), "CVodeSStolerances");
  m.check(CVodeSetMaxNumSteps(mem, sim.max_internal_steps), "CVodeSetMaxNumSteps");

  m.nls.reset(SUNNonlinSol_FixedPoint(m.y.get(), 0, ctx));
  if (!m.nls) throw RuntimeFailure("SUNDIALS SUNNonlinSol_FixedPoint failed");
  m.check(CVodeSetNonlinearSolver(mem, m.nls.get()), "CVodeSetNonlinearSolver");

  if (n_roots > 0) {
    m.check(CVodeRootInit(mem, n_roots, &Impl::roots), "CVodeRootInit");
    m.check(CVodeSetRootDirection(mem, m.root_direction.data()), "CVodeSetRootDirection");
    // dh/dt is identically zero at rest (v = 0); that is expected, not a warning.
    m.check(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");
  }
}

CvodeIntegrator::~CvodeIntegrator() = default;

const SegmentResult& CvodeIntegrator::advance(double t0, double t1, const StateVector& x0,
                                              const InputVector& u) {
  Impl& m = *impl_;
  if (!std::isfinite(t0) || !std::isfinite(t1) || t1 < t0) {
    throw RuntimeFailure("CvodeIntegrator::advance: need finite t0 <= t1, got [" +
                         Impl::format_time(t0) + ", " + Impl::format_time(t1) + "]");
  }
  if (!x0.allFinite() || !u.allFinite()) {
    throw RuntimeFailure("CvodeIntegrator::advance: non-finite initial state or input at t = " +
                         Impl::format_time(t0));
  }

  m.result = SegmentResult{};
  m.cvode_message[0] = '\0';
  m.callback_error = nullptr;
  m.u = u;
  if (x0.size() != m.n || u.size() != m.system->input_dim()) {
    throw RuntimeFailure("CvodeIntegrator::advance: state or input of the wrong size");
  }
  double* y = N_VGetArrayPointer(m.y.get());
  Eigen::Map<Eigen::VectorXd>(y, m.n) = x0;

  // Starting inside, or on the boundary heading in, is an entry at t0: CVODE
  // does not report a root at the initial time.
  m.record(y, t0);
  m.close_roots = false;
  m.any_muted = false;
  std::fill(m.muted.begin(), m.muted.end(), 0);
  m.started_at = x0;
  if (m.enters_any(y, t0)) m.mark_entry(t0);
  if (t1 == t0) {
    m.result.x_end = x0;
    return m.result;
  }

  void* mem = m.mem.get();
  m.check(CVodeReInit(mem, t0, m.y.get()), "CVodeReInit", t0);
  m.check(CVodeSetStopTime(mem, t1), "CVodeSetStopTime", t0);

  // max_internal_steps is a budget for the whole period; CVODE counts per
  // CVode call, and every root return starts a new call.
  const long budget = m.sim.max_internal_steps;
  long steps = 0;         // this period's CVODE steps so far
  long steps_before = 0;  // those taken before the last restart
  int restarts = 0;
  double t = t0;
  double restarted_at = t0;
  while (t < t1) {
    const long remaining = budget - steps;
    if (remaining <= 0) {
      m.fail("CVode", CV_TOO_MUCH_WORK, t);
    }
    m.check(CVodeSetMaxNumSteps(mem, remaining), "CVodeSetMaxNumSteps", t);
    realtype t_out = t;
    const int flag = CVode(mem, t1, m.y.get(), &t_out, CV_NORMAL);
    if (flag == CV_ILL_INPUT && m.close_roots && !m.callback_error && t > restarted_at &&
        restarts < kMaxCloseRootRestarts) {
      // CVODE stops when, after a root at t, some root function is exactly 0
      // at t and still exactly 0 just after it (a touch that the state does
      // not leave within round-off, e.g. far from the origin where a step of
      // 1e-13 s does not change the position's doubles). That is a result,
      // not a failure: restart at t. The restart's initial-point check
      // deactivates root functions that are 0 there until they move away.
      m.close_roots = false;
      m.cvode_message[0] = '\0';
      m.check(CVodeGetDky(mem, t, 0, m.y.get()), "CVodeGetDky", t);  // the state at the root
      steps_before = steps;
      m.check(CVodeReInit(mem, t, m.y.get()), "CVodeReInit", t);
      m.check(CVodeSetStopTime(mem, t1), "CVodeSetStopTime", t);
      m.started_at = Eigen::Map<const Eigen::VectorXd>(y, m.n);
      restarted_at = t;
      ++restarts;
      continue;
    }
    if (flag < 0) m.fail("CVode", flag, t_out);
    // CVODE 6.4 can return CV_SUCCESS at tout without having stepped there: when
    // its step size underflows to 0 (huge states), the final CVodeGetDky fails,
    // reports through the error handler, and the flag is lost. Any error message
    // during the call is therefore a failure.
    if (m.cvode_message[0] != '\0') {
      throw RuntimeFailure("CVODE CVode returned " + flag_name(flag) +
                           " at t = " + Impl::format_time(t_out) +
                           " but reported an error: " + m.cvode_message.data());
    }
    long steps_now = 0;
    m.check(CVodeGetNumSteps(mem, &steps_now), "CVodeGetNumSteps", t_out);
    steps = steps_before + steps_now;
    t = t_out;

    if (flag == CV_ROOT_RETURN) {
      m.check(CVodeGetRootInfo(mem, m.roots_found.data()), "CVodeGetRootInfo", t);
      // A root of h reported as decreasing is an entry unless h only reached
      // 0 exactly and turns back (a touch): judge by h and its derivatives.
      for (std::size_t i = 0; i < m.barriers.size(); ++i) {
        if (m.roots_found[kRootsPerObstacle * i] < 0 && m.enters(i, y, t)) m.mark_entry(t);
      }
      // A root at which the state is still, bit for bit, the state CVODE
      // started from: the root lies within a time the state's doubles cannot
      // resolve (e.g. a start on the boundary with a tangent heading, where
      // dh/dt changes sign 1e-16 s later; issue 22, A8). Each restart would
      // find it again at the same state, a step of 1e-16 s further, until
      // the restarts ran out. It says nothing the start state did not (that
      // was recorded and judged), so its root functions read a constant
      // while the state stays there, and CVODE can step on.
      if (Eigen::Map<const Eigen::VectorXd>(y, m.n) == m.started_at) {
        m.muted_at = m.started_at;
        m.any_muted = true;
        for (std::size_t k = 0; k < m.roots_found.size(); ++k) {
          if (m.roots_found[k] != 0) m.muted[k] = 1;
        }
      }
    }
    // An entry shows up as a root of h. When a step jumps over a shallow chord,
    // h has the same sign at both step ends, but dh/dt changes sign at the
    // deepest point; while CVODE narrows that root it samples h < 0 and then
    // reports h's crossing first. The check below is only a last guard for
    // round-off-level grazing, where t is within CVODE's root tolerance.
    if (m.record(y, t) < 0.0) m.mark_entry(t);
    if (flag == CV_SUCCESS || flag == CV_TSTOP_RETURN) break;
  }
  m.result.x_end = Eigen::Map<const Eigen::VectorXd>(y, m.n);
  m.result.internal_steps = steps;
  return m.result;
}

}  // namespace hocbf::sim
