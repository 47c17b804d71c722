#pragma once
// Owns one nlopt_opt (RAII), shared by the MPC and the safety filter: each
// creates its NLopt problems once and destroys them with itself.
#include <nlopt.h>

#include <memory>
#include <string>
#include <type_traits>

#include "hocbf/errors.hpp"

namespace hocbf {

struct NloptDeleter {
  void operator()(nlopt_opt opt) const noexcept { nlopt_destroy(opt); }
};

using NloptHandle = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, NloptDeleter>;

/// nlopt_create, owned; RuntimeFailure naming WHO when NLopt cannot create it.
inline NloptHandle make_nlopt(nlopt_algorithm algorithm, unsigned dimension,
                              const std::string& who) {
  NloptHandle handle(nlopt_create(algorithm, dimension));
  if (!handle) throw RuntimeFailure("nlopt_create failed for the " + who);
  return handle;
}

}  // namespace hocbf
