#include "hocbf/analysis/bound_map.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>

#include "hocbf/analysis/error_bounds.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/filter/filter_problem.hpp"
#include "hocbf/filter/filter_settings_check.hpp"
#include "hocbf/interrupt.hpp"
#include "hocbf/io/number_format.hpp"
#include "hocbf/io/yaml_format.hpp"
#include "hocbf/systems/system_registry.hpp"
#include "hocbf/worker_threads.hpp"

namespace hocbf::analysis {
namespace {

double axis_value(const config::GridAxis& a, int i) {
  return a.count == 1 ? a.min : a.min + (a.max - a.min) * i / (a.count - 1);
}

struct Stats {
  int cells = 0;
  double min = 0, max = 0, mean = 0, median = 0;
};

Stats stats(std::vector<double> v) {
  Stats s;
  s.cells = static_cast<int>(v.size());
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  s.median = v[v.size() / 2];
  return s;
}

}  // namespace

BoundMap compute_bound_map(const config::Scenario& scenario, int threads) {
  if (!scenario.moving_barrier_key.empty()) {
    // A map cell is a state alone; a moving obstacle's barrier also needs a
    // time, and a map at t = 0 would pass for a statement about every time.
    throw InputError(scenario.moving_barrier_location + ": " + scenario.moving_barrier_key +
                     ": the bound map evaluates each state without a time, and this barrier "
                     "depends on time (for bound-map: obstacles without velocity, h without t)");
  }
  const auto start = std::chrono::steady_clock::now();
  const config::BoundMapConfig& g = scenario.bound_map;
  BoundMap map;
  const config::GridAxis& gx = g.axes[0];
  const config::GridAxis& gy = g.axes[1];
  map.cells.resize(static_cast<std::size_t>(gx.count) * static_cast<std::size_t>(gy.count));
  const BisectionSettings settings{g.eps_max, g.eps_tolerance};
  // Rows are handed out one at a time: cells near an obstacle cost more.
  std::atomic<int> next_row{0};
  std::atomic<int> rows_done{0};
  const auto worker = [&] {
    const auto problem_ptr = systems::make_filter_problem(scenario);
    filter::FilterProblem& problem = *problem_ptr;
    StateVector x = g.fixed;
    while (!stop_requested()) {  // a stop abandons the map between rows
      const int j = next_row.fetch_add(1);
      if (j >= gy.count) return;
      for (int i = 0; i < gx.count; ++i) {
        BoundCell& cell =
            map.cells[static_cast<std::size_t>(j) * static_cast<std::size_t>(gx.count) +
                      static_cast<std::size_t>(i)];
        cell.x = axis_value(gx, i);
        cell.y = axis_value(gy, j);
        x(g.components[0]) = cell.x;
        x(g.components[1]) = cell.y;
        cell.eps_prop2 = eps_prop2(problem, x, settings);
        cell.eps_feasible = eps_feasible(problem, x, settings);
      }
      rows_done.fetch_add(1);
    }
  };
  const int n = std::max(1, std::min(threads, gy.count));
  run_on_threads(n, [&](int) { worker(); });
  if (stop_requested()) {
    throw Interrupted("bound-map abandoned after " + std::to_string(rows_done.load()) + " of " +
                      std::to_string(gy.count) + " rows of cells");
  }
  map.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return map;
}

std::string bound_map_csv(const BoundMap& map, const config::Scenario& scenario) {
  const auto& states = scenario.system_model().states();
  const auto& g = scenario.bound_map;
  std::string out = states[static_cast<std::size_t>(g.components[0])].name + "," +
                    states[static_cast<std::size_t>(g.components[1])].name +
                    ",eps_prop2,eps_feasible\n";
  for (const auto& c : map.cells) {
    out += io::format_number(c.x) + "," + io::format_number(c.y) + ",";
    if (c.eps_prop2) out += io::format_number(*c.eps_prop2);
    out += ",";
    if (c.eps_feasible) out += io::format_number(*c.eps_feasible);
    out += "\n";
  }
  return out;
}

std::string bound_map_yaml(const BoundMap& map, const config::Scenario& s) {
  using io::format_number;
  const config::BoundMapConfig& g = s.bound_map;
  std::string out;
  const model::System& sys = s.system_model();
  const auto& states = sys.states();
  // The held components, in state order (the unicycle's: v, theta).
  for (int i = 0; i < sys.state_dim(); ++i) {
    if (i == g.components[0] || i == g.components[1]) continue;
    out += states[static_cast<std::size_t>(i)].name + ": " + format_number(g.fixed(i)) + "\n";
  }
  out += "input_bounds: {";
  for (int j = 0; j < sys.input_dim(); ++j) {
    out += (j ? ", " : "") + sys.inputs()[static_cast<std::size_t>(j)].name + ": " +
           io::yaml_list({s.input_bounds.lo(j), s.input_bounds.hi(j)});
  }
  out += "}\n";
  if (sys.planar()) out += "obstacles: " + io::yaml_obstacles(s.obstacles) + "\n";
  if (!s.barriers.empty()) out += "barriers: " + io::yaml_barrier_kinds(s.barriers) + "\n";
  out += "penalty: " + io::yaml_list(s.filter.class_k.penalty) + "\n";
  const char* modes[] = {"analytic", "manual", "sampled"};
  out += std::string("lipschitz_mode: ") + modes[static_cast<int>(s.filter.lipschitz.mode)] + "\n";
  const auto axis_text = [&](int k) {
    const auto& a = g.axes[static_cast<std::size_t>(k)];
    return states[static_cast<std::size_t>(g.components[static_cast<std::size_t>(k)])].name +
           ": [" + format_number(a.min) + ", " + format_number(a.max) + ", " +
           std::to_string(a.count) + "]";
  };
  out += "grid: {" + axis_text(0) + ", " + axis_text(1) + "}\n";
  std::vector<double> prop2, feasible, difference;
  int optimistic = 0;
  for (const auto& c : map.cells) {
    if (!c.eps_prop2 || !c.eps_feasible) continue;
    prop2.push_back(*c.eps_prop2);
    feasible.push_back(*c.eps_feasible);
    difference.push_back(*c.eps_prop2 - *c.eps_feasible);
    if (*c.eps_prop2 > *c.eps_feasible + g.eps_tolerance) ++optimistic;
  }
  const auto block = [&](const char* name, const Stats& st) {
    out += std::string(name) + ": {cells: " + std::to_string(st.cells) +
           ", min: " + format_number(st.min) + ", median: " + format_number(st.median) +
           ", mean: " + format_number(st.mean) + ", max: " + format_number(st.max) + "}\n";
  };
  out += "statistics:\n";
  out += "  ";
  block("eps_prop2", stats(prop2));
  out += "  ";
  block("eps_feasible", stats(feasible));
  out += "  ";
  block("prop2_minus_feasible", stats(difference));
  out += "  prop2_optimistic_cells: " + std::to_string(optimistic) + "\n";
  return out;
}

}  // namespace hocbf::analysis
