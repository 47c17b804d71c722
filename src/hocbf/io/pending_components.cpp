// TEMPORARY placeholders so the runner and CLI build before the filter, MPC,
// integrator and sensing branches merge. Deleted at merge.
#include "hocbf/errors.hpp"
#include "hocbf/filter/safety_filter.hpp"
namespace hocbf {
namespace filter {
void validate_filter(const config::Scenario&, config::Diagnostics&) {}
std::unique_ptr<SafetyFilter> make_safety_filter(const config::Scenario&) { throw RuntimeFailure("pending"); }
}  // namespace filter
}  // namespace hocbf
