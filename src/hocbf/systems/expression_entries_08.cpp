// The expression systems of up to 8 states (expression_entries.hpp).
#include "hocbf/systems/expression_entries_impl.hpp"

namespace hocbf::systems {
template std::vector<SystemEntry> expression_entries_with_states<8>();
}  // namespace hocbf::systems
