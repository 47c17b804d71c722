#pragma once
// Text from the user (a YAML value or key, a CSV cell, a file name, a --set
// argument) echoed in a message must not break "one line a problem" nor send
// control sequences to the terminal: control bytes are written as escapes.
#include <cstdio>
#include <string>

namespace hocbf {

/// TEXT with every C0 control byte and DEL written as \n, \r, \t or \xNN,
/// every C1 control character (UTF-8 C2 80 to C2 9F) as \u00NN, and the
/// line and paragraph separators U+2028 and U+2029 (E2 80 A8, E2 80 A9: line
/// breaks to many terminals, editors and JSON/JavaScript readers) as \u2028
/// and \u2029. Everything else, backslashes included, is kept, so
/// printable(printable(s)) == printable(s) and a message can be made
/// printable at any stage.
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
    } else if (c == 0xE2 && i + 2 < text.size() &&
               static_cast<unsigned char>(text[i + 1]) == 0x80 &&
               (static_cast<unsigned char>(text[i + 2]) == 0xA8 ||
                static_cast<unsigned char>(text[i + 2]) == 0xA9)) {
      out += static_cast<unsigned char>(text[i + 2]) == 0xA8 ? "\\u2028" : "\\u2029";
      i += 2;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

/// The most characters of one user-given value or key that a message echoes
/// (README, "Command line"): a longer one is cut there and ends in "...", so
/// that a 100 MB scalar makes a short line, not a 100 MB one.
inline constexpr std::size_t kMaxEchoedChars = 100;

/// TEXT cut after its first kMaxEchoedChars characters (UTF-8 code points,
/// so no character is split) with "..." appended; TEXT itself when shorter.
inline std::string shortened(const std::string& text) {
  std::size_t chars = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    // A byte 10xxxxxx continues a character; any other starts one.
    if ((static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) continue;
    if (chars == kMaxEchoedChars) return text.substr(0, i) + "...";
    ++chars;
  }
  return text;
}

}  // namespace hocbf
