# The `game` command line. Only threads.cpp touches torch (at::set_num_threads), through the
# light ATen header, so the CLI stays quick to rebuild.
add_library(game_cli STATIC cli.cpp progress.cpp env_commands.cpp agent_commands.cpp threads.cpp)
target_link_libraries(game_cli PUBLIC game_rl game_envs CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt ${TORCH_LIBRARIES})
target_include_directories(game_cli PUBLIC ${PROJECT_SOURCE_DIR}/tools)

add_executable(game main.cpp)
target_link_libraries(game PRIVATE game_cli)
set_target_properties(game PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
