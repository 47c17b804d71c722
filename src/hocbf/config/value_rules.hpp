#pragma once
// The value rules live in hocbf/value_rules.hpp (the components' settings
// checks use them too); config keeps its historical names.
#include "hocbf/value_rules.hpp"

namespace hocbf::config {
using hocbf::IntegerRule;
using hocbf::NumberRule;
namespace rules = hocbf::rules;
}  // namespace hocbf::config
