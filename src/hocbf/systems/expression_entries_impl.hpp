#pragma once
// The definition of expression_entry<NX, NU>(), included by the one file of
// each pair (expression_entry_NXxNU.cpp) and nowhere else.
#include <string>

#include "hocbf/model/expression_system.hpp"
#include "hocbf/systems/expression_entries.hpp"
#include "hocbf/systems/system_components.hpp"

namespace hocbf::systems {

template <int NX, int NU>
SystemEntry expression_entry() {
  return make_entry<model::ExpressionSystemT<NX, NU>>(
      "a system written as expressions: up to " + std::to_string(NX) + " states, " +
      std::to_string(NU) + " input" + (NU == 1 ? "" : "s"));
}

}  // namespace hocbf::systems
