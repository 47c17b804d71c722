#pragma once
// A scenario's barrier with the key path it came from, for messages.
#include <string>

#include "hocbf/barrier/barrier_kinds.hpp"

namespace hocbf::filter {

struct NamedBarrier {
  barrier::AnyBarrier barrier;
  std::string path;   ///< the key path, e.g. "obstacles.0"
  std::string label;  ///< for prose, e.g. "obstacle 0"
};

}  // namespace hocbf::filter
