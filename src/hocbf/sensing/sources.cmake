# Sources of the sensing concern (explicit list).
list(APPEND HOCBF_CORE_SOURCES
  ${HOCBF_SRC}/sensing/chi_squared.cpp
  ${HOCBF_SRC}/sensing/discrete_prediction.cpp
  ${HOCBF_SRC}/sensing/estimation_pipeline.cpp
  ${HOCBF_SRC}/sensing/estimator.cpp
  ${HOCBF_SRC}/sensing/extended_kalman_filter.cpp
  ${HOCBF_SRC}/sensing/measurement_model.cpp
  ${HOCBF_SRC}/sensing/random.cpp
  ${HOCBF_SRC}/sensing/sensing_model.cpp
  ${HOCBF_SRC}/sensing/sensor_readings.cpp
  ${HOCBF_SRC}/sensing/stealthy_attack.cpp
  ${HOCBF_SRC}/sensing/unscented_kalman_filter.cpp
  ${HOCBF_SRC}/sensing/worst_case.cpp)
