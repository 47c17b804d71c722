// The components of the expression systems of up to 12 states and 4 inputs
// (expression_entries.hpp).
#include "hocbf/systems/expression_entries_impl.hpp"

namespace hocbf::systems {
template SystemEntry expression_entry<12, 4>();
}  // namespace hocbf::systems
