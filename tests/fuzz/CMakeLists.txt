# Fuzz targets, one per reader of user files (tests/fuzz/README.md). Built two ways:
# - GAME_FUZZ=ON (clang; tools/fuzz TARGET SECONDS): libFuzzer with ASan and UBSan, every
#   library compiled with coverage for it (the top-level CMakeLists.txt);
# - otherwise: each target with a replay main, and a ctest that runs its corpus (the seed
#   inputs made from real files, and every finding kept as a regression input) on every build.
add_custom_target(fuzz_targets)  # every target, for `tools/fuzz all`
function(game_fuzz_target name)
  game_is_torch_free(torch_free ${ARGN})
  add_dependencies(fuzz_targets ${name})
  if(GAME_FUZZ)
    add_executable(${name} ${name}.cpp)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${name} ${name}.cpp replay_main.cpp)
    add_test(NAME fuzz.${name}.replay COMMAND ${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set(label unit)
    if(torch_free)
      set(label unit-torch-free)
      add_dependencies(torch_free_tests ${name})
    endif()
    set_tests_properties(fuzz.${name}.replay PROPERTIES LABELS ${label} TIMEOUT 120)
  endif()
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

game_fuzz_target(fuzz_mapping game_mapping game_envs)
game_fuzz_target(fuzz_config game_experiments game_models)
game_fuzz_target(fuzz_agent_file game_rl)
game_fuzz_target(fuzz_dataset_file game_data_torch)
game_fuzz_target(fuzz_models_bundle game_models)
game_fuzz_target(fuzz_npz_dataset game_data)
