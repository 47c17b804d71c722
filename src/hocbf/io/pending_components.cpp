// TEMPORARY placeholders so the runner and CLI build before the filter, MPC,
// integrator and sensing branches merge. Deleted at merge.
#include "hocbf/control/performance_controller.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/filter/safety_filter.hpp"
#include "hocbf/sensing/sensing_model.hpp"
#include "hocbf/sim/cvode_integrator.hpp"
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
namespace sensing {
std::unique_ptr<SensingModel> make_sensing_model(const config::Scenario&) { throw RuntimeFailure("pending"); }
}  // namespace sensing
namespace sim {
struct CvodeIntegrator::Impl {};
CvodeIntegrator::CvodeIntegrator(const config::SimulationConfig&, std::vector<config::Obstacle>) {}
CvodeIntegrator::~CvodeIntegrator() = default;
const SegmentResult& CvodeIntegrator::advance(double, double, const Eigen::Ref<const State>&, const Eigen::Ref<const Input>&) { throw RuntimeFailure("pending"); }
}  // namespace sim
}  // namespace hocbf
