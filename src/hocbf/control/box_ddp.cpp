// The one instantiation of the MPC problem and of box DDP for each shipped
// system (box_ddp.hpp declares them extern).
#include "hocbf/control/box_ddp.hpp"

namespace hocbf::control {
template class MpcProblemT<model::Unicycle>;
template class MpcProblemT<model::DoubleIntegrator>;
template class MpcProblemT<model::DubinsCar>;
template class MpcProblemT<model::AdaptiveCruise>;
template class BoxDdpT<model::Unicycle>;
template class BoxDdpT<model::DoubleIntegrator>;
template class BoxDdpT<model::DubinsCar>;
template class BoxDdpT<model::AdaptiveCruise>;
}  // namespace hocbf::control
