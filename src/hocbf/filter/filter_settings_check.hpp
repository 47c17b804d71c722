#pragma once
// The one place where the rules on filter.* settings live (the README's
// table says the same): every check that needs no system, barrier or state.
// validate_filter runs it first; the safety filter's constructor relies on it.
#include <string>

#include "hocbf/diagnostics.hpp"
#include "hocbf/filter/filter_settings.hpp"
#include "hocbf/filter/filter_types.hpp"

namespace hocbf::filter {

/// Checks F for a system of STATE_DIM states and INPUT_DIM inputs; false
/// (with the errors in D) when a rule is broken. Warns when epsilon is set but
/// unused.
bool check_filter_settings(const FilterSettings& f, int state_dim, int input_dim, Diagnostics& d);

}  // namespace hocbf::filter
