// The components of the expression systems of up to 12 states and 2 inputs
// (expression_entries.hpp).
#include "hocbf/systems/expression_entries_impl.hpp"

namespace hocbf::systems {
template SystemEntry expression_entry<12, 2>();
}  // namespace hocbf::systems
