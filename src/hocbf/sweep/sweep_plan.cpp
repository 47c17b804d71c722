#include "hocbf/sweep/sweep_plan.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "hocbf/config/yaml_document.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/printable_text.hpp"
#include "hocbf/sim/scenario_loading.hpp"

namespace hocbf::sweep {
namespace {

std::string location_of(const std::string& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return file + ":1:1";
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

std::string flow_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << node;
  return e.c_str();
}

std::string read_text(const std::string& file) { return config::read_text_file(file, "file"); }

// FNV-1a over the text, for the shard fingerprint.
std::string fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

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
  const auto error = [&](const YAML::Node& at, const std::string& path, const std::string& what) {
    // Keys and the file name come from the user: one line whatever they hold.
    errors.push_back(printable(location_of(file, at) + ": " + path + ": " + what));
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
  if (const YAML::Node s = root["seeds"]) {
    try {
      sweep.seeds = s.as<int>();
    } catch (const YAML::Exception&) {
      sweep.seeds = 0;
    }
    if (sweep.seeds < 1 || sweep.seeds > 10000000) error(s, "seeds", "expected an integer >= 1");
  }
  if (const YAML::Node s = root["seed"]) {
    try {
      if (!s.IsScalar() || s.Scalar().empty() || s.Scalar()[0] == '-')
        throw YAML::Exception({}, "");
      sweep.seed = s.as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      error(s, "seed", "expected an integer >= 0");
    }
  }
  if (const YAML::Node s = root["keep_trajectories"]) {
    try {
      sweep.keep_trajectories = s.as<bool>();
    } catch (const YAML::Exception&) {
      error(s, "keep_trajectories", "expected true or false");
    }
  }
  if (!errors.empty()) {
    std::string all;
    for (const auto& e : errors) all += (all.empty() ? "" : "\n") + e;
    throw InputError(all);
  }
  return sweep;
}

SweepPlan plan_sweep(const SweepFile& sweep) {
  SweepPlan plan;
  plan.sweep = sweep;
  const std::string base_text = read_text(sweep.base);

  std::size_t points = 1;
  for (const auto& g : sweep.grid) points *= g.values.size();
  const std::size_t total = points * static_cast<std::size_t>(sweep.seeds);
  if (total > 10000000) throw InputError(sweep.file + ":1:1: grid: more than 10^7 runs");
  plan.runs.reserve(total);

  // The fingerprint covers everything that decides the runs.
  std::string identity =
      base_text + "\n#seed " + std::to_string(sweep.seed) + " seeds " + std::to_string(sweep.seeds);
  for (const auto& f : sweep.fixed) identity += "\n#set " + f;
  for (const auto& g : sweep.grid) {
    identity += "\n#grid " + g.path;
    for (const auto& v : g.values) identity += " " + v;
  }
  plan.fingerprint = fnv1a(identity);

  bool grid_sets_seed = false;
  for (const auto& g : sweep.grid) grid_sets_seed |= g.path == "sensing.seed";

  for (std::size_t r = 0; r < total; ++r) {
    PlannedRun run;
    run.index = static_cast<int>(r);
    std::size_t point = r / static_cast<std::size_t>(sweep.seeds);
    // Last grid key fastest: decompose the point index in mixed radix.
    run.values.resize(sweep.grid.size());
    for (std::size_t k = sweep.grid.size(); k-- > 0;) {
      const std::size_t n = sweep.grid[k].values.size();
      run.values[k] = sweep.grid[k].values[point % n];
      point /= n;
    }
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
    // A bad value fails the whole sweep here, before any run starts; its
    // message points at the grid key in the sweep file.
    run.scenario = sim::validate_document(doc, diagnostics).scenario;
    run.seed = run.scenario.sensing.seed;
    plan.runs.push_back(std::move(run));
  }
  return plan;
}

std::pair<int, int> shard_range(int total, int shard, int shards) {
  const auto begin = static_cast<long long>(total) * shard / shards;
  const auto end = static_cast<long long>(total) * (shard + 1) / shards;
  return {static_cast<int>(begin), static_cast<int>(end)};
}

}  // namespace hocbf::sweep
