#pragma once
// Text from the user (a YAML value or key, a CSV cell, a file name, a --set
// argument) echoed in a message must not break "one line a problem" nor send
// control sequences to the terminal: control bytes are written as escapes.
#include <cstdio>
#include <string>

namespace hocbf {

/// TEXT with every C0 control byte and DEL written as \n, \r, \t or \xNN, and
/// every C1 control character (UTF-8 C2 80 to C2 9F) as \u00NN. Everything
/// else, backslashes included, is kept, so printable(printable(s)) ==
/// printable(s) and a message can be made printable at any stage.
inline std::string printable(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  char escape[8];
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7F) {
      std::snprintf(escape, sizeof escape, "\\x%02X", c);
      out += escape;
    } else if (c == 0xC2 && i + 1 < text.size() &&
               static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
               static_cast<unsigned char>(text[i + 1]) <= 0x9F) {
      std::snprintf(escape, sizeof escape, "\\u%04X", static_cast<unsigned char>(text[i + 1]));
      out += escape;
      ++i;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

}  // namespace hocbf
