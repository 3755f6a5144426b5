find_package(GTest REQUIRED)
include(GoogleTest)

# Per-test time limits in seconds; instrumented builds (AIAUV_SANITIZE, several times slower,
# scripts/sanitize.sh) get ten times as long, since a test's own limit overrides ctest --timeout.
if(AIAUV_SANITIZE)
  set(AIAUV_TIMEOUT_SCALE 10)
else()
  set(AIAUV_TIMEOUT_SCALE 1)
endif()
function(aiauv_test_timeout test seconds)
  math(EXPR scaled "${seconds} * ${AIAUV_TIMEOUT_SCALE}")
  set_tests_properties(${test} PROPERTIES TIMEOUT ${scaled})
endfunction()

# Tests whose Python loads the package's extension (aiauv._core). Under the sanitizers the
# interpreter is not instrumented: the ASan runtime must come first, so it is preloaded, with
# libstdc++ (the interpreter does not link it, and ASan's __cxa_throw interceptor needs it at
# start-up, or the first C++ exception aborts). LeakSanitizer is off in these processes: at exit
# the interpreter keeps allocations that are not the project's; every other test checks leaks.
if(AIAUV_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE AIAUV_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                  OUTPUT_VARIABLE AIAUV_STDCXX_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
function(aiauv_python_extension_test test)
  if(AIAUV_SANITIZE)
    set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT
                 "LD_PRELOAD=${AIAUV_ASAN_RUNTIME}:${AIAUV_STDCXX_RUNTIME}"
                 "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:detect_stack_use_after_return=1")
  endif()
endfunction()

# A test script of tests/ run by `shell` with the simulator and Debian's python3 as its
# arguments, from the source tree: exit code 77 (a Python module missing) is a skip, and its
# Python may load the package's extension.
function(aiauv_python_script_test test shell script seconds)
  add_test(NAME ${test}
           COMMAND ${shell} ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:aiauv-sim>
                   /usr/bin/python3
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${test} PROPERTIES SKIP_RETURN_CODE 77)
  aiauv_test_timeout(${test} ${seconds})
  aiauv_python_extension_test(${test})
endfunction()

# The GoogleTest tests mirror the modules: tests/<module>/test_*.cpp tests src/<module>/ (the
# module whose code a test exercises; end-to-end tests through the binary are in tests/cli/).
# tests/support/ holds shared test support (reference implementations, test robots, matrix
# comparison). A directory of tests without a module of that name is refused here.
file(GLOB AIAUV_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
list(FILTER AIAUV_TEST_SOURCES EXCLUDE REGEX "/tests/support/")
file(GLOB AIAUV_TESTS_OUTSIDE_MODULES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source IN LISTS AIAUV_TEST_SOURCES AIAUV_TESTS_OUTSIDE_MODULES)
  get_filename_component(dir ${source} DIRECTORY)
  get_filename_component(module ${dir} NAME)
  if(NOT IS_DIRECTORY ${PROJECT_SOURCE_DIR}/src/${module})
    message(FATAL_ERROR "${source}: tests live in tests/<module>/, beside a src/<module>/")
  endif()
endforeach()
file(GLOB AIAUV_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)

add_executable(aiauv_tests ${AIAUV_TEST_SOURCES} ${AIAUV_TEST_SUPPORT})
target_include_directories(aiauv_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(aiauv_tests PRIVATE aiauv yaml-cpp HDF5::HDF5 GTest::gtest GTest::gtest_main aiauv_warnings)
target_compile_definitions(aiauv_tests PRIVATE
  AIAUV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AIAUV_CLI_PATH="$<TARGET_FILE:aiauv-sim>"
  AIAUV_NATIVE_BUILD=$<BOOL:${AIAUV_NATIVE}>)
add_dependencies(aiauv_tests aiauv-sim)

# Velocity-law plug-ins for tests/app/test_velocity_law_plugin.cpp (stage_law_plugin: for
# tests/sim/test_closed_loop_stages.cpp), built as a user would: MODULE
# libraries against the public headers only (aiauv::headers, nothing of the project linked).
# faulty_plugin_v99 is the same source claiming interface version 99, faulty_plugin_bad_list the
# same with a broken parameter list, faulty_plugin_v3 the same exporting only a v3 entry point,
# faulty_plugin_align32 the same with Eigen aligned to 32 bytes (as an -mavx build would be);
# smc_plugin_v1 is the SMC plug-in built against the headers of interface version 1
# (plugins/interface_v1/, before VelocityLawInputs::model_stages).
function(aiauv_test_plugin name source)
  add_library(${name} MODULE plugins/${source})
  target_link_libraries(${name} PRIVATE aiauv::headers aiauv_warnings)
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)
  add_dependencies(aiauv_tests ${name})
endfunction()
aiauv_test_plugin(aiauv_test_smc_plugin smc_plugin.cpp)
aiauv_test_plugin(aiauv_test_faulty_plugin faulty_plugin.cpp)
aiauv_test_plugin(aiauv_test_faulty_plugin_v99 faulty_plugin.cpp)
target_compile_definitions(aiauv_test_faulty_plugin_v99 PRIVATE AIAUV_TEST_PLUGIN_INTERFACE_VERSION=99)
aiauv_test_plugin(aiauv_test_faulty_plugin_bad_list faulty_plugin.cpp)
target_compile_definitions(aiauv_test_faulty_plugin_bad_list PRIVATE AIAUV_TEST_PLUGIN_BAD_LIST=1)
aiauv_test_plugin(aiauv_test_faulty_plugin_v3 faulty_plugin.cpp)
target_compile_definitions(aiauv_test_faulty_plugin_v3 PRIVATE AIAUV_TEST_PLUGIN_EXPORT_V3=1)
aiauv_test_plugin(aiauv_test_faulty_plugin_align32 faulty_plugin.cpp)
target_compile_definitions(aiauv_test_faulty_plugin_align32 PRIVATE EIGEN_MAX_ALIGN_BYTES=32)
aiauv_test_plugin(aiauv_test_no_entry_point no_entry_point.cpp)
aiauv_test_plugin(aiauv_test_joint_task_plugin joint_task_plugin.cpp)
aiauv_test_plugin(aiauv_test_stage_law_plugin stage_law_plugin.cpp)
aiauv_test_plugin(aiauv_test_smc_plugin_v1 smc_plugin.cpp)
target_include_directories(aiauv_test_smc_plugin_v1 BEFORE PRIVATE
                           ${CMAKE_CURRENT_SOURCE_DIR}/plugins/interface_v1)
target_compile_definitions(aiauv_test_smc_plugin_v1 PRIVATE AIAUV_TEST_PLUGIN_INTERFACE_V1=1)
target_compile_definitions(aiauv_tests PRIVATE
  AIAUV_TEST_SMC_PLUGIN="$<TARGET_FILE:aiauv_test_smc_plugin>"
  AIAUV_TEST_STAGE_LAW_PLUGIN="$<TARGET_FILE:aiauv_test_stage_law_plugin>"
  AIAUV_TEST_FAULTY_PLUGIN="$<TARGET_FILE:aiauv_test_faulty_plugin>"
  AIAUV_TEST_FAULTY_PLUGIN_V99="$<TARGET_FILE:aiauv_test_faulty_plugin_v99>"
  AIAUV_TEST_FAULTY_PLUGIN_BAD_LIST="$<TARGET_FILE:aiauv_test_faulty_plugin_bad_list>"
  AIAUV_TEST_FAULTY_PLUGIN_V3="$<TARGET_FILE:aiauv_test_faulty_plugin_v3>"
  AIAUV_TEST_SMC_PLUGIN_V1="$<TARGET_FILE:aiauv_test_smc_plugin_v1>"
  AIAUV_TEST_FAULTY_PLUGIN_ALIGN32="$<TARGET_FILE:aiauv_test_faulty_plugin_align32>"
  AIAUV_TEST_NO_ENTRY_POINT="$<TARGET_FILE:aiauv_test_no_entry_point>"
  AIAUV_TEST_JOINT_TASK_PLUGIN="$<TARGET_FILE:aiauv_test_joint_task_plugin>")
# Labelled "unit": the set scripts/sanitize.sh --unit (and so .ci/run) runs under the sanitizers.
gtest_discover_tests(aiauv_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS unit)

# The figure script (scripts/plot_run.py) on a short run: Debian's python3 with h5py, numpy and
# matplotlib (scripts/setup.sh installs them); skipped (77) where they are missing.
aiauv_python_script_test(plot_run_script bash test_plot_run.sh 300)

# The Python package (python/, docs/python.md): the pytest suite of tests/python with the build
# tree's package and simulator; needs pytest and h5py (python3-pytest, python3-h5py).
if(AIAUV_PYTHON_MODULE)
  execute_process(COMMAND ${AIAUV_PYTHON_EXECUTABLE} -c "import pytest, h5py, numpy"
                  RESULT_VARIABLE _pytest_rc OUTPUT_QUIET ERROR_QUIET)
  if(_pytest_rc EQUAL 0)
    add_test(NAME python_package
             COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
                     AIAUV_SIM=$<TARGET_FILE:aiauv-sim>
                     ${AIAUV_PYTHON_EXECUTABLE} -m pytest ${CMAKE_CURRENT_SOURCE_DIR}/python -q
                     -p no:cacheprovider
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    aiauv_test_timeout(python_package 600)
aiauv_python_extension_test(python_package)
    # In-process runs and velocity laws written in Python (tests/python_run/): a test of its
    # own, so that ctest -j runs it beside the reader's suite; the stage law plug-in is the
    # C++ twin of its model_stages law.
    add_test(NAME python_in_process
             COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
                     AIAUV_SIM=$<TARGET_FILE:aiauv-sim>
                     AIAUV_TEST_STAGE_LAW_PLUGIN=$<TARGET_FILE:aiauv_test_stage_law_plugin>
                     ${AIAUV_PYTHON_EXECUTABLE} -m pytest ${CMAKE_CURRENT_SOURCE_DIR}/python_run
                     -q -p no:cacheprovider
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    aiauv_test_timeout(python_in_process 600)
aiauv_python_extension_test(python_in_process)
  else()
    message(STATUS "${AIAUV_PYTHON_EXECUTABLE} lacks pytest, h5py or numpy "
                   "(python3-pytest, python3-h5py): the test python_package is not added")
  endif()
endif()

# Regression of the paper study: the short version of every scenario of scenarios/paper/ and
# scenarios/paper_restoring/ (and of its fast variant) against the references in
# tests/data/SET_short/ (tests/paper_regression.sh; scripts/update_references.sh regenerates
# them). Tests are named paper_regression_NAME and paper_restoring_regression_NAME.
foreach(set paper paper_restoring)
  file(GLOB AIAUV_PAPER_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/${set}/*.yaml)
  foreach(scenario ${AIAUV_PAPER_SCENARIOS})
    get_filename_component(name ${scenario} NAME_WE)
    if(NOT name MATCHES "_fast$")
      add_test(NAME ${set}_regression_${name}
               COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paper_regression.sh $<TARGET_FILE:aiauv-sim> ${name} ${set}
               WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
      aiauv_test_timeout(${set}_regression_${name} 600)
    endif()
  endforeach()
endforeach()

# The regularised GSTA under CVODE (tests/gsta_regularised_regression.sh) on the short runs of
# the four GSTA paper scenarios, against the exact law's RK4 references.
foreach(set paper paper_restoring)
  foreach(name fig3_gsta fig8_gsta_table3)
    add_test(NAME ${set}_gsta_smooth_regression_${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gsta_regularised_regression.sh $<TARGET_FILE:aiauv-sim> ${name} ${set}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    aiauv_test_timeout(${set}_gsta_smooth_regression_${name} 600)
  endforeach()
endforeach()

# The sliding_mode integrator on the restoring set's GSTA closed loops against RK4 computed in
# the test (tests/sliding_mode_closed_loop.sh: 4 s from a moving start, task errors within 1e-4).
foreach(name fig3_gsta fig8_gsta_table3)
  add_test(NAME sliding_mode_closed_loop_${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sliding_mode_closed_loop.sh $<TARGET_FILE:aiauv-sim> ${name} paper_restoring
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  aiauv_test_timeout(sliding_mode_closed_loop_${name} 600)
endforeach()

# scripts/envelope_deviation.py on runs inside and outside an envelope of shifted references.
aiauv_python_script_test(envelope_deviation_script sh test_envelope_deviation.sh 300)

# Every scenario of scenarios/vms/ (docs/vms.md): its run matches tests/data/vms_short/NAME.h5
# and its tasks converge (tests/vms_regression.sh). Tests are named vms_regression_NAME.
file(GLOB AIAUV_VMS_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/vms/*.yaml)
foreach(scenario ${AIAUV_VMS_SCENARIOS})
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME vms_regression_${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/vms_regression.sh $<TARGET_FILE:aiauv-sim> ${name}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  aiauv_test_timeout(vms_regression_${name} 600)
endforeach()

# The installed SDK (tests/sdk_example.sh): install into a temporary prefix, build
# examples/custom_law/ against it with find_package(aiauv), run its two scenarios.
add_test(NAME sdk_example
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk_example.sh ${PROJECT_BINARY_DIR} ${CMAKE_CXX_COMPILER})
aiauv_test_timeout(sdk_example 300)

# The paper's claims both ways on one run of the main job (both fast sets, ~20 s on 2 cores):
# paper_claims.py --check exits 0 on the restoring set, 1 on the nominal set.
aiauv_python_script_test(paper_restoring_claims bash test_restoring_claims.sh 900)

# The paper-study script itself (scripts/reproduce_paper.sh), on the fast fig2_smc run of each
# set, from another working directory.
add_test(NAME reproduce_paper_script
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_reproduce_paper.sh $<TARGET_FILE:aiauv-sim> /usr/bin/python3
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
aiauv_test_timeout(reproduce_paper_script 300)
aiauv_python_extension_test(reproduce_paper_script)

# Replays (`aiauv-sim view`, docs/replay.md). replay_browser opens the HTML page in headless
# Chromium (Debian's chromium, scripts/setup.sh) with the network off and checks the drawing
# against the run file; replay_files reads the glTF export back, checks the bad-input errors,
# every robot of configs/robots/, open-loop, failed, interrupted and decimated runs and the
# videos. Both need Debian's python3 with h5py, numpy, PIL and yaml; a missing chromium or
# module skips (77) with the reason.
add_test(NAME replay_browser
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/replay/test_replay_browser.py
                 $<TARGET_FILE:aiauv-sim> ${PROJECT_SOURCE_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(replay_browser PROPERTIES SKIP_RETURN_CODE 77)
aiauv_test_timeout(replay_browser 600)
add_test(NAME replay_files
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/replay/test_replay_files.py
                 $<TARGET_FILE:aiauv-sim> ${PROJECT_SOURCE_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(replay_files PROPERTIES SKIP_RETURN_CODE 77)
aiauv_test_timeout(replay_files 600)
# A study through scripts/slurm_sweep.sbatch on a real single-node Slurm that the test starts and
# stops itself (tests/slurm/real_slurm_test.sh, docs/sweeps.md): sbatch --wait --array, scancel of
# a task mid-case, resubmission, --collect against a --jobs 2 run. Needs root and the packages
# munge and slurm-wlm (scripts/setup.sh); skipped (77) otherwise.
add_test(NAME real_slurm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/real_slurm_test.sh $<TARGET_FILE:aiauv-sim>)
set_tests_properties(real_slurm PROPERTIES SKIP_RETURN_CODE 77)
aiauv_test_timeout(real_slurm 300)
# A small soak of the sweep (scripts/soak_sweep.sh; the 400-case run is documented in
# docs/sweeps.md): 40 cases under random SIGKILLs of workers and of the sweep, resumed until
# done, the table bit-identical to an undisturbed run and no case run twice at once.
add_test(NAME soak_sweep_small
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/soak_sweep.sh --cases 40 --kills 6 --seed 7)
set_tests_properties(soak_sweep_small PROPERTIES ENVIRONMENT AIAUV_SIM=$<TARGET_FILE:aiauv-sim>)
aiauv_test_timeout(soak_sweep_small 300)
# scripts/time_gsta_studies.sh on a reduced robustness study (4 cases each way): the variant
# study it writes runs the GSTA on RK4, its table and ratios (tests/test_time_gsta_studies.sh).
aiauv_python_script_test(time_gsta_studies_script bash test_time_gsta_studies.sh 300)
# scripts/work_precision.sh on 0.2 s of a nominal and a restoring-set (SET/NAME) GSTA scenario
# (tests/test_work_precision.sh).
aiauv_python_script_test(work_precision_script bash test_work_precision.sh 300)

# The layering rule (cmake/check_layers.cmake, also run on every build): on the real tree it must
# pass; on tests/layering/fixture, with one planted upward include among allowed ones, it must
# report exactly that include (proof that the check can fail).
add_test(NAME layering_check
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
add_test(NAME layering_check_detects_upward_include
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/layering/fixture -DEXPECT_FAILURE=ON
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(layering_check_detects_upward_include PROPERTIES
  PASS_REGULAR_EXPRESSION "include/aiauv/math/planted_upward.hpp:4: math includes app, a higher layer"
  FAIL_REGULAR_EXPRESSION "allowed.cpp")

# Relative links of README.md and docs/*.md (tests/check_doc_links.py, Debian's python3): every
# target file exists inside the repository and every #anchor is a heading of its target. On
# tests/data/docs_links_fixture, with one planted missing file and one planted missing anchor
# among good links, it must report exactly those two (proof that the check can fail).
add_test(NAME docs_links
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_links.py --root ${PROJECT_SOURCE_DIR})
add_test(NAME docs_links_detects_broken
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_links.py
                 --root ${CMAKE_CURRENT_SOURCE_DIR}/data/docs_links_fixture
                 --expect-problem "no such file 'docs/no_such_file.md'"
                 --expect-problem "no heading '#no-such-heading' in README.md")
set_tests_properties(docs_links_detects_broken PROPERTIES
  PASS_REGULAR_EXPRESSION "every expected problem found, no other")

# The key tables of docs/*.md between `<!-- generated: aiauv-sim ... -->` comments equal what the
# command prints from the readers' declarations (scripts/update_doc_tables.py rewrites them); on
# tests/doc_tables/fixture, with one stale table, the check must fail (proof that it can).
add_test(NAME doc_tables
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/update_doc_tables.py
                 $<TARGET_FILE:aiauv-sim> --check)
add_test(NAME doc_tables_detect_a_stale_table
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/update_doc_tables.py
                 $<TARGET_FILE:aiauv-sim> --check --root ${CMAKE_CURRENT_SOURCE_DIR}/doc_tables/fixture)
set_tests_properties(doc_tables_detect_a_stale_table PROPERTIES
  PASS_REGULAR_EXPRESSION "stale.md:6: the table of `aiauv-sim schema scenario --markdown output` differs")

# The JSON Schema of scenario files (`aiauv-sim schema scenario`) with Debian's python3-jsonschema
# (tests/check_scenario_schema.py): a valid draft 2020-12 schema, every shipped scenario,
# controller and task file valid, and wrong files refused at the expected path by the schema and
# at the same key path by the loader.
add_test(NAME scenario_schema
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_scenario_schema.py
                 $<TARGET_FILE:aiauv-sim>)

# The JSON Schemas of robot, study and state files (`aiauv-sim schema robot|study|state`) with
# Debian's python3-jsonschema (tests/check_robot_study_schema.py): every shipped robot, study,
# state file and scenario initial_state valid, and wrong files (a misspelt key, a value out of
# range, a wrong type, ...) refused at the expected path by the schema and at the same key path
# by the loader.
add_test(NAME robot_schema
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_robot_study_schema.py
                 $<TARGET_FILE:aiauv-sim> robot)
add_test(NAME study_schema
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_robot_study_schema.py
                 $<TARGET_FILE:aiauv-sim> study)
add_test(NAME state_schema
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_robot_study_schema.py
                 $<TARGET_FILE:aiauv-sim> state)

# No work-log words in the tree (tests/check_logbook_words.sh holds the list): every git-tracked
# text file must pass; on a copy of tests/logbook_words/fixture (near misses and a binary file)
# with one word planted at run time, the check must report exactly that line and exit 1 (proof
# that it can fail).
add_test(NAME no_logbook_words
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_logbook_words.sh ${PROJECT_SOURCE_DIR})
add_test(NAME no_logbook_words_detects_planted_word
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_check_logbook_words.sh)
