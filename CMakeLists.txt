cmake_minimum_required(VERSION 3.20)
project(aiauv-sim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AIAUV_WERROR "Treat compiler warnings as errors" ON)
option(AIAUV_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AIAUV_BUILD_BENCHMARKS "Build the Google Benchmark suite when Google Benchmark is found" ON)
option(AIAUV_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; instruments everything with ASan and UBSan)" OFF)
option(AIAUV_NATIVE "Optimise for the build machine (-march=native); off keeps binaries portable across cluster nodes" OFF)
option(AIAUV_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize.sh)" OFF)

if(AIAUV_SANITIZE)
  # Every target, the tests included: a sanitizer runtime needs the whole binary instrumented.
  # UB aborts at the first report so that a test fails instead of printing and passing.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense
             sunnonlinsolfixedpoint)
find_package(HDF5 REQUIRED COMPONENTS C)

if(AIAUV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "AIAUV_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14), see docs/fuzzing.md")
  endif()
  # Coverage for libFuzzer and sanitizers in every target; the fuzz targets add the driver.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings apply to our own targets only; third-party headers come in as SYSTEM includes.
add_library(aiauv_warnings INTERFACE)
target_compile_options(aiauv_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                                -Wconversion -Wno-sign-conversion)
if(AIAUV_WERROR)
  target_compile_options(aiauv_warnings INTERFACE -Werror)
endif()
if(AIAUV_NATIVE)
  # GCC 12 reports false maybe-uninitialized warnings inside its own AVX-512 intrinsics headers.
  target_compile_options(aiauv_warnings INTERFACE -march=native -Wno-maybe-uninitialized)
endif()

# Version and git revision, for provenance in outputs and `aiauv-sim --version`.
find_package(Git QUIET)
set(AIAUV_GIT_REVISION "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12
                  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                  OUTPUT_VARIABLE _rev OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _rc)
  if(_rc EQUAL 0 AND _rev)
    set(AIAUV_GIT_REVISION "${_rev}")
  endif()
endif()
configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp @ONLY)

add_library(aiauv STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp
  src/math/rotation.cpp
  src/math/spatial.cpp
  src/math/dense_cholesky.cpp
  src/model/robot_description.cpp
  src/model/robot_model.cpp
  src/model/link_physics.cpp
  src/dynamics/workspace.cpp
  src/dynamics/kinematics.cpp
  src/dynamics/jacobians.cpp
  src/dynamics/mass_matrix.cpp
  src/dynamics/generalized_forces.cpp
  src/dynamics/forward_dynamics.cpp
  src/dynamics/plant_state.cpp
  src/actuation/thruster_map.cpp
  src/actuation/allocation.cpp
  src/actuation/saturation.cpp
  src/io/input_error.cpp
  src/io/input_file.cpp
  src/io/yaml_reader.cpp
  src/io/robot_loader.cpp
  src/io/state_loader.cpp
  src/io/hdf5_writer.cpp
  src/io/hdf5_reader.cpp
  src/io/run_metrics.cpp
  src/io/hdf5_compare.cpp
  src/sim/rk4_integrator.cpp
  src/sim/cvode_integrator.cpp
  src/sim/actuators.cpp
  src/sim/closed_loop.cpp
  src/sim/measurement_noise.cpp
  src/sim/schedule.cpp
  src/sim/open_loop_control.cpp
  src/sim/recorder.cpp
  src/sim/divergence_guard.cpp
  src/sim/run_loop.cpp
  src/kinematic_control/reference_filter.cpp
  src/kinematic_control/task.cpp
  src/kinematic_control/srmtp.cpp
  src/kinematic_control/kinematic_controller.cpp
  src/control/velocity_controllers.cpp
  src/control/dynamic_control.cpp
  src/io/scenario_loader.cpp
  src/io/scenario_runner.cpp
)
target_include_directories(aiauv PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(aiauv PRIVATE
  AIAUV_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs"
  AIAUV_YAML_CPP_VERSION="${yaml-cpp_VERSION}")
target_link_libraries(aiauv PUBLIC Eigen3::Eigen
                            PRIVATE yaml-cpp HDF5::HDF5 SUNDIALS::cvode SUNDIALS::nvecserial
                                    SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
                                    SUNDIALS::sunnonlinsolfixedpoint aiauv_warnings)

add_executable(aiauv-sim
  src/cli/main.cpp
  src/cli/inspect_command.cpp
  src/cli/run_command.cpp
  src/cli/summary_command.cpp
  src/cli/compare_command.cpp
  src/cli/json_writer.cpp
  src/cli/output_guard.cpp
)
target_include_directories(aiauv-sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(aiauv-sim PRIVATE aiauv CLI11::CLI11 aiauv_warnings)
set_target_properties(aiauv-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(AIAUV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(AIAUV_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(AIAUV_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: benchmarks are not built")
  endif()
endif()
