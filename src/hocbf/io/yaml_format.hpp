#pragma once
// Flow-style YAML pieces shared by the output files (summary.yaml, bound_map.yaml).
#include <string>
#include <vector>

#include "hocbf/config/scenario.hpp"
#include "hocbf/io/number_format.hpp"

namespace hocbf::io {

/// [a, b, ...]
inline std::string yaml_list(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i)
    out += std::string(i ? ", " : "") + format_yaml_number(values[i]);
  return out + "]";
}

/// [[xo, yo, D], ...]; a moving obstacle [xo, yo, D, vx, vy] (its centre at
/// t = 0 and its velocity), a static one as before.
inline std::string yaml_obstacles(const std::vector<config::Obstacle>& obstacles) {
  std::string out = "[";
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const auto& o = obstacles[i];
    out += std::string(i ? ", " : "") +
           (o.moving()
                ? yaml_list({o.center.x(), o.center.y(), o.radius, o.velocity.x(), o.velocity.y()})
                : yaml_list({o.center.x(), o.center.y(), o.radius}));
  }
  return out + "]";
}

/// TEXT as a double-quoted YAML scalar: always a string, whatever its
/// characters ("1", "true" and "~" stay strings); \\ and \" escaped, a
/// newline and a tab as \n and \t, other control characters as \xNN, UTF-8
/// as it is. summary.yaml and the Python module's YAML writer use it.
inline std::string yaml_quoted(const std::string& text) {
  static const char* const kHex = "0123456789abcdef";
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

/// [kind, ...]: the kinds of a scenario's `barriers:` list, in order; an
/// expression barrier as {type: expression, h: "TEXT"} (its h as written,
/// parameters under parameters: {name: value}).
inline std::string yaml_barrier_kinds(const std::vector<barrier::BarrierSpec>& barriers) {
  std::string out = "[";
  for (std::size_t i = 0; i < barriers.size(); ++i) {
    const auto& b = barriers[i];
    out += i ? ", " : "";
    if (b.type != "expression" || b.values.names.count("h") == 0) {
      out += b.type;
      continue;
    }
    out += "{type: expression, h: " + yaml_quoted(b.values.name("h"));
    const auto parameters = b.values.table("parameters");
    if (!parameters.empty()) {
      out += ", parameters: {";
      for (std::size_t k = 0; k < parameters.size(); ++k)
        out +=
            (k ? ", " : "") + parameters[k].first + ": " + format_yaml_number(parameters[k].second);
      out += "}";
    }
    out += "}";
  }
  return out + "]";
}

}  // namespace hocbf::io
