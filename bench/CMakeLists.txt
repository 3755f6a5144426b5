# Google Benchmark suite; run a Release build:  ./build/bench/aiauv_bench
add_executable(aiauv_bench bench_dynamics.cpp)
target_link_libraries(aiauv_bench PRIVATE aiauv benchmark::benchmark aiauv_warnings)
target_compile_definitions(aiauv_bench PRIVATE AIAUV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
