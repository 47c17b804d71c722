// The expression systems of up to 4 states (expression_entries.hpp).
#include "hocbf/systems/expression_entries_impl.hpp"

namespace hocbf::systems {
template std::vector<SystemEntry> expression_entries_with_states<4>();
}  // namespace hocbf::systems
