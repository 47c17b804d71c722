#pragma once
// A scenario file as a YAML tree, with the command line's --set overrides
// applied, and the knowledge of where each key came from so that every
// problem can be reported as FILE:LINE:COL: KEY.PATH: message.
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "hocbf/config/diagnostics.hpp"

namespace hocbf::config {

class YamlDocument {
 public:
  /// Parses FILE. A missing, unreadable or malformed file is an InputError
  /// with one line naming the file (and line:col for a syntax error).
  static YamlDocument from_file(const std::string& file);
  /// Parses TEXT as if it were the file named NAME (tests, sweeps).
  static YamlDocument from_string(const std::string& text, const std::string& name);

  /// Applies one `key.path=value` override; VALUE is read as YAML. Missing
  /// maps along the path are created; an index past a list's end or a path
  /// through a scalar is an error in DIAGNOSTICS (the reader reports unknown keys).
  /// LOCATION is where problems with the override's keys are reported
  /// (default "--set:1:COL", COL the column of VALUE in the assignment).
  void apply_override(const std::string& assignment, Diagnostics& diagnostics,
                      const std::string& location = {});

  const YAML::Node& root() const { return root_; }
  const std::string& file() const { return file_; }

  /// Remembers where the node for PATH sits (called by the reader).
  void record(const std::string& path, const YAML::Node& node);
  /// Remembers PATH at the character OFFSET (0-based) inside the string of
  /// the scalar NODE (an expression's error column). Exact for a scalar on
  /// one line: plain, single-quoted (a '' counts as the one ' it stands
  /// for), double-quoted with one-character escapes (\" \\ \n ...); for a
  /// \x, \u or \U escape before OFFSET or a scalar folded over lines, the
  /// scalar's own column (the mapping is not exact there).
  void record_inside(const std::string& path, const YAML::Node& node, int offset);
  /// "FILE:LINE:COL" of PATH, or of its nearest recorded ancestor, or "FILE:1:1".
  std::string locate(const std::string& path) const;
  /// One line a problem: "LOCATION: PATH: what (expected)".
  std::string format(const Diagnostic& diagnostic) const;

 private:
  YamlDocument(YAML::Node root, std::string file, std::string text)
      : root_(std::move(root)), file_(std::move(file)), text_(std::move(text)) {}

  YAML::Node root_;
  std::string file_;
  std::string text_;  ///< the parsed text (for record_inside)
  std::map<std::string, std::string> locations_;
  struct OverrideSource {
    std::string path;      // dotted key path the override set
    std::string location;  // where its problems are reported
  };
  std::vector<OverrideSource> overridden_;
};

/// Parses TEXT (named NAME in messages) as one YAML document without
/// aliases or anchors; InputError with FILE:LINE:COL otherwise. A text without
/// content (empty, blank or comments only) is an empty map; a document that is
/// null (`~`) stays null.
YAML::Node load_yaml(const std::string& text, const std::string& name);

/// The same for a value (a --set VALUE): a null value stays null, whatever the text.
YAML::Node load_yaml_value(const std::string& text, const std::string& name);

/// The whole of FILE (a regular file); InputError naming it otherwise.
std::string read_text_file(const std::string& file, const std::string& what);

/// Joins the formatted errors of DIAGNOSTICS, one a line.
std::string format_errors(const YamlDocument& document, const Diagnostics& diagnostics);

}  // namespace hocbf::config
