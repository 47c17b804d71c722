// The evaluator for the scalars of HOCBF_EXPRESSION_SCALARS_AD (scalar_instances.hpp).
#define HOCBF_EXPRESSION_INSTANTIATING
#include "hocbf/expression/evaluator.hpp"
#include "hocbf/expression/joint_program.hpp"

HOCBF_EXPRESSION_SCALARS_AD(HOCBF_EXPRESSION_INSTANTIATE_RUN)
HOCBF_EXPRESSION_SCALARS_AD(HOCBF_EXPRESSION_INSTANTIATE_RUN_JOINT)
