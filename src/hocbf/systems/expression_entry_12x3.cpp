// The components of the expression systems of up to 12 states and 3 inputs
// (expression_entries.hpp).
#include "hocbf/systems/expression_entries_impl.hpp"

namespace hocbf::systems {
template SystemEntry expression_entry<12, 3>();
}  // namespace hocbf::systems
