#pragma once
// The definition of expression_entries_with_states<NX>(), included by the
// one file of each NX (expression_entries_NN.cpp) and nowhere else.
#include <string>
#include <utility>
#include <vector>

#include "hocbf/model/expression_system.hpp"
#include "hocbf/systems/expression_entries.hpp"
#include "hocbf/systems/system_components.hpp"

namespace hocbf::systems {

namespace detail {
template <int NX, int... NU>
std::vector<SystemEntry> expression_entries(std::integer_sequence<int, NU...>) {
  std::vector<SystemEntry> out;
  (out.push_back(make_entry<model::ExpressionSystemT<NX, NU + 1>>(
       "a system written as expressions: up to " + std::to_string(NX) + " states, " +
       std::to_string(NU + 1) + " input" + (NU == 0 ? "" : "s"))),
   ...);
  return out;
}
}  // namespace detail

template <int NX>
std::vector<SystemEntry> expression_entries_with_states() {
  return detail::expression_entries<NX>(std::make_integer_sequence<int, kMaxInputDim>{});
}

}  // namespace hocbf::systems
