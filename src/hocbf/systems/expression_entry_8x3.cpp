// The components of the expression systems of up to 8 states and 3 inputs
// (expression_entries.hpp).
#include "hocbf/systems/expression_entries_impl.hpp"

namespace hocbf::systems {
template SystemEntry expression_entry<8, 3>();
}  // namespace hocbf::systems
