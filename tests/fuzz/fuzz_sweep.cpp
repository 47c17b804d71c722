// Fuzz target: the sweep-file reader (sweep::read_sweep_file without the file
// system) and, when the grid is small, its plan (sweep::plan_sweep, which
// checks the size and validates each distinct grid point once) and the lazy
// expansion of its runs, the path `hocbf-sim sweep` takes: every run's
// scenario is the base with the file's `set:`, its seed and grid values
// applied and validated. The base scenario is always
// configs/paper/fig2_homrcbf.yaml, whatever `base:` says, so that the input
// decides the overrides and not which file of the machine is read.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_check.hpp"
#include "hocbf/sweep/sweep_plan.hpp"

namespace {

constexpr const char* kFile = "fuzz-sweep.yaml";
constexpr const char* kBase = HOCBF_SOURCE_DIR "/configs/paper/fig2_homrcbf.yaml";
// Planning validates every grid point (about 0.2 ms each, more sanitized); a
// few keep each input fast. The seeds cost nothing to plan (any number is
// one check a point), and a few runs of each plan are expanded.
constexpr std::size_t kMaxPlannedPoints = 4;
constexpr std::size_t kExpandedRuns = 6;

// The grid's points, or kMaxPlannedPoints + 1 when there are more.
std::size_t points_of(const hocbf::sweep::SweepFile& sweep) {
  std::size_t points = 1;
  for (const auto& g : sweep.grid) {
    if (g.values.size() > kMaxPlannedPoints || points * g.values.size() > kMaxPlannedPoints) {
      return kMaxPlannedPoints + 1;
    }
    points *= g.values.size();
  }
  return points;
}

// What the documented order says run INDEX takes: grid point INDEX / seeds,
// the last grid key fastest.
std::vector<std::string> expected_values(const hocbf::sweep::SweepFile& sweep, std::size_t index) {
  std::vector<std::string> values(sweep.grid.size());
  std::size_t point = index / static_cast<std::size_t>(sweep.seeds);
  for (std::size_t k = sweep.grid.size(); k-- > 0;) {
    values[k] = sweep.grid[k].values[point % sweep.grid[k].values.size()];
    point /= sweep.grid[k].values.size();
  }
  return values;
}

bool sets_seed(const hocbf::sweep::SweepFile& sweep) {
  return std::any_of(sweep.grid.begin(), sweep.grid.end(),
                     [](const hocbf::sweep::GridKey& g) { return g.path == "sensing.seed"; });
}

// The invariants of a plan that planning accepted.
void check_plan(const hocbf::sweep::SweepFile& sweep, const hocbf::sweep::SweepPlan& plan,
                const std::string& text) {
  using namespace hocbf;
  const std::size_t points = points_of(sweep);
  const std::size_t runs = points * static_cast<std::size_t>(sweep.seeds);
  if (plan.points != points || plan.runs.size() != runs) {
    fuzz::fail("the plan has " + std::to_string(plan.points) + " points and " +
                   std::to_string(plan.runs.size()) + " runs for " + std::to_string(points) +
                   " and " + std::to_string(runs),
               text);
  }
  // The first runs (the first points' replicates) and the last one.
  std::vector<std::size_t> indices;
  for (std::size_t i = 0; i < std::min(runs, kExpandedRuns); ++i) indices.push_back(i);
  if (runs > kExpandedRuns) indices.push_back(runs - 1);
  sweep::PlannedRun previous;
  bool have_previous = false;
  for (const std::size_t i : indices) {
    // Planning checked each point as its first replicate; every run of an
    // accepted plan must then expand without error (only the seed differs).
    sweep::PlannedRun full;
    fuzz::expect_input_errors_only(
        [&] { full = plan.runs[i]; },
        [&](const std::string& message) {
          fuzz::fail("run " + std::to_string(i) + " of an accepted plan is refused", message);
        });
    if (full.index != static_cast<int>(i) || full.values != expected_values(sweep, i) ||
        plan.runs.values(i) != full.values || full.scenario.sensing.seed != full.seed) {
      fuzz::fail("run " + std::to_string(i) + " is not the run the documented order gives", text);
    }
    if (!sets_seed(sweep) && full.seed != sweep::run_seed(sweep.seed, full.index)) {
      fuzz::fail("run " + std::to_string(i) + " does not have the seed of its index", text);
    }
    // The shortcut a worker takes from its previous run of the same point
    // gives what the full expansion gives.
    const sweep::PlannedRun fast = plan.runs.at(i, have_previous ? &previous : nullptr);
    if (fast.index != full.index || fast.seed != full.seed || fast.values != full.values ||
        fast.scenario.sensing.seed != full.scenario.sensing.seed ||
        fast.scenario.filter.epsilon != full.scenario.filter.epsilon ||
        fast.scenario.obstacles.size() != full.scenario.obstacles.size()) {
      fuzz::fail("run " + std::to_string(i) + " expanded from the previous run differs", text);
    }
    previous = full;
    have_previous = true;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hocbf;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<sweep::SweepFile> read;
  fuzz::expect_input_errors_only(
      [&] { read.push_back(sweep::parse_sweep_file(text, kFile)); },
      [&](const std::string& message) { fuzz::check_message(message, {kFile}); });
  if (read.empty() || points_of(read.front()) > kMaxPlannedPoints) return 0;
  sweep::SweepFile sweep = read.front();
  sweep.base = kBase;
  fuzz::expect_input_errors_only(
      [&] {
        const sweep::SweepPlan plan = sweep::plan_sweep(sweep);
        check_plan(sweep, plan, text);
      },
      [&](const std::string& message) {
        fuzz::check_message(message, {kFile, kBase});
      });
  return 0;
}
