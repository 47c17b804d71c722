// The evaluator for the scalars of HOCBF_EXPRESSION_SCALARS_DUAL (scalar_instances.hpp).
#define HOCBF_EXPRESSION_INSTANTIATING
#include "hocbf/expression/evaluator.hpp"

HOCBF_EXPRESSION_SCALARS_DUAL(HOCBF_EXPRESSION_INSTANTIATE_RUN)
