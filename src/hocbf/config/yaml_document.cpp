#include "hocbf/config/yaml_document.hpp"

#include <fstream>
#include <sstream>

#include "hocbf/errors.hpp"

namespace hocbf::config {
namespace {

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(path);
  while (std::getline(in, part, '.')) parts.push_back(part);
  return parts;
}

bool parse_index(const std::string& s, std::size_t& index) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  index = static_cast<std::size_t>(std::stoul(s));
  return true;
}

bool is_prefix_path(const std::string& prefix, const std::string& path) {
  return path == prefix ||
         (path.size() > prefix.size() && path.compare(0, prefix.size(), prefix) == 0 &&
          path[prefix.size()] == '.');
}

}  // namespace

YamlDocument YamlDocument::from_string(const std::string& text, const std::string& name) {
  try {
    YAML::Node root = YAML::Load(text);
    if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    YamlDocument doc(root, name);
    return doc;
  } catch (const YAML::ParserException& e) {
    throw InputError(name + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": (document): malformed YAML: " + e.msg +
                     " (a YAML mapping of scenario keys)");
  }
}

YamlDocument YamlDocument::from_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw InputError(file +
                     ":1:1: (file): cannot open the scenario file (an existing, readable "
                     "YAML file)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return from_string(text.str(), file);
}

void YamlDocument::apply_override(const std::string& assignment, Diagnostics& diagnostics,
                                  const std::string& location) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    diagnostics.error("--set " + assignment, "an override must be KEY.PATH=VALUE",
                      "e.g. filter.epsilon=1");
    return;
  }
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  overridden_.push_back(
      {path, location.empty() ? "--set:1:" + std::to_string(path.size() + 2) : location});
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    diagnostics.error(path, "the value '" + text + "' is not valid YAML: " + e.msg,
                      "a YAML scalar, list or map");
    return;
  }
  const std::vector<std::string> parts = split_path(path);
  YAML::Node current;
  current.reset(root_);
  std::string walked;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& key = parts[i];
    walked += (walked.empty() ? "" : ".") + key;
    if (key.empty()) {
      diagnostics.error(path, "empty component in the key path", "dotted keys like a.b.0.c");
      return;
    }
    const bool last = i + 1 == parts.size();
    if (current.IsSequence()) {
      std::size_t index = 0;
      if (!parse_index(key, index) || index >= current.size()) {
        diagnostics.error(walked, "no such list element",
                          "an index below " + std::to_string(current.size()));
        return;
      }
      if (last) {
        current[index] = value;
        return;
      }
      YAML::Node next = current[index];
      current.reset(next);
    } else if (current.IsMap() || current.IsNull() || !current.IsDefined()) {
      if (last) {
        current[key] = value;
        return;
      }
      if (!current[key].IsDefined() || current[key].IsNull()) {
        current[key] = YAML::Node(YAML::NodeType::Map);
      }
      YAML::Node next = current[key];
      current.reset(next);
    } else {
      diagnostics.error(walked, "is a scalar, so it has no key '" + parts[i] + "'",
                        "a path through maps and lists");
      return;
    }
  }
}

void YamlDocument::record(const std::string& path, const YAML::Node& node) {
  for (const auto& o : overridden_) {
    if (is_prefix_path(o.path, path)) {
      locations_[path] = o.location;
      return;
    }
  }
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return;
  locations_[path] =
      file_ + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

std::string YamlDocument::locate(const std::string& path) const {
  std::string p = path;
  while (true) {
    const auto it = locations_.find(p);
    if (it != locations_.end()) return it->second;
    const auto dot = p.rfind('.');
    if (dot == std::string::npos) break;
    p.erase(dot);
  }
  for (const auto& o : overridden_) {
    if (is_prefix_path(o.path, path) || is_prefix_path(path, o.path)) return o.location;
  }
  return file_ + ":1:1";
}

std::string YamlDocument::format(const Diagnostic& d) const {
  std::string line = locate(d.path) + ": " + d.path + ": " + d.what;
  if (!d.expected.empty()) line += " (" + d.expected + ")";
  return line;
}

std::string format_errors(const YamlDocument& document, const Diagnostics& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics.errors()) {
    if (!out.empty()) out += '\n';
    out += document.format(d);
  }
  return out;
}

}  // namespace hocbf::config
