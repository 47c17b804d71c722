# Sources of the expression concern (explicit list).
list(APPEND HOCBF_CORE_SOURCES
  ${HOCBF_SRC}/expression/parser.cpp
  ${HOCBF_SRC}/expression/joint_program.cpp
  ${HOCBF_SRC}/expression/scalar_instances_dual.cpp
  ${HOCBF_SRC}/expression/scalar_instances_multi.cpp
  ${HOCBF_SRC}/expression/scalar_instances_ad.cpp
  ${HOCBF_SRC}/expression/scalar_instances_ad2.cpp)
