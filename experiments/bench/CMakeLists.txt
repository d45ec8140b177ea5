# Benchmarks: speed is measured here, never in tests. Run: build/bench_rl
add_executable(bench_rl bench_rl.cpp)
target_link_libraries(bench_rl PRIVATE game_rl benchmark::benchmark)
set_target_properties(bench_rl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(bench_models bench_models.cpp)
target_link_libraries(bench_models PRIVATE game_models game_data)
set_target_properties(bench_models PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(bench_fitness bench_fitness.cpp)
target_link_libraries(bench_fitness PRIVATE game_fitness game_search)
set_target_properties(bench_fitness PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(bench_keepaway bench_keepaway.cpp)
target_link_libraries(bench_keepaway PRIVATE game_rl benchmark::benchmark)
set_target_properties(bench_keepaway PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
