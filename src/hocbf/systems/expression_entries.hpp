#pragma once
// The registry entries of the expression systems (model/expression_system.hpp):
// ExpressionSystemT<NX, NU> with every component, for NX each state capacity
// (model::kExpressionStateCapacities) and NU in 1..kMaxInputDim. The
// components are compiled once per pair, each pair in its own file
// (expression_entry_NXxNU.cpp), which a parallel build compiles side by side
// (and each within a compiler's memory: all of one capacity in one file took
// several GB).
#include <vector>

#include "hocbf/systems/system_registry.hpp"

namespace hocbf::systems {

/// The entry of capacity NX and NU inputs (defined in expression_entry_NXxNU.cpp).
template <int NX, int NU>
SystemEntry expression_entry();

/// Every expression system entry, by capacity, then inputs
/// (find_expression_system picks one).
const std::vector<SystemEntry>& expression_system_entries();

}  // namespace hocbf::systems
