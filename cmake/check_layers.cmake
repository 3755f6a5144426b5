# The layering rule of docs/architecture.md, checked on every build and by ctest:
# a file of module M (include/aiauv/M/..., src/M/...) may include headers of M and of the modules
# below it, never above. Run as
#   cmake -DROOT=<source dir> [-DEXPECT_FAILURE=ON] -P cmake/check_layers.cmake
# It prints every upward include (file:line: M includes N) and fails when there is one.
# EXPECT_FAILURE inverts the verdict: the test that proves the check can fail runs it on a
# fixture tree with a planted upward include (tests/layering/).
cmake_minimum_required(VERSION 3.20)

# Lowest first. `aiauv/version.hpp` (no module) is below everything.
set(LAYERS math model dynamics actuation system kinematic_control control sim io analysis replay app cli)

if(NOT DEFINED ROOT)
  message(FATAL_ERROR "check_layers: pass -DROOT=<source dir>")
endif()

file(GLOB_RECURSE files RELATIVE "${ROOT}"
     "${ROOT}/include/aiauv/*.hpp" "${ROOT}/src/*.hpp" "${ROOT}/src/*.cpp")
set(violations "")
set(checked 0)
foreach(rel IN LISTS files)
  if(rel MATCHES "^include/aiauv/([^/]+)/")
    set(module "${CMAKE_MATCH_1}")
  elseif(rel MATCHES "^src/([^/]+)/")
    set(module "${CMAKE_MATCH_1}")
  else()
    continue()  # aiauv/version.hpp and generated files
  endif()
  list(FIND LAYERS "${module}" own)
  if(own EQUAL -1)
    list(APPEND violations "${rel}: module '${module}' is not in the layer list of cmake/check_layers.cmake")
    continue()
  endif()
  math(EXPR checked "${checked} + 1")
  file(STRINGS "${ROOT}/${rel}" lines)
  set(line_no 0)
  foreach(line IN LISTS lines)
    math(EXPR line_no "${line_no} + 1")
    # Public headers ("aiauv/M/x.hpp") and private ones, relative to src/ ("M/x.hpp").
    if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*\"(aiauv/)?([a-z_]+)/[^\"]+\"")
      set(target "${CMAKE_MATCH_2}")
      list(FIND LAYERS "${target}" other)
      if(other GREATER own)
        list(APPEND violations "${rel}:${line_no}: ${module} includes ${target}, a higher layer")
      endif()
    endif()
  endforeach()
endforeach()

list(LENGTH violations n)
if(EXPECT_FAILURE)
  if(n EQUAL 0)
    message(FATAL_ERROR "check_layers: expected an upward include under ${ROOT}, found none")
  endif()
  message(STATUS "check_layers: found the planted violation(s) as expected:")
  foreach(v IN LISTS violations)
    message(STATUS "  ${v}")
  endforeach()
  return()
endif()
if(n GREATER 0)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "check_layers: ${n} include(s) against the layering "
                      "(docs/architecture.md):\n  ${text}")
endif()
message(STATUS "check_layers: ${checked} files, every include points to the same or a lower layer")
