# Benchmarks: speed is measured here, never in tests. Run: build/bench_rl
add_executable(bench_rl bench_rl.cpp)
target_link_libraries(bench_rl PRIVATE game_rl benchmark::benchmark)
set_target_properties(bench_rl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(bench_models bench_models.cpp)
target_link_libraries(bench_models PRIVATE game_models game_data)
set_target_properties(bench_models PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Eigen's activations beside the kernel's: the same source for plain x86-64 and for AVX2 + FMA.
add_library(bench_eigen_x86_64 OBJECT eigen_activations.cpp)
target_compile_definitions(bench_eigen_x86_64 PRIVATE EIGEN_ACTIVATIONS_NAMESPACE=eigen_x86_64)
add_library(bench_eigen_avx2 OBJECT eigen_activations.cpp)
target_compile_definitions(bench_eigen_avx2 PRIVATE EIGEN_ACTIVATIONS_NAMESPACE=eigen_avx2)
target_compile_options(bench_eigen_avx2 PRIVATE -mavx2 -mfma)
foreach(eigen bench_eigen_x86_64 bench_eigen_avx2)
  target_link_libraries(${eigen} PRIVATE Eigen3::Eigen)
  target_include_directories(${eigen} PRIVATE ${PROJECT_SOURCE_DIR})
endforeach()

add_executable(bench_fitness bench_fitness.cpp activation_ulps.cpp $<TARGET_OBJECTS:bench_eigen_x86_64> $<TARGET_OBJECTS:bench_eigen_avx2>)
target_link_libraries(bench_fitness PRIVATE game_fitness game_search)
set_target_properties(bench_fitness PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(bench_keepaway bench_keepaway.cpp)
target_link_libraries(bench_keepaway PRIVATE game_rl benchmark::benchmark)
set_target_properties(bench_keepaway PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
