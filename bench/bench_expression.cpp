// The expression engine (src/hocbf/expression/): the unicycle's f and g
// written as expressions against the compiled model::Unicycle's drift and
// input_matrix, in double and in Dual<double> (one tangent, as the barrier
// chain's Lie derivative along f); and a 7-state, 2-input system (a dynamic
// bicycle with Pacejka tyres, every intermediate written out, as an
// expression system without local names has to) whose f and g hold several
// hundred operations: its parse time and one f + g evaluation; and the same
// system as a whole scenario in YAML text, loaded (BM_SevenStateLoadScenario)
// and evaluated through the loaded ExpressionSystemModel
// (BM_SevenStateModelDriftInputMatrix). Issue 23's targets: loading such a
// scenario <= 0.5 s, one f + g evaluation <= 5 us.
//
//   build/bin/bench_expression --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "hocbf/expression/evaluator.hpp"
#include "hocbf/expression/parser.hpp"
#include "hocbf/math/dual.hpp"
#include "hocbf/model/expression_system_model.hpp"
#include "hocbf/model/unicycle.hpp"
#include "hocbf/sim/scenario_loading.hpp"

namespace hx = hocbf::expression;
using hocbf::math::Dual;
using hocbf::model::Unicycle;

namespace {

// f and g of an expression system, compiled: what the scenario reader will
// build from model: {type: expression} (not wired yet).
struct ExpressionSystemText {
  hx::Declarations names;
  std::vector<std::string> f;
  std::vector<std::vector<std::string>> g;
};

struct CompiledSystem {
  std::vector<hx::Program> f;
  std::vector<std::vector<hx::Program>> g;
  std::vector<double> parameters;

  int instructions() const {
    int n = 0;
    for (const auto& p : f) n += static_cast<int>(p.code.size());
    for (const auto& row : g) {
      for (const auto& p : row) n += static_cast<int>(p.code.size());
    }
    return n;
  }
};

CompiledSystem compile(const ExpressionSystemText& text, std::vector<double> parameters) {
  const hx::SymbolTable symbols(text.names);
  CompiledSystem s;
  for (const auto& e : text.f) s.f.push_back(hx::parse(e, symbols));
  for (const auto& row : text.g) {
    s.g.emplace_back();
    for (const auto& e : row) s.g.back().push_back(hx::parse(e, symbols));
  }
  s.parameters = std::move(parameters);
  return s;
}

// f(x) and g(x) into out (row-major g after f). A program that is one
// constant (the zeros of g) is read, not run.
template <class S>
void evaluate_system(const CompiledSystem& s, const S* x, S* out) {
  const hx::Variables<S> at{x, nullptr, s.parameters.data(), S(0.0)};
  auto run = [&](const hx::Program& p) {
    return p.code.size() == 1 && p.code[0].op == hx::Op::kConstant ? S(p.code[0].value)
                                                                   : hx::evaluate(p, at);
  };
  int k = 0;
  for (const auto& p : s.f) out[k++] = run(p);
  for (const auto& row : s.g) {
    for (const auto& p : row) out[k++] = run(p);
  }
}

// The alternative to the flat program, for the measurement only: a compact
// tree (nodes in one array, children by index) built from the program and
// evaluated recursively.
struct TreeNode {
  hx::Op op;
  std::int32_t slot;
  double value;
  std::int32_t left = -1, right = -1;
};
struct Tree {
  std::vector<TreeNode> nodes;
  int root = -1;
};

Tree tree_of(const hx::Program& p) {
  Tree t;
  std::vector<int> stack;
  for (const hx::Instruction& in : p.code) {
    TreeNode n{in.op, in.slot, in.value};
    if (hx::is_binary(in.op)) {
      n.right = stack.back();
      stack.pop_back();
      n.left = stack.back();
      stack.pop_back();
    } else if (!hx::is_push(in.op)) {
      n.left = stack.back();
      stack.pop_back();
    }
    t.nodes.push_back(n);
    stack.push_back(static_cast<int>(t.nodes.size()) - 1);
  }
  t.root = stack.back();
  return t;
}

// Double only, and only the operations the bicycle uses besides the pushes.
double evaluate_tree(const Tree& t, int i, const hx::Variables<double>& at) {
  const TreeNode& n = t.nodes[static_cast<std::size_t>(i)];
  switch (n.op) {
    case hx::Op::kConstant:
      return n.value;
    case hx::Op::kState:
      return at.state[n.slot];
    case hx::Op::kParameter:
      return at.parameters[n.slot];
    default:
      break;
  }
  const double a = evaluate_tree(t, n.left, at);
  switch (n.op) {
    case hx::Op::kNegate:
      return -a;
    case hx::Op::kSin:
      return std::sin(a);
    case hx::Op::kCos:
      return std::cos(a);
    case hx::Op::kAtan:
      return std::atan(a);
    case hx::Op::kTanh:
      return std::tanh(a);
    case hx::Op::kExp:
      return std::exp(a);
    case hx::Op::kAbs:
      return std::abs(a);
    default:
      break;
  }
  const double b = evaluate_tree(t, n.right, at);
  switch (n.op) {
    case hx::Op::kAdd:
      return a + b;
    case hx::Op::kSubtract:
      return a - b;
    case hx::Op::kMultiply:
      return a * b;
    case hx::Op::kDivide:
      return a / b;
    case hx::Op::kPower:
    case hx::Op::kPowerFixedExponent:
      return std::pow(a, b);
    case hx::Op::kHypot:
      return std::hypot(a, b);
    default:
      return std::nan("");
  }
}

ExpressionSystemText unicycle_text() {
  return {{{"x", "y", "v", "theta"}, {"a", "omega"}, {}, ""},
          {"v*cos(theta)", "v*sin(theta)", "0", "0"},
          {{"0", "0"}, {"0", "0"}, {"1", "0"}, {"0", "1"}}};
}

// The 7-state system: x, y, psi (yaw), vx, vy, r (yaw rate), delta (steering
// angle); inputs: the longitudinal force and the steering rate.
ExpressionSystemText bicycle_text() {
  const std::string alpha_f = "(delta - atan((vy + lf*r)/vx))";
  const std::string alpha_r = "(-atan((vy - lr*r)/vx))";
  auto pacejka = [](const std::string& d, const std::string& alpha) {
    return "(" + d + "*sin(Cp*atan(Bp*" + alpha + " - Ep*(Bp*" + alpha + " - atan(Bp*" + alpha +
           ")))))";
  };
  const std::string fyf = pacejka("Df", alpha_f);
  const std::string fyr = pacejka("Dr", alpha_r);
  const std::string drag = "(cd*vx*hypot(vx, vy) + crr*m*9.81*tanh(vx/0.1))";
  return {{{"x", "y", "psi", "vx", "vy", "r", "delta"},
           {"F", "ddelta"},
           {"m", "Iz", "lf", "lr", "Bp", "Cp", "Ep", "Df", "Dr", "cd", "crr"},
           ""},
          {"vx*cos(psi) - vy*sin(psi)", "vx*sin(psi) + vy*cos(psi)", "r",
           "vy*r - (" + fyf + "*sin(delta) + " + drag + ")/m",
           "-vx*r + (" + fyf + "*cos(delta) + " + fyr + ")/m",
           "(lf*" + fyf + "*cos(delta) - lr*" + fyr + ")/Iz", "0"},
          {{"0", "0"},
           {"0", "0"},
           {"0", "0"},
           {"cos(delta)^2/m + sin(delta)^2/(m + 0.1*Iz/(lf^2))", "0"},
           {"sin(delta)*cos(delta)*(1/m - 1/(m + 0.1*Iz/(lf^2)))", "0"},
           {"0", "0"},
           {"0", "1/(1 + exp(-10*(1.2 - abs(delta))))"}}};
}
const std::vector<double> kBicycleParameters = {1500.0, 2500.0, 1.2,    1.4, 10.0, 1.9,
                                                0.97,   6000.0, 5500.0, 0.4, 0.015};
const double kBicycleState[] = {1.0, 2.0, 0.3, 12.0, 0.4, 0.1, 0.05};

void BM_UnicycleCompiledDouble(benchmark::State& state) {
  Unicycle::StateT<double> x(1.0, 2.0, 1.5, 0.3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    auto f = Unicycle::drift<double>(x);
    auto g = Unicycle::input_matrix<double>(x);
    benchmark::DoNotOptimize(f);
    benchmark::DoNotOptimize(g);
  }
}
BENCHMARK(BM_UnicycleCompiledDouble);

void BM_UnicycleExpressionDouble(benchmark::State& state) {
  const CompiledSystem s = compile(unicycle_text(), {});
  double x[4] = {1.0, 2.0, 1.5, 0.3};
  double out[12];
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    evaluate_system(s, x, out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_UnicycleExpressionDouble);

void BM_UnicycleCompiledDual(benchmark::State& state) {
  Unicycle::StateT<Dual<double>> x;
  x << Dual<double>(1.0, 0.5), Dual<double>(2.0, -0.2), Dual<double>(1.5, 0.1),
      Dual<double>(0.3, 1.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    auto f = Unicycle::drift<Dual<double>>(x);
    auto g = Unicycle::input_matrix<Dual<double>>(x);
    benchmark::DoNotOptimize(f);
    benchmark::DoNotOptimize(g);
  }
}
BENCHMARK(BM_UnicycleCompiledDual);

void BM_UnicycleExpressionDual(benchmark::State& state) {
  const CompiledSystem s = compile(unicycle_text(), {});
  Dual<double> x[4] = {{1.0, 0.5}, {2.0, -0.2}, {1.5, 0.1}, {0.3, 1.0}};
  Dual<double> out[12];
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    evaluate_system(s, x, out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_UnicycleExpressionDual);

void BM_SevenStateParse(benchmark::State& state) {
  const ExpressionSystemText text = bicycle_text();
  int instructions = 0;
  for (auto _ : state) {
    const CompiledSystem s = compile(text, kBicycleParameters);
    instructions = s.instructions();
    benchmark::DoNotOptimize(instructions);
  }
  state.counters["instructions"] = instructions;
}
BENCHMARK(BM_SevenStateParse)->Unit(benchmark::kMicrosecond);

void BM_SevenStateEvaluateDouble(benchmark::State& state) {
  const CompiledSystem s = compile(bicycle_text(), kBicycleParameters);
  double x[7];
  std::copy(std::begin(kBicycleState), std::end(kBicycleState), x);
  double out[21];
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    evaluate_system(s, x, out);
    benchmark::DoNotOptimize(out);
  }
  state.counters["instructions"] = s.instructions();
}
BENCHMARK(BM_SevenStateEvaluateDouble);

// The same f + g through the compact tree (tree_of): the flat program's
// alternative, checked to give the same doubles.
void BM_SevenStateEvaluateTreeDouble(benchmark::State& state) {
  const CompiledSystem s = compile(bicycle_text(), kBicycleParameters);
  std::vector<Tree> trees;
  for (const auto& p : s.f) trees.push_back(tree_of(p));
  for (const auto& row : s.g) {
    for (const auto& p : row) trees.push_back(tree_of(p));
  }
  double x[7];
  std::copy(std::begin(kBicycleState), std::end(kBicycleState), x);
  const hx::Variables<double> at{x, nullptr, s.parameters.data(), 0.0};
  double flat[21];
  evaluate_system(s, x, flat);
  for (std::size_t k = 0; k < trees.size(); ++k) {
    if (evaluate_tree(trees[k], trees[k].root, at) != flat[k]) {
      state.SkipWithError("the tree and the flat program disagree");
      return;
    }
  }
  double out[21];
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    for (std::size_t k = 0; k < trees.size(); ++k) {
      const Tree& t = trees[k];
      out[k] = t.nodes.size() == 1 && t.nodes[0].op == hx::Op::kConstant
                   ? t.nodes[0].value
                   : evaluate_tree(t, t.root, at);
    }
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_SevenStateEvaluateTreeDouble);

void BM_SevenStateEvaluateDual(benchmark::State& state) {
  const CompiledSystem s = compile(bicycle_text(), kBicycleParameters);
  Dual<double> x[7];
  for (int i = 0; i < 7; ++i) x[i] = Dual<double>(kBicycleState[i], 0.1 * (i + 1));
  Dual<double> out[21];
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    evaluate_system(s, x, out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_SevenStateEvaluateDual);

void BM_SevenStateEvaluateDual2(benchmark::State& state) {
  using D2 = Dual<Dual<double>>;
  const CompiledSystem s = compile(bicycle_text(), kBicycleParameters);
  D2 x[7];
  for (int i = 0; i < 7; ++i) {
    x[i] = D2(Dual<double>(kBicycleState[i], 0.1 * (i + 1)), Dual<double>(0.2 * i, 0.0));
  }
  D2 out[21];
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    evaluate_system(s, x, out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_SevenStateEvaluateDual2);

// The 7-state system as a whole scenario, in YAML: f and g quoted, the
// parameters by name (kBicycleParameters), an obstacle ahead, the MPC and
// the HOCBF (relative degree 2: F and the steering rate reach the position's
// second derivative). What loading means for issue 23's 0.5 s: the text read,
// the expressions parsed and checked, the relative degree found, every check
// of hocbf-sim run's loading (sim::load_scenario_text).
std::string quoted(const std::string& e) { return "\"" + e + "\""; }

std::string bicycle_scenario_yaml() {
  const ExpressionSystemText text = bicycle_text();
  std::string y = "model:\n  type: expression\n  states: [";
  for (std::size_t i = 0; i < text.names.states.size(); ++i) {
    y += (i ? ", " : "") + text.names.states[i];
  }
  y += "]\n  inputs: [F, ddelta]\n  parameters: {";
  for (std::size_t i = 0; i < text.names.parameters.size(); ++i) {
    y += (i ? ", " : "") + text.names.parameters[i] + ": " + std::to_string(kBicycleParameters[i]);
  }
  y += "}\n  f:\n";
  for (const std::string& e : text.f) y += "    - " + quoted(e) + "\n";
  y += "  g:\n";
  for (const auto& row : text.g) y += "    - [" + quoted(row[0]) + ", " + quoted(row[1]) + "]\n";
  y += "  position: [x, y]\n  speed: vx\n";
  y += "initial_state: {x: 0.0, y: 0.0, psi: 0.0, vx: 12.0, vy: 0.4, r: 0.1, delta: 0.05}\n";
  y += "input_bounds: {F: [-6000.0, 3000.0], ddelta: [-0.5, 0.5]}\n";
  y += "simulation: {duration: 5.0, control_period: 0.05}\n";
  y += "obstacles:\n  - {center: [40.0, 1.0], radius: 2.0}\n";
  y += "controller: {type: mpc, goal: [80.0, 0.0], speed_ref: 12.0}\n";
  y += "filter: {type: hocbf, class_k: {type: linear, penalty: 1.0}}\n";
  return y;
}

// The scenario, or a skipped benchmark naming what the reader refused (a
// throw would end the whole program, and every other benchmark with it).
bool loads(benchmark::State& state, const std::string& yaml) {
  try {
    hocbf::sim::load_scenario_text(yaml, "bicycle.yaml", {});
    return true;
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return false;
  }
}

void BM_SevenStateLoadScenario(benchmark::State& state) {
  const std::string yaml = bicycle_scenario_yaml();
  if (!loads(state, yaml)) return;
  for (auto _ : state) {
    const hocbf::sim::LoadedScenario loaded =
        hocbf::sim::load_scenario_text(yaml, "bicycle.yaml", {});
    benchmark::DoNotOptimize(&loaded.scenario);
  }
}
BENCHMARK(BM_SevenStateLoadScenario)->Unit(benchmark::kMillisecond);

// One f + g evaluation of the loaded scenario's system, through the runtime
// face the integrator and the estimators use (ExpressionSystemModel::drift
// and input_matrix), checked against the bare programs above.
void BM_SevenStateModelDriftInputMatrix(benchmark::State& state) {
  if (!loads(state, bicycle_scenario_yaml())) return;
  const hocbf::config::Scenario scenario =
      hocbf::sim::load_scenario_text(bicycle_scenario_yaml(), "bicycle.yaml", {}).scenario;
  const auto* model =
      dynamic_cast<const hocbf::model::ExpressionSystemModel*>(&scenario.system_model());
  if (model == nullptr) {
    state.SkipWithError("the scenario's system is not an expression system");
    return;
  }
  double x[7];
  std::copy(std::begin(kBicycleState), std::end(kBicycleState), x);
  double f[7], g[14];
  {
    const CompiledSystem s = compile(bicycle_text(), kBicycleParameters);
    double flat[21];
    evaluate_system(s, x, flat);
    model->drift(x, f);
    model->input_matrix(x, g);
    for (int i = 0; i < 7; ++i) {
      // flat: f, then g row-major; g here: column-major
      if (f[i] != flat[i] || g[i] != flat[7 + 2 * i] || g[7 + i] != flat[8 + 2 * i]) {
        state.SkipWithError("the loaded model and the bare programs disagree");
        return;
      }
    }
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    model->drift(x, f);
    model->input_matrix(x, g);
    benchmark::DoNotOptimize(f);
    benchmark::DoNotOptimize(g);
  }
}
BENCHMARK(BM_SevenStateModelDriftInputMatrix);

}  // namespace
