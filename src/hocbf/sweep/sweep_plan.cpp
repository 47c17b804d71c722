#include "hocbf/sweep/sweep_plan.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <set>
#include <sstream>

#include "hocbf/config/yaml_document.hpp"
#include "hocbf/diagnostics.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/interrupt.hpp"
#include "hocbf/io/fnv1a.hpp"
#include "hocbf/printable_text.hpp"
#include "hocbf/sim/scenario_loading.hpp"
#include "hocbf/worker_threads.hpp"

namespace hocbf::sweep {
namespace {

std::string location_of(const std::string& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return file + ":1:1";
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

// Emits NODE as flow YAML, keeping a quoted (or otherwise non-plain) scalar
// quoted: read back as an override, '1' must stay the string it was, not
// become the number 1 (yaml-cpp's emitter drops the quotes of such scalars).
void emit_flow(YAML::Emitter& e, const YAML::Node& node) {
  if (node.IsSequence()) {
    e << YAML::BeginSeq;
    for (const auto& item : node) emit_flow(e, item);
    e << YAML::EndSeq;
  } else if (node.IsMap()) {
    e << YAML::BeginMap;
    for (const auto& kv : node) {
      e << YAML::Key;
      emit_flow(e, kv.first);
      e << YAML::Value;
      emit_flow(e, kv.second);
    }
    e << YAML::EndMap;
  } else if (node.IsScalar()) {
    if (node.Tag() != "?") e << YAML::DoubleQuoted;
    e << node.Scalar();
  } else {
    e << YAML::Null;
  }
}

std::string flow_text(const YAML::Node& node) {
  if (node.IsScalar() && node.Tag() == "?") return node.Scalar();
  YAML::Emitter e;
  e << YAML::Flow;
  emit_flow(e, node);
  return e.c_str();
}

// Sweep-level numbers and booleans are plain scalars, like the scenario's.
bool is_plain_scalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "?"; }

std::string read_text(const std::string& file) { return config::read_text_file(file, "file"); }

}  // namespace

std::uint64_t run_seed(std::uint64_t master, int index) {
  std::uint64_t z = master + 0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(index) + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return (z ^ (z >> 31)) >> 1;  // < 2^63: stays a plain YAML integer
}

SweepFile read_sweep_file(const std::string& file) {
  return parse_sweep_file(config::read_text_file(file, "sweep file"), file);
}

SweepFile parse_sweep_file(const std::string& text, const std::string& file) {
  SweepFile sweep;
  sweep.file = file;
  const YAML::Node root = config::load_yaml(text, file);
  std::vector<std::string> errors;
  std::size_t more_errors = 0;  // past kMaxReportedProblems, only counted
  const auto error = [&](const YAML::Node& at, const std::string& path, const std::string& what) {
    if (errors.size() == kMaxReportedProblems) {
      ++more_errors;
      return;
    }
    // Keys and the file name come from the user: one line whatever they hold.
    errors.push_back(printable(location_of(file, at) + ": " + shortened(path) + ": " + what));
  };
  if (!root.IsMap()) {
    throw InputError(printable(file) +
                     ":1:1: (document): expected a map (keys base, grid, set, seeds, seed, "
                     "keep_trajectories)");
  }
  // The keys of MAP (under PATH) in order; a key that is not a string, or
  // that comes twice (yaml-cpp would keep the first silently), is an error.
  const auto keys_of = [&](const YAML::Node& map, const std::string& path) {
    std::vector<std::pair<std::string, YAML::Node>> keys;
    std::set<std::string> seen;
    for (const auto& kv : map) {
      const std::string where = path.empty() ? "" : path + ".";
      if (!kv.first.IsScalar()) {
        error(kv.first, where + "?", "a key that is not a string (dotted keys are strings)");
        continue;
      }
      const std::string key = kv.first.Scalar();
      if (!seen.insert(key).second) {
        error(kv.first, where + key, "duplicate key (each key once)");
        continue;
      }
      keys.emplace_back(key, kv.first);
    }
    return keys;
  };
  const std::set<std::string> known = {"base", "grid", "set", "seeds", "seed", "keep_trajectories"};
  for (const auto& [key, key_node] : keys_of(root, "")) {
    if (!known.count(key)) {
      error(key_node, key, "unknown key (one of: base, grid, keep_trajectories, seed, seeds, set)");
    }
  }
  const std::filesystem::path folder = std::filesystem::path(file).parent_path();
  if (!root["base"] || !root["base"].IsScalar()) {
    error(root["base"] ? root["base"] : root, "base",
          "missing or not a path (the base scenario, relative to the sweep file)");
  } else {
    sweep.base = (folder / root["base"].Scalar()).lexically_normal().string();
  }
  if (const YAML::Node g = root["grid"]) {
    if (!g.IsMap()) {
      error(g, "grid", "expected a map from dotted key to a list of values");
    } else {
      for (const auto& [key, key_node] : keys_of(g, "grid")) {
        const YAML::Node values = g[key];
        if (!values.IsSequence() || values.size() == 0) {
          error(values, "grid." + key, "expected a non-empty list of values");
          continue;
        }
        GridKey gk{key, {}, location_of(file, key_node)};
        for (const auto& v : values) gk.values.push_back(flow_text(v));
        sweep.grid.push_back(gk);
      }
    }
  }
  if (const YAML::Node s = root["set"]) {
    if (!s.IsMap()) {
      error(s, "set", "expected a map from dotted key to a value");
    } else {
      for (const auto& [key, key_node] : keys_of(s, "set")) {
        sweep.fixed.push_back(key + "=" + flow_text(s[key]));
        sweep.fixed_locations.push_back(location_of(file, key_node));
      }
    }
  }
  sweep.seeds_location = file + ":1:1";
  if (const YAML::Node s = root["seeds"]) {
    sweep.seeds_location = location_of(file, s);
    // A plain integer, however large (all digits: too large for a long long
    // too), is one; a quoted number is a string.
    const bool plain = is_plain_scalar(s);
    const std::string seeds_text = plain ? s.Scalar() : std::string();
    const bool digits =
        !seeds_text.empty() && seeds_text.find_first_not_of("0123456789") == std::string::npos;
    long long seeds = 0;
    if (plain) {
      try {
        seeds = s.as<long long>();
      } catch (const YAML::Exception&) {
        seeds = digits ? std::numeric_limits<long long>::max() : 0;
      }
    }
    if (seeds > static_cast<long long>(kMaxSweepRuns)) {
      error(s, "seeds",
            shortened(seeds_text) +
                " exceeds the 10^7-run limit (an integer in [1, 10^7]: a sweep " +
                "has at most 10^7 runs, grid points x seeds)");
    } else if (seeds < 1) {
      error(s, "seeds", "expected an integer >= 1");
    } else {
      sweep.seeds = static_cast<int>(seeds);
    }
  }
  if (const YAML::Node s = root["seed"]) {
    try {
      if (!is_plain_scalar(s) || s.Scalar().empty() || s.Scalar()[0] == '-')
        throw YAML::Exception({}, "");
      sweep.seed = s.as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      error(s, "seed", "expected an integer >= 0");
    }
  }
  if (const YAML::Node s = root["keep_trajectories"]) {
    try {
      if (!is_plain_scalar(s)) throw YAML::Exception({}, "");
      sweep.keep_trajectories = s.as<bool>();
    } catch (const YAML::Exception&) {
      error(s, "keep_trajectories", "expected true or false");
    }
  }
  if (!errors.empty()) {
    std::string all;
    for (const auto& e : errors) all += (all.empty() ? "" : "\n") + e;
    if (more_errors > 0) {
      all += "\n" + printable(file) + ":1:1: (document): ... " + std::to_string(more_errors) +
             " more problem" + (more_errors == 1 ? "" : "s") + " not shown (at most " +
             std::to_string(kMaxReportedProblems) + " are reported)";
    }
    throw InputError(all);
  }
  return sweep;
}

// What expanding a run needs; shared by the copies of a plan's RunList.
struct RunList::Expansion {
  SweepFile sweep;
  std::string base_text;
  bool grid_sets_seed = false;

  std::vector<std::string> values(std::size_t run) const {
    std::vector<std::string> values(sweep.grid.size());
    std::size_t point = run / static_cast<std::size_t>(sweep.seeds);
    // Last grid key fastest: decompose the point index in mixed radix.
    for (std::size_t k = sweep.grid.size(); k-- > 0;) {
      const std::size_t n = sweep.grid[k].values.size();
      values[k] = sweep.grid[k].values[point % n];
      point /= n;
    }
    return values;
  }

  PlannedRun expand(std::size_t index) const {
    PlannedRun run;
    run.index = static_cast<int>(index);
    run.values = values(index);
    config::YamlDocument doc = config::YamlDocument::from_string(base_text, sweep.base);
    config::Diagnostics diagnostics;
    for (std::size_t i = 0; i < sweep.fixed.size(); ++i) {
      doc.apply_override(sweep.fixed[i], diagnostics, sweep.fixed_locations[i]);
    }
    if (!grid_sets_seed) {
      run.seed = run_seed(sweep.seed, run.index);
      doc.apply_override("sensing.seed=" + std::to_string(run.seed), diagnostics,
                         sweep.file + ":1:1");
    }
    for (std::size_t k = 0; k < sweep.grid.size(); ++k) {
      doc.apply_override(sweep.grid[k].path + "=" + run.values[k], diagnostics,
                         sweep.grid[k].location);
    }
    // A bad value's message points at the grid key in the sweep file.
    run.scenario = sim::validate_document(doc, diagnostics).scenario;
    run.seed = run.scenario.sensing.seed;
    return run;
  }
};

PlannedRun RunList::operator[](std::size_t index) const { return expansion_->expand(index); }

PlannedRun RunList::at(std::size_t index, const PlannedRun* same_point) const {
  const auto seeds = static_cast<std::size_t>(expansion_->sweep.seeds);
  if (!same_point || expansion_->grid_sets_seed ||
      static_cast<std::size_t>(same_point->index) / seeds != index / seeds) {
    return expansion_->expand(index);
  }
  // What expand() gives: the seed override is the only difference, and the
  // reader turns "sensing.seed=N" into exactly N.
  PlannedRun run = *same_point;
  run.index = static_cast<int>(index);
  run.seed = run_seed(expansion_->sweep.seed, run.index);
  run.scenario.sensing.seed = run.seed;
  return run;
}

std::vector<std::string> RunList::values(std::size_t index) const {
  return expansion_->values(index);
}

// Builds plans; a friend of RunList.
struct SweepPlanner {
  static SweepPlan plan(const SweepFile& sweep, const PlanOptions& options);
};

namespace {

// The number of grid points, checked against the cap before each
// multiplication (a product that wrapped around would plan 0 runs).
std::size_t count_points(const SweepFile& sweep) {
  std::size_t points = 1;
  for (const auto& g : sweep.grid) {
    const std::size_t n = g.values.size();
    if (points > kMaxSweepRuns / n) {
      throw InputError(printable(g.location + ": grid." + g.path +
                                 ": with this key the grid has more than 10^7 points (a sweep " +
                                 "has at most 10^7 runs, grid points x seeds)"));
    }
    points *= n;
  }
  if (points > kMaxSweepRuns / static_cast<std::size_t>(sweep.seeds)) {
    throw InputError(printable(sweep.seeds_location + ": seeds: " + std::to_string(points) +
                               " grid points x " + std::to_string(sweep.seeds) +
                               " seeds is more than 10^7 runs (at most 10^7 runs, grid points " +
                               "x seeds)"));
  }
  return points;
}

// Validates grid points [0, POINTS) on THREADS threads, each point as its
// first replicate. The error reported is the first bad point's, as a serial
// check would find it: a thread skips points above the lowest bad one found.
void check_points(const RunList::Expansion& expansion, std::size_t points, int seeds,
                  const PlanOptions& options) {
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> first_bad{kNone};
  std::atomic<bool> stop{false};
  std::mutex mutex;  // guards the fields below and the progress callback
  std::string first_bad_message;
  std::exception_ptr unexpected;
  std::size_t done = 0;

  const auto worker = [&] {
    while (!stop.load()) {
      const std::size_t p = next.fetch_add(1);
      if (p >= points || p > first_bad.load()) return;
      if (stop_requested()) {
        stop = true;
        return;
      }
      try {
        expansion.expand(p * static_cast<std::size_t>(seeds));
      } catch (const InputError& e) {
        std::lock_guard<std::mutex> lock(mutex);
        if (p < first_bad.load()) {
          first_bad = p;
          first_bad_message = e.what();
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!unexpected) unexpected = std::current_exception();
        stop = true;
        return;
      }
      std::lock_guard<std::mutex> lock(mutex);
      ++done;
      if (options.progress) options.progress(done, points);
    }
  };
  const int n = static_cast<int>(
      std::max<std::size_t>(1, std::min<std::size_t>(points, std::max(1, options.threads))));
  run_on_threads(n, [&](int) { worker(); });
  if (unexpected) std::rethrow_exception(unexpected);
  if (first_bad.load() != kNone) throw InputError(first_bad_message);
  if (stop_requested()) {
    throw Interrupted("sweep abandoned while checking its grid points (" + std::to_string(done) +
                      " of " + std::to_string(points) + " checked)");
  }
}

}  // namespace

SweepPlan SweepPlanner::plan(const SweepFile& sweep, const PlanOptions& options) {
  SweepPlan plan;
  plan.sweep = sweep;
  plan.points = count_points(sweep);
  const std::size_t total = plan.points * static_cast<std::size_t>(sweep.seeds);

  auto expansion = std::make_shared<RunList::Expansion>();
  expansion->sweep = sweep;
  expansion->base_text = read_text(sweep.base);
  for (const auto& g : sweep.grid) expansion->grid_sets_seed |= g.path == "sensing.seed";

  // The fingerprint covers everything that decides the runs.
  std::string identity = expansion->base_text + "\n#seed " + std::to_string(sweep.seed) +
                         " seeds " + std::to_string(sweep.seeds);
  for (const auto& f : sweep.fixed) identity += "\n#set " + f;
  for (const auto& g : sweep.grid) {
    identity += "\n#grid " + g.path;
    for (const auto& v : g.values) identity += " " + v;
  }
  plan.fingerprint = io::fnv1a_hex(identity);

  // A bad key or value fails the whole sweep here, before any run starts.
  check_points(*expansion, plan.points, sweep.seeds, options);
  plan.runs.expansion_ = std::move(expansion);
  plan.runs.size_ = total;
  return plan;
}

SweepPlan plan_sweep(const SweepFile& sweep, const PlanOptions& options) {
  return SweepPlanner::plan(sweep, options);
}

std::pair<int, int> shard_range(int total, int shard, int shards) {
  const auto begin = static_cast<long long>(total) * shard / shards;
  const auto end = static_cast<long long>(total) * (shard + 1) / shards;
  return {static_cast<int>(begin), static_cast<int>(end)};
}

}  // namespace hocbf::sweep
