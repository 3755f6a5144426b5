# libFuzzer targets (docs/fuzzing.md): configured only with -DAIAUV_FUZZ=ON and clang, which
# instruments the whole library (top-level CMakeLists.txt) with ASan, UBSan and coverage.
set(AIAUV_FUZZ_TARGETS fuzz_robot fuzz_scenario fuzz_set fuzz_hdf5)
foreach(target ${AIAUV_FUZZ_TARGETS})
  add_executable(${target} ${target}.cpp fuzz_support.cpp)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PRIVATE aiauv yaml-cpp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_definitions(${target} PRIVATE AIAUV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
