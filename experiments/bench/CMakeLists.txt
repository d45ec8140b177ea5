# Benchmarks: speed is measured here, never in tests. Run: build/bench_rl
add_executable(bench_rl bench_rl.cpp)
target_link_libraries(bench_rl PRIVATE game_rl benchmark::benchmark)
set_target_properties(bench_rl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
