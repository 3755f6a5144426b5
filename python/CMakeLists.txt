# The Python package aiauv (docs/python.md): python/aiauv/*.py and the pybind11 extension
# aiauv._core, laid out in ${CMAKE_BINARY_DIR}/python/aiauv so that PYTHONPATH=build/python
# imports it from the build tree, and installed into the prefix's Python site directory.
# Needs Debian's pybind11-dev and python3-dev (scripts/setup.sh); without them it is skipped.

# The project's Python is Debian's /usr/bin/python3 (it has numpy and h5py; a pyenv python3
# earlier in PATH does not): found first unless Python3_EXECUTABLE says otherwise.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "pybind11 or the Python headers not found (Debian: pybind11-dev, python3-dev): "
                 "the Python package aiauv is not built")
  set(AIAUV_PYTHON_MODULE OFF PARENT_SCOPE)
  return()
endif()
message(STATUS "Python package aiauv: ${Python3_EXECUTABLE} ${Python3_VERSION}, "
               "pybind11 ${pybind11_VERSION}")
set(AIAUV_PYTHON_MODULE ON PARENT_SCOPE)
set(AIAUV_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)

set(package_dir ${CMAKE_BINARY_DIR}/python/aiauv)
# NO_EXTRAS: no link-time optimisation (it would recompile the reader at every link).
# The extension links the simulator's own layer libraries (position-independent, CMakeLists.txt):
# a run from Python executes the objects `aiauv-sim run` executes. --exclude-libs keeps their
# symbols out of the extension's dynamic symbol table.
pybind11_add_module(aiauv_python_core MODULE NO_EXTRAS core.cpp robot.cpp run.cpp
                    python_velocity_law.cpp)
target_include_directories(aiauv_python_core PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(aiauv_python_core PRIVATE ${AIAUV_LAYER_LIBRARIES} yaml-cpp HDF5::HDF5
                                                aiauv_warnings)
target_link_options(aiauv_python_core PRIVATE -Wl,--exclude-libs,ALL)
target_compile_definitions(aiauv_python_core PRIVATE AIAUV_VERSION="${PROJECT_VERSION}")
set_target_properties(aiauv_python_core PROPERTIES OUTPUT_NAME _core CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The pure-Python modules, copied next to the extension on every build.
file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/aiauv/*.py)
set(copied)
foreach(source ${python_sources})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${package_dir}/${name}
                     DEPENDS ${source} VERBATIM)
  list(APPEND copied ${package_dir}/${name})
endforeach()
add_custom_target(aiauv_python ALL DEPENDS ${copied} aiauv_python_core)

# Relative to the install prefix: lib/python3.X/site-packages (the posix_prefix scheme, where
# `pip install --prefix` puts packages). Debian's own Python searches
# /usr/local/lib/python3/dist-packages instead: set this to lib/python3/dist-packages there.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
          "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '', 'base': ''}).lstrip('/'))"
  OUTPUT_VARIABLE default_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(AIAUV_PYTHON_INSTALL_DIR "${default_site}" CACHE STRING
    "Where `cmake --install` puts the Python package aiauv, relative to the prefix")
install(TARGETS aiauv_python_core LIBRARY DESTINATION ${AIAUV_PYTHON_INSTALL_DIR}/aiauv
        COMPONENT python)
install(FILES ${python_sources} DESTINATION ${AIAUV_PYTHON_INSTALL_DIR}/aiauv COMPONENT python)
