# Google Benchmark suites; run them from a Release build:
#   ./build/bench/aiauv_bench       plant model (forward dynamics and its stages; the 14x14
#                                   Cholesky against Eigen LLT/LDLT: BM_MassMatrixSolve*) and
#                                   one closed-loop right-hand side per paper controller
#                                   (BM_ClosedLoopRhs/*, PID and FL also with the former
#                                   central-difference zeta_r_dot)
#   ./build/bench/aiauv_bench_sim   end-to-end runs (100 s open loop, RK4 and CVODE)
#   ./build/bench/aiauv_bench_kinematic  the kinematic layer with and without the exact
#                                   zeta_r_dot
#   ./build/bench/aiauv_bench_python  a velocity law written in Python: per call and per
#                                   closed-loop right-hand side, beside the built-in SMC
#   ./build/bench/aiauv_bench_study study planning against the number of cases and of links,
#                                   robot validation against the number of links
add_executable(aiauv_bench bench_dynamics.cpp bench_closed_loop.cpp)
target_link_libraries(aiauv_bench PRIVATE aiauv benchmark::benchmark aiauv_warnings)
# The closed-loop fixture builds the control system as the app does (its private registries).
target_include_directories(aiauv_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(aiauv_bench PRIVATE AIAUV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET aiauv_test_smc_plugin)  # the tests' SMC plug-in: BM_ClosedLoopRhs/SMC_plugin
  target_compile_definitions(aiauv_bench PRIVATE
                             AIAUV_BENCH_SMC_PLUGIN="$<TARGET_FILE:aiauv_test_smc_plugin>")
  add_dependencies(aiauv_bench aiauv_test_smc_plugin)
endif()

add_executable(aiauv_bench_sim bench_simulator.cpp)
target_link_libraries(aiauv_bench_sim PRIVATE aiauv benchmark::benchmark aiauv_warnings)
target_compile_definitions(aiauv_bench_sim PRIVATE AIAUV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(aiauv_bench_kinematic bench_kinematic.cpp)
target_link_libraries(aiauv_bench_kinematic PRIVATE aiauv benchmark::benchmark aiauv_warnings)
target_compile_definitions(aiauv_bench_kinematic PRIVATE AIAUV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# A velocity law written in Python (python/python_velocity_law.cpp) against the built-in SMC:
# per call and in the closed loop, with an embedded interpreter (docs/python.md, "Cost").
if(AIAUV_PYTHON_MODULE)
  find_package(Python3 COMPONENTS Interpreter Development.Embed)
  find_package(pybind11 CONFIG QUIET)
endif()
if(AIAUV_PYTHON_MODULE AND TARGET Python3::Python AND TARGET pybind11::headers)
  add_executable(aiauv_bench_python bench_python_law.cpp
                 ${PROJECT_SOURCE_DIR}/python/python_velocity_law.cpp)
  target_include_directories(aiauv_bench_python PRIVATE ${PROJECT_SOURCE_DIR}/src
                                                        ${PROJECT_SOURCE_DIR}/python)
  target_link_libraries(aiauv_bench_python PRIVATE aiauv benchmark::benchmark pybind11::headers
                                                   Python3::Python
                                                   aiauv_warnings)
  target_compile_definitions(aiauv_bench_python PRIVATE AIAUV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # pybind11's namespace is hidden: classes holding its objects must be too (as in a module).
  set_target_properties(aiauv_bench_python PROPERTIES CXX_VISIBILITY_PRESET hidden
                        VISIBILITY_INLINES_HIDDEN ON)
endif()
add_executable(aiauv_bench_study bench_study.cpp)
target_link_libraries(aiauv_bench_study PRIVATE aiauv benchmark::benchmark aiauv_warnings)

add_subdirectory(mujoco)
