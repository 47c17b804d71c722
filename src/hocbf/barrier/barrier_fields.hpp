#pragma once
// How a barrier kind describes its parameters, so that one generic reader
// (config/) turns `barriers: [{type: KIND, ...}]` into values and the kind
// itself checks and builds from them (barrier_kinds.hpp). A kind never sees
// YAML.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hocbf/model/variable_info.hpp"

namespace hocbf::barrier {

enum class FieldType {
  kNumber,     ///< one finite number
  kVector2,    ///< [a, b], two finite numbers
  kStateName,  ///< the name of one of the system's states
  /// An expression's text (expression/parser.hpp), kept in FieldValues::names;
  /// the reader reports the kind's errors in it at the column inside the text.
  kExpression,
  /// {name: number, ...}: named numbers (FieldValues::tables), in file order.
  kNamedNumbers,
};

struct FieldInfo {
  std::string name;
  FieldType type = FieldType::kNumber;
  std::string unit;
  model::ParameterRule rule = model::ParameterRule::kAny;  ///< for every number of the field
  bool required = true;
  std::vector<double> default_value;  ///< when not required (numbers)
  std::string meaning;
};

/// What the reader found: numbers by field name, state names by field name.
struct FieldValues {
  std::map<std::string, std::vector<double>> numbers;
  std::map<std::string, std::string> names;
  std::map<std::string, std::vector<std::pair<std::string, double>>> tables;

  bool has(const std::string& field) const {
    return numbers.count(field) != 0 || names.count(field) != 0 || tables.count(field) != 0;
  }
  double number(const std::string& field) const { return numbers.at(field).at(0); }
  const std::vector<double>& vector(const std::string& field) const { return numbers.at(field); }
  const std::string& name(const std::string& field) const { return names.at(field); }
  /// A kNamedNumbers field (empty when absent).
  std::vector<std::pair<std::string, double>> table(const std::string& field) const {
    const auto it = tables.find(field);
    return it == tables.end() ? std::vector<std::pair<std::string, double>>{} : it->second;
  }
};

/// A kind's refusal to build: the field it concerns (empty for the entry as a
/// whole), what is wrong and what was expected.
struct BuildError {
  std::string field;
  std::string what;
  std::string expected;
  /// For a kExpression field: the 0-based column inside its text the error
  /// points at (-1: the field as a whole). For a kNamedNumbers field: the
  /// index of the entry (-1: the field as a whole).
  int column = -1;
};

/// One barrier as a scenario writes it: its kind and its values.
struct BarrierSpec {
  std::string type;
  FieldValues values;
};

}  // namespace hocbf::barrier
