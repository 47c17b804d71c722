# A program of your own on the installed hocbf-sim library (docs/cpp-api.md):
#   cmake -S examples/cpp/consumer -B consumer-build -DCMAKE_PREFIX_PATH=DIR
#   cmake --build consumer-build && consumer-build/run_scenario SCENARIO.yaml [KEY=VALUE...]
cmake_minimum_required(VERSION 3.18)
project(hocbf_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(hocbf REQUIRED)
add_executable(run_scenario run_scenario.cpp)
target_link_libraries(run_scenario PRIVATE hocbf::core)
