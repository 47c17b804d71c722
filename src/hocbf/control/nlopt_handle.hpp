#pragma once
// Owns one nlopt_opt (RAII): created once with the controller, destroyed with it.
#include <nlopt.h>

#include <memory>
#include <type_traits>

namespace hocbf::control {

struct NloptDeleter {
  void operator()(nlopt_opt opt) const noexcept { nlopt_destroy(opt); }
};

using NloptHandle = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, NloptDeleter>;

}  // namespace hocbf::control
