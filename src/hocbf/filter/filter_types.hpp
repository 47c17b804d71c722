#pragma once
// The registry of safety filter types (filter.type): one line a type in
// filter_types.cpp says its name and what it needs, and the reader, the
// validation, the outputs and the factory read it from there. docs/extending.md
// says how to add one.
#include <string>
#include <vector>

#include "hocbf/filter/filter_settings.hpp"

namespace hocbf::filter {

struct FilterTypeInfo {
  FilterType type;
  const char* name;   ///< filter.type in a scenario, and in outputs
  bool barriers;      ///< evaluates barriers (all but none)
  bool first_order;   ///< needs every barrier to have relative degree 1 (cbf, mr-cbf)
  bool robust;        ///< uses filter.epsilon and the Lipschitz constants
  const char* instead;  ///< the type to suggest when first_order does not fit
  const char* summary;  ///< one line for the README and --help
};

/// Every filter type, in the order the reader lists them.
const std::vector<FilterTypeInfo>& filter_types();
/// The entry of TYPE.
const FilterTypeInfo& filter_type_info(FilterType type);
/// The entry named NAME, or null.
const FilterTypeInfo* find_filter_type(const std::string& name);
/// "none", "cbf", ...
inline const char* filter_type_name(FilterType type) { return filter_type_info(type).name; }

}  // namespace hocbf::filter
