#pragma once
// No bound object is used unconstructed. `hocbf.SafetyFilter.__new__(
// hocbf.SafetyFilter)` makes an instance whose __init__ never ran: no C++
// object, a null value pointer. pybind11 (2.10, Debian's) passes it on to a
// method bound as a member function pointer as `this == nullptr` (a crash) and
// to a lambda taking a reference as a RuntimeError, or, through a holder, a
// RuntimeError about holders. Here every load of a class declared with
// HOCBF_PYTHON_CONSTRUCTED_ONLY (as self, as an argument, through its
// shared_ptr holder) first checks that its holder was constructed, which only
// __init__ does, and raises TypeError otherwise: one check for every method,
// property and function that takes the class, in the caster, not in each
// method.
#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <type_traits>
#include <typeinfo>

namespace hocbf::python {

/// How a user makes a T (the TypeError's advice): specialised by the macros.
template <class T>
const char* constructed_by();

/// Throws TypeError when SRC is an instance of the bound class TYPE whose
/// C++ object was never constructed; MADE_BY says how one is made. Anything
/// else is left to pybind11's own load (None, other types: the usual
/// "incompatible function arguments").
inline void require_constructed(pybind11::handle src, const std::type_info& type,
                                const char* made_by) {
  namespace detail = pybind11::detail;
  detail::type_info* bound = detail::get_type_info(type);
  if (bound == nullptr || !src || !PyObject_TypeCheck(src.ptr(), bound->type)) return;
  auto* inst = reinterpret_cast<detail::instance*>(src.ptr());
  const detail::value_and_holder v_h = inst->get_value_and_holder(bound, false);
  if (v_h.inst != nullptr && v_h.holder_constructed()) return;
  const std::string name = bound->type->tp_name;
  throw pybind11::type_error(name + ": the object was never initialised (__new__ without " +
                             "__init__); make one with " + made_by);
}

/// type_caster_base<T> (T as self, T&, T*) with the check first.
template <class T>
class ConstructedCaster : public pybind11::detail::type_caster_base<T> {
 public:
  bool load(pybind11::handle src, bool convert) {
    require_constructed(src, typeid(T), constructed_by<T>());
    return pybind11::detail::type_caster_base<T>::load(src, convert);
  }
};

/// The shared_ptr holder's caster (an argument of type std::shared_ptr<T>)
/// with the check first.
template <class T, class Holder>
class ConstructedHolderCaster : public pybind11::detail::copyable_holder_caster<T, Holder> {
 public:
  bool load(pybind11::handle src, bool convert) {
    require_constructed(src, typeid(T), constructed_by<std::remove_const_t<T>>());
    return pybind11::detail::copyable_holder_caster<T, Holder>::load(src, convert);
  }
};

}  // namespace hocbf::python

/// After the definition of the bound class TYPE (fully qualified), before any
/// binding code of the translation unit, at global scope: every load of TYPE
/// checks that it was constructed. MADE_BY: how a user makes one (text).
#define HOCBF_PYTHON_CONSTRUCTED_ONLY(TYPE, MADE_BY)                            \
  namespace hocbf::python {                                                     \
  template <>                                                                   \
  inline const char* constructed_by<TYPE>() {                                   \
    return MADE_BY;                                                             \
  }                                                                             \
  }                                                                             \
  namespace pybind11::detail {                                                  \
  template <>                                                                   \
  class type_caster<TYPE> : public ::hocbf::python::ConstructedCaster<TYPE> {}; \
  }                                                                             \
  static_assert(true, "a semicolon after the macro")

/// The same for a class held by std::shared_ptr: also the loads of
/// std::shared_ptr<TYPE> and std::shared_ptr<const TYPE>.
#define HOCBF_PYTHON_CONSTRUCTED_ONLY_SHARED(TYPE, MADE_BY)                                        \
  HOCBF_PYTHON_CONSTRUCTED_ONLY(TYPE, MADE_BY);                                                    \
  namespace pybind11::detail {                                                                     \
  template <>                                                                                      \
  class type_caster<std::shared_ptr<TYPE>>                                                         \
      : public ::hocbf::python::ConstructedHolderCaster<TYPE, std::shared_ptr<TYPE>> {};           \
  template <>                                                                                      \
  class type_caster<std::shared_ptr<const TYPE>>                                                   \
      : public ::hocbf::python::ConstructedHolderCaster<const TYPE, std::shared_ptr<const TYPE>> { \
  };                                                                                               \
  }                                                                                                \
  static_assert(true, "a semicolon after the macro")
