// The same optimum (issue 11): warm-start MPC problems recorded from
// LD_SLSQP runs of the paper's and the benchmark scenarios (the MPC replacing
// the benchmarks' go-to-goal and CLF-QP controllers where they have one), each solved
// from its recorded initial guess by box_ddp (the default), by today's
// LD_SLSQP settings, and by a tightly converged reference (LD_SLSQP, relative
// tolerance 1e-12, no evaluation cap). box_ddp must come within 1e-6
// (relative) of the reference cost at least as often as SLSQP does, keep
// every input in the box, and converge.
//
// Recording: a run (sim::ClosedLoop) keeps every estimate its MPC saw.
// Feeding them in order to a fresh LD_SLSQP controller with the run's
// settings replays the run's MPC problems, each with the warm start the run
// used (MpcControllerT::last_initial_guess) and the previous input (the
// controller's own previous output).
#include <gtest/gtest.h>
#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "hocbf/control/box_ddp.hpp"
#include "hocbf/control/mpc_controller.hpp"
#include "hocbf/model/adaptive_cruise.hpp"
#include "hocbf/model/double_integrator.hpp"
#include "hocbf/model/dubins_car.hpp"
#include "hocbf/model/unicycle.hpp"
#include "hocbf/nlopt_handle.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sim/scenario_loading.hpp"
#include "hocbf/systems/system_components.hpp"

namespace {

using hocbf::config::Scenario;

struct Recorded {
  std::vector<double> x_hat;  // the estimate the solve started from
  std::vector<double> u_prev;
  std::vector<double> guess;
};

struct Tally {
  int problems = 0;
  int ddp_within = 0, slsqp_within = 0;
  int ddp_converged = 0, ddp_out_of_box = 0;
  double ddp_worst = 0.0, slsqp_worst = 0.0;  // largest (J - J_ref) / |J_ref|
  int ddp_iterations = 0, ddp_max_iterations = 0;
};

constexpr double kSameOptimum = 1e-6;
constexpr int kRuns = 8;
constexpr int kProblemsPerRun = 63;  // 504 problems

template <class Sys>
struct Nlopt {
  hocbf::control::MpcProblemT<Sys>* problem;
  static double objective(unsigned, const double* u, double* g, void* data) noexcept {
    return static_cast<Nlopt*>(data)->problem->evaluate(u, g);
  }
};

// SLSQP from u (overwritten); returns the cost at the result.
template <class Sys>
double slsqp(hocbf::control::MpcProblemT<Sys>& problem, std::vector<double>& u,
             const typename Sys::template InputT<double>& lo,
             const typename Sys::template InputT<double>& hi, double ftol, int maxeval) {
  constexpr int kU = Sys::kInputDim;
  const unsigned n = static_cast<unsigned>(u.size());
  hocbf::NloptHandle opt = hocbf::make_nlopt(NLOPT_LD_SLSQP, n, "test");
  std::vector<double> l(n), h(n);
  for (unsigned i = 0; i < n; ++i) {
    l[i] = lo(static_cast<int>(i % kU));
    h[i] = hi(static_cast<int>(i % kU));
  }
  Nlopt<Sys> data{&problem};
  nlopt_set_lower_bounds(opt.get(), l.data());
  nlopt_set_upper_bounds(opt.get(), h.data());
  nlopt_set_min_objective(opt.get(), &Nlopt<Sys>::objective, &data);
  nlopt_set_ftol_rel(opt.get(), ftol);
  nlopt_set_maxeval(opt.get(), maxeval);  // 0: no cap
  double cost = 0.0;
  nlopt_optimize(opt.get(), u.data(), &cost);  // a roundoff-limited end still returns its best
  return problem.evaluate(u.data(), nullptr);
}

template <class Sys>
void replay(const Scenario& scenario, const std::string& name, Tally& tally) {
  constexpr int kN = Sys::kStateDim;
  constexpr int kU = Sys::kInputDim;
  using State = typename Sys::template StateT<double>;
  using Input = typename Sys::template InputT<double>;
  const Sys& sys = hocbf::systems::typed_system<Sys>(scenario);
  const hocbf::control::ControllerSettings& c = scenario.controller;
  ASSERT_EQ(c.algorithm, "LD_SLSQP");
  std::vector<hocbf::sim::StepRecord> rows;
  {
    hocbf::sim::ClosedLoop loop(scenario);
    rows = loop.run().trajectory;
  }
  const Input lo = scenario.input_bounds.lo, hi = scenario.input_bounds.hi;

  // Record every warm-started problem of the run.
  hocbf::control::MpcControllerT<Sys> mpc(sys, c, scenario.input_bounds, c.approach_distance);
  std::vector<Recorded> recorded;
  Input u_prev = Input::Zero();
  for (const auto& row : rows) {
    const State x_hat = row.x_hat;
    const hocbf::control::ControllerOutput out = mpc.compute(row.t, x_hat);
    EXPECT_EQ(Input(out.u), Input(row.u_perf)) << name << ": the replay is the run";
    if (mpc.last_summary().warm_started) {
      recorded.push_back({std::vector<double>(x_hat.data(), x_hat.data() + kN),
                          std::vector<double>(u_prev.data(), u_prev.data() + kU),
                          mpc.last_initial_guess()});
    }
    u_prev = out.u;
  }
  ASSERT_GE(recorded.size(), static_cast<std::size_t>(kProblemsPerRun)) << name;

  hocbf::control::MpcProblemT<Sys> problem(
      sys, c.horizon, c.step, hocbf::control::detail::cost_parameters(c, c.approach_distance));
  hocbf::control::BoxDdpT<Sys> ddp(c.horizon);
  hocbf::control::BoxDdpSettings settings;  // box_ddp with the run's caps
  settings.max_iterations = c.max_iterations;
  settings.max_time = c.max_time;
  settings.tolerance = c.tolerance;
  for (int p = 0; p < kProblemsPerRun; ++p) {
    const Recorded& r = recorded[static_cast<std::size_t>(p) * recorded.size() / kProblemsPerRun];
    problem.set_initial_state(Eigen::Map<const State>(r.x_hat.data()));
    problem.set_previous_input(Eigen::Map<const Input>(r.u_prev.data()));

    std::vector<double> u_ref = r.guess;
    const double j_ref = slsqp<Sys>(problem, u_ref, lo, hi, 1e-12, 0);
    std::vector<double> u_slsqp = r.guess;
    const double j_slsqp = slsqp<Sys>(problem, u_slsqp, lo, hi, c.tolerance, c.max_iterations);
    std::vector<double> u_ddp = r.guess;
    problem.set_initial_state(Eigen::Map<const State>(r.x_hat.data()));
    const hocbf::control::BoxDdpResult result = ddp.solve(problem, lo, hi, u_ddp.data(), settings);
    const double j_ddp = problem.evaluate(u_ddp.data(), nullptr);
    EXPECT_NEAR(j_ddp, result.cost, 1e-12 * std::abs(j_ddp)) << "reported cost";

    const double gap_ddp = (j_ddp - j_ref) / std::abs(j_ref);
    const double gap_slsqp = (j_slsqp - j_ref) / std::abs(j_ref);
    ++tally.problems;
    tally.ddp_within += gap_ddp <= kSameOptimum;
    tally.slsqp_within += gap_slsqp <= kSameOptimum;
    tally.ddp_worst = std::max(tally.ddp_worst, gap_ddp);
    tally.slsqp_worst = std::max(tally.slsqp_worst, gap_slsqp);
    tally.ddp_converged += result.status == hocbf::control::BoxDdpStatus::kConverged;
    tally.ddp_iterations += result.iterations;
    tally.ddp_max_iterations = std::max(tally.ddp_max_iterations, result.iterations);
    for (std::size_t i = 0; i < u_ddp.size(); ++i) {
      const int j = static_cast<int>(i % kU);
      tally.ddp_out_of_box += u_ddp[i] < lo(j) || u_ddp[i] > hi(j);
    }
  }
}

// CONFIG's run with LD_SLSQP as its MPC (and the MPC as its controller).
void replay(const std::string& config, Tally& tally) {
  const std::string root = HOCBF_SOURCE_DIR;
  const Scenario s =
      hocbf::sim::load_scenario(
          root + "/" + config,
          {"controller.type=mpc", "controller.algorithm=LD_SLSQP", "controller.max_time=60"})
          .scenario;
  const std::string type = s.system->type();
  if (type == "unicycle") {
    replay<hocbf::model::Unicycle>(s, config, tally);
  } else if (type == "double_integrator") {
    replay<hocbf::model::DoubleIntegrator>(s, config, tally);
  } else if (type == "dubins_car") {
    replay<hocbf::model::DubinsCar>(s, config, tally);
  } else if (type == "acc") {
    replay<hocbf::model::AdaptiveCruise>(s, config, tally);
  } else {
    FAIL() << config << ": no MPC replay for model " << type;
  }
}

TEST(MpcOptimum, BoxDdpReachesTheReferenceAtLeastAsOftenAsSlsqp) {
  Tally tally;
  for (const char* config :
       {"configs/paper/fig1_hocbf.yaml", "configs/paper/fig2_homrcbf.yaml",
        "configs/benchmarks/double_integrator.yaml",
        "configs/benchmarks/double_integrator_bias.yaml", "configs/benchmarks/dubins_car.yaml",
        "configs/benchmarks/dubins_car_bias.yaml", "configs/benchmarks/acc.yaml",
        "configs/benchmarks/acc_gap_bias.yaml"}) {
    const Tally before = tally;
    replay(config, tally);
    std::printf("%s: %d problems, within: box_ddp %d, LD_SLSQP %d\n", config,
                tally.problems - before.problems, tally.ddp_within - before.ddp_within,
                tally.slsqp_within - before.slsqp_within);
  }
  std::printf(
      "problems %d: within %.0e of the reference: box_ddp %d, LD_SLSQP %d; worst gap box_ddp "
      "%.3e, LD_SLSQP %.3e; box_ddp converged %d, iterations mean %.2f max %d\n",
      tally.problems, kSameOptimum, tally.ddp_within, tally.slsqp_within, tally.ddp_worst,
      tally.slsqp_worst, tally.ddp_converged,
      static_cast<double>(tally.ddp_iterations) / tally.problems, tally.ddp_max_iterations);
  ASSERT_EQ(tally.problems, kRuns * kProblemsPerRun);
  EXPECT_GE(tally.ddp_within, tally.slsqp_within);
  EXPECT_EQ(tally.ddp_converged, tally.problems);
  EXPECT_EQ(tally.ddp_out_of_box, 0);
}

}  // namespace
