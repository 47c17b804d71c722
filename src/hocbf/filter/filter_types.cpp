#include "hocbf/filter/filter_types.hpp"

#include <stdexcept>

namespace hocbf::filter {

const std::vector<FilterTypeInfo>& filter_types() {
  // The registration lines: one a filter type.
  static const std::vector<FilterTypeInfo> types = {
      {FilterType::kNone, "none", false, false, false, "", "no filter: u_perf clipped to the box"},
      {FilterType::kCbf, "cbf", true, true, false, "hocbf",
       "the CBF-QP (Ames et al.), relative degree 1"},
      {FilterType::kHocbf, "hocbf", true, false, false, "",
       "the HOCBF-QP (Xiao and Belta), any relative degree"},
      {FilterType::kMrCbf, "mr-cbf", true, true, true, "ho-mr-cbf",
       "the measurement-robust CBF (Dean et al., Cosner et al.), relative degree 1"},
      {FilterType::kHoMrCbf, "ho-mr-cbf", true, false, true, "",
       "the paper's high-order measurement-robust CBF, any relative degree"},
  };
  return types;
}

const FilterTypeInfo& filter_type_info(FilterType type) {
  for (const auto& t : filter_types()) {
    if (t.type == type) return t;
  }
  throw std::logic_error("filter type without a registry entry");
}

const FilterTypeInfo* find_filter_type(const std::string& name) {
  for (const auto& t : filter_types()) {
    if (name == t.name) return &t;
  }
  return nullptr;
}

}  // namespace hocbf::filter
