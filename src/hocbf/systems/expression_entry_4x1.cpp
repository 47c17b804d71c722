// The components of the expression systems of up to 4 states and 1 input
// (expression_entries.hpp).
#include "hocbf/systems/expression_entries_impl.hpp"

namespace hocbf::systems {
template SystemEntry expression_entry<4, 1>();
}  // namespace hocbf::systems
