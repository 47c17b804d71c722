#pragma once
// How a barrier kind describes its parameters, so that one generic reader
// (config/) turns `barriers: [{type: KIND, ...}]` into values and the kind
// itself checks and builds from them (barrier_kinds.hpp). A kind never sees
// YAML.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hocbf/model/variable_info.hpp"

namespace hocbf::barrier {

enum class FieldType {
  kNumber,     ///< one finite number
  kVector2,    ///< [a, b], two finite numbers
  kStateName,  ///< the name of one of the system's states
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

  bool has(const std::string& field) const {
    return numbers.count(field) != 0 || names.count(field) != 0;
  }
  double number(const std::string& field) const { return numbers.at(field).at(0); }
  const std::vector<double>& vector(const std::string& field) const { return numbers.at(field); }
  const std::string& name(const std::string& field) const { return names.at(field); }
};

/// A kind's refusal to build: the field it concerns (empty for the entry as a
/// whole), what is wrong and what was expected.
struct BuildError {
  std::string field;
  std::string what;
  std::string expected;
};

/// One barrier as a scenario writes it: its kind and its values.
struct BarrierSpec {
  std::string type;
  FieldValues values;
};

}  // namespace hocbf::barrier
