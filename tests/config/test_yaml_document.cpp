// The YAML layer under every reader: one document, stuck parses refused
// rather than looped on, and messages that stay one line whatever the user's
// text holds.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "../support/watchdog.hpp"
#include "hocbf/config/scenario_reader.hpp"
#include "hocbf/config/yaml_document.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/printable_text.hpp"

namespace hocbf::config {
namespace {

// The InputError message of load_yaml(TEXT), or "" when it parses; fails the
// test (and ends the program) if the parse does not return.
std::string load_error(const std::string& text, const std::string& name = "t.yaml") {
  std::string message;
  hocbf::testing::within_seconds(10, "load_yaml of '" + text + "'", [&] {
    try {
      load_yaml(text, name);
    } catch (const InputError& e) {
      message = e.what();
    }
  });
  return message;
}

TEST(LoadYaml, AStrayCommaIsMalformedNotAHang) {
  // yaml-cpp 0.7 reports these as new empty documents forever (its issue 1040).
  EXPECT_EQ(load_error(","),
            "t.yaml:1:1: (document): malformed YAML: unexpected ',' (a YAML mapping)");
  EXPECT_EQ(load_error("[1],"),
            "t.yaml:1:4: (document): malformed YAML: unexpected ',' (a YAML mapping)");
  EXPECT_EQ(load_error("- 1\n,"),
            "t.yaml:2:1: (document): malformed YAML: unexpected ',' (a YAML mapping)");
  for (const char* text : {"\"x\",", "!t ,", "&a ,", "{a: 1},"}) {
    EXPECT_NE(load_error(text).find("malformed YAML: unexpected ','"), std::string::npos) << text;
  }
  // After a block map yaml-cpp itself refuses it.
  EXPECT_NE(load_error("a: [1]\n,\n").find("t.yaml:2:1: (document): malformed YAML"),
            std::string::npos);
}

TEST(LoadYaml, ASecondDocumentIsStillReportedAsOne) {
  EXPECT_EQ(load_error("a: 1\n---\nb: 2\n"),
            "t.yaml:2:1: (document): a second YAML document (one document a file)");
  EXPECT_EQ(load_error("a: 1\n...\nb: 2\n"),
            "t.yaml:3:1: (document): a second YAML document (one document a file)");
  EXPECT_EQ(load_error("--- \n---\n"),
            "t.yaml:2:1: (document): a second YAML document (one document a file)");
}

TEST(LoadYaml, OneDocumentWithOrWithoutMarkersParses) {
  for (const char* text : {"", "# only a comment\n", "---\n", "---\na: 1\n", "a: 1\n...\n",
                           "%YAML 1.2\n---\na: [1, 2]\n"}) {
    EXPECT_EQ(load_error(text), "") << text;
    EXPECT_TRUE(load_yaml(text, "t.yaml").IsMap()) << text;
  }
}

TEST(YamlDocument, AnOverrideValueWithAStrayCommaIsAnError) {
  for (const char* assignment : {"filter.epsilon=,", "filter.epsilon=[1],", "filter.type=!t ,"}) {
    YamlDocument doc = YamlDocument::from_string("filter: {epsilon: 1}\n", "t.yaml");
    Diagnostics diagnostics;
    hocbf::testing::within_seconds(10, std::string("--set ") + assignment,
                                   [&] { doc.apply_override(assignment, diagnostics); });
    ASSERT_EQ(diagnostics.errors().size(), 1u) << assignment;
    EXPECT_NE(format_errors(doc, diagnostics).find("is not valid YAML"), std::string::npos);
  }
}

std::string read_errors(const std::string& text, const std::string& name = "t.yaml") {
  YamlDocument doc = YamlDocument::from_string(text, name);
  Diagnostics diagnostics;
  read_scenario(doc, diagnostics);
  return format_errors(doc, diagnostics);
}

TEST(YamlDocument, EchoedValuesAndKeysStayOnOneLine) {
  // A quoted value holding a newline: one line, the newline written as \n.
  const std::string value = read_errors("filter: {type: \"ho\\ncbf\"}\n");
  EXPECT_EQ(
      value,
      "t.yaml:1:16: filter.type: unknown value the quoted string 'ho\\ncbf' (one of none, cbf, "
      "hocbf, mr-cbf, ho-mr-cbf, inflated, issf, tissf, rcbf, trcbf)");
  // Control bytes in a key (a terminal escape) and a carriage return.
  const std::string key = read_errors("filter: {\"ep\\esilon\": 1}\n\"a\\rb\": 2\n");
  EXPECT_EQ(std::count(key.begin(), key.end(), '\n'), 1) << key;
  EXPECT_NE(key.find("filter.ep\\x1Bsilon: unknown key"), std::string::npos) << key;
  EXPECT_NE(key.find("a\\rb: unknown key"), std::string::npos) << key;
  EXPECT_EQ(key.find('\x1b'), std::string::npos);
  EXPECT_EQ(key.find('\r'), std::string::npos);
}

TEST(YamlDocument, AFileNameWithANewlineStaysOnOneLine) {
  EXPECT_EQ(load_error("[1", "a\nb.yaml").find("a\\nb.yaml:1:"), 0u);
  EXPECT_EQ(read_errors("simulation: {duration: -1}\n", "a\nb.yaml"),
            "a\\nb.yaml:1:24: simulation.duration: out of range, found '-1' (a finite number > 0)");
}

TEST(Printable, EscapesControlBytesOnlyAndIsIdempotent) {
  EXPECT_EQ(printable("plain ASCII, backslash \\ and UTF-8 \xc3\xa9"),
            "plain ASCII, backslash \\ and UTF-8 \xc3\xa9");
  EXPECT_EQ(printable(std::string("a\nb\rc\td\x01\x7f", 9)), "a\\nb\\rc\\td\\x01\\x7F");
  EXPECT_EQ(printable(std::string("\0", 1)), "\\x00");
  EXPECT_EQ(printable("next line \xc2\x85, CSI \xc2\x9b"), "next line \\u0085, CSI \\u009B");
  const std::string once = printable("x\ny\x1b");
  EXPECT_EQ(printable(once), once);
}

}  // namespace
}  // namespace hocbf::config
