include(GoogleTest)

# One test binary per unit keeps rebuilds small; all run under ctest.
function(game_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

game_test(mountain_car_test game_envs)
game_test(keepaway_test game_rl)
game_test(keepaway_server_rules_test game_rl)
game_test(tile_coder_test game_rl)
game_test(sarsa_lambda_test game_rl)
game_test(agent_file_test game_rl)
game_test(learning_test game_rl)
game_test(dataset_test game_data_torch)
game_test(decision_process_test game_data_torch)
game_test(search_test game_search)
game_test(rank_sum_test game_stats)
game_test(curve_shape_test game_stats)
game_test(transfer_test game_transfer)
game_test(sarsa_tuning_test game_transfer)
game_test(cmac_weight_transfer_test game_transfer)
game_test(keeper_learning_test game_transfer)
game_test(mapped_fitness_test game_fitness game_data)
game_test(batched_fit_test game_models)
game_test(transition_trainer_test game_models)
target_compile_definitions(transition_trainer_test PRIVATE GAME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# End to end: drives the real `game` binary.
game_test(cli_test game_util nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE GAME_BINARY="$<TARGET_FILE:game>" GAME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_test game)

game_test(experiment_config_test game_experiments)
target_compile_definitions(experiment_config_test PRIVATE GAME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

game_test(experiment_test game_util nlohmann_json::nlohmann_json)
target_compile_definitions(experiment_test PRIVATE GAME_BINARY="$<TARGET_FILE:game>")
add_dependencies(experiment_test game)

# The gamerl Python package, through Debian's /usr/bin/python3: one ctest per test class.
if(GAME_BUILD_PYTHON)
  foreach(case GymnasiumStyle SameAsTheCli KeepawayAec MappingTools)
    add_test(NAME gamerl.${case} COMMAND /usr/bin/python3 -m unittest -v test_gamerl.${case}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(gamerl.${case} PROPERTIES TIMEOUT 300
                         ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR};GAME_BINARY=$<TARGET_FILE:game>;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
