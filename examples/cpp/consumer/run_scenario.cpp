// Loads a scenario (with --set style overrides) and runs it: hocbf-sim run in ten lines.
#include <iomanip>
#include <iostream>

#include "hocbf/errors.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sim/scenario_loading.hpp"

int main(int argc, char** argv) try {
  if (argc < 2) return std::cerr << "usage: run_scenario SCENARIO.yaml [KEY=VALUE...]\n", 2;
  const auto loaded = hocbf::sim::load_scenario(argv[1], {argv + 2, argv + argc});
  hocbf::sim::ClosedLoop loop(loaded.scenario);
  hocbf::sim::CollectingSink rows;  // or your own sim::StepSink
  const hocbf::sim::RunSummary s = loop.run(rows);
  std::cout << std::setprecision(12) << "steps " << s.steps << " rows " << rows.rows.size()
            << " min_distance " << s.min_distance << " collided " << s.collided << '\n';
} catch (const hocbf::InputError& e) {  // FILE:LINE:COL: KEY.PATH: what (expected)
  return std::cerr << e.what() << '\n', 2;
}
