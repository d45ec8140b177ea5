# The `game` command line. Only the commands that handle tensors (models) include torch; the
# rest stay quick to rebuild.
add_library(game_cli STATIC cli.cpp progress.cpp env_commands.cpp agent_commands.cpp train_options.cpp file_options.cpp keepaway_commands.cpp data_commands.cpp models_commands.cpp search_commands.cpp experiment_command.cpp stats_commands.cpp threads.cpp)
target_link_libraries(game_cli PUBLIC game_experiments game_stats game_fitness game_search game_mapping game_models game_data_torch game_data game_rl game_envs CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt ${TORCH_LIBRARIES})
target_include_directories(game_cli PUBLIC ${PROJECT_SOURCE_DIR}/tools)

add_executable(game main.cpp)
target_link_libraries(game PRIVATE game_cli)
set_target_properties(game PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(game_cli PRIVATE GAME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
