#pragma once
// The diagnostics live in hocbf/diagnostics.hpp (every component's settings
// check reports into them); config keeps its historical names.
#include "hocbf/diagnostics.hpp"

namespace hocbf::config {
using hocbf::Diagnostic;
using hocbf::Diagnostics;
}  // namespace hocbf::config
