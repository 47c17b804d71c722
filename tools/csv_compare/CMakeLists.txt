# hocbf-csv-compare: golden-file comparison with tolerances. Standard library
# only; the logic is a library of its own so the tests can call it directly.
add_library(hocbf_csv_compare STATIC csv_compare.cpp)
target_include_directories(hocbf_csv_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(hocbf-csv-compare main.cpp)
target_link_libraries(hocbf-csv-compare PRIVATE hocbf_csv_compare)
