#pragma once
// What every fuzz target checks of an outcome, whatever the input: bad input
// is an InputError and nothing else escapes; its message is one line a
// problem, each line starting with "FILE:LINE:COL: " (or "--set:1:COL: ")
// and holding no control byte. A broken invariant aborts, which libFuzzer
// reports as a crash and the replay (replay_main.cpp) as a failed test.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>
#include <vector>

#include "hocbf/errors.hpp"
#include "hocbf/printable_text.hpp"

namespace hocbf::fuzz {

[[noreturn]] inline void fail(const std::string& what, const std::string& detail) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n  %s\n", what.c_str(),
               printable(detail).c_str());
  std::fflush(stderr);
  std::abort();
}

/// True when LINE starts with "NAME:LINE:COL: " for one of NAMES, LINE and
/// COL positive decimal integers, and has something after it.
inline bool has_location(const std::string& line, const std::vector<std::string>& names) {
  for (const auto& name : names) {
    if (line.compare(0, name.size() + 1, name + ":") != 0) continue;
    std::size_t i = name.size() + 1;
    bool ok = true;
    for (int field = 0; field < 2 && ok; ++field) {
      const std::size_t digits = i;
      while (i < line.size() && line[i] >= '0' && line[i] <= '9') ++i;
      ok = i > digits && line[digits] != '0' && i < line.size() && line[i] == ':';
      ++i;
    }
    if (ok && i + 1 < line.size() && line[i] == ' ') return true;
  }
  return false;
}

/// Checks an InputError's MESSAGE: EXPECTED_LINES lines (0: one or more),
/// each located in one of NAMES, none with a control byte.
inline void check_message(const std::string& message, const std::vector<std::string>& names,
                          std::size_t expected_lines = 0) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= message.size()) {
    const std::size_t end = message.find('\n', start);
    lines.push_back(message.substr(start, end == std::string::npos ? end : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  if (expected_lines != 0 && lines.size() != expected_lines) {
    fail("the message has " + std::to_string(lines.size()) + " lines for " +
             std::to_string(expected_lines) + " problems",
         message);
  }
  for (const auto& line : lines) {
    for (unsigned char c : line) {
      if (c < 0x20 || c == 0x7F) fail("a control byte in a message line", line);
    }
    if (!has_location(line, names)) fail("a message line without FILE:LINE:COL: ", line);
  }
}

/// Runs FN; an InputError is a normal outcome whose message CHECK examines,
/// any other exception breaks the contract.
template <class Fn, class Check>
void expect_input_errors_only(Fn&& fn, Check&& check) {
  try {
    fn();
  } catch (const InputError& e) {
    check(std::string(e.what()));
  } catch (const std::exception& e) {
    fail(std::string("an exception other than InputError escaped: ") + typeid(e).name(), e.what());
  } catch (...) {
    fail("a non-standard exception escaped", "");
  }
}

}  // namespace hocbf::fuzz
