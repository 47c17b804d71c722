#include "hocbf/sweep/sweep_table.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "hocbf/errors.hpp"
#include "hocbf/io/fnv1a.hpp"
#include "hocbf/io/input_file.hpp"
#include "hocbf/io/number_format.hpp"
#include "hocbf/printable_text.hpp"

namespace hocbf::sweep {
namespace {

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"')
      quoted += "\"\"";
    else if (c == '\n' || c == '\r')
      quoted += ' ';
    else
      quoted += c;
  }
  return quoted + "\"";
}

const char* kMetrics =
    "steps,min_h,min_h_hat,min_distance,min_distance_hat,collided,collision_time,"
    "infeasible_steps,filter_failed_steps,mpc_fallback_steps,reached_goal,time_to_goal,"
    "final_goal_distance,error";

// A shard's file, or an InputError naming the OS's reason it cannot be read.
std::string read_text(const std::filesystem::path& file) {
  return io::read_input_file(file.string(), "shard file");
}

}  // namespace

std::string sweep_header(const SweepFile& sweep) {
  std::string h = "run";
  for (const auto& g : sweep.grid) h += "," + csv_cell(g.path);
  h += ",seed,";
  h += kMetrics;
  return h;
}

std::string sweep_row(const PlannedRun& run, const RunOutcome& o) {
  std::string row = std::to_string(o.index);
  for (const auto& v : run.values) row += "," + csv_cell(v);
  row += "," + std::to_string(run.seed);
  if (o.ok) {
    const auto& s = o.summary;
    const auto n = [](double v) { return "," + io::format_number(v); };
    row += "," + std::to_string(s.steps) + n(s.min_h) + n(s.min_h_hat) + n(s.min_distance) +
           n(s.min_distance_hat) + "," + (s.collided ? "1" : "0") + n(s.collision_time) + "," +
           std::to_string(s.infeasible_steps) + "," + std::to_string(s.filter_failed_steps) + "," +
           std::to_string(s.mpc_fallback_steps) + "," + (s.reached_goal ? "1" : "0") +
           n(s.time_to_goal) + n(s.final_goal_distance) + ",";
  } else {
    // One empty cell per metric column before `error` (the last one).
    const std::string metrics = kMetrics;
    const auto empty_cells = std::count(metrics.begin(), metrics.end(), ',');
    row += std::string(static_cast<std::size_t>(empty_cells) + 1, ',') + csv_cell(o.error);
  }
  return row + "\n";
}

std::string shard_manifest(const SweepPlan& plan, int shard, int shards, int begin, int end,
                           const std::string& csv_hash) {
  std::ostringstream m;
  m << "sweep: " << plan.sweep.file << "\n"
    << "fingerprint: \"" << plan.fingerprint << "\"\n"
    << "runs: " << plan.runs.size() << "\n"
    << "shard: " << shard << "\n"
    << "shards: " << shards << "\n"
    << "begin: " << begin << "\n"
    << "end: " << end << "\n"
    << "sweep_csv_fnv1a: \"" << csv_hash << "\"\n";
  return m.str();
}

void check_merge_output(const std::vector<std::string>& dirs, const std::string& output) {
  for (const auto& dir : dirs) {
    std::error_code ec;  // a folder that does not exist is no input's folder
    if (std::filesystem::equivalent(dir, output, ec) && !ec) {
      throw InputError(printable("-o: '" + shortened(output) + "' is the shard folder '" +
                                 shortened(dir) +
                                 "' given as input (a merge replaces the output folder's "
                                 "sweep.csv, shard.yaml and runs/: write it to a folder that is "
                                 "none of the inputs)"));
    }
  }
}

std::string merge_shards(const std::vector<std::string>& dirs) {
  struct Shard {
    std::string dir;
    long begin = 0, end = 0;
    std::string header;
    std::string body;
  };
  std::vector<Shard> shards;
  std::string fingerprint;
  long total = -1;
  for (const auto& dir : dirs) {
    const auto manifest_path = std::filesystem::path(dir) / "shard.yaml";
    YAML::Node m;
    try {
      m = YAML::Load(read_text(manifest_path));
    } catch (const YAML::Exception& e) {
      throw InputError(manifest_path.string() + ":1:1: (document): malformed shard manifest (" +
                       e.what() + ")");
    }
    Shard s;
    s.dir = dir;
    std::string fp, csv_hash;
    long runs = 0;
    try {
      fp = m["fingerprint"].as<std::string>();
      runs = m["runs"].as<long>();
      s.begin = m["begin"].as<long>();
      s.end = m["end"].as<long>();
      // Absent in shards written before it was recorded: the run column still is checked.
      if (m["sweep_csv_fnv1a"]) csv_hash = m["sweep_csv_fnv1a"].as<std::string>();
    } catch (const YAML::Exception&) {
      throw InputError(manifest_path.string() +
                       ":1:1: (document): not a shard manifest (fingerprint, runs, begin, end)");
    }
    if (fingerprint.empty()) {
      fingerprint = fp;
      total = runs;
    } else if (fp != fingerprint || runs != total) {
      throw InputError(manifest_path.string() +
                       ":1:1: fingerprint: this shard belongs to another sweep than " +
                       shards.front().dir + " (shards of one sweep file)");
    }
    const std::string csv_path = (std::filesystem::path(dir) / "sweep.csv").string();
    const std::string csv = read_text(csv_path);
    const auto eol = csv.find('\n');
    s.header = csv.substr(0, eol);
    s.body = eol == std::string::npos ? "" : csv.substr(eol + 1);
    const long rows = static_cast<long>(std::count(s.body.begin(), s.body.end(), '\n'));
    if (rows != s.end - s.begin) {
      throw InputError(csv_path + ":1:1: (rows): " + std::to_string(rows) +
                       " rows, but the manifest says " + std::to_string(s.end - s.begin) +
                       " (a complete shard)");
    }
    // Row i holds run begin + i: a sweep.csv of another shard (or sweep) put
    // here, even with the same number of rows, is refused.
    std::size_t at = 0;
    for (long i = 0; i < rows; ++i) {
      const std::size_t next = s.body.find('\n', at);
      const std::size_t comma = s.body.find(',', at);
      const std::string cell = s.body.substr(at, std::min(next, comma) - at);
      const std::string expected = std::to_string(s.begin + i);
      if (cell != expected) {
        throw InputError(csv_path + ":" + std::to_string(i + 2) + ":1: run: found '" +
                         shortened(cell) + "', expected " + expected + " (" +
                         manifest_path.string() + " says this shard holds runs " +
                         std::to_string(s.begin) + ".." + std::to_string(s.end - 1) +
                         "; is this another shard's sweep.csv?)");
      }
      at = next + 1;
    }
    if (!csv_hash.empty() && io::fnv1a_hex(csv) != csv_hash) {
      throw InputError(csv_path + ":1:1: (file): its content hash " + io::fnv1a_hex(csv) +
                       " is not the " + csv_hash + " that " + manifest_path.string() +
                       " records (the file was changed or replaced after the shard wrote it; "
                       "rerun the shard)");
    }
    shards.push_back(std::move(s));
  }
  if (shards.empty()) throw InputError("merge: no shard directories given (one or more DIRs)");
  std::sort(shards.begin(), shards.end(),
            [](const Shard& a, const Shard& b) { return a.begin < b.begin; });
  long expected = 0;
  std::string out = shards.front().header + "\n";
  for (const auto& s : shards) {
    if (s.header != shards.front().header) {
      throw InputError(s.dir + "/sweep.csv:1:1: (header): differs from the other shards' header");
    }
    if (s.begin != expected) {
      const std::string runs =
          s.begin > expected
              ? std::to_string(expected) + ".." + std::to_string(s.begin - 1) + " are missing"
              : std::to_string(s.begin) + ".." + std::to_string(expected - 1) +
                    " are in two shards";
      throw InputError(s.dir + "/shard.yaml:1:1: begin: runs " + runs +
                       " (every run in exactly one shard)");
    }
    out += s.body;
    expected = s.end;
  }
  if (expected != total) {
    throw InputError("merge: runs " + std::to_string(expected) + ".." + std::to_string(total - 1) +
                     " are missing (every shard of the sweep)");
  }
  return out;
}

}  // namespace hocbf::sweep
