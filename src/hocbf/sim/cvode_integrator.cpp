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
#include "hocbf/model/unicycle.hpp"
#include "hocbf/sim/obstacle_metrics.hpp"

// Method choice. The unicycle with a held input is not stiff: its Jacobian
//   J = [[0,0,cos th,-v sin th],[0,0,sin th,v cos th],[0,0,0,0],[0,0,0,0]]
// is nilpotent (J^2 = 0), so every eigenvalue is zero. Adams-Moulton is the
// right family for non-stiff problems (higher order for the same number of RHS
// evaluations than BDF), and the fixed-point corrector converges in about two
// iterations because the iteration matrix h*gamma*J is nilpotent too. That
// needs neither a Jacobian nor a dense matrix or linear solver, which keeps the
// per-step cost to a few RHS evaluations.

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

// Number of root functions per obstacle: h_i and dh_i/dt.
constexpr int kRootsPerObstacle = 2;

// Restarts allowed in one control period after CVODE stopped at a root that
// stays exactly zero just after it (see advance()); each needs progress in t.
constexpr int kMaxCloseRootRestarts = 100;

}  // namespace

struct CvodeIntegrator::Impl {
  struct Circle {
    double cx, cy, radius;
  };

  // Declaration order is the reverse of destruction order: CVODE memory goes
  // first, the context last.
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> ctx;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> y;  // state, in and out
  std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NonlinearSolverDeleter> nls;
  std::unique_ptr<void, CvodeDeleter> mem;

  config::SimulationConfig sim;
  std::vector<Circle> circles;
  std::vector<int> roots_found;     // CVodeGetRootInfo output, sized once
  std::vector<int> root_direction;  // -1 for h (entry), +1 for dh/dt (distance minimum)

  Input u = Input::Zero();  // the held input the RHS reads
  SegmentResult result;

  // Filled by the C callbacks instead of letting anything escape them.
  std::exception_ptr callback_error;
  std::array<char, 512> cvode_message{};  // last error reported by CVODE's handler
  // Set by the handler when CVODE refused to go on from a root because some
  // root function is exactly 0 at it and just after it (cvRcheck2's CLOSERT).
  bool close_roots = false;

  // --- C callbacks -------------------------------------------------------
  static int rhs(realtype /*t*/, N_Vector y, N_Vector ydot, void* user_data) noexcept {
    auto* self = static_cast<Impl*>(user_data);
    try {
      const Eigen::Map<const State> x(N_VGetArrayPointer(y));
      Eigen::Map<State> dx(N_VGetArrayPointer(ydot));
      dx = model::Unicycle::dynamics<double>(x, self->u);
      if (!dx.allFinite()) {
        throw RuntimeFailure("CVODE right-hand side: non-finite state derivative");
      }
      return 0;
    } catch (...) {
      self->callback_error = std::current_exception();
      return -1;  // unrecoverable: CVode returns CV_RHSFUNC_FAIL
    }
  }

  static int roots(realtype /*t*/, N_Vector y, realtype* g, void* user_data) noexcept {
    auto* self = static_cast<Impl*>(user_data);
    try {
      const Eigen::Map<const State> x(N_VGetArrayPointer(y));
      const double vx = x(2) * std::cos(x(3));
      const double vy = x(2) * std::sin(x(3));
      for (std::size_t i = 0; i < self->circles.size(); ++i) {
        const Circle& c = self->circles[i];
        const double dx = x(0) - c.cx;
        const double dy = x(1) - c.cy;
        // Without cancellation: exactly 0 only on the boundary (obstacle_metrics.hpp).
        g[kRootsPerObstacle * i] = circle_barrier(dx, dy, c.radius);
        g[kRootsPerObstacle * i + 1] = 2.0 * (dx * vx + dy * vy);
        // CVODE's sign tests silently misbehave on inf/NaN; say what happened.
        if (!std::isfinite(g[kRootsPerObstacle * i]) ||
            !std::isfinite(g[kRootsPerObstacle * i + 1])) {
          throw RuntimeFailure("CVODE root function: non-finite barrier value for obstacle " +
                               std::to_string(i));
        }
      }
      return 0;
    } catch (...) {
      self->callback_error = std::current_exception();
      return -1;  // CVode returns CV_RTFUNC_FAIL
    }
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
  // The distance has the sign of h, so min_distance < 0 exactly when min_h < 0.
  double record(const double* x) {
    double h_min = std::numeric_limits<double>::infinity();
    for (const Circle& c : circles) {
      const double dx = x[0] - c.cx;
      const double dy = x[1] - c.cy;
      h_min = std::min(h_min, circle_barrier(dx, dy, c.radius));
      result.min_distance = std::min(result.min_distance, boundary_distance(dx, dy, c.radius));
    }
    result.min_h = std::min(result.min_h, h_min);
    return h_min;
  }

  // True when the state x goes strictly inside obstacle C right after this
  // instant under the held input: h < 0, or h = 0 with the first nonzero time
  // derivative of h (up to the second) negative. A touch (h = 0, dh/dt = 0,
  // d2h/dt2 >= 0) is not an entry: the obstacle is the open set h < 0.
  bool enters(const double* x, const Circle& c) const {
    const double dx = x[0] - c.cx;
    const double dy = x[1] - c.cy;
    const double h = circle_barrier(dx, dy, c.radius);
    if (h != 0.0) return h < 0.0;
    const double cos_th = std::cos(x[3]), sin_th = std::sin(x[3]);
    const double vx = x[2] * cos_th, vy = x[2] * sin_th;  // p'
    const double dh_half = dx * vx + dy * vy;
    if (dh_half != 0.0) return dh_half < 0.0;
    const double ax = u(0) * cos_th - x[2] * u(1) * sin_th;  // p''
    const double ay = u(0) * sin_th + x[2] * u(1) * cos_th;
    return vx * vx + vy * vy + dx * ax + dy * ay < 0.0;  // d2h/dt2 / 2
  }
  bool enters_any(const double* x) const {
    for (const Circle& c : circles)
      if (enters(x, c)) return true;
    return false;
  }

  void mark_entry(double t) {
    if (result.entered) return;
    result.entered = true;
    result.entry_time = t;
  }
};

CvodeIntegrator::CvodeIntegrator(const config::SimulationConfig& sim,
                                 std::vector<config::Obstacle> obstacles)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.sim = sim;
  // CVODE would silently replace a non-positive mxstep by its default of 500.
  if (sim.max_internal_steps <= 0) {
    throw RuntimeFailure("CvodeIntegrator: simulation.max_internal_steps must be positive, got " +
                         std::to_string(sim.max_internal_steps));
  }
  m.circles.reserve(obstacles.size());
  for (const config::Obstacle& o : obstacles) {
    m.circles.push_back({o.center.x(), o.center.y(), o.radius});
  }
  const int n_roots = static_cast<int>(kRootsPerObstacle * m.circles.size());
  m.roots_found.assign(n_roots, 0);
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
  m.y.reset(N_VNew_Serial(kStateDim, ctx));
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

const SegmentResult& CvodeIntegrator::advance(double t0, double t1,
                                              const Eigen::Ref<const State>& x0,
                                              const Eigen::Ref<const Input>& u) {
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
  double* y = N_VGetArrayPointer(m.y.get());
  Eigen::Map<State> y_state(y);
  y_state = x0;

  // Starting inside, or on the boundary heading in, is an entry at t0: CVODE
  // does not report a root at the initial time.
  m.close_roots = false;
  m.record(y);
  if (m.enters_any(y)) m.mark_entry(t0);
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
      for (std::size_t i = 0; i < m.circles.size(); ++i) {
        if (m.roots_found[kRootsPerObstacle * i] < 0 && m.enters(y, m.circles[i])) m.mark_entry(t);
      }
    }
    // An entry shows up as a root of h. When a step jumps over a shallow chord,
    // h has the same sign at both step ends, but dh/dt changes sign at the
    // deepest point; while CVODE narrows that root it samples h < 0 and then
    // reports h's crossing first. The check below is only a last guard for
    // round-off-level grazing, where t is within CVODE's root tolerance.
    if (m.record(y) < 0.0) m.mark_entry(t);
    if (flag == CV_SUCCESS || flag == CV_TSTOP_RETURN) break;
  }
  m.result.x_end = Eigen::Map<const State>(y);
  m.result.internal_steps = steps;
  return m.result;
}

}  // namespace hocbf::sim
