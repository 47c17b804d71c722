#pragma once
// The registry entries of the expression systems (model/expression_system.hpp):
// ExpressionSystemT<NX, NU> with every component, for NX each state capacity
// (model::kExpressionStateCapacities) and NU in 1..kMaxInputDim. The
// components are compiled once per pair, so the pairs are spread over one
// file per capacity (expression_entries_NN.cpp), which a parallel build
// compiles side by side.
#include <vector>

#include "hocbf/systems/system_registry.hpp"

namespace hocbf::systems {

/// The entries of capacity NX and 1..kMaxInputDim inputs, in that order
/// (defined in expression_entries_NN.cpp).
template <int NX>
std::vector<SystemEntry> expression_entries_with_states();

/// Every expression system entry, by capacity, then inputs
/// (find_expression_system picks one).
const std::vector<SystemEntry>& expression_system_entries();

}  // namespace hocbf::systems
