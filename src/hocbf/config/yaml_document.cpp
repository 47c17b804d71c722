#include "hocbf/config/yaml_document.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hocbf/errors.hpp"
#include "hocbf/io/input_file.hpp"
#include "hocbf/printable_text.hpp"

namespace hocbf::config {
namespace {

// Every component, empty ones included: "a.b." is ["a", "b", ""], so that a
// stray dot is an error rather than silently dropped (std::getline would drop
// the trailing empty part).
std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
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

namespace {

// Finds what the node tree cannot show: a second document, aliases
// (yaml-cpp shares one node between an anchor and its aliases, so an
// override of one would silently change all of them) and anchors (useless
// without aliases, and a sign that the file was meant for a reader that has them).
class StructureCheck : public YAML::EventHandler {
 public:
  int documents = 0;
  bool alias = false;
  YAML::Mark alias_mark;
  bool anchor = false;
  YAML::Mark anchor_mark;
  YAML::Mark last_document_mark;  // where the latest document's first token sits

  void OnDocumentStart(const YAML::Mark& mark) override {
    ++documents;
    last_document_mark = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t a) override { note_anchor(mark, a); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    if (!alias) alias_mark = mark;
    alias = true;
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t a,
                const std::string&) override {
    note_anchor(mark, a);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t a,
                       YAML::EmitterStyle::value) override {
    note_anchor(mark, a);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t a,
                  YAML::EmitterStyle::value) override {
    note_anchor(mark, a);
  }
  void OnMapEnd() override {}

 private:
  void note_anchor(const YAML::Mark& mark, YAML::anchor_t a) {
    if (a == YAML::NullAnchor || anchor) return;
    anchor = true;
    anchor_mark = mark;
  }
};

std::string at(const std::string& name, const YAML::Mark& mark) {
  return printable(name) + ":" + std::to_string(mark.line + 1) + ":" +
         std::to_string(mark.column + 1);
}

}  // namespace

YAML::Node load_yaml_value(const std::string& text, const std::string& name) {
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    StructureCheck check;
    // yaml-cpp 0.7 reports a token it cannot place (a stray ',' or one after
    // a tag or anchor) as a new empty document without consuming it, forever
    // (upstream issue 1040). So: at most three documents are looked at, which
    // is enough to tell a real second document (it moves on) from a stuck
    // one (it starts where the previous one did).
    YAML::Mark second_document_mark;
    int previous_pos = -1;
    while (check.documents < 3 && parser.HandleNextDocument(check)) {
      const YAML::Mark start = check.last_document_mark;
      if (start.pos == previous_pos) {
        const auto pos = static_cast<std::size_t>(start.pos);
        const std::string token = pos < text.size() ? text.substr(pos, 1) : std::string();
        throw InputError(printable(at(name, start) + ": (document): malformed YAML: unexpected '" +
                                   token + "' (a YAML mapping)"));
      }
      previous_pos = start.pos;
      if (check.documents == 2) second_document_mark = start;
    }
    if (check.documents > 1) {
      throw InputError(at(name, second_document_mark) +
                       ": (document): a second YAML document (one document a file)");
    }
    if (check.alias) {
      throw InputError(at(name, check.alias_mark) +
                       ": (document): YAML aliases are not supported (write the value out)");
    }
    if (check.anchor) {
      throw InputError(at(name, check.anchor_mark) +
                       ": (document): YAML anchors are not supported (remove the &name)");
    }
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(printable(at(name, e.mark) + ": (document): malformed YAML: " + e.msg +
                               " (a YAML mapping)"));
  }
}

YAML::Node load_yaml(const std::string& text, const std::string& name) {
  YAML::Node root = load_yaml_value(text, name);
  // A text without content (empty, blanks, comments, only document markers)
  // is the empty map. A document that says null (`~`, `null`, `!!null`) is
  // not a map: its node's mark sits on that word, where an empty document's
  // sits on the end of the text or on its `...` marker.
  if (root.IsNull()) {
    const YAML::Mark mark = root.Mark();
    const auto pos = static_cast<std::size_t>(mark.pos);
    const bool says_null = !mark.is_null() && mark.pos >= 0 && pos < text.size() &&
                           text.compare(pos, 3, "...") != 0 &&
                           !std::isspace(static_cast<unsigned char>(text[pos])) && text[pos] != '#';
    if (!says_null) root = YAML::Node(YAML::NodeType::Map);
  }
  return root;
}

std::string read_text_file(const std::string& file, const std::string& what) {
  return io::read_input_file(file, what);
}

YamlDocument YamlDocument::from_string(const std::string& text, const std::string& name) {
  return YamlDocument(load_yaml(text, name), name, text);
}

YamlDocument YamlDocument::from_file(const std::string& file) {
  return from_string(read_text_file(file, "scenario file"), file);
}

void YamlDocument::apply_override(const std::string& assignment, Diagnostics& diagnostics,
                                  const std::string& location) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    overridden_.push_back({"--set", location.empty() ? "--set:1:1" : location});
    diagnostics.error("--set", "'" + shortened(assignment) + "' is not an override",
                      "KEY.PATH=VALUE, e.g. filter.epsilon=1");
    return;
  }
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  // Every problem of this override is reported at its own location.
  overridden_.push_back(
      {path, location.empty() ? "--set:1:" + std::to_string(path.size() + 2) : location});
  if (text.find_first_not_of(" \t") == std::string::npos) {
    diagnostics.error(path, "empty value", "KEY.PATH=VALUE with a YAML value");
    return;
  }
  const std::vector<std::string> parts = split_path(path);
  for (const std::string& key : parts) {
    if (key.empty()) {
      diagnostics.error(path, "empty component in the key path", "dotted keys like a.b.0.c");
      return;
    }
  }
  YAML::Node value;
  try {
    // null stays null (the reader then says what the key expects); it must not
    // become an empty map, which would silently reset a block to its defaults.
    value = load_yaml_value(text, "--set");
  } catch (const InputError& e) {
    diagnostics.error(path, "the value '" + shortened(text) + "' is not valid YAML: " + e.what(),
                      "a YAML scalar, list or map");
    return;
  }
  YAML::Node current;
  current.reset(root_);
  std::string walked;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& key = parts[i];
    const std::string parent = walked;
    walked += (walked.empty() ? "" : ".") + key;
    const bool last = i + 1 == parts.size();
    if (current.IsSequence()) {
      std::size_t index = 0;
      if (!parse_index(key, index) || index >= current.size()) {
        diagnostics.error(path, parent + " has no element '" + key + "'",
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
        std::size_t index = 0;
        if (parse_index(parts[i + 1], index)) {
          // Defaults are not in the document, so there is no list to index.
          diagnostics.error(path,
                            walked + " is not in the file, so it has no element " + parts[i + 1],
                            "set the whole list, e.g. " + walked + "=[...]");
          return;
        }
        current[key] = YAML::Node(YAML::NodeType::Map);
      }
      YAML::Node next = current[key];
      current.reset(next);
    } else {
      diagnostics.error(path, parent + " is a scalar, so it has no key '" + key + "'",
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

void YamlDocument::record_inside(const std::string& path, const YAML::Node& node, int offset) {
  record(path, node);
  for (const auto& o : overridden_) {
    if (is_prefix_path(o.path, path)) return;  // an override: its own location
  }
  const YAML::Mark mark = node.Mark();
  if (mark.is_null() || mark.pos < 0 || offset < 0) return;
  const std::size_t start = static_cast<std::size_t>(mark.pos);
  if (start >= text_.size()) return;
  const char quote = text_[start];
  std::size_t i = (quote == '\'' || quote == '"') ? start + 1 : start;
  for (int k = 0; k < offset; ++k) {
    if (i >= text_.size() || text_[i] == '\n' || text_[i] == '\r') return;
    if (quote == '\'' && text_[i] == '\'' && i + 1 < text_.size() && text_[i + 1] == '\'') {
      i += 2;
    } else if (quote == '"' && text_[i] == '\\') {
      if (i + 1 >= text_.size()) return;
      const char e = text_[i + 1];
      if (e == 'x' || e == 'u' || e == 'U' || e == '\n' || e == '\r') return;
      i += 2;
    } else {
      ++i;
    }
  }
  locations_[path] = file_ + ":" + std::to_string(mark.line + 1) + ":" +
                     std::to_string(mark.column + 1 + static_cast<int>(i - start));
}

std::string YamlDocument::locate(const std::string& path) const {
  // A key under an override came from it, whatever the file had there.
  for (auto o = overridden_.rbegin(); o != overridden_.rend(); ++o) {
    if (is_prefix_path(o->path, path)) return o->location;
  }
  // A key the file does not have, on the way to an override's key
  // (--set filter.class_k.x.y=1 makes filter.class_k.x): the override made
  // it, so its problems are the override's, not those of the nearest
  // ancestor the file has.
  if (locations_.count(path) == 0) {
    for (auto o = overridden_.rbegin(); o != overridden_.rend(); ++o) {
      if (is_prefix_path(path, o->path)) return o->location;
    }
  }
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
  // A key path holds keys of the user's: a long one is cut like a value.
  std::string line = locate(d.path) + ": " + shortened(d.path) + ": " + d.what;
  if (!d.expected.empty()) line += " (" + d.expected + ")";
  // Keys, values and file names in it came from the user.
  return printable(line);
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
