#include "hocbf/config/scenario.hpp"

#include "hocbf/model/unicycle.hpp"

namespace hocbf::config {

Scenario::Scenario()
    : system(std::make_shared<const model::SystemModel<model::Unicycle>>(std::vector<double>{})) {}

}  // namespace hocbf::config
