// The components of the expression systems of up to 8 states and 2 inputs
// (expression_entries.hpp).
#include "hocbf/systems/expression_entries_impl.hpp"

namespace hocbf::systems {
template SystemEntry expression_entry<8, 2>();
}  // namespace hocbf::systems
