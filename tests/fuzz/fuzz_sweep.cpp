// Fuzz target: the sweep-file reader (sweep::read_sweep_file without the file
// system) and, when the sweep is small, its plan: every run's scenario is the
// base with the file's `set:` and grid values applied and validated, the path
// `hocbf-sim sweep` takes before any run starts. The base scenario is always
// configs/paper/fig2_homrcbf.yaml, whatever `base:` says, so that the input
// decides the overrides and not which file of the machine is read.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_check.hpp"
#include "hocbf/sweep/sweep_plan.hpp"

namespace {

constexpr const char* kFile = "fuzz-sweep.yaml";
constexpr const char* kBase = HOCBF_SOURCE_DIR "/configs/paper/fig2_homrcbf.yaml";
// Planning validates every run; a few keep each input fast.
constexpr std::size_t kMaxPlannedRuns = 4;

std::size_t runs_of(const hocbf::sweep::SweepFile& sweep) {
  std::size_t runs = static_cast<std::size_t>(sweep.seeds < 1 ? 1 : sweep.seeds);
  for (const auto& g : sweep.grid) {
    if (g.values.size() > kMaxPlannedRuns || runs > kMaxPlannedRuns) return kMaxPlannedRuns + 1;
    runs *= g.values.size();
  }
  return runs;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hocbf;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<sweep::SweepFile> read;
  fuzz::expect_input_errors_only(
      [&] { read.push_back(sweep::parse_sweep_file(text, kFile)); },
      [&](const std::string& message) { fuzz::check_message(message, {kFile}); });
  if (read.empty() || runs_of(read.front()) > kMaxPlannedRuns) return 0;
  sweep::SweepFile sweep = read.front();
  sweep.base = kBase;
  fuzz::expect_input_errors_only(
      [&] {
        const sweep::SweepPlan plan = sweep::plan_sweep(sweep);
        if (plan.runs.size() != runs_of(sweep)) {
          fuzz::fail("the plan has " + std::to_string(plan.runs.size()) + " runs for " +
                         std::to_string(runs_of(sweep)),
                     text);
        }
      },
      [&](const std::string& message) {
        fuzz::check_message(message, {kFile, kBase});
      });
  return 0;
}
