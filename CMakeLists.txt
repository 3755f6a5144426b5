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

# Optimisation and debug information of the sanitizer build. -O1 with line tables only (-g1:
# file and line in every report) compiles two to four times faster than -O3 -g, whose full debug
# information of the instrumented, inlined Eigen code dominates the build (docs/reliability.md,
# "Sanitizers"); -O1 is also the level the sanitizers' documentation recommends.
set(AIAUV_SANITIZE_OPT_FLAGS "-O1 -g1" CACHE STRING
    "Optimisation and debug-info flags of the AIAUV_SANITIZE build (they override the build type's -O)")
if(AIAUV_SANITIZE)
  # Every target, the tests included: a sanitizer runtime needs the whole binary instrumented.
  # UB aborts at the first report so that a test fails instead of printing and passing.
  # GCC 12 reports false maybe-uninitialized warnings inside libstdc++ (<regex>'s std::function)
  # when sanitizers instrument it; -Werror would turn them into errors.
  separate_arguments(_aiauv_sanitize_opt UNIX_COMMAND "${AIAUV_SANITIZE_OPT_FLAGS}")
  add_compile_options(${_aiauv_sanitize_opt} -fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense
             sunnonlinsolfixedpoint)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(ZLIB REQUIRED)  # the recorder deflates its chunks itself (src/io/hdf5_writer.cpp)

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
  # -ffp-contract=off: on FMA hardware GCC would fuse a * b + c differently in formulations the
  # tests compare to the bit (a fast path against the general one), so keep the portable
  # build's rounding of each product and sum; the vector width still comes from the machine.
  target_compile_options(aiauv_warnings INTERFACE -march=native -Wno-maybe-uninitialized
                                                  -ffp-contract=off)
endif()

# Version and git revision, for provenance in outputs and `aiauv-sim --version`: written at
# configure time and again at every build (cmake/git_revision.cmake), so that a commit in a
# configured tree is what the next build's runs record.
find_package(Git QUIET)
set(AIAUV_VERSION_ARGS -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
    -DIN=${CMAKE_CURRENT_SOURCE_DIR}/src/version.cpp.in
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp -DGIT=${GIT_EXECUTABLE}
    -DPROJECT_VERSION=${PROJECT_VERSION} -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE})
execute_process(COMMAND ${CMAKE_COMMAND} ${AIAUV_VERSION_ARGS} -P
                        ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_revision.cmake)
add_custom_target(aiauv_git_revision
                  COMMAND ${CMAKE_COMMAND} ${AIAUV_VERSION_ARGS} -P
                          ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_revision.cmake
                  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp
                  COMMENT "Git revision for the provenance" VERBATIM)

# One static library per layer (docs/architecture.md), lowest first; each links only the layers
# below it, so a symbol of a higher layer cannot be used, and cmake/check_layers.cmake (run on
# every build and by ctest) refuses an #include of a higher layer. A module's sources are every
# src/<module>/*.cpp: a new file in a module needs no CMake change.
# Include directories and the warnings are build-tree properties ($<BUILD_INTERFACE:...>): the
# installed package (below) points at the installed headers and carries no warning flags.
include(GNUInstallDirs)
set(AIAUV_PUBLIC_INCLUDE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Every layer library is position-independent code, so that the same objects link into the
# executable and into shared objects: the Python extension (python/CMakeLists.txt), a user's
# own shared library built against the installed SDK. -fno-semantic-interposition keeps the
# code what -fPIE makes of it (calls inside a library stay direct and inlinable; nothing here is
# meant to be interposed); docs/performance.md measures it.
add_library(aiauv_pic INTERFACE)
target_compile_options(aiauv_pic INTERFACE -fno-semantic-interposition)
add_library(aiauv_version STATIC ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp)
add_dependencies(aiauv_version aiauv_git_revision)
set_target_properties(aiauv_version PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(aiauv_version PRIVATE $<BUILD_INTERFACE:aiauv_pic>)
target_include_directories(aiauv_version PUBLIC ${AIAUV_PUBLIC_INCLUDE})
target_link_libraries(aiauv_version PRIVATE $<BUILD_INTERFACE:aiauv_warnings>)

# aiauv_add_module(NAME [DEPENDS module...] [PRIVATE_LIBS target...])
function(aiauv_add_module name)
  cmake_parse_arguments(ARG "" "" "DEPENDS;PRIVATE_LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(aiauv_${name} STATIC ${sources})
  add_library(aiauv::${name} ALIAS aiauv_${name})
  target_include_directories(aiauv_${name} PUBLIC ${AIAUV_PUBLIC_INCLUDE}
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  list(TRANSFORM ARG_DEPENDS PREPEND aiauv_)
  target_link_libraries(aiauv_${name} PUBLIC Eigen3::Eigen ${ARG_DEPENDS}
                                      PRIVATE ${ARG_PRIVATE_LIBS} $<BUILD_INTERFACE:aiauv_warnings>
                                              $<BUILD_INTERFACE:aiauv_pic>)
  set_target_properties(aiauv_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_dependencies(aiauv_${name} aiauv_check_layers)
endfunction()

# The layering check, before any module compiles; re-run when a source or header changes.
file(GLOB_RECURSE AIAUV_LAYERED_FILES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/include/aiauv/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/src/*.hpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/check_layers.stamp
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR} -P
          ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layers.cmake
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/check_layers.stamp
  DEPENDS ${AIAUV_LAYERED_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layers.cmake
  COMMENT "Checking the layering of include/ and src/ (cmake/check_layers.cmake)"
  VERBATIM)
add_custom_target(aiauv_check_layers DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/check_layers.stamp)

aiauv_add_module(math)
aiauv_add_module(model DEPENDS math)
# The strip drag's station loop vectorises its square roots only without errno (the arguments
# are sums of squares; sqrt is correctly rounded either way, so results do not change).
set_source_files_properties(src/model/link_physics.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
aiauv_add_module(dynamics DEPENDS model)
aiauv_add_module(actuation DEPENDS dynamics)
aiauv_add_module(system DEPENDS dynamics)
aiauv_add_module(kinematic_control DEPENDS system)
aiauv_add_module(control DEPENDS kinematic_control actuation)
aiauv_add_module(sim DEPENDS kinematic_control actuation system
                 PRIVATE_LIBS SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
                              SUNDIALS::sunlinsoldense SUNDIALS::sunnonlinsolfixedpoint)
aiauv_add_module(io DEPENDS system PRIVATE_LIBS yaml-cpp HDF5::HDF5 ZLIB::ZLIB)
aiauv_add_module(analysis DEPENDS io PRIVATE_LIBS yaml-cpp)
# Replays of run files (`aiauv-sim view`, docs/replay.md). The HTML page embeds three.js, read
# at build time from Debian's libjs-three (scripts/setup.sh installs it); without it the module
# builds and `view` refuses HTML output only.
aiauv_add_module(replay DEPENDS io PRIVATE_LIBS yaml-cpp)
find_file(AIAUV_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH
          DOC "three.js for the replay page (Debian's libjs-three)")
set(_three "${AIAUV_THREE_JS}")
if(NOT _three)
  set(_three "")
  message(STATUS "three.js not found (apt-get install libjs-three, or scripts/setup.sh): "
                 "`aiauv-sim view` cannot write HTML replays")
endif()
set(AIAUV_REPLAY_ASSETS ${CMAKE_CURRENT_BINARY_DIR}/generated/replay_assets.cpp)
add_custom_command(
  OUTPUT ${AIAUV_REPLAY_ASSETS}
  COMMAND ${CMAKE_COMMAND} -DOUT=${AIAUV_REPLAY_ASSETS}
          -DHTML=${CMAKE_CURRENT_SOURCE_DIR}/src/replay/viewer/viewer.html
          -DJS=${CMAKE_CURRENT_SOURCE_DIR}/src/replay/viewer/viewer.js -DTHREE=${_three}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_replay_assets.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/replay/viewer/viewer.html
          ${CMAKE_CURRENT_SOURCE_DIR}/src/replay/viewer/viewer.js ${_three}
          ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_replay_assets.cmake
  COMMENT "Embedding the replay page's assets"
  VERBATIM)
target_sources(aiauv_replay PRIVATE ${AIAUV_REPLAY_ASSETS})
# dlopen for velocity-law plug-ins (src/app/velocity_law_plugin.cpp).
aiauv_add_module(app DEPENDS control sim io analysis version PRIVATE_LIBS yaml-cpp ${CMAKE_DL_LIBS})
target_compile_definitions(aiauv_app PRIVATE
  AIAUV_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs"
  AIAUV_YAML_CPP_VERSION="${yaml-cpp_VERSION}")

# Everything below the command line, for the tests, benchmarks and fuzz targets, and installed
# as aiauv::aiauv: every layer library, highest first (the order a static link needs).
set(AIAUV_LAYER_LIBRARIES aiauv_app aiauv_replay aiauv_analysis aiauv_io aiauv_sim aiauv_control
    aiauv_kinematic_control aiauv_system aiauv_actuation aiauv_dynamics aiauv_model aiauv_math
    aiauv_version)
add_library(aiauv INTERFACE)
target_link_libraries(aiauv INTERFACE ${AIAUV_LAYER_LIBRARIES})
if(AIAUV_SANITIZE)
  # Whatever builds against the instrumented libraries (the installed SDK's users included:
  # tests/sdk_example.sh) must be instrumented too: besides the runtimes, Eigen allocates
  # differently under ASan (its own aligned malloc), so a plain consumer frees an instrumented
  # library's Eigen storage with the wrong free.
  target_compile_options(aiauv INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=undefined)
  target_link_options(aiauv INTERFACE -fsanitize=address,undefined)
endif()
# The public headers and Eigen, nothing to link: what a velocity-law plug-in builds against
# (installed as aiauv::headers, docs/extending.md).
add_library(aiauv_headers INTERFACE)
add_library(aiauv::headers ALIAS aiauv_headers)
target_include_directories(aiauv_headers INTERFACE ${AIAUV_PUBLIC_INCLUDE})
target_link_libraries(aiauv_headers INTERFACE Eigen3::Eigen)

add_executable(aiauv-sim
  src/cli/main.cpp
  src/cli/authoring.cpp
  src/cli/inspect_command.cpp
  src/cli/run_command.cpp
  src/cli/summary_command.cpp
  src/cli/compare_command.cpp
  src/cli/sweep_command.cpp
  src/cli/view_command.cpp
  src/cli/schema_command.cpp
  src/cli/json_writer.cpp
  src/cli/output_guard.cpp
  src/cli/read_watchdog.cpp
  src/cli/number_checks.cpp
)
target_include_directories(aiauv-sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(aiauv-sim PRIVATE aiauv CLI11::CLI11 aiauv_warnings)
set_target_properties(aiauv-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The installed SDK (docs/architecture.md, "Install layout"): the binary, the public headers,
# the layer libraries, configs/ and scenarios/ under share/aiauv/, and the CMake package
# (find_package(aiauv CONFIG) -> aiauv::aiauv, aiauv::headers).
set(AIAUV_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/aiauv)
set_target_properties(aiauv PROPERTIES EXPORT_NAME aiauv)
set_target_properties(aiauv_headers PROPERTIES EXPORT_NAME headers)
install(TARGETS aiauv-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${AIAUV_LAYER_LIBRARIES} aiauv aiauv_headers EXPORT aiauvTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/aiauv DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY configs scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/aiauv)
install(EXPORT aiauvTargets NAMESPACE aiauv:: DESTINATION ${AIAUV_CMAKE_DIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/aiauvConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/aiauvConfig.cmake
                              INSTALL_DESTINATION ${AIAUV_CMAKE_DIR}
                              PATH_VARS CMAKE_INSTALL_BINDIR CMAKE_INSTALL_DATADIR)
# Before 1.0 a minor version may change the API: only the same major.minor is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/aiauvConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/aiauvConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/aiauvConfigVersion.cmake
        DESTINATION ${AIAUV_CMAKE_DIR})

# The Python package aiauv (python/CMakeLists.txt, docs/python.md); skipped without pybind11.
add_subdirectory(python)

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
