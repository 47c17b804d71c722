// Library version, set by CMake from the project version.
#include "hocbf/version.hpp"

namespace hocbf {
const char* version() { return HOCBF_VERSION; }
}  // namespace hocbf
