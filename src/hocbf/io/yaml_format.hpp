#pragma once
// Flow-style YAML pieces shared by the output files (summary.yaml, bound_map.yaml).
#include <string>
#include <vector>

#include "hocbf/config/scenario.hpp"
#include "hocbf/io/number_format.hpp"

namespace hocbf::io {

/// [a, b, ...]
inline std::string yaml_list(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i)
    out += std::string(i ? ", " : "") + format_yaml_number(values[i]);
  return out + "]";
}

/// [[xo, yo, D], ...]; a moving obstacle [xo, yo, D, vx, vy] (its centre at
/// t = 0 and its velocity), a static one as before.
inline std::string yaml_obstacles(const std::vector<config::Obstacle>& obstacles) {
  std::string out = "[";
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const auto& o = obstacles[i];
    out += std::string(i ? ", " : "") +
           (o.moving()
                ? yaml_list({o.center.x(), o.center.y(), o.radius, o.velocity.x(), o.velocity.y()})
                : yaml_list({o.center.x(), o.center.y(), o.radius}));
  }
  return out + "]";
}

/// [kind, ...]: the kinds of a scenario's `barriers:` list, in order.
inline std::string yaml_barrier_kinds(const std::vector<barrier::BarrierSpec>& barriers) {
  std::string out = "[";
  for (std::size_t i = 0; i < barriers.size(); ++i) out += (i ? ", " : "") + barriers[i].type;
  return out + "]";
}

}  // namespace hocbf::io
