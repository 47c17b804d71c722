#pragma once
// The registry of safety filter types (filter.type): an enum value and one
// line in filter_types() say a type's name and what it needs; the reader, the
// validation, the outputs and the factory read it from there.
// docs/extending.md says how to add one.
#include <stdexcept>
#include <string>
#include <vector>

namespace hocbf::filter {

/// The types, in the registry's order.
enum class FilterType {
  kNone,
  kCbf,
  kHocbf,
  kMrCbf,
  kHoMrCbf,
  kInflated,
  kIssf,
  kTissf,
  kRcbf,
  kTrcbf
};

/// How a type changes the HOCBF condition F + G u >= 0 at the estimate
/// (docs/baselines.md): the last condition of the chain is
///   kNone:        F + G u                                   (cbf, hocbf; inflated: of h - shift)
///   kLipschitz:   F + G u - eps (L_sum + L_g ||u||)         (mr-cbf, ho-mr-cbf)
///   kIssf:        F + G u - ||G||^2 / eps_issf              (issf)
///   kTissf:       F + G u - ||G||^2 / eps(psi_{m-1})        (tissf)
///   kRcbf:        F + G u - (k1 ||G|| + k2 ||G||^2)         (rcbf)
///   kTrcbf:       F + G u - (k1 ||G|| + k2 ||G||^2) / eps(psi_{m-1})   (trcbf)
/// with eps(psi) = eps0 exp(beta psi).
enum class RobustTerm { kNone, kLipschitz, kIssf, kTissf, kRcbf, kTrcbf };

struct FilterTypeInfo {
  FilterType type;
  const char* name;     ///< filter.type in a scenario, and in outputs
  bool barriers;        ///< evaluates barriers (all but none)
  bool first_order;     ///< needs every barrier to have relative degree 1 (cbf, mr-cbf)
  bool robust;          ///< uses filter.epsilon and the Lipschitz constants
  const char* instead;  ///< the type to suggest when first_order does not fit
  const char* summary;  ///< one line for the README and --help
  RobustTerm term = RobustTerm::kNone;  ///< what the type subtracts from F + G u
  bool inflates = false;  ///< runs on the barriers shifted by filter.epsilon (inflated)

  /// Whether filter.epsilon means anything to the type: the one place that
  /// decides it (the validation's warning, the closed loop's eps).
  bool uses_epsilon() const { return robust || inflates; }
};

/// Every filter type, in the order the reader lists them.
inline const std::vector<FilterTypeInfo>& filter_types() {
  // The registration lines: one a filter type.
  static const std::vector<FilterTypeInfo> types = {
      {FilterType::kNone, "none", false, false, false, "", "no filter: u_perf clipped to the box"},
      {FilterType::kCbf, "cbf", true, true, false, "hocbf",
       "the CBF-QP (Ames et al.), relative degree 1"},
      {FilterType::kHocbf, "hocbf", true, false, false, "",
       "the HOCBF-QP (Xiao and Belta), any relative degree"},
      {FilterType::kMrCbf, "mr-cbf", true, true, true, "ho-mr-cbf",
       "the measurement-robust CBF (Dean et al., Cosner et al.), relative degree 1",
       RobustTerm::kLipschitz},
      {FilterType::kHoMrCbf, "ho-mr-cbf", true, false, true, "",
       "the paper's high-order measurement-robust CBF, any relative degree",
       RobustTerm::kLipschitz},
      {FilterType::kInflated, "inflated", true, false, false, "",
       "the HOCBF of every barrier made conservative by filter.epsilon (baseline)",
       RobustTerm::kNone, true},
      {FilterType::kIssf, "issf", true, false, false, "",
       "input-to-state safe HOCBF (Kolathaya and Ames), - ||G||^2 / filter.issf.epsilon",
       RobustTerm::kIssf},
      {FilterType::kTissf, "tissf", true, false, false, "",
       "tunable ISSf (Alan et al.), - ||G||^2 / (eps0 exp(beta psi_{m-1}))", RobustTerm::kTissf},
      {FilterType::kRcbf, "rcbf", true, false, false, "",
       "robustifying term without a known bound, - (k1 ||G|| + k2 ||G||^2)", RobustTerm::kRcbf},
      {FilterType::kTrcbf, "trcbf", true, false, false, "",
       "rcbf's term divided by eps0 exp(beta psi_{m-1})", RobustTerm::kTrcbf},
  };
  return types;
}

inline const FilterTypeInfo& filter_type_info(FilterType type) {
  for (const auto& t : filter_types()) {
    if (t.type == type) return t;
  }
  throw std::logic_error("filter type without a registry entry");
}

inline const FilterTypeInfo* find_filter_type(const std::string& name) {
  for (const auto& t : filter_types()) {
    if (name == t.name) return &t;
  }
  return nullptr;
}

/// The types that use filter.epsilon, in the registry's order, as prose:
/// "mr-cbf, ho-mr-cbf and inflated".
inline std::string filter_types_using_epsilon() {
  std::vector<std::string> names;
  for (const auto& t : filter_types()) {
    if (t.uses_epsilon()) names.emplace_back(t.name);
  }
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  }
  return out;
}

/// "none", "cbf", ...
inline const char* filter_type_name(FilterType type) { return filter_type_info(type).name; }

}  // namespace hocbf::filter
