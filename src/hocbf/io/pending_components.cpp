// TEMPORARY placeholders so the runner and CLI build before the filter, MPC,
// integrator and sensing branches merge. Deleted at merge.
#include "hocbf/control/performance_controller.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/filter/safety_filter.hpp"
namespace hocbf {
namespace control {
void validate_controller(const config::Scenario&, config::Diagnostics&) {}
std::unique_ptr<PerformanceController> make_performance_controller(const config::Scenario&) {
  throw RuntimeFailure("pending");
}
}  // namespace control
namespace filter {
void validate_filter(const config::Scenario&, config::Diagnostics&) {}
std::unique_ptr<SafetyFilter> make_safety_filter(const config::Scenario&) { throw RuntimeFailure("pending"); }
}  // namespace filter
}  // namespace hocbf
