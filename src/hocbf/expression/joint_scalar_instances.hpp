#pragma once
// run_joint (joint_program.hpp) for the scalars of scalar_instances.hpp,
// compiled once in the expression layer (scalar_instances_*.cpp) for the
// same reason as run(). Included at the end of joint_program.hpp.
#include "hocbf/expression/scalar_instances.hpp"

#define HOCBF_EXPRESSION_RUN_JOINT_SIGNATURE(S)                                            \
  void hocbf::expression::detail::run_joint<S>(const hocbf::expression::JointProgram&,     \
                                               const hocbf::expression::Variables<S>&, S*, \
                                               const std::int32_t*);
#define HOCBF_EXPRESSION_EXTERN_RUN_JOINT(S) extern template HOCBF_EXPRESSION_RUN_JOINT_SIGNATURE(S)
#define HOCBF_EXPRESSION_INSTANTIATE_RUN_JOINT(S) template HOCBF_EXPRESSION_RUN_JOINT_SIGNATURE(S)

#ifndef HOCBF_EXPRESSION_INSTANTIATING
HOCBF_EXPRESSION_SCALARS_DUAL(HOCBF_EXPRESSION_EXTERN_RUN_JOINT)
HOCBF_EXPRESSION_SCALARS_MULTI(HOCBF_EXPRESSION_EXTERN_RUN_JOINT)
HOCBF_EXPRESSION_SCALARS_AD(HOCBF_EXPRESSION_EXTERN_RUN_JOINT)
HOCBF_EXPRESSION_SCALARS_AD2(HOCBF_EXPRESSION_EXTERN_RUN_JOINT)
#endif
