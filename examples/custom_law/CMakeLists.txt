# A velocity law of its own, built outside aiauv-sim against the installed SDK (README.md):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build
cmake_minimum_required(VERSION 3.20)
project(aiauv_custom_law LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(aiauv 0.1 CONFIG REQUIRED)

# The law: a MODULE library (loaded by aiauv-sim with dlopen); the public headers and Eigen only.
add_library(pd_restoring_law MODULE pd_restoring_law.cpp)
target_link_libraries(pd_restoring_law PRIVATE aiauv::headers)

# A program on the simulator's libraries (aiauv::aiauv): loads a scenario and reports its law.
add_executable(check_scenario check_scenario.cpp)
target_link_libraries(check_scenario PRIVATE aiauv::aiauv)
