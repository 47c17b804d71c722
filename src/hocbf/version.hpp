#pragma once
namespace hocbf {
/// The project version, e.g. "0.1.0".
const char* version();
}  // namespace hocbf
